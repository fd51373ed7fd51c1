#include "run_command_line.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli.h"
#include "core/error.h"

namespace xpmarl {
namespace {

CLI::Validator controllerName() {
  return CLI::Validator([](std::string& name) { return controllerNameProblem(name); }, "");
}

CLI::Validator notEmpty() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("must not be empty") : std::string(); },
                        "");
}

// SUMO's --time-to-teleport: seconds > 0, or -1 for never.
CLI::Validator secondsOrNever() {
  return CLI::Validator(
      [](std::string& text) {
        char* end = nullptr;
        const double t = text.empty() ? 0 : std::strtod(text.c_str(), &end);
        if (end && *end == '\0' && std::isfinite(t) && (t > 0 || t == -1)) return std::string();
        return "expected seconds > 0, or -1 for never, got '" + text + "'";
      },
      "");
}

void dropEmpty(std::vector<std::string>& items) {
  items.erase(std::remove(items.begin(), items.end(), std::string()), items.end());
}

nlohmann::json readSettingsFile(const std::string& path, const std::string& where) {
  nlohmann::json j;
  try {
    std::ifstream in(path);
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError({where + ": not valid JSON (" + e.what() + ")"});
  }
  if (!j.is_object()) throw ConfigError({where + ": expected a JSON object of settings"});
  return j;
}

}  // namespace

RunCommandLine parseRunCommandLine(const std::vector<std::string>& args) {
  RunCommandLine out;
  RunConfig& c = out.config;
  bool quiet = false;
  std::string config_file;

  CLI::App app("Runs CAVs on a SUMO network: every 50 ms each CAV's command goes through the kinematic bicycle "
               "model and is placed in SUMO, which runs background traffic and collision bookkeeping. Without "
               "--net and --scenario it drives 15 CAVs of the trained M1 policy on the shipped CPM network.",
               "xpmarl-sumo");
  configureApp(app);
  app.get_help_ptr()->configurable(false);
  app.add_option("--net", c.net, "SUMO network (.net.xml); default: the shipped " + defaultNet())
      ->type_name("FILE");
  app.add_option("--scenario", c.scenario,
                 "cpm_intersection, cpm_full, cpm_merge_in, cpm_merge_out, or a scenario JSON file")
      ->type_name("NAME|FILE");
  app.add_option("--routes", c.routes, "route files, comma-separated; default: cpm_loops.rou.xml beside the net")
      ->type_name("FILES")
      ->delimiter(',')
      ->default_str("");
  app.add_option("--additional", c.additional,
                 "SUMO additional files (vehicle types), comma-separated; default: cpm_vtypes.add.xml beside the "
                 "net, if present")
      ->type_name("FILES")
      ->delimiter(',')
      ->default_str("");
  app.add_option("--agents", c.agents, "number of CAVs (a scenario's own number if not given)")
      ->type_name("N")
      ->transform(integerAtLeast(1));
  app.add_option("--steps", c.steps, "control steps of 50 ms (a scenario's episode length - 1 if not given)")
      ->type_name("N")
      ->transform(integerAtLeast(1));
  app.add_option("--seed", c.seed, "run seed, 0 .. 2^64-1")->type_name("N")->transform(unsignedInteger());
  app.add_option("--controller", c.controller,
                 "m1 XP-MARL, m2 MAPPO, m3 opponent modelling, m4 random priorities, m5 communication noise, "
                 "or rule (the rule-based baseline)")
      ->type_name("NAME")
      ->check(controllerName());
  app.add_option("--policy", c.policy,
                 "policy file of m1..m5, or random (untrained networks); default: <models-dir>/<controller>.pt")
      ->type_name("FILE|random");
  app.add_option("--models-dir", c.models_dir, "where the trained policies are looked up")->type_name("DIR");
  app.add_flag("--sequential", c.sequential,
               "XP-MARL: one policy pass per agent in rank order (default: one per dependency level)");
  app.add_flag("--sample-actions", c.sample_actions,
               "m1..m5: sample actions and priority scores (seeded by --seed) instead of the mode");
  app.add_flag("--stale-respawn-observation", c.stale_respawn_observation,
               "the reference's step order: a re-spawned agent acts once on its pre-reset observation");
  app.add_flag("--noise-reference-layout", c.noise_reference_layout,
               "M5: the reference code's noise layout, with noise on the zero placeholders");
  app.add_flag("--zero-slots", c.zero_slots,
               "m1, m3..m5 (an ablation): the decision actor's 4 action slots held at zero, so it cannot see "
               "propagated actions; priorities and rank are still computed");
  app.add_option("--rule-lookahead", c.rule_lookahead,
                 "rule: the pure-pursuit look-ahead along the path, in m (default: the baseline's 0.25)")
      ->type_name("M")
      ->check(numberAbove(0));
  app.add_option("--obs-output", c.obs_output, "per-step observations of every agent as JSON lines")
      ->type_name("FILE");
  app.add_option("--events-output", c.events_output,
                 "CSV of every spawn and every agent in a collision (position, path, bounds, actions)")
      ->type_name("FILE");
  app.add_option("--background", c.background, "SUMO-driven vehicles kept on the net")
      ->type_name("N")
      ->transform(integerAtLeast(0));
  app.add_option("--background-warmup", c.background_warmup,
                 "SUMO steps of 50 ms that the traffic (--background and the route files') runs alone before the "
                 "CAVs spawn, so that it has spread and queued")
      ->type_name("N")
      ->transform(integerAtLeast(0));
  app.add_option("--fcd-output", c.fcd_output, "SUMO floating car data (positions with 6 decimals)")
      ->type_name("FILE");
  app.add_option("--metrics-output", c.metrics_output, "metrics of the run as JSON")->type_name("FILE");
  app.add_option("--sumo-log", c.sumo_log, "SUMO's warnings and errors (default: warnings off)")
      ->type_name("FILE");
  app.add_flag("--gui", c.gui, "run in sumo-gui over TraCI (needs a display)");
  app.add_flag("--realtime", c.realtime, "with --gui: each step lasts at least 50 ms of wall time");
  app.add_option("--screenshot-dir", c.screenshot_dir,
                 "with --gui: PNG frames of the view, DIR/frame_<step>.png (made if missing)")
      ->type_name("DIR");
  app.add_option("--screenshot-every", c.screenshot_every, "with --screenshot-dir: a frame every N steps")
      ->type_name("N")
      ->transform(integerAtLeast(1));
  app.add_option("--sumo-port", c.sumo_port,
                 "connect to a running SUMO server on this port (with --gui: the port for sumo-gui); "
                 "0: embedded SUMO")
      ->type_name("PORT")
      ->transform(integerIn(0, 65535));
  app.add_option("--sumo-host", c.sumo_host, "host of the SUMO server")->type_name("HOST");
  app.add_option("--sumo-order", c.sumo_order,
                 "with --sumo-port: this client's execution order on a server started with --num-clients (TraCI "
                 "setOrder; lower steps first); 0: the only client")
      ->type_name("K")
      ->transform(integerIn(0, 1000000));
  app.add_option("--vmas-drag", c.vmas_drag, "VMAS velocity filter of the CPM reproduction (on|off)")
      ->type_name("on|off")
      ->default_str("on")
      ->transform(onOff());
  app.add_option("--cav-type", c.cav_type,
                 "SUMO vehicle type of CAVs and background vehicles (default: the scenario's, cpm_lab)")
      ->type_name("TYPE")
      ->check(notEmpty());
  app.add_option("--time-to-teleport", c.time_to_teleport,
                 "SUMO teleports a background vehicle stuck this long, in s; -1: never")
      ->type_name("S")
      ->check(secondsOrNever());
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_option("--config", config_file,
                 "JSON file with the same settings (keys: option names with '_' for '-'); the command line "
                 "overrides it")
      ->type_name("FILE")
      ->configurable(false)
      ->check(inputFile());

  std::ostringstream help;
  if (!parseArguments(app, args, help)) {
    out.help = true;
    out.help_text = help.str();
    return out;
  }
  if (!config_file.empty()) {
    const std::string where = "--config '" + config_file + "'";
    std::vector<std::string> problems;
    applyJsonSettings(app, readSettingsFile(config_file, where), where, problems);
    if (!problems.empty()) throw ConfigError(problems);
  }
  c.progress = !quiet;
  dropEmpty(c.routes);
  dropEmpty(c.additional);
  // With a scenario, what is not given explicitly comes from it (0 = "the scenario's").
  if (!c.scenario.empty()) {
    if (app.count("--agents") == 0) c.agents = 0;
    if (app.count("--steps") == 0) c.steps = 0;
  }
  validateRunConfig(c);
  return out;
}

}  // namespace xpmarl
