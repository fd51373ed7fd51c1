#pragma once
// The multi-agent environment (SPEC §3-§6) on one co-simulation: reset(seed) and step(joint action), with
// per-agent observations (32 values, SPEC §4.4), rewards (SPEC §5), done flags, collision flags and
// re-spawns under the scenario's episode rules. One environment owns one SUMO (one per process).
// Order inside step (SPEC §9.4): dynamics + placement + SUMO step, collisions, per-agent reward from the
// short-term points of the previous step, new short-term points, observations (logging the actions), done,
// then re-spawns. Differences from the reference (docs/SPEC-DIFFERENCES.md): a re-spawned agent's returned
// observation is the one after its re-spawn (the reference returns the stale pre-reset one); SUMO-driven
// background vehicles count as vehicles for neighbours, near-vehicle penalties and collisions.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "env/observation.h"
#include "env/path_tracker.h"
#include "env/reward.h"
#include "env/scenario.h"
#include "env/spawner.h"
#include "sim/co_simulation.h"
#include "sim/collision_attribution.h"

namespace xpmarl {

using ObservationMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct EnvDef {
  Scenario scenario;
  CoSimulationDef cosim;  // SUMO connection, dynamics, background traffic; files come from the scenario
  RewardDef reward;
  ObservationDef observation;
  // The reference's step order (SPEC §9.2): observations are computed before the re-spawns of the step, so
  // a re-spawned agent (and every agent looking at it) acts once on the pre-reset state. Off: after them.
  bool stale_respawn_observation = false;
  // The reference's log of past steering actions (SPEC §5 steering-change term), which no reset clears: a
  // re-spawned agent's first steering change is taken against its previous life's last action, and a full
  // reset logs the last actions once more (TorchRL's VmasEnv re-observes on reset), so the first step of an
  // episode has no steering change. Off: the log starts at zero with every spawn.
  bool steering_log_across_spawns = false;
};

// Why an agent was placed: a full reset, or a re-spawn of one agent (SPEC §3.2) after a collision (testing
// rules) or at its path's entry or exit.
enum class SpawnReason { Reset, Collision, Entry, Exit };
const char* spawnReasonName(SpawnReason r);  // "reset", "collision", "entry", "exit"

struct SpawnRecord {
  int agent = -1;
  int path = -1;   // index into CoSimulation::paths()
  int point = -1;  // centre-line point index it was placed at
  SpawnReason reason = SpawnReason::Reset;
  Vec2 position_world = Vec2::Zero();
  double yaw = 0, speed = 0;
};

// The state of an agent in a collision, read right after the step and before any re-spawn (the reference's
// events_ref_*.csv rows, so both can be compared event by event).
struct CollisionRecord {
  int agent = -1;
  bool agent_agent = false, agent_lane = false, agent_vehicle = false;
  Vec2 position_world = Vec2::Zero();
  double yaw = 0, speed = 0;
  int path = -1, spawn_point = -1;
  SpawnReason spawn_reason = SpawnReason::Reset;
  int steps_since_spawn = 0;  // steps since the spawn, this one included (1 = the first step after it)
  int closest_index = 0;      // PathTracker::closest index ("nearest point ahead")
  double s_along_path = 0;    // arc length of that centre point (m)
  BoundaryDistances bounds;   // SPEC §4.4 idx 8/9 distances to the shared bounds (m)
  double center_distance = 0; // to the centre line (m)
  // agent_vehicle: the SUMO vehicle it touches (the first, if several) and who ran into whom.
  std::string vehicle_id;
  ContactKind contact = ContactKind::Lateral;
};

struct EnvStep {
  int step = 0;                              // steps since the last full reset
  ObservationMatrix observations;            // agents x 32, after this step (and after re-spawns, unless
                                             // EnvDef::stale_respawn_observation)
  std::vector<std::array<int, 2>> neighbours;  // per agent: indices into the world's vehicles (agents first,
                                               // then background), kNoNeighbour if none
  std::vector<double> rewards;
  std::vector<RewardTerms> reward_terms;
  CollisionReport collisions;                // of this step, before re-spawns
  std::vector<SumoCollision> sumo_collisions;
  std::vector<bool> respawned;               // agents re-spawned at the end of this step
  std::vector<SpawnRecord> spawns;           // every placement of this step (or of the reset), in order
  std::vector<CollisionRecord> collision_records;  // one per agent in a collision this step
  std::vector<double> speeds;                // |v| per agent after the step (before re-spawns)
  std::vector<double> centerline_distances;  // per agent after the step (before re-spawns)
  bool done = false;                         // the episode is over: call reset
  bool truncated = false;                    // done because the step limit was reached
};

class XpEnv {
 public:
  explicit XpEnv(const EnvDef& def);
  const EnvStep& reset(std::uint64_t seed);
  // Forgets what a reset carries over from earlier episodes (the steering log across spawns): the next reset()
  // places the agents as on a freshly built environment. A training fragment starts with it, so it does not
  // depend on the fragments this environment ran before (a resume or another worker would not have them).
  void forgetEpisodes();
  // One command per agent: [speed m/s, steering rad]. Throws Error for a wrong count or a NaN/Inf command.
  const EnvStep& step(const std::vector<CavCommand>& actions);

  const EnvStep& last() const { return last_; }
  int agentCount() const { return def_.scenario.agents; }
  const Scenario& scenario() const { return def_.scenario; }
  const CoSimulation& sim() const { return *sim_; }
  CoSimulation& sim() { return *sim_; }
  const PathTracker& tracker(int agent) const { return agents_.at(agent).tracker; }

 private:
  struct AgentBook {
    PathTracker tracker;
    std::array<Vec2, 3> short_term_world;
    double steering_latest = 0, steering_second_latest = 0;  // logged actions (SPEC §5 one-step lag)
    EgoFeatures features;  // after the last step or spawn
    SpawnRecord spawned;   // how it was placed last
    int steps_since_spawn = 0;
  };
  void updateFeatures(int agent, const PathClosest& closest, const BoundaryDistances& bounds);
  SpawnRecord spawn(int agent, const std::vector<Vec2>& occupied, SpawnReason reason);
  CollisionRecord collisionRecord(int agent, const EnvStep& step) const;
  std::vector<VehicleView> worldVehicles() const;
  void observeAll(EnvStep& out);
  std::vector<Vec2> occupiedExcept(int agent) const;

  EnvDef def_;
  std::unique_ptr<CoSimulation> sim_;
  std::vector<int> candidate_paths_;
  int tracker_capacity_ = 0;
  std::unique_ptr<Spawner> spawner_;
  std::vector<AgentBook> agents_;
  EnvStep last_;
  bool started_ = false;
};

}  // namespace xpmarl
