#pragma once
// The figures of an evaluation (the paper's violin plots per model, trimmed medians marked, optional
// reference medians as markers), drawn by evaluation/plot_eval.py with Debian's /usr/bin/python3 and
// python3-matplotlib, from the per-run CSV (evalRunsCsv) and the report (evalReport: the medians it marks and the
// metric table that says what to draw).
#include <string>

namespace xpmarl {

// Why the figures could not be drawn ("" if they can): no python3 or matplotlib, or a reference medians file
// the script refuses. Checked before the first run.
std::string figuresProblem(const std::string& reference_medians);

// Draws <metric>.png files into dir (created if needed) from runs_csv and report_json (the report as JSON).
// reference_medians: a JSON file or "". Throws Error with the script's message.
void drawFigures(const std::string& runs_csv, const std::string& report_json, const std::string& dir,
                 const std::string& reference_medians);

}  // namespace xpmarl
