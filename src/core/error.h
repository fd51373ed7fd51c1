#pragma once
// The one exception family of the project, below every layer: every layer throws (subclasses of)
// xpmarl::Error, and the programs catch it in main to print a clear message and exit non-zero.
// ConfigError carries several problems at once (a configuration is checked completely before any work
// starts, and every problem is reported): one line each, joined with '\n' in what().
#include <stdexcept>
#include <string>
#include <vector>

namespace xpmarl {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ConfigError : Error {
  explicit ConfigError(std::vector<std::string> problems);
  std::vector<std::string> problems;  // one line each
};

// text as one line: its lines trimmed and joined with "; ", empty ones dropped (SUMO and other libraries
// report in several lines; every message of ours is one).
std::string oneLine(const std::string& text);

}  // namespace xpmarl
