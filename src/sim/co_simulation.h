#pragma once
// One co-simulation: SUMO runs the network, background traffic and its collision bookkeeping; we own the
// CAVs. Every step each CAV's command goes through CavDynamics and the result is placed in SUMO on its own
// path's lane (so SUMO-driven vehicles see it and react), SUMO advances one step, and collisions are
// detected geometrically (ours) next to SUMO's own list.
// Agents are numbered 0..n-1. Re-spawning an agent gives it a new SUMO vehicle ("cav<i>.<generation>").
// A CAV's SUMO route never repeats an edge: Debian's SUMO 1.15 crashes (segfault in planMove) when
// vehicles placed by moveToXY run on routes with repeated edges, and moveToXY slows down with the route
// length. On a loop the route is one lap from the CAV's edge; when the CAV reaches the lap's last edge it
// continues as a fresh SUMO vehicle (next generation) whose lap starts there. So a CAV's SUMO id changes
// on every re-spawn and every lap; "cav<i>." always names agent i.
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "geometry/indexed_polyline.h"
#include "geometry/oriented_box.h"
#include "map/road_map.h"
#include "sim/cav_dynamics.h"
#include "sim/collision_checker.h"
#include "sim/sumo_bridge.h"

namespace xpmarl {

struct CoSimulationDef {
  SumoConnectionDef sumo;
  CavDynamicsDef dynamics;
  std::string cav_type = "cpm_lab";         // SUMO vType of CAVs and background vehicles
  int background_vehicles = 0;              // SUMO-driven vehicles of ours kept on the net (on the CAV paths'
                                            // routes), besides whatever the route files drive
  std::uint64_t seed = 0;                   // background route choice
  // SUMO steps run right after the start with SUMO's traffic alone, before any CAV exists: the traffic has
  // spread, braked and queued where it queues when the first agents spawn (clear of it). For short training
  // episodes, whose fresh SUMO would otherwise only ever show vehicles just inserted (docs/TRAINING.md).
  int background_warmup_steps = 0;
};

struct CavCommand {
  double speed = 0;     // m/s
  double steering = 0;  // rad
};

struct BackgroundVehicle {
  std::string id;
  OrientedBox box;        // centre, yaw, size (SUMO's front bumper moved back by half the length)
  Vec2 velocity_world{0, 0};
};

struct StepOutcome {
  CollisionReport collisions;               // ours; vehicle indices refer to background()
  std::vector<SumoCollision> sumo_collisions;
};

class CoSimulation {
 public:
  explicit CoSimulation(const CoSimulationDef& def);
  ~CoSimulation();
  CoSimulation(const CoSimulation&) = delete;
  CoSimulation& operator=(const CoSimulation&) = delete;

  SumoBridge& sumo() { return *sumo_; }
  const RoadMap& map() const { return map_; }
  // One path per named route of the route files (<route id=...>), in route-id order: the CAVs' reference
  // paths. The routes SUMO makes for vehicles, flows and trips themselves (ids starting with '!') are traffic.
  const std::vector<ReferencePath>& paths() const { return paths_; }
  int pathIndex(const std::string& route_id) const;  // throws Error for an unknown route
  const CavDynamics& dynamics() const { return dynamics_; }

  // Places agent `agent` (0..agentCount(); agentCount() appends a new one) on path `path` in `state`.
  void spawnAgent(int agent, int path, const CavState& state);
  int agentCount() const { return static_cast<int>(agents_.size()); }
  const CavState& agentState(int agent) const { return agents_.at(agent).state; }
  int agentPath(int agent) const { return agents_.at(agent).path; }
  const std::string& agentSumoId(int agent) const { return agents_.at(agent).sumo_id; }  // current generation
  OrientedBox agentBox(int agent) const;
  // Every vehicle SUMO drives that is not a CAV, after the last step: --background vehicles, the route files'
  // vehicles, flows and trips, those of other TraCI clients. In SUMO's order.
  const std::vector<BackgroundVehicle>& background() const { return background_; }
  // How many of the --background vehicles asked for are driving now (the rest wait for insertion).
  int runningOwnBackground() const { return running_own_background_; }

  // commands: one per agent. Throws Error for a wrong count or a non-finite command (naming the agent).
  StepOutcome step(const std::vector<CavCommand>& commands);

 private:
  struct Agent {
    std::string sumo_id;
    int path = -1;
    int generation = 0;
    int route_first = 0;  // index into the path's edges where the CAV's SUMO route starts
    bool placed_on_last_edge = false;
    CavState state;
  };
  void place(Agent& agent);
  void insertVehicle(int agent, int first_edge);
  std::vector<std::string> routeFrom(const ReferencePath& path, int first_edge) const;
  void keepBackground();
  void readBackground();

  CoSimulationDef def_;
  CavDynamics dynamics_;
  std::unique_ptr<SumoBridge> sumo_;
  RoadMap map_;
  std::vector<ReferencePath> paths_;
  std::vector<IndexedPolyline> path_centers_;  // paths_[k].center_world, for placing CAVs every step
  std::vector<std::string> route_ids_;
  std::set<std::string> cav_routes_added_;  // the CAV routes SUMO holds (one per path and first edge)
  std::vector<Agent> agents_;
  std::vector<BackgroundVehicle> background_;
  std::vector<std::string> background_ids_;
  int background_serial_ = 0;
  int running_own_background_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace xpmarl
