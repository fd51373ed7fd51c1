#pragma once
// The settings of one `xpmarl-sumo` run, from the command line and/or a JSON file (--config; the command
// line overrides the file). Every problem is collected and reported at once, before SUMO starts.
// JSON keys are the long option names with '_' for '-', e.g. {"net": "...", "agents": 15, "fcd_output": "..."}.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "geometry/error.h"

namespace xpmarl {

struct ConfigError : Error {
  explicit ConfigError(std::vector<std::string> problems);
  std::vector<std::string> problems;  // one line each
};

// Where the trained policies of the project live (its models/ directory, fixed at build time).
std::string defaultModelsDir();

struct RunConfig {
  std::string net;                      // required
  std::vector<std::string> routes;      // default: cpm_loops.rou.xml beside the net
  std::vector<std::string> additional;  // default: cpm_vtypes.add.xml beside the net, if present
  std::string scenario;                 // a scenario name (sumo_net/scenarios) or JSON file; empty: generic
  int agents = 15;                      // with a scenario: 0 until resolved = the scenario's
  int steps = 1200;                     // with a scenario: 0 until resolved = the scenario's episode length
  std::uint64_t seed = 0;
  std::string controller = "m1";         // rule (the rule-based baseline), m1, m2, m3, m4, m5
  std::string policy;                    // m1..m5: a policy file, or "random" (untrained networks);
                                         // not given: <models_dir>/<controller>.pt, the shipped trained policy
  std::string models_dir = defaultModelsDir();
  std::string obs_output;                // JSON lines: step, agent, rank, observation
  std::string events_output;             // CSV: every spawn and every agent in a collision, one row each
  bool sequential = false;               // one policy pass per agent instead of one per dependency level
  bool sample_actions = false;           // m1..m5: sample actions/scores (seeded) instead of the mode
  bool stale_respawn_observation = false; // the reference's order: observe before re-spawns (SPEC §9.2)
  bool noise_reference_layout = false;   // M5: the reference code's noise layout and placeholder noise
  int background = 0;
  std::string fcd_output;
  std::string metrics_output;
  std::string sumo_log;
  bool gui = false;
  int sumo_port = 0;                    // > 0 without --gui: connect to a running SUMO server
  std::string sumo_host = "127.0.0.1";
  bool vmas_drag = true;
  std::string cav_type = "cpm_lab";
  double time_to_teleport = -1;          // SUMO's --time-to-teleport for jams of background traffic
  bool progress = true;
};

struct ParsedCommandLine {
  RunConfig config;
  bool help = false;
};

// Throws ConfigError listing every problem (unknown options, bad values, unreadable files, ...).
ParsedCommandLine parseCommandLine(const std::vector<std::string>& args);
std::string usage();
// Appends a problem line unless `path` is an existing, readable, non-empty regular file.
void checkReadableFile(const std::string& what, const std::string& path, std::vector<std::string>& problems);
nlohmann::json toJson(const RunConfig& config);

}  // namespace xpmarl
