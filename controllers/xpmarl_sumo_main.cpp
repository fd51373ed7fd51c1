// xpmarl-sumo: CAVs under a controller on a SUMO network, with metrics, FCD and a progress line.
// Exit codes: 0 done, 2 bad input or a SUMO failure (one line per problem on stderr). A run that fails part-way
// still writes --metrics-output, over the steps before the failure and marked "complete": false.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli.h"
#include "controller_factory.h"
#include "io/atomic_file.h"
#include "rl/torch_policy.h"
#include "run_command_line.h"
#include "run_session.h"

namespace {

void printSummary(const xpmarl::RunResult& r) {
  const xpmarl::RunConfig& c = r.config;
  const auto& m = r.metrics;
  std::printf("xpmarl-sumo: %s, scenario %s, %d agents, %lld steps, seed %llu, %s\n", r.sumo_version.c_str(),
              r.scenario.c_str(), c.agents, static_cast<long long>(m.steps), static_cast<unsigned long long>(c.seed),
              c.net.c_str());
  std::printf("controller: %s\n", r.controller.c_str());
  std::printf("collision rate: agent-agent %.3f %%, agent-lane %.3f %%, total %.3f %%, agent-vehicle %.3f %%\n",
              m.collision_rate_agent_agent, m.collision_rate_agent_lane, m.collision_rate_total,
              m.collision_rate_agent_vehicle);
  std::printf("relative average speed %.2f %% (mean %.3f m/s), centre-line deviation %.2f %% (mean %.4f m)\n",
              m.relative_average_speed, m.mean_speed, m.centerline_deviation, m.mean_centerline_distance);
  std::printf("SUMO collisions %lld, respawns %lld, %.2f s wall (%.0f steps/s)\n",
              static_cast<long long>(r.sumo_collisions),
              static_cast<long long>(r.respawns), r.wall_seconds,
              r.wall_seconds > 0 ? static_cast<double>(m.steps) / r.wall_seconds : 0.0);
  if (m.collision_rate_agent_vehicle > 0) {
    std::printf("agent-vehicle collisions:");
    for (const auto& [kind, n] : r.agent_vehicle_contacts) std::printf(" %s %lld", kind.c_str(), static_cast<long long>(n));
    std::printf("\n");
  }
  if (r.world_vehicles_mean > 0) std::printf("SUMO-driven vehicles in the world: %.1f on average\n", r.world_vehicles_mean);
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-sumo", [&] {
    const xpmarl::RunCommandLine command_line =
        xpmarl::parseRunCommandLine(std::vector<std::string>(argv + 1, argv + argc));
    if (command_line.help) {
      std::cout << command_line.help_text;
      return 0;
    }
    const xpmarl::RunConfig& config = command_line.config;
    xpmarl::useTorchThreads(1);  // one CAV step is a few tiny passes: threads would only add overhead
    auto controller = xpmarl::makeController(xpmarl::controllerSpec(config));
    xpmarl::RunResult result;
    try {
      result = xpmarl::runSession(config, *controller, &std::cerr);
    } catch (const xpmarl::RunFailed& failed) {
      if (!config.metrics_output.empty())
        xpmarl::writeFileAtomically(config.metrics_output, xpmarl::toJson(failed.partial).dump(2) + "\n");
      throw;
    }
    printSummary(result);
    if (const std::string w = xpmarl::backgroundShortfall(result); !w.empty())
      std::fprintf(stderr, "xpmarl-sumo: warning: %s\n", w.c_str());
    if (!config.metrics_output.empty())
      xpmarl::writeFileAtomically(config.metrics_output, xpmarl::toJson(result).dump(2) + "\n");
    return 0;
  });
}
