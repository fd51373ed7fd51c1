#pragma once
// xpmarl-sumo's command line: every setting of RunConfig as a CLI11 option with its range check, and
// --config FILE, a JSON object of the same settings (keys: the long option names with '_' for '-', e.g.
// {"scenario": "cpm_full", "fcd_output": "run.xml"}) applied to what the command line leaves unset, so the
// command line overrides the file. A metrics JSON's "config" object is such a file: it replays the run.
// With a scenario, --agents and --steps not given (on the command line or in the file) are the scenario's.
#include <string>
#include <vector>

#include "run_config.h"

namespace xpmarl {

struct RunCommandLine {
  RunConfig config;  // validated (validateRunConfig)
  bool help = false;  // --help was asked for: help_text is all there is
  std::string help_text;
};

// Throws ConfigError: the first problem of the command line itself (an unknown option, a value out of range),
// or every problem of the config file, or every problem validateRunConfig finds.
RunCommandLine parseRunCommandLine(const std::vector<std::string>& args);

}  // namespace xpmarl
