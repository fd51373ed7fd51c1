// xpmarl-bench-cosim: co-simulation throughput on the CPM network (docs/BENCHMARKS.md).
//   1. 4 CAVs on the 24 intersection routes, rule-based controller (full step: controller, dynamics,
//      placement, SUMO step, collision checks, respawns);
//   2. 15 CAVs on the 40 loop routes, the same;
//   3. bare SUMO: 15 SUMO-driven vehicles on the loop routes, nothing else, through the same bridge;
// and with --scale-scenario FILE (a generated scenario, xpmarl-generate), the scale case of issue 10:
//   4. --scale-cavs CAVs under M1 (--scale-policy, level-batched decisions) + --scale-vehicles SUMO-driven
//      vehicles (--background) on that network;
//   5. bare SUMO with cavs + vehicles SUMO-driven vehicles on the scenario's routes, through the same bridge.
// Each case reports steps/s, ms per step and its cost against its bare-SUMO case (1-2 against 3, 4 against 5:
// "x bare SUMO", the ratio issue 17 sets targets for); the scale rows also the vehicles actually driving.
// usage: xpmarl-bench-cosim [--net-dir DIR] [--steps N] [--scale-scenario FILE ...] [--metrics-output FILE]
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_bare_sumo.h"
#include "cli.h"
#include "io/atomic_file.h"
#include "learned_controllers.h"
#include "rule_based_controller.h"
#include "run_config.h"
#include "run_session.h"

namespace {

struct Measured {
  std::string name;
  int agents;
  int steps;
  double seconds;
  double vehicles = -1;  // SUMO-driven vehicles per step on average (-1: not measured)
};

Measured coSimulation(const std::string& name, const std::string& dir, const std::string& routes, int agents,
                      int steps) {
  xpmarl::RunConfig c;
  c.net = dir + "/cpm.net.xml";
  c.routes = {dir + "/" + routes};
  c.additional = {dir + "/cpm_vtypes.add.xml"};
  c.agents = agents;
  c.steps = steps;
  c.progress = false;
  xpmarl::RuleBasedController controller;
  xpmarl::RunResult r = xpmarl::runSession(c, controller, nullptr);
  return {name, agents, steps, r.wall_seconds};
}

Measured bareSumo(const std::string& name, const std::string& net, const std::vector<std::string>& routes_files,
                  const std::vector<std::string>& additional, int vehicles, int steps) {
  const xpmarl::BareSumoRun r = xpmarl::runBareSumo(net, routes_files, additional, vehicles, steps);
  return {name, vehicles, steps, r.seconds, r.vehicles_mean};
}

// The scale case: CAVs under M1 with level-batched decisions, plus SUMO-driven --background vehicles.
Measured scaleCoSimulation(const std::string& scenario, int cavs, int vehicles, const std::string& policy, int steps) {
  xpmarl::RunConfig c;
  c.scenario = scenario;
  c.agents = cavs;
  c.background = vehicles;
  c.steps = steps;
  c.controller = "m1";
  c.policy = policy;
  c.progress = false;
  xpmarl::LearnedControllerDef def;
  def.variant = xpmarl::ModelVariant::M1;
  def.policy = policy;
  xpmarl::LearnedController controller(def);
  const xpmarl::RunResult r = xpmarl::runSession(c, controller, nullptr);
  if (const std::string w = xpmarl::backgroundShortfall(r); !w.empty())
    std::fprintf(stderr, "xpmarl-bench-cosim: warning: %s\n", w.c_str());
  return {"co-simulation, M1 CAVs + SUMO vehicles (scale)", cavs, steps, r.wall_seconds, r.world_vehicles_mean};
}

int benchmark(int argc, char** argv) {
  std::string dir = XPMARL_DEFAULT_NET_DIR, metrics_output;
  int steps = 6000;
  CLI::App app("Co-simulation throughput on the CPM network: CAVs under the rule-based controller on the "
               "intersection and loop routes, and bare SUMO with 15 SUMO-driven vehicles; with --scale-scenario, "
               "also M1 CAVs plus SUMO vehicles on a generated network against bare SUMO with as many vehicles.",
               "xpmarl-bench-cosim");
  xpmarl::configureApp(app);
  app.add_option("--net-dir", dir, "directory of cpm.net.xml, its routes and cpm_vtypes.add.xml")
      ->type_name("DIR")
      ->check(xpmarl::existingDirectory());
  app.add_option("--steps", steps, "control steps per case")->type_name("N")->transform(xpmarl::integerAtLeast(1));
  std::string scale_scenario, scale_policy = xpmarl::defaultModelsDir() + "/m1.pt";
  int scale_cavs = 200, scale_vehicles = 800, scale_steps = 600;
  bool cpm_off = false;
  app.add_option("--scale-scenario", scale_scenario, "a generated scenario JSON for the scale case (cases 4, 5)")
      ->type_name("FILE")
      ->check(xpmarl::inputFile());
  app.add_option("--scale-cavs", scale_cavs, "CAVs in the scale case")->type_name("N")->transform(xpmarl::integerAtLeast(1));
  app.add_option("--scale-vehicles", scale_vehicles, "SUMO-driven vehicles beside them (--background)")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(0));
  app.add_option("--scale-policy", scale_policy, "the M1 policy of the scale case")->type_name("FILE")->check(xpmarl::inputFile());
  app.add_option("--scale-steps", scale_steps, "control steps of the scale cases")->type_name("N")->transform(xpmarl::integerAtLeast(1));
  app.add_flag("--no-cpm", cpm_off, "skip the CPM cases 1-3");
  app.add_option("--metrics-output", metrics_output, "the rows as JSON")
      ->type_name("FILE")
      ->check(xpmarl::outputFile());
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;
  std::vector<Measured> rows;
  std::vector<std::size_t> bare_of;  // per row: the bare-SUMO row it is compared with
  if (!cpm_off) {
    bare_of.insert(bare_of.end(), {2, 2, 2});
    rows.push_back(coSimulation("co-simulation, CAVs on the intersection routes", dir, "cpm_intersection.rou.xml", 4, steps));
    rows.push_back(coSimulation("co-simulation, CAVs on the loop routes", dir, "cpm_loops.rou.xml", 15, steps));
    rows.push_back(bareSumo("bare SUMO, 15 SUMO-driven vehicles on the loops", dir + "/cpm.net.xml",
                            {dir + "/cpm_loops.rou.xml"}, {dir + "/cpm_vtypes.add.xml"}, 15, steps));
  }
  if (!scale_scenario.empty()) {
    xpmarl::RunConfig files;
    files.scenario = scale_scenario;
    xpmarl::resolveScenario(files);
    bare_of.insert(bare_of.end(), {rows.size() + 1, rows.size() + 1});
    rows.push_back(scaleCoSimulation(scale_scenario, scale_cavs, scale_vehicles, scale_policy, scale_steps));
    rows.push_back(bareSumo("bare SUMO, the same number of SUMO-driven vehicles", files.net, files.routes,
                            files.additional, scale_cavs + scale_vehicles, scale_steps));
  }
  nlohmann::json j = nlohmann::json::array();
  std::printf("%-48s %7s %7s %10s %9s %14s %10s %12s\n", "case", "agents", "steps", "steps/s", "ms/step",
              "agent-steps/s", "vehicles", "x bare SUMO");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Measured& m = rows[i];
    const Measured& bare = rows[bare_of[i]];
    const double rate = m.steps / m.seconds;
    // The cost of a step against the bare SUMO step it is compared with (1 for the bare rows themselves).
    const double ratio = (m.seconds / m.steps) / (bare.seconds / bare.steps);
    std::printf("%-48s %7d %7d %10.1f %9.2f %14.0f %10.1f %12.2f\n", m.name.c_str(), m.agents, m.steps, rate,
                1000 / rate, rate * m.agents, m.vehicles, ratio);
    j.push_back({{"case", m.name}, {"agents", m.agents}, {"steps", m.steps}, {"seconds", m.seconds},
                 {"steps_per_s", rate}, {"ms_per_step", 1000 / rate}, {"agent_steps_per_s", rate * m.agents},
                 {"sumo_vehicles_mean", m.vehicles}, {"times_bare_sumo", ratio}});
  }
  if (!metrics_output.empty()) xpmarl::writeFileAtomically(metrics_output, j.dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-bench-cosim", [&] { return benchmark(argc, argv); });
}
