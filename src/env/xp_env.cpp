#include "env/xp_env.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace xpmarl {
namespace {
constexpr int kTriesPerAgent = 2000;
constexpr int kPlacementAttempts = 50;
}  // namespace

const char* spawnReasonName(SpawnReason r) {
  switch (r) {
    case SpawnReason::Reset: return "reset";
    case SpawnReason::Collision: return "collision";
    case SpawnReason::Entry: return "entry";
    case SpawnReason::Exit: return "exit";
  }
  return "?";
}

XpEnv::XpEnv(const EnvDef& def) : def_(def) {
  CoSimulationDef cosim = def_.cosim;
  cosim.sumo.net_file = def_.scenario.net;
  cosim.sumo.route_files = def_.scenario.routes;
  cosim.sumo.additional_files = def_.scenario.additional;
  cosim.cav_type = def_.scenario.vehicle_type;
  sim_ = std::make_unique<CoSimulation>(cosim);
  if (sim_->paths().empty()) throw Error("scenario '" + def_.scenario.name + "': the route files hold no routes");
  std::size_t max_points = 0;
  for (std::size_t p = 0; p < sim_->paths().size(); ++p) {
    candidate_paths_.push_back(static_cast<int>(p));
    max_points = std::max(max_points, sim_->paths()[p].center_world.size());
  }
  tracker_capacity_ = static_cast<int>(max_points) + PathTracker::kBufferSlack;  // SPEC §1.8
}

std::vector<Vec2> XpEnv::occupiedExcept(int agent) const {
  std::vector<Vec2> out;
  for (int i = 0; i < sim_->agentCount(); ++i)
    if (i != agent) out.push_back(sim_->agentState(i).pose.position_world);
  for (const BackgroundVehicle& b : sim_->background()) out.push_back(b.box.center_world);
  return out;
}

SpawnRecord XpEnv::spawn(int agent, const std::vector<Vec2>& occupied, SpawnReason reason) {
  Spawn s = spawner_->draw(sim_->paths(), candidate_paths_, occupied);
  sim_->spawnAgent(agent, s.path, s.state);
  PathTracker tracker(sim_->paths()[s.path], tracker_capacity_);
  const PathClosest c = tracker.closest(s.state.pose.position_world);
  const BoundaryDistances bounds = tracker.boundaryDistances(sim_->agentBox(agent));
  const SpawnRecord record{agent, s.path, s.point, reason, s.state.pose.position_world, s.state.pose.yaw,
                           s.state.speed()};
  AgentBook book{tracker, tracker.shortTermPoints(c.index), 0.0, 0.0, {}, record, 0};
  const bool known = agent < static_cast<int>(agents_.size());
  if (known && def_.steering_log_across_spawns) {
    book.steering_latest = agents_[agent].steering_latest;
    book.steering_second_latest = agents_[agent].steering_second_latest;
  }
  if (known)
    agents_[agent] = std::move(book);
  else
    agents_.push_back(std::move(book));
  updateFeatures(agent, c, bounds);
  return record;
}

CollisionRecord XpEnv::collisionRecord(int agent, const EnvStep& step) const {
  const CollisionReport& c = step.collisions;
  const AgentBook& book = agents_[agent];
  const CavState& s = sim_->agentState(agent);
  CollisionRecord r;
  r.agent = agent;
  r.agent_agent = c.agent_agent[agent];
  r.agent_lane = c.agent_lane[agent];
  r.agent_vehicle = c.agent_vehicle[agent];
  r.position_world = s.pose.position_world;
  r.yaw = s.pose.yaw;
  r.speed = s.speed();
  r.path = book.spawned.path;
  r.spawn_point = book.spawned.point;
  r.spawn_reason = book.spawned.reason;
  r.steps_since_spawn = book.steps_since_spawn;
  const PathClosest closest = book.tracker.closest(s.pose.position_world);
  r.closest_index = closest.index;
  r.s_along_path = sim_->paths()[book.spawned.path].center_world.arcLengthAtVertex(
      std::min<std::size_t>(closest.index, sim_->paths()[book.spawned.path].center_world.size() - 1));
  r.bounds = book.tracker.boundaryDistances(sim_->agentBox(agent));
  r.center_distance = closest.distance;
  for (const auto& [a, v] : c.agent_vehicle_pairs) {
    if (a != agent) continue;
    const BackgroundVehicle& veh = sim_->background()[v];
    const std::string& cav_id = sim_->agentSumoId(agent);
    const SumoCollision* sumo = nullptr;
    for (const SumoCollision& sc : step.sumo_collisions)
      if ((sc.collider == cav_id && sc.victim == veh.id) || (sc.collider == veh.id && sc.victim == cav_id)) sumo = &sc;
    r.vehicle_id = veh.id;
    r.contact = attributeContact({sim_->agentBox(agent), s.velocity_world}, cav_id, {veh.box, veh.velocity_world},
                                 veh.id, sumo);
    break;
  }
  return r;
}

void XpEnv::updateFeatures(int agent, const PathClosest& closest, const BoundaryDistances& bounds) {
  AgentBook& book = agents_[agent];
  book.short_term_world = book.tracker.shortTermPoints(closest.index);
  book.features = EgoFeatures{book.short_term_world, closest.distance, bounds.left, bounds.right};
}

void XpEnv::forgetEpisodes() {
  agents_.clear();  // spawn() rebuilds every agent's book, with a zero steering log
  started_ = false;
}

const EnvStep& XpEnv::reset(std::uint64_t seed) {
  SpawnRule rule;
  rule.range = def_.scenario.spawn;
  rule.max_speed = def_.cosim.dynamics.vehicle.max_speed;
  rule.max_tries = kTriesPerAgent;
  spawner_ = std::make_unique<Spawner>(rule, seed);
  // Full reset (SPEC §3.1 step 4): agents placed in index order, each clear of the ones before it (and of
  // background vehicles). Where the first agents leave no room for a later one, the reference would retry
  // forever; here the whole placement starts over, a bounded number of times.
  // Only a full map is retried; a SUMO error or anything else keeps its cause.
  std::vector<SpawnRecord> spawns;
  std::size_t most_placed = 0;
  for (int attempt = 0;; ++attempt) {
    std::vector<Vec2> occupied;
    for (const BackgroundVehicle& b : sim_->background()) occupied.push_back(b.box.center_world);
    try {
      spawns.clear();
      for (int i = 0; i < agentCount(); ++i) {
        spawns.push_back(spawn(i, occupied, SpawnReason::Reset));
        occupied.push_back(sim_->agentState(i).pose.position_world);
      }
      break;
    } catch (const PlacementError&) {
      most_placed = std::max(most_placed, spawns.size());
      if (attempt + 1 >= kPlacementAttempts)
        throw PlacementError("scenario '" + def_.scenario.name + "': cannot place " + std::to_string(agentCount()) +
                             " agents " + std::to_string(std::lround(rule.min_center_distance * 1000)) +
                             " mm apart and clear of " + std::to_string(sim_->background().size()) +
                             " SUMO vehicles: at most " + std::to_string(most_placed) + " fitted in " +
                             std::to_string(kPlacementAttempts) + " attempts (too many agents for this map)");
    }
  }
  if (def_.steering_log_across_spawns)
    for (AgentBook& book : agents_) book.steering_second_latest = book.steering_latest;
  started_ = true;
  last_ = EnvStep{};
  const int n = agentCount();
  last_.rewards.assign(n, 0.0);
  last_.reward_terms.assign(n, RewardTerms{});
  last_.respawned.assign(n, false);
  last_.collisions.agent_agent.assign(n, false);
  last_.collisions.agent_lane.assign(n, false);
  last_.collisions.agent_vehicle.assign(n, false);
  last_.spawns = std::move(spawns);
  observeAll(last_);
  return last_;
}

std::vector<VehicleView> XpEnv::worldVehicles() const {
  std::vector<VehicleView> all;
  all.reserve(sim_->agentCount() + sim_->background().size());
  for (int i = 0; i < sim_->agentCount(); ++i) all.push_back({sim_->agentBox(i), sim_->agentState(i).velocity_world});
  for (const BackgroundVehicle& b : sim_->background()) all.push_back({b.box, b.velocity_world});
  return all;
}

void XpEnv::observeAll(EnvStep& out) {
  const int n = agentCount();
  const std::vector<VehicleView> all = worldVehicles();
  out.observations.resize(n, kObservationSize);
  out.neighbours.assign(n, {kNoNeighbour, kNoNeighbour});
  for (int i = 0; i < n; ++i) {
    out.neighbours[i] = nearestNeighbours(i, all);
    buildObservation(i, all, agents_[i].features, out.neighbours[i], def_.observation,
                     out.observations.row(i).data());
  }
}

const EnvStep& XpEnv::step(const std::vector<CavCommand>& actions) {
  if (!started_) throw Error("XpEnv::step before reset");
  const int n = agentCount();
  if (static_cast<int>(actions.size()) != n)
    throw Error("got " + std::to_string(actions.size()) + " actions for " + std::to_string(n) + " agents");
  std::vector<Vec2> position_prev(n);
  for (int i = 0; i < n; ++i) position_prev[i] = sim_->agentState(i).pose.position_world;

  StepOutcome outcome = sim_->step(actions);
  EnvStep out;
  out.step = last_.step + 1;
  out.collisions = outcome.collisions;
  out.sumo_collisions = std::move(outcome.sumo_collisions);
  out.rewards.resize(n);
  out.reward_terms.resize(n);
  out.speeds.resize(n);
  out.centerline_distances.resize(n);
  out.respawned.assign(n, false);

  const std::vector<VehicleView> all = worldVehicles();
  for (int i = 0; i < n; ++i) {
    AgentBook& book = agents_[i];
    const CavState& s = sim_->agentState(i);
    const OrientedBox box = sim_->agentBox(i);
    const PathClosest closest = book.tracker.closest(s.pose.position_world);
    RewardInput in;
    in.position_prev_world = position_prev[i];
    in.position_world = s.pose.position_world;
    in.velocity_world = s.velocity_world;
    in.short_term_prev_world = book.short_term_world;
    const BoundaryDistances bounds = book.tracker.boundaryDistances(box);
    in.boundary_distance_min = bounds.min;
    for (std::size_t j = 0; j < all.size(); ++j)
      if (static_cast<int>(j) != i) in.distances_to_other_agents.push_back((all[j].box.center_world - box.center_world).norm());
    in.center_distance = closest.distance;
    in.steering_latest = book.steering_latest;
    in.steering_second_latest = book.steering_second_latest;
    in.collision_agent = out.collisions.agent_agent[i] || out.collisions.agent_vehicle[i];
    in.collision_lane = out.collisions.agent_lane[i];
    in.reached_exit = book.tracker.touchesExit(box);
    out.reward_terms[i] = computeReward(in, def_.reward);
    out.rewards[i] = out.reward_terms[i].total;
    out.speeds[i] = s.speed();
    out.centerline_distances[i] = closest.distance;
    updateFeatures(i, closest, bounds);
    ++book.steps_since_spawn;
    // The observation step logs this step's action: the next reward sees it as "latest".
    const double max_steer = def_.cosim.dynamics.vehicle.max_steering;
    book.steering_second_latest = book.steering_latest;
    book.steering_latest = std::clamp(actions[i].steering, -max_steer, max_steer);
  }

  const bool any_collision = out.collisions.anyAgentAgent() || out.collisions.anyAgentLane() ||
                             out.collisions.anyAgentVehicle();
  if (any_collision)
    for (int i = 0; i < n; ++i)
      if (out.collisions.agent_agent[i] || out.collisions.agent_lane[i] || out.collisions.agent_vehicle[i])
        out.collision_records.push_back(collisionRecord(i, out));
  out.truncated = out.step >= def_.scenario.episode_steps - 1;
  out.done = out.truncated || (def_.scenario.rules == EpisodeRules::Training && any_collision);

  if (def_.stale_respawn_observation) observeAll(out);
  // Re-spawns (SPEC §3.2): testing re-spawns every agent in a collision or at its entry/exit; training
  // re-spawns agents at their entry/exit while the episode goes on.
  if (!out.done || def_.scenario.rules == EpisodeRules::Testing) {
    for (int i = 0; i < n; ++i) {
      const OrientedBox box = sim_->agentBox(i);
      const bool collided = out.collisions.agent_agent[i] || out.collisions.agent_lane[i] ||
                            out.collisions.agent_vehicle[i];
      const bool entry = agents_[i].tracker.touchesEntry(box), exit = agents_[i].tracker.touchesExit(box);
      const bool respawn_collided = def_.scenario.rules == EpisodeRules::Testing && collided;
      if (entry || exit || respawn_collided) {
        const SpawnReason why =
            respawn_collided ? SpawnReason::Collision : (exit ? SpawnReason::Exit : SpawnReason::Entry);
        out.spawns.push_back(spawn(i, occupiedExcept(i), why));
        out.respawned[i] = true;
      }
    }
  }
  if (!def_.stale_respawn_observation) observeAll(out);
  last_ = std::move(out);
  return last_;
}

}  // namespace xpmarl
