#pragma once
// A progress line for long jobs: done/total, rate and ETA, redrawn at most once per interval on one line.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace xpmarl {

class ProgressLine {
 public:
  ProgressLine(std::ostream* out, std::int64_t total, std::string unit, double interval_s = 1.0);
  void update(std::int64_t done);  // prints if the interval has passed
  void finish(std::int64_t done);  // prints the final line and a newline
  double elapsedSeconds() const;

 private:
  void print(std::int64_t done);
  std::ostream* out_;
  std::int64_t total_;
  std::string unit_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace xpmarl
