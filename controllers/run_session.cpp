#include "run_session.h"

#include "env/spawner.h"
#include "geometry/intersection.h"
#include "io/progress.h"

namespace xpmarl {
namespace {

CoSimulationDef coSimulationDef(const RunConfig& c) {
  CoSimulationDef def;
  SumoConnectionDef& s = def.sumo;
  s.mode = c.gui ? SumoConnectionDef::Mode::Gui
                 : (c.sumo_port > 0 ? SumoConnectionDef::Mode::Remote : SumoConnectionDef::Mode::Embedded);
  s.host = c.sumo_host;
  s.port = c.sumo_port;
  s.net_file = c.net;
  s.route_files = c.routes;
  s.additional_files = c.additional;
  s.seed = static_cast<int>(c.seed % 2147483647ULL);
  s.fcd_output = c.fcd_output;
  s.log_file = c.sumo_log;
  def.dynamics.vmas_drag = c.vmas_drag;
  def.cav_type = c.cav_type;
  def.background_vehicles = c.background;
  def.seed = c.seed * 2 + 1;  // background traffic: its own stream, apart from spawning
  def.route_horizon = c.steps * def.dynamics.dt;
  return def;
}

// Entry or exit contact of an open path: the box crosses the segment between the corridor's bounds at
// the path's start or end (SPEC §6.1).
bool touchesEntryOrExit(const ReferencePath& path, const OrientedBox& box) {
  if (path.is_loop) return false;
  const auto& l = path.corridor.left_world.points();
  const auto& r = path.corridor.right_world.points();
  if (l.empty() || r.empty()) return false;
  return boxCrossesPolyline(box, Polyline({l.front(), r.front()})) ||
         boxCrossesPolyline(box, Polyline({l.back(), r.back()}));
}

std::vector<Vec2> centresExcept(const CoSimulation& sim, int skip) {
  std::vector<Vec2> out;
  for (int i = 0; i < sim.agentCount(); ++i)
    if (i != skip) out.push_back(sim.agentState(i).pose.position_world);
  for (const BackgroundVehicle& b : sim.background()) out.push_back(b.box.center_world);
  return out;
}

}  // namespace

RunResult runSession(const RunConfig& config, Controller& controller, std::ostream* progress) {
  CoSimulation sim(coSimulationDef(config));
  RunResult result;
  result.sumo_version = sim.sumo().version();
  result.controller = controller.name();
  result.learned_policy = controller.isLearned();

  std::vector<int> candidates;
  for (std::size_t p = 0; p < sim.paths().size(); ++p) candidates.push_back(static_cast<int>(p));
  Spawner spawner(SpawnRule{}, config.seed);
  for (int i = 0; i < config.agents; ++i) {
    Spawn s = spawner.draw(sim.paths(), candidates, centresExcept(sim, -1));
    sim.spawnAgent(i, s.path, s.state);
  }

  RunMetrics metrics;
  ProgressLine line(config.progress ? progress : nullptr, config.steps, "steps");
  for (int t = 0; t < config.steps; ++t) {
    StepOutcome out = sim.step(controller.act(sim));
    std::vector<double> speeds, distances;
    for (int i = 0; i < sim.agentCount(); ++i) {
      const CavState& s = sim.agentState(i);
      speeds.push_back(s.speed());
      distances.push_back(sim.paths()[sim.agentPath(i)].center_world.distance(s.pose.position_world));
    }
    metrics.record(out.collisions, speeds, distances);
    result.sumo_collisions += static_cast<std::int64_t>(out.sumo_collisions.size());
    result.sumo_teleports += out.sumo_teleports;
    for (int i = 0; i < sim.agentCount(); ++i) {
      const bool collided = out.collisions.agent_agent[i] || out.collisions.agent_lane[i] ||
                            out.collisions.agent_vehicle[i];
      if (!collided && !touchesEntryOrExit(sim.paths()[sim.agentPath(i)], sim.agentBox(i))) continue;
      Spawn s = spawner.draw(sim.paths(), candidates, centresExcept(sim, i));
      sim.spawnAgent(i, s.path, s.state);
      ++result.respawns;
    }
    line.update(t + 1);
  }
  line.finish(config.steps);
  result.wall_seconds = line.elapsedSeconds();
  result.metrics = metrics.summary();
  sim.sumo().close();
  return result;
}

nlohmann::json toJson(const RunResult& r, const RunConfig& config) {
  const RunMetricsSummary& m = r.metrics;
  return nlohmann::json{{"steps", m.steps},
                        {"agents", config.agents},
                        {"controller", r.controller},
                        {"learned_policy", r.learned_policy},
                        {"collision_rate_agent_agent", m.collision_rate_agent_agent},
                        {"collision_rate_agent_lane", m.collision_rate_agent_lane},
                        {"collision_rate_agent_vehicle", m.collision_rate_agent_vehicle},
                        {"collision_rate_total", m.collision_rate_total},
                        {"relative_average_speed", m.relative_average_speed},
                        {"centerline_deviation", m.centerline_deviation},
                        {"mean_speed", m.mean_speed},
                        {"mean_centerline_distance", m.mean_centerline_distance},
                        {"sumo_collisions", r.sumo_collisions},
                        {"sumo_teleports", r.sumo_teleports},
                        {"respawns", r.respawns},
                        {"sumo_version", r.sumo_version},
                        {"seed", config.seed},
                        {"wall_seconds", r.wall_seconds},
                        {"config", toJson(config)}};
}

}  // namespace xpmarl
