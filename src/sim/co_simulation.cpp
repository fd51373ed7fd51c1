#include "sim/co_simulation.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace xpmarl {
namespace {

// Checked before SUMO starts.
const CoSimulationDef& checked(const CoSimulationDef& def) {
  if (def.background_vehicles < 0)
    throw Error("background vehicles: a count >= 0, got " + std::to_string(def.background_vehicles));
  if (def.background_warmup_steps < 0)
    throw Error("background warm-up: a step count >= 0, got " + std::to_string(def.background_warmup_steps));
  return def;
}

}  // namespace

CoSimulation::CoSimulation(const CoSimulationDef& def)
    : def_(checked(def)), dynamics_(def.dynamics), sumo_(SumoBridge::open(def.sumo)), rng_(def.seed) {
  SumoBridge& sumo = *sumo_;
  map_ = RoadMap::build(sumo.lanes(), [&](const std::string& edge) {
    return sumo.edgeParameter(edge, "xpmarl.road_group");
  });
  for (const std::string& id : sumo.routeIds())
    if (id.empty() || id[0] != '!') route_ids_.push_back(id);
  std::sort(route_ids_.begin(), route_ids_.end());
  for (const std::string& id : route_ids_) {
    paths_.push_back(map_.referencePath(id, sumo.routeEdges(id)));
    path_centers_.emplace_back(paths_.back().center_world);
  }
  std::vector<std::string> types = sumo.vehicleTypeIds();
  if (std::find(types.begin(), types.end(), def_.cav_type) == types.end())
    throw Error("vehicle type '" + def_.cav_type + "' is not defined in the loaded SUMO files");
  keepBackground();
  for (int t = 0; t < def_.background_warmup_steps; ++t) {  // as step() does, without CAVs
    sumo_->step();
    readBackground();
    keepBackground();
  }
}

CoSimulation::~CoSimulation() = default;

int CoSimulation::pathIndex(const std::string& route_id) const {
  auto it = std::lower_bound(route_ids_.begin(), route_ids_.end(), route_id);
  if (it == route_ids_.end() || *it != route_id) throw Error("unknown route '" + route_id + "'");
  return static_cast<int>(it - route_ids_.begin());
}

OrientedBox CoSimulation::agentBox(int agent) const {
  const CavState& s = agents_.at(agent).state;
  const VehicleParams& v = dynamics_.def().vehicle;
  return OrientedBox{s.pose.position_world, s.pose.yaw, v.length, v.width};
}

std::vector<std::string> CoSimulation::routeFrom(const ReferencePath& path, int first_edge) const {
  std::vector<std::string> edges(path.edges.begin() + first_edge, path.edges.end());
  if (path.is_loop) edges.insert(edges.end(), path.edges.begin(), path.edges.begin() + first_edge);
  return edges;
}

void CoSimulation::spawnAgent(int agent, int path, const CavState& state) {
  if (agent < 0 || agent > agentCount()) throw Error("agent index " + std::to_string(agent) + " out of range");
  if (path < 0 || path >= static_cast<int>(paths_.size())) throw Error("path index out of range");
  if (agent == agentCount()) agents_.emplace_back();
  Agent& a = agents_[agent];
  a.path = path;
  a.state = state;
  const ReferencePath& p = paths_[path];
  const Polyline& line = p.center_world;
  insertVehicle(agent, p.spanAt(line.arcLength(line.closest(state.pose.position_world))).edge);
  place(a);
}

void CoSimulation::insertVehicle(int agent, int first_edge) {
  Agent& a = agents_[agent];
  if (!a.sumo_id.empty()) sumo_->removeVehicle(a.sumo_id);
  a.sumo_id = "cav" + std::to_string(agent) + "." + std::to_string(a.generation++);
  a.route_first = first_edge;
  a.placed_on_last_edge = false;
  // One SUMO route per (path, first edge), added once: SUMO keeps every route added over TraCI for the whole
  // run, so a route per vehicle generation would grow its memory with every re-spawn and lap.
  const std::string route = "xpmarl_cav_route." + std::to_string(a.path) + "." + std::to_string(first_edge);
  if (cav_routes_added_.insert(route).second) sumo_->addRoute(route, routeFrom(paths_[a.path], a.route_first));
  sumo_->addVehicle(a.sumo_id, route, def_.cav_type, "0", 0.0);
  sumo_->detachFromSumoControl(a.sumo_id);
}

void CoSimulation::place(Agent& a) {
  const ReferencePath& path = paths_[a.path];
  const Vec2& centre = a.state.pose.position_world;
  const PathLaneSpan& span = path.spanAt(path.center_world.arcLength(path_centers_[a.path].closest(centre)));
  const MapLane& lane = map_.lanes()[span.lane];
  const int n = static_cast<int>(path.edges.size());
  if (path.is_loop && a.placed_on_last_edge) {
    // Last step put the CAV on its lap's last edge. SUMO's setRoute keeps the edges already driven (the
    // route would grow by a lap each time and repeat edges), so the next lap is a fresh SUMO vehicle.
    const int last = (a.route_first + n - 1) % n;
    if (sumo_->vehicle(a.sumo_id).lane_id.rfind(path.edges[last] + "_", 0) == 0)
      insertVehicle(static_cast<int>(&a - agents_.data()), last);
  }
  a.placed_on_last_edge = !lane.internal && (span.edge - a.route_first + n) % n == n - 1;
  const VehicleParams& v = dynamics_.def().vehicle;
  const double yaw = a.state.pose.yaw;
  const Vec2 front = centre + 0.5 * v.length * Vec2(std::cos(yaw), std::sin(yaw));
  // Internal lanes cannot be named as a target edge; SUMO maps onto the route's junction lane itself.
  sumo_->placeVehicle(a.sumo_id, lane.internal ? "" : lane.edge_id, lane.index_on_edge, front, yaw,
                      a.state.speed());
}

StepOutcome CoSimulation::step(const std::vector<CavCommand>& commands) {
  if (commands.size() != agents_.size())
    throw Error("got " + std::to_string(commands.size()) + " commands for " + std::to_string(agents_.size()) +
                " agents");
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    try {
      agents_[i].state = dynamics_.step(agents_[i].state, commands[i].speed, commands[i].steering);
    } catch (const Error& e) {
      throw Error("agent " + std::to_string(i) + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    try {
      place(agents_[i]);
    } catch (const Error& e) {
      throw Error("agent " + std::to_string(i) + ": " + e.what());
    }
  }
  sumo_->step();

  StepOutcome out;
  out.sumo_collisions = sumo_->collisions();
  readBackground();
  keepBackground();

  std::vector<OrientedBox> agent_boxes, vehicle_boxes;
  std::vector<const CorridorBoundaries*> corridors;
  for (int i = 0; i < agentCount(); ++i) {
    agent_boxes.push_back(agentBox(i));
    corridors.push_back(&paths_[agents_[i].path].corridor);
  }
  for (const BackgroundVehicle& b : background_) vehicle_boxes.push_back(b.box);
  out.collisions = checkCollisions(agent_boxes, vehicle_boxes, corridors);
  return out;
}

void CoSimulation::readBackground() {
  std::unordered_set<std::string> arrived;
  for (const std::string& id : sumo_->arrivedIds()) arrived.insert(id);
  std::vector<std::string> alive;
  for (const std::string& id : background_ids_)
    if (!arrived.count(id)) alive.push_back(id);
  background_ids_ = std::move(alive);

  // Every vehicle SUMO drives is in the world, wherever it came from: --background, the route files' vehicles,
  // flows and trips, another TraCI client. Only the CAVs are ours.
  std::unordered_set<std::string> cavs, own(background_ids_.begin(), background_ids_.end());
  for (const Agent& a : agents_) cavs.insert(a.sumo_id);
  background_.clear();
  running_own_background_ = 0;
  for (const std::string& id : sumo_->vehicleIds()) {
    if (cavs.count(id)) continue;
    running_own_background_ += own.count(id);
    VehicleData v = sumo_->vehicle(id);
    Vec2 dir(std::cos(v.yaw), std::sin(v.yaw));
    background_.push_back({id, OrientedBox{v.front_world - 0.5 * v.length * dir, v.yaw, v.length, v.width},
                           v.speed * dir});
  }
}

void CoSimulation::keepBackground() {
  if (route_ids_.empty()) return;
  std::uniform_int_distribution<std::size_t> pick(0, route_ids_.size() - 1);
  while (static_cast<int>(background_ids_.size()) < def_.background_vehicles) {
    std::string id = "bg" + std::to_string(background_serial_++);
    sumo_->addVehicle(id, route_ids_[pick(rng_)], def_.cav_type, "random_free", 0.0);
    background_ids_.push_back(id);
  }
}

}  // namespace xpmarl
