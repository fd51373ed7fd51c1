#pragma once
// The progress line of every long job (a run's steps, an evaluation's runs, a training's iterations):
//   "<what> done/total  <rate> <unit>/s  elapsed <t>  ETA <t>  <detail>"
// On a terminal it is one line redrawn with '\r' at most once per interval; in a log (redraw = false) every
// update is a line of its own. The rate counts only what was done since the line started (a resumed run's
// earlier iterations are not in it), in rate units: items x rate_per_item (e.g. frames per iteration).
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace xpmarl {

struct ProgressDef {
  std::string what = "steps";  // what done/total count
  std::int64_t total = 0;
  std::int64_t first = 0;      // already done when the line starts
  std::int64_t eta_to = 0;     // the ETA is to this count (0: total), e.g. a training's --stop-after
  std::string rate_unit;       // empty: `what`
  double rate_per_item = 1;
  bool redraw = true;
  double interval_s = 1.0;     // redraw: at most one redraw per interval
};

class ProgressLine {
 public:
  ProgressLine(std::ostream* out, ProgressDef def);  // out == nullptr: prints nothing
  // Ends a redrawn line that was not finished, so that an error message after it starts on a line of its own.
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(std::int64_t done, const std::string& detail = "");  // redraw: only once the interval passed
  void finish(std::int64_t done, const std::string& detail = "");  // the final line, ended
  double elapsedSeconds() const;

 private:
  void print(std::int64_t done, const std::string& detail);
  std::ostream* out_;
  ProgressDef def_;
  bool open_ = false;  // a redrawn line is on the terminal without its newline
  std::chrono::steady_clock::time_point start_, last_;
};

// Seconds as "4.2 s", "3m07s" or "1h02m07s"; "?" for an unknown (negative or infinite) time.
std::string formatDuration(double seconds);
// The wall-clock time now in UTC, ISO 8601 to the second ("2026-12-19T04:50:00Z"), for a job's records.
std::string utcNow();

}  // namespace xpmarl
