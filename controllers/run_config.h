#pragma once
// The settings of one `xpmarl-sumo` run (its command line is controllers/run_command_line.h), and the checks
// that need several settings or the file system. Every problem is collected and reported at once, before
// SUMO starts.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "controller_factory.h"

namespace xpmarl {

// Where the trained policies of the project live (its models/ directory, fixed at build time).
std::string defaultModelsDir();
// The trained policy shipped for a model: <models_dir>/<controller>.pt (it may not exist: only m1, m2 are shipped).
std::string shippedPolicy(const std::string& models_dir, const std::string& controller);
// The network a run without --net and --scenario drives on: the project's sumo_net/cpm.net.xml (fixed at
// build time, as the models directory).
std::string defaultNet();

struct RunConfig {
  std::string net;                      // empty: defaultNet() (generic runs) or the scenario's
  std::vector<std::string> routes;      // default: cpm_loops.rou.xml beside the net
  std::vector<std::string> additional;  // default: cpm_vtypes.add.xml beside the net, if present
  std::string scenario;                 // a scenario name (sumo_net/scenarios) or JSON file; empty: generic
  int agents = 15;                      // with a scenario: 0 = the scenario's
  int steps = 1200;                     // with a scenario: 0 = the scenario's episode length - 1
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
  bool zero_slots = false;               // m1, m3..m5 (an ablation): the decision actor's action slots held at 0
  double rule_lookahead = 0;             // rule: its pure-pursuit look-ahead in m; 0: the baseline's
  int background = 0;
  int background_warmup = 0;             // SUMO steps of the traffic alone before the CAVs spawn (co_simulation.h)
  std::string fcd_output;
  std::string metrics_output;
  std::string sumo_log;
  bool gui = false;
  bool realtime = false;                 // --gui: steps paced at 50 ms of wall time
  std::string screenshot_dir;            // --gui: PNG frames of the live view (live_view.h)
  int screenshot_every = 1;
  int sumo_port = 0;                    // > 0 without --gui: connect to a running SUMO server
  std::string sumo_host = "127.0.0.1";
  int sumo_order = 0;                   // > 0 with --sumo-port: our place among several TraCI clients (setOrder)
  bool vmas_drag = true;
  std::string cav_type;                  // SUMO vType of CAVs and background; empty: the scenario's (cpm_lab)
  double time_to_teleport = -1;          // SUMO's --time-to-teleport for jams of background traffic
  bool progress = true;
};

// The controller of the run, for makeController (controller_factory.h; --controller names are its
// knownControllers()).
ControllerSpec controllerSpec(const RunConfig& config);

// Fills what follows from other settings (the default net of a generic run, the route and vType files
// beside the net, the shipped policy of a model) and checks the files and combinations. Throws ConfigError
// listing every problem.
void validateRunConfig(RunConfig& config);

// Every setting, keyed like the command line's long options with '_' for '-': what --config reads back.
nlohmann::json toJson(const RunConfig& config);

}  // namespace xpmarl
