#include "run_config.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/paths.h"

namespace xpmarl {

std::string defaultModelsDir() { return XPMARL_MODELS_DIR; }
std::string defaultNet() { return XPMARL_DEFAULT_NET; }
std::string shippedPolicy(const std::string& models_dir, const std::string& controller) {
  return models_dir + "/" + controller + ".pt";
}

ControllerSpec controllerSpec(const RunConfig& c) {
  ControllerSpec spec;
  spec.name = c.controller;
  spec.policy = c.policy;
  spec.seed = c.seed;
  spec.level_batched = !c.sequential;
  spec.sample_actions = c.sample_actions;
  spec.noise_reference_layout = c.noise_reference_layout;
  spec.zero_slots = c.zero_slots;
  spec.rule_lookahead = c.rule_lookahead;
  return spec;
}

void validateRunConfig(RunConfig& c) {
  std::vector<std::string> problems;
  const bool remote = c.sumo_port > 0 && !c.gui;
  if (c.controller == "rule" && !c.policy.empty())
    problems.push_back("--policy: the rule-based controller uses no policy");
  if (c.controller == "rule" && c.sample_actions)
    problems.push_back("--sample-actions: the rule-based controller has no action distribution");
  if (c.zero_slots && (c.controller == "rule" || c.controller == "m2"))
    problems.push_back("--zero-slots: " + c.controller + " has no action slots (m1, m3, m4, m5 have)");
  if (c.rule_lookahead != 0 && c.controller != "rule")
    problems.push_back("--rule-lookahead: only the rule-based controller has a look-ahead (--controller rule)");
  if (c.controller != "rule" && c.policy.empty()) {
    const std::string shipped = shippedPolicy(c.models_dir, c.controller);
    if (isRegularFile(shipped))
      c.policy = shipped;
    else
      problems.push_back("--controller " + c.controller + ": no trained policy '" + shipped +
                         "'; give --policy FILE (or --policy random for untrained networks)");
  } else if (!c.policy.empty() && c.policy != "random") {
    checkReadableFile("--policy", c.policy, problems);
  }
  if (!c.obs_output.empty()) checkOutputFile("--obs-output", c.obs_output, problems);
  if (!c.events_output.empty()) checkOutputFile("--events-output", c.events_output, problems);
  // With a scenario the files come from it (checked when it is loaded), unless given here. A remote server
  // has its own net and routes.
  if (c.scenario.empty()) {
    if (c.net.empty() && !remote) c.net = defaultNet();
    if (!c.net.empty()) {
      checkReadableFile("--net", c.net, problems);
      const std::string dir = directoryOf(c.net);
      if (c.routes.empty() && isRegularFile(dir + "/cpm_loops.rou.xml")) c.routes = {dir + "/cpm_loops.rou.xml"};
      if (c.additional.empty() && isRegularFile(dir + "/cpm_vtypes.add.xml")) c.additional = {dir + "/cpm_vtypes.add.xml"};
    }
    if (c.routes.empty() && !remote) problems.push_back("--routes is required for this network (SUMO route files)");
  } else if (!c.net.empty()) {
    checkReadableFile("--net", c.net, problems);
  }
  for (const auto& r : c.routes) checkReadableFile("--routes", r, problems);
  for (const auto& a : c.additional) checkReadableFile("--additional", a, problems);
  if (!c.fcd_output.empty()) checkOutputFile("--fcd-output", c.fcd_output, problems);
  if (!c.metrics_output.empty()) checkOutputFile("--metrics-output", c.metrics_output, problems);
  if (!c.sumo_log.empty()) checkOutputFile("--sumo-log", c.sumo_log, problems);
  if (!c.gui && c.realtime) problems.push_back("--realtime: only with --gui");
  if (c.background_warmup < 0)
    problems.push_back("--background-warmup: a number of steps >= 0, got " + std::to_string(c.background_warmup));
  if (!c.gui && !c.screenshot_dir.empty()) problems.push_back("--screenshot-dir: only with --gui");
  if (!c.screenshot_dir.empty() && !std::filesystem::is_directory(c.screenshot_dir))
    checkOutputFile("--screenshot-dir", c.screenshot_dir, problems);  // a directory it can make
  if (remote) {
    // A running server was started with its own options; ours cannot reach it.
    if (!c.fcd_output.empty()) problems.push_back("--fcd-output: not available with --sumo-port (start the server with --fcd-output)");
    if (!c.sumo_log.empty()) problems.push_back("--sumo-log: not available with --sumo-port (start the server with --error-log)");
  } else if (c.sumo_order > 0) {
    problems.push_back("--sumo-order: only with --sumo-port (a server that other TraCI clients share)");
  }
  if (!problems.empty()) throw ConfigError(problems);
}

nlohmann::json toJson(const RunConfig& c) {
  nlohmann::json j{{"net", c.net},
                   {"scenario", c.scenario},
                   {"routes", c.routes},
                   {"additional", c.additional},
                   {"agents", c.agents},
                   {"steps", c.steps},
                   {"seed", c.seed},
                   {"controller", c.controller},
                   {"policy", c.policy},
                   {"models_dir", c.models_dir},
                   {"obs_output", c.obs_output},
                   {"events_output", c.events_output},
                   {"sequential", c.sequential},
                   {"sample_actions", c.sample_actions},
                   {"stale_respawn_observation", c.stale_respawn_observation},
                   {"noise_reference_layout", c.noise_reference_layout},
                   {"zero_slots", c.zero_slots},
                   {"background", c.background},
                   {"background_warmup", c.background_warmup},
                   {"fcd_output", c.fcd_output},
                   {"metrics_output", c.metrics_output},
                   {"sumo_log", c.sumo_log},
                   {"gui", c.gui},
                   {"realtime", c.realtime},
                   {"screenshot_dir", c.screenshot_dir},
                   {"screenshot_every", c.screenshot_every},
                   {"sumo_port", c.sumo_port},
                   {"sumo_host", c.sumo_host},
                   {"sumo_order", c.sumo_order},
                   {"vmas_drag", c.vmas_drag},
                   {"cav_type", c.cav_type},
                   {"time_to_teleport", c.time_to_teleport},
                   {"quiet", !c.progress}};
  if (c.rule_lookahead > 0) j["rule_lookahead"] = c.rule_lookahead;  // 0 (the baseline's) is no option value
  return j;
}

}  // namespace xpmarl
