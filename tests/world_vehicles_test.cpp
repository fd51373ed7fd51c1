// Every vehicle SUMO drives is a world vehicle (DESIGN): route-file vehicles, flows and trips are SUMO
// traffic that CAVs observe, collide with and count, next to --background vehicles; only named routes are
// CAV reference paths. On the real CPM network with tests/data/mixed_traffic.rou.xml.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "env/xp_env.h"
#include "rule_based_controller.h"
#include "sim/co_simulation.h"

namespace xpmarl {
namespace {

const std::string kNet = XPMARL_SOURCE_DIR "/sumo_net/";
const std::string kMixed = XPMARL_SOURCE_DIR "/tests/data/mixed_traffic.rou.xml";

CoSimulationDef mixedDef(int background = 0) {
  CoSimulationDef def;
  def.sumo.net_file = kNet + "cpm.net.xml";
  def.sumo.route_files = {kMixed};
  def.sumo.additional_files = {kNet + "cpm_vtypes.add.xml"};
  def.background_vehicles = background;
  return def;
}

std::set<std::string> idsOf(const std::vector<BackgroundVehicle>& vs) {
  std::set<std::string> out;
  for (const BackgroundVehicle& v : vs) out.insert(v.id);
  return out;
}

TEST(WorldVehicles, NamedRoutesArePathsEverythingElseIsTraffic) {
  CoSimulation sim(mixedDef(2));
  ASSERT_EQ(sim.paths().size(), 2u);
  EXPECT_EQ(sim.paths()[0].name, "cav_east");
  EXPECT_EQ(sim.paths()[1].name, "cav_north");
  std::set<std::string> seen;
  int own_running = 0;
  for (int t = 0; t < 120; ++t) {
    sim.step({});
    for (const std::string& id : idsOf(sim.background())) seen.insert(id.rfind("flow.", 0) == 0 ? "flow" : id);
    own_running = std::max(own_running, sim.runningOwnBackground());
  }
  for (const char* id : {"blocker", "embedded", "flow", "trip", "bg0", "bg1"}) EXPECT_TRUE(seen.count(id)) << id;
  EXPECT_EQ(own_running, 2);
}

TEST(WorldVehicles, ACavRunningIntoARouteFileVehicleIsAnAgentVehicleCollision) {
  CoSimulation sim(mixedDef());
  for (int t = 0; t < 20; ++t) sim.step({});  // the blocker is inserted and stops 0.55 m into L11
  const auto before = idsOf(sim.background());
  ASSERT_TRUE(before.count("blocker"));
  const int path = sim.pathIndex("cav_east");
  const ReferencePath& p = sim.paths()[path];
  sim.spawnAgent(0, path, spawnState(p.center_world.pointAt(0.05), p.center_world.headingAt(0.05), 0.8));
  bool hit = false;
  for (int t = 0; t < 60 && !hit; ++t) {
    const StepOutcome out = sim.step({CavCommand{1.0, 0.0}});
    for (const auto& [agent, vehicle] : out.collisions.agent_vehicle_pairs)
      hit = hit || (agent == 0 && sim.background()[vehicle].id == "blocker");
  }
  EXPECT_TRUE(hit) << "the CAV drove through the stopped route-file vehicle unnoticed";
}

TEST(WorldVehicles, CavsObserveRouteFileVehiclesAsNeighbours) {
  EnvDef def;
  def.scenario = genericScenario(kNet + "cpm.net.xml", {kMixed}, {kNet + "cpm_vtypes.add.xml"}, 1, 400);
  XpEnv env(def);
  env.reset(3);
  int observed = 0;
  for (int t = 0; t < 200; ++t) {
    const EnvStep& s = env.step({CavCommand{0.0, 0.0}});
    for (int k = 0; k < 2; ++k) observed += s.neighbours[0][k] >= env.agentCount();
  }
  EXPECT_GT(observed, 0) << "the agent never had a SUMO-driven vehicle among its 2 observed neighbours";
}

// J105 gives the E-W road priority (docs/MAP.md). A CAV crossing on it (L89 -> L63) and, a little behind in time,
// a SUMO vehicle from the south (L65 -> L13) heading for the same crossing point: the SUMO vehicle slows and
// lets the CAV through instead of running into its side.
TEST(WorldVehicles, ASumoVehicleGivesWayToACavCrossingAhead) {
  CoSimulationDef def;
  def.sumo.net_file = kNet + "cpm.net.xml";
  def.sumo.route_files = {kNet + "cpm_intersection.rou.xml"};
  def.sumo.additional_files = {kNet + "cpm_vtypes.add.xml"};
  CoSimulation sim(def);
  const int path = sim.pathIndex("intersection_13");  // lanelets 89 104 78 63: west to east, straight
  const ReferencePath& p = sim.paths()[path];
  sim.spawnAgent(0, path, spawnState(p.center_world.pointAt(0.7), p.center_world.headingAt(0.7), 0.8));
  sim.sumo().addVehicle("minor", "intersection_19", "cpm_lab", "0", 0.8);  // 65 76 24 13: south to north
  RuleBasedController controller{RuleBasedControllerDef{}};
  double min_distance = 1e9;
  bool minor_slowed = false;
  for (int t = 0; t < 120; ++t) {
    const StepOutcome out = sim.step(controller.act(sim));
    EXPECT_FALSE(out.collisions.anyAgentVehicle()) << "step " << t;
    for (const BackgroundVehicle& b : sim.background())
      if (b.id == "minor") {
        min_distance = std::min(min_distance, (b.box.center_world - sim.agentBox(0).center_world).norm());
        minor_slowed = minor_slowed || b.velocity_world.norm() < 0.3;
      }
  }
  EXPECT_TRUE(minor_slowed) << "the SUMO vehicle never slowed for the CAV";
  EXPECT_GT(min_distance, 0.2);
}

}  // namespace
}  // namespace xpmarl
