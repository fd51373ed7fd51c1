#include "run_values.h"

namespace xpmarl {

const std::vector<RunValueDef>& runValueDefs() {
  // clang-format off
  static const std::vector<RunValueDef> defs{
      {"steps", "recorded steps", nullptr, nullptr, false, false, true, true,
       [](const RunResult& r) { return double(r.metrics.steps); }},
      {"collision_rate_agent_agent", "collision rate, agent-agent (% of steps)", "CR A-A (%)", "%.3f", true, false, false, true,
       [](const RunResult& r) { return r.metrics.collision_rate_agent_agent; }},
      {"collision_rate_agent_lane", "collision rate, agent-lane (% of steps)", "CR A-L (%)", "%.3f", true, false, false, true,
       [](const RunResult& r) { return r.metrics.collision_rate_agent_lane; }},
      {"collision_rate_total", "collision rate, total (%)", "CR total (%)", "%.3f", true, true, false, true,
       [](const RunResult& r) { return r.metrics.collision_rate_total; }},
      {"collision_rate_agent_vehicle", "collision rate, agent-vehicle (% of steps)", "CR A-V (%)", "%.3f", true, false, false, true,
       [](const RunResult& r) { return r.metrics.collision_rate_agent_vehicle; }},
      {"relative_average_speed", "relative average speed (%)", "rel. avg. speed (%)", "%.2f", true, true, false, true,
       [](const RunResult& r) { return r.metrics.relative_average_speed; }},
      {"centerline_deviation", "centre-line deviation (%), d / 0.08 m", "CD (%)", "%.2f", true, true, false, true,
       [](const RunResult& r) { return r.metrics.centerline_deviation; }},
      {"centerline_deviation_reference", "centre-line deviation (%), the reference's d / (0.45 m x 0.08 m)",
       "CD, reference's definition (%)", "%.2f", true, true, false, true,
       [](const RunResult& r) { return r.metrics.centerline_deviation_reference; }},
      {"mean_speed", "mean speed (m/s)", nullptr, nullptr, false, false, false, true,
       [](const RunResult& r) { return r.metrics.mean_speed; }},
      {"mean_centerline_distance", "mean distance to the centre line (m)", nullptr, nullptr, false, false, false, true,
       [](const RunResult& r) { return r.metrics.mean_centerline_distance; }},
      {"sumo_collisions", "SUMO's own collision records", nullptr, nullptr, false, false, true, false,
       [](const RunResult& r) { return double(r.sumo_collisions); }},
      {"respawns", "agent re-spawns", nullptr, nullptr, false, false, true, false,
       [](const RunResult& r) { return double(r.respawns); }},
      {"episodes", "episodes (full resets + 1)", nullptr, nullptr, false, false, true, false,
       [](const RunResult& r) { return double(r.episodes + 1); }},
      {"mean_reward_per_agent_step", "mean reward per agent and step", nullptr, nullptr, false, false, false, false,
       [](const RunResult& r) {
         return r.metrics.steps > 0 ? r.reward_sum / (double(r.metrics.steps) * r.config.agents) : 0.0;
       }},
  };
  // clang-format on
  return defs;
}

nlohmann::json runValueDefsJson() {
  nlohmann::json table = nlohmann::json::array();
  for (const RunValueDef& d : runValueDefs())
    table.push_back({{"key", d.key}, {"title", d.title}, {"statistic", d.statistic}, {"plotted", d.plotted}});
  return table;
}

std::vector<double> runValuesOf(const RunResult& result) {
  std::vector<double> values;
  for (const RunValueDef& d : runValueDefs()) values.push_back(d.of(result));
  return values;
}

}  // namespace xpmarl
