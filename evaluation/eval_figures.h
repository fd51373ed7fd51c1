#pragma once
// The figures of an evaluation (the paper's violin plots per model, trimmed medians marked, optional
// reference medians as markers), drawn by evaluation/plot_eval.py with Debian's /usr/bin/python3 and
// python3-matplotlib, which read the per-run CSV (evalRunsCsv).
#include <string>

namespace xpmarl {

// Why the figures could not be drawn ("" if they can): no python3 or matplotlib, or a reference medians file
// the script refuses. Checked before the first run.
std::string figuresProblem(const std::string& reference_medians);

// Draws <metric>.png files into dir (created if needed) from runs_csv. reference_medians: a JSON file or "".
// Throws Error with the script's message.
void drawFigures(const std::string& runs_csv, const std::string& dir, const std::string& reference_medians);

}  // namespace xpmarl
