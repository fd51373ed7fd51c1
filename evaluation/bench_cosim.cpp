// xpmarl-bench-cosim: co-simulation throughput on the CPM network (docs/BENCHMARKS.md).
//   1. 4 CAVs on the 24 intersection routes, rule-based controller (full step: controller, dynamics,
//      placement, SUMO step, collision checks, respawns);
//   2. 15 CAVs on the 40 loop routes, the same;
//   3. bare SUMO: 15 SUMO-driven vehicles on the loop routes, nothing else, through the same bridge.
// usage: xpmarl-bench-cosim [--net-dir DIR] [--steps N] [--metrics-output FILE]
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/cli.h"
#include "rule_based_controller.h"
#include "run_session.h"

namespace {

struct Measured {
  std::string name;
  int agents;
  int steps;
  double seconds;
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

Measured bareSumo(const std::string& dir, int vehicles, int steps) {
  xpmarl::SumoConnectionDef def;
  def.net_file = dir + "/cpm.net.xml";
  def.route_files = {dir + "/cpm_loops.rou.xml"};
  def.additional_files = {dir + "/cpm_vtypes.add.xml"};
  auto sumo = xpmarl::SumoBridge::open(def);
  std::vector<std::string> routes = sumo->routeIds();
  int serial = 0;
  auto add = [&] {
    sumo->addVehicle("bg" + std::to_string(serial), routes[serial % routes.size()], "cpm_lab", "random_free", 0.0);
    ++serial;
  };
  for (int i = 0; i < vehicles; ++i) add();
  auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < steps; ++t) {
    sumo->step();
    // Keep the count: a vehicle at the end of its one-lap route is replaced at once.
    for (std::size_t k = sumo->arrivedIds().size(); k > 0; --k) add();
  }
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sumo->close();
  return {"bare SUMO, 15 SUMO-driven vehicles on the loops", vehicles, steps, s};
}

int benchmark(int argc, char** argv) {
  std::string dir = XPMARL_DEFAULT_NET_DIR, metrics_output;
  int steps = 6000;
  CLI::App app("Co-simulation throughput on the CPM network: CAVs under the rule-based controller on the "
               "intersection and loop routes, and bare SUMO with 15 SUMO-driven vehicles.",
               "xpmarl-bench-cosim");
  xpmarl::configureApp(app);
  app.add_option("--net-dir", dir, "directory of cpm.net.xml, its routes and cpm_vtypes.add.xml")
      ->type_name("DIR")
      ->check(xpmarl::existingDirectory());
  app.add_option("--steps", steps, "control steps per case")->type_name("N")->check(xpmarl::integerAtLeast(1));
  app.add_option("--metrics-output", metrics_output, "the rows as JSON")
      ->type_name("FILE")
      ->check(xpmarl::outputFile());
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;
  std::vector<Measured> rows{
      coSimulation("co-simulation, CAVs on the intersection routes", dir, "cpm_intersection.rou.xml", 4, steps),
      coSimulation("co-simulation, CAVs on the loop routes", dir, "cpm_loops.rou.xml", 15, steps),
      bareSumo(dir, 15, steps)};
  nlohmann::json j = nlohmann::json::array();
  std::printf("%-48s %7s %7s %12s %16s\n", "case", "agents", "steps", "steps/s", "agent-steps/s");
  for (const Measured& m : rows) {
    const double rate = m.steps / m.seconds;
    std::printf("%-48s %7d %7d %12.0f %16.0f\n", m.name.c_str(), m.agents, m.steps, rate, rate * m.agents);
    j.push_back({{"case", m.name}, {"agents", m.agents}, {"steps", m.steps}, {"seconds", m.seconds},
                 {"steps_per_s", rate}, {"agent_steps_per_s", rate * m.agents}});
  }
  if (!metrics_output.empty()) xpmarl::writeFileAtomically(metrics_output, j.dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-bench-cosim", [&] { return benchmark(argc, argv); });
}
