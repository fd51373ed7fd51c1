#pragma once
// The values one run reports, as one table: every program that writes, reads or summarises run values
// (the run's metrics JSON, xpmarl-eval's report, CSV and Markdown table, xpmarl-seed-stats, the figures) takes
// their names, units and definitions from here. Order: the CSV's column order after model and seed.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_session.h"

namespace xpmarl {

struct RunValueDef {
  const char* key;         // the JSON / CSV name
  const char* title;       // what it is, with its unit (figure axes, the report's metric list)
  const char* heading;     // the Markdown column of xpmarl-eval's table; nullptr: not in the table
  const char* format;      // printf format of that column
  bool statistic;          // the report gives its trimmed median and mean; xpmarl-seed-stats compares seeds on it
  bool plotted;            // a figure of xpmarl-eval --figures
  bool integer;            // a count: written as an integer
  bool of_metrics;         // a value of the step metrics alone (RunMetricsSummary), e.g. for the Python env
  double (*of)(const RunResult&);
};

const std::vector<RunValueDef>& runValueDefs();

// The table as JSON, [{"key", "title", "statistic", "plotted"}], for the files that carry it to other
// programs (the report's and xpmarl-seed-stats's "metrics"; evaluation/plot_eval.py draws what it names).
nlohmann::json runValueDefsJson();

// One value per runValueDefs() entry, in that order.
std::vector<double> runValuesOf(const RunResult& result);

}  // namespace xpmarl
