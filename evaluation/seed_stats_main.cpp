// xpmarl-seed-stats: the statistics over training seeds (seed_statistics.h) from xpmarl-eval reports. Every
// model entry of the reports whose label is NAME:POLICY (or NAME) is one seed of model NAME (m1..m5, rule), in
// the order given; the per-run values are the report's. For each model and metric with a statistic
// (run_values.h: the collision rates, relative average speed, both centre-line deviations): every seed's value, the median over seeds with its 95 % hierarchical
// bootstrap interval; the change relative to --baseline with its interval; and for every other model the
// one-sided exact permutation test "model < baseline" on the per-seed values. The test has that direction for
// every metric: for a collision rate a small p favours the model, for the speed it says the model is slower.
// Writes JSON (--metrics-output) and Markdown (stdout and --markdown).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "run_values.h"
#include "seed_statistics.h"

namespace {

// The metrics with a per-run statistic (run_values.h), in the table's order.
const std::vector<std::string>& statisticKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const xpmarl::RunValueDef& d : xpmarl::runValueDefs())
      if (d.statistic) k.push_back(d.key);
    return k;
  }();
  return keys;
}

struct Seed {
  std::string label;  // NAME:POLICY as in the report
  std::map<std::string, std::vector<double>> runs;
};

nlohmann::json readReport(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw xpmarl::Error(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw xpmarl::Error(path + ": not JSON (" + e.what() + ")");
  }
}

// model name -> its seeds, in the order of the reports and their entries.
std::vector<std::pair<std::string, std::vector<Seed>>> seedsOf(const std::vector<std::string>& reports) {
  std::vector<std::pair<std::string, std::vector<Seed>>> models;
  for (const std::string& path : reports) {
    const nlohmann::json report = readReport(path);
    try {
      for (const nlohmann::json& m : report.at("models")) {
        Seed s;
        s.label = m.at("model").get<std::string>();
        for (const nlohmann::json& run : m.at("runs"))
          for (const std::string& k : statisticKeys()) s.runs[k].push_back(run.at(k).get<double>());
        const std::string name = s.label.substr(0, s.label.find(':'));
        auto it = std::find_if(models.begin(), models.end(), [&](const auto& e) { return e.first == name; });
        if (it == models.end()) it = models.insert(models.end(), {name, {}});
        it->second.push_back(std::move(s));
      }
    } catch (const nlohmann::json::exception& e) {
      throw xpmarl::Error(path + ": not an xpmarl-eval report (" + e.what() + ")");
    }
  }
  return models;
}

std::vector<std::vector<double>> runsOf(const std::vector<Seed>& seeds, const std::string& metric) {
  std::vector<std::vector<double>> out;
  for (const Seed& s : seeds) out.push_back(s.runs.at(metric));
  return out;
}

std::string fmt(double v, const char* f = "%.3f") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

int seedStats(int argc, char** argv) {
  std::vector<std::string> reports;
  std::string baseline = "m2", metrics_output, markdown;
  xpmarl::BootstrapDef boot;
  CLI::App app("Statistics over training seeds from xpmarl-eval reports (--metrics-output JSON): each entry "
               "NAME:POLICY is one seed of model NAME. Per model and metric: every seed's value (the paper's "
               "statistic of its runs), the median over seeds with a 95 % bootstrap interval (seeds, then runs "
               "within a seed), the change relative to --baseline and a one-sided exact permutation test "
               "'model < baseline' on the per-seed values.",
               "xpmarl-seed-stats");
  xpmarl::configureApp(app);
  app.add_option("reports", reports, "xpmarl-eval reports")->type_name("REPORT.json")->required()->check(xpmarl::inputFile());
  app.add_option("--baseline", baseline, "the model the others are compared with")->type_name("NAME");
  app.add_option("--replicates", boot.replicates, "bootstrap replicates")->type_name("N")->transform(xpmarl::integerAtLeast(100));
  app.add_option("--bootstrap-seed", boot.seed, "seed of the bootstrap")->type_name("N")->transform(xpmarl::unsignedInteger());
  app.add_option("--metrics-output", metrics_output, "the statistics as JSON")->type_name("FILE")->check(xpmarl::outputFile());
  app.add_option("--markdown", markdown, "the Markdown tables")->type_name("FILE")->check(xpmarl::outputFile());
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;

  const auto models = seedsOf(reports);
  const auto base = std::find_if(models.begin(), models.end(), [&](const auto& e) { return e.first == baseline; });
  if (base == models.end()) throw xpmarl::ConfigError({"--baseline " + baseline + ": no such model in the reports"});
  for (const auto& [name, seeds] : models)
    for (const Seed& s : seeds)
      for (const std::string& k : statisticKeys())
        if (s.runs.at(k).size() != seeds.front().runs.at(k).size())
          throw xpmarl::Error(s.label + ": " + std::to_string(s.runs.at(k).size()) + " runs, " + seeds.front().label +
                              " has " + std::to_string(seeds.front().runs.at(k).size()));

  nlohmann::json out{{"reports", reports}, {"baseline", baseline}, {"bootstrap_replicates", boot.replicates},
                     {"bootstrap_seed", boot.seed}, {"metrics", xpmarl::runValueDefsJson()}, {"models", nlohmann::json::array()}};
  std::ostringstream md;
  md << "| model | seeds | metric | median over seeds [95 % CI] | per seed | vs " << baseline
     << " [95 % CI] | p (model < " << baseline << ") |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [name, seeds] : models) {
    nlohmann::json entry{{"model", name}, {"seeds", nlohmann::json::array()}};
    for (const Seed& s : seeds) entry["seeds"].push_back(s.label);
    for (const std::string& k : statisticKeys()) {
      const auto runs = runsOf(seeds, k);
      const xpmarl::SeedSummary s = xpmarl::summarizeSeeds(runs, boot);
      nlohmann::json m{{"per_seed", s.seed_values}, {"median", s.value}, {"ci95", {s.ci95.low, s.ci95.high}}};
      std::string rel = "-", p = "-";
      if (name != baseline) {
        const auto base_runs = runsOf(base->second, k);
        const xpmarl::RelativeChange c = xpmarl::relativeChange(runs, base_runs, boot);
        std::vector<double> base_values;
        for (const auto& r : base_runs) base_values.push_back(xpmarl::trimmedMedian(r));
        const xpmarl::PermutationTest t = xpmarl::permutationTestLess(s.seed_values, base_values);
        m["relative_to_baseline"] = {
            {"value", c.defined ? nlohmann::json(c.value) : nlohmann::json()},
            {"ci95", c.ci_defined ? nlohmann::json{c.ci95.low, c.ci95.high} : nlohmann::json()}};
        m["permutation_test_less"] = {{"observed_mean_difference", t.observed}, {"p_value", t.p_value},
                                      {"permutations", t.permutations}};
        // A change over a baseline of 0 is undefined (JSON null): "n/a".
        rel = (c.defined ? fmt(100 * c.value, "%+.0f %%") : std::string("n/a")) + " [" +
              (c.ci_defined ? fmt(100 * c.ci95.low, "%+.0f") + ", " + fmt(100 * c.ci95.high, "%+.0f") : std::string("n/a")) +
              "]";
        p = fmt(t.p_value, "%.3f") + " (" + std::to_string(t.permutations) + ")";
      }
      entry[k] = m;
      std::string per_seed;
      for (double v : s.seed_values) per_seed += (per_seed.empty() ? "" : ", ") + fmt(v);
      md << "| " << name << " | " << seeds.size() << " | " << k << " | " << fmt(s.value) << " [" << fmt(s.ci95.low)
         << ", " << fmt(s.ci95.high) << "] | " << per_seed << " | " << rel << " | " << p << " |\n";
    }
    out["models"].push_back(entry);
  }
  std::cout << md.str();
  if (!metrics_output.empty()) xpmarl::writeFileAtomically(metrics_output, out.dump(2) + "\n");
  if (!markdown.empty()) xpmarl::writeFileAtomically(markdown, md.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-seed-stats", [&] { return seedStats(argc, argv); });
}
