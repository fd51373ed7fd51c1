// Integration tests on the real CPM network with embedded SUMO (libsumo): road map, CAV placement,
// SUMO-driven vehicles reacting to CAVs, collision bookkeeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "core/error.h"
#include "geometry/intersection.h"
#include "rule_based_controller.h"
#include "sim/co_simulation.h"

namespace xpmarl {
namespace {

const std::string kNet = XPMARL_SOURCE_DIR "/sumo_net/";

CoSimulationDef cpmDef(std::vector<std::string> routes) {
  CoSimulationDef def;
  def.sumo.net_file = kNet + "cpm.net.xml";
  for (auto& r : routes) def.sumo.route_files.push_back(kNet + r);
  def.sumo.additional_files = {kNet + "cpm_vtypes.add.xml"};
  return def;
}

TEST(CpmRoadMap, PathsHaveTheReferencePointCountsAndLengths) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml", "cpm_intersection.rou.xml"}));
  EXPECT_EQ(sim.map().lanes().size(), 174u);
  // SPEC §1.6: centre points including the closing duplicate, and lengths, per loop.
  const std::map<std::string, std::pair<std::size_t, double>> loops{
      {"path_1", {177, 14.202}}, {"path_2", {125, 9.225}}, {"path_3", {125, 9.225}},  {"path_4", {125, 8.880}},
      {"path_5", {125, 8.880}},  {"path_6", {145, 12.219}}, {"path_7", {145, 12.219}}};
  for (const auto& [name, expected] : loops) {
    const ReferencePath& p = sim.paths()[sim.pathIndex(name)];
    EXPECT_TRUE(p.is_loop) << name;
    EXPECT_EQ(p.center_world.size(), expected.first) << name;
    EXPECT_NEAR(p.center_world.length(), expected.second, 1.5e-3) << name;
  }
  // SPEC §1.7: intersection paths, open, 31 or 41 points.
  const ReferencePath& i1 = sim.paths()[sim.pathIndex("intersection_1")];
  EXPECT_FALSE(i1.is_loop);
  EXPECT_EQ(i1.center_world.size(), 41u);
  EXPECT_NEAR(i1.center_world.length(), 3.326, 1.5e-3);
  EXPECT_NEAR(i1.center_world.points().front().x(), 3.896, 1e-3);
  EXPECT_NEAR(i1.center_world.points().back().x(), 0.604, 1e-3);
}

TEST(CpmRoadMap, CorridorsHoldEveryCentredVehicleWithoutBoundaryCrossing) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml", "cpm_intersection.rou.xml"}));
  for (const ReferencePath& p : sim.paths()) {
    const auto& pts = p.center_world.points();
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Vec2 d = pts[k + 1] - pts[k];
      if (d.norm() < 1e-6) continue;
      OrientedBox box{pts[k], std::atan2(d.y(), d.x()), 0.16, 0.08};
      ASSERT_FALSE(boxCrossesPolyline(box, p.corridor.left_world)) << p.name << " point " << k;
      ASSERT_FALSE(boxCrossesPolyline(box, p.corridor.right_world)) << p.name << " point " << k;
      // The corridor is one lane (0.15 m) or two (0.30 m) wide: the centre is 0.075 or 0.225 m from a bound.
      const double dl = p.corridor.left_world.distance(pts[k]), dr = p.corridor.right_world.distance(pts[k]);
      ASSERT_GT(std::min(dl, dr), 0.07) << p.name << " point " << k;
    }
  }
}

TEST(CpmRoadMap, RoadGroupsFromTheNetworkFormTwoLaneCorridors) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  const RoadMap& map = sim.map();
  // Group [11, 12] (SPEC §1.4), left to right, and the intersection pair [25, 18] (L11->L13, L12->L14).
  const RoadCorridor& c = map.corridors()[map.lane("L11_0").corridor];
  ASSERT_EQ(c.lanes_left_to_right.size(), 2u);
  EXPECT_EQ(map.lanes()[c.lanes_left_to_right[0]].id, "L11_0");
  EXPECT_EQ(map.lanes()[c.lanes_left_to_right[1]].id, "L12_0");
  EXPECT_EQ(map.lane("L4_0").corridor, map.lane("L22_0").corridor);  // group [4, 3, 22]
  EXPECT_NE(map.lane("L4_0").corridor, map.lane("L6_0").corridor);
}

TEST(CoSimulation, PlacesTheCavExactlyWhereTheDynamicsPutIt) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  const int path = sim.pathIndex("path_1");
  const ReferencePath& p = sim.paths()[path];
  const Vec2 start = p.center_world.points()[10];
  const Vec2 d = p.center_world.points()[11] - start;
  sim.spawnAgent(0, path, spawnState(start, std::atan2(d.y(), d.x()), 0.5));
  RuleBasedController controller;
  for (int t = 0; t < 60; ++t) {
    sim.step(controller.act(sim));
    const VehicleData v = sim.sumo().vehicle(sim.agentSumoId(0));
    const OrientedBox box = sim.agentBox(0);
    EXPECT_NEAR((v.front_world - box.frontBumper()).norm(), 0.0, 1e-5) << "step " << t;
    EXPECT_NEAR(std::remainder(v.yaw - box.yaw, 2 * M_PI), 0.0, 1e-5);
    // SUMO keeps the CAV on a lane of its own path, not on the nearest lane of any direction.
    bool on_path = false;
    for (const PathLaneSpan& s : p.spans) on_path |= sim.map().lanes()[s.lane].id == v.lane_id;
    EXPECT_TRUE(on_path) << "step " << t << " lane '" << v.lane_id << "'";
  }
}

// SUMO keeps every route added over TraCI until it closes: re-spawning a CAV again and again must reuse the
// route of its path and first edge, or a long run's memory grows with every re-spawn (issue 19 soak).
TEST(CoSimulation, RespawnsReuseTheirSumoRouteInsteadOfAddingOneEach) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  const int path = sim.pathIndex("path_1");
  const ReferencePath& p = sim.paths()[path];
  const Vec2 start = p.center_world.points()[10];
  const Vec2 d = p.center_world.points()[11] - start;
  const std::size_t routes_before = sim.sumo().routeIds().size();
  std::vector<std::string> ids;
  for (int k = 0; k < 20; ++k) {
    sim.spawnAgent(0, path, spawnState(start, std::atan2(d.y(), d.x()), 0.5));
    ids.push_back(sim.agentSumoId(0));
    sim.step({CavCommand{0.5, 0.0}});
  }
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), 20u) << "every re-spawn is a new SUMO vehicle";
  EXPECT_EQ(sim.sumo().routeIds().size(), routes_before + 1) << "one route for path_1 from the spawn edge";
}

TEST(CoSimulation, SumoDrivenVehicleBrakesBehindASlowCav) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  // A slow CAV 1.2 m into path_1 (outer ring, lanelet 4 onwards); a SUMO vehicle starts behind it on the
  // same edge at full speed.
  const int path = sim.pathIndex("path_1");
  const ReferencePath& p = sim.paths()[path];
  const double s0 = 1.2;
  const Vec2 start = p.center_world.pointAt(s0);
  sim.spawnAgent(0, path, spawnState(start, p.center_world.headingAt(s0), 0.16));
  sim.sumo().addVehicle("follower", "path_1", "cpm_lab", "0", 1.0);
  RuleBasedControllerDef slow;
  slow.cruise_speed = 0.2;
  RuleBasedController controller(slow);
  double min_gap = 1e9, follower_speed = 0;
  for (int t = 0; t < 400; ++t) {
    StepOutcome out = sim.step(controller.act(sim));
    EXPECT_TRUE(out.sumo_collisions.empty()) << "step " << t;
    const auto ids = sim.sumo().vehicleIds();
    if (std::find(ids.begin(), ids.end(), "follower") == ids.end()) continue;
    const VehicleData f = sim.sumo().vehicle("follower");
    const Vec2 dir(std::cos(f.yaw), std::sin(f.yaw));
    const OrientedBox fb{f.front_world - 0.5 * f.length * dir, f.yaw, f.length, f.width};
    EXPECT_FALSE(boxesOverlap(fb, sim.agentBox(0))) << "step " << t;
    min_gap = std::min(min_gap, (sim.agentBox(0).center_world - fb.center_world).norm() - 0.16);
    follower_speed = f.speed;
  }
  // It caught up (the CAV drives 0.8 * 0.2 m/s) and follows at the CAV's speed instead of running into it.
  EXPECT_LT(min_gap, 0.5);
  EXPECT_GT(min_gap, 0.0);
  EXPECT_NEAR(follower_speed, 0.16, 0.03);
}

TEST(CoSimulation, SumoDrivenVehicleBrakesBehindABrakingCav) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  // A CAV cruises on path_1 with a SUMO vehicle following it; then the CAV stops dead (speed command 0).
  const int path = sim.pathIndex("path_1");
  const ReferencePath& p = sim.paths()[path];
  const double s0 = 1.2;
  sim.spawnAgent(0, path, spawnState(p.center_world.pointAt(s0), p.center_world.headingAt(s0), 0.5));
  sim.sumo().addVehicle("follower", "path_1", "cpm_lab", "0", 1.0);
  RuleBasedControllerDef cruise;
  cruise.cruise_speed = 0.5;
  RuleBasedController controller(cruise);
  double follower_speed_before = 0, follower_speed_after = 1e9, min_gap = 1e9;
  for (int t = 0; t < 500; ++t) {
    std::vector<CavCommand> cmd = controller.act(sim);
    const bool braking = t >= 300;
    if (braking) cmd[0].speed = 0.0;
    const StepOutcome out = sim.step(cmd);
    ASSERT_FALSE(out.collisions.anyAgentVehicle()) << "step " << t;
    EXPECT_TRUE(out.sumo_collisions.empty()) << "step " << t;
    const auto ids = sim.sumo().vehicleIds();
    if (std::find(ids.begin(), ids.end(), "follower") == ids.end()) continue;
    const VehicleData f = sim.sumo().vehicle("follower");
    const Vec2 dir(std::cos(f.yaw), std::sin(f.yaw));
    const OrientedBox fb{f.front_world - 0.5 * f.length * dir, f.yaw, f.length, f.width};
    min_gap = std::min(min_gap, (sim.agentBox(0).center_world - fb.center_world).norm() - 0.16);
    if (t == 299) follower_speed_before = f.speed;
    if (t == 499) follower_speed_after = f.speed;
  }
  // It followed at the CAV's cruising speed (0.8 * 0.5 m/s), then stopped behind the stopped CAV.
  EXPECT_NEAR(follower_speed_before, 0.4, 0.05);
  EXPECT_LT(follower_speed_after, 0.01);
  EXPECT_GT(min_gap, 0.0);
}

// The largest distance of the CG from path_1's centre line over 300 steps of the rule-based controller alone on
// the outer ring (its curves and its corner at the intersection).
double largestDeviation(const RuleBasedControllerDef& def) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  const int path = sim.pathIndex("path_1");
  const Polyline& line = sim.paths()[path].center_world;
  sim.spawnAgent(0, path, spawnState(line.pointAt(0.5), line.headingAt(0.5), 0.5));
  RuleBasedController controller(def);
  double largest = 0;
  for (int t = 0; t < 300; ++t) {
    sim.step(controller.act(sim));
    const Vec2 p = sim.agentState(0).pose.position_world;
    largest = std::max(largest, (line.pointAt(line.arcLength(line.closest(p))) - p).norm());
  }
  return largest;
}

TEST(RuleBasedController, AShorterLookAheadCutsTheCurvesLess) {
  RuleBasedControllerDef shorter;
  shorter.lookahead = 0.12;
  const double baseline = largestDeviation({}), tighter = largestDeviation(shorter);
  EXPECT_LT(tighter, 0.8 * baseline) << "look-ahead 0.25: " << baseline << " m, 0.12: " << tighter << " m";
  EXPECT_LT(baseline, 0.035) << "either keeps the CG within (lane width - vehicle width) / 2 of the centre line";
}

TEST(RuleBasedController, NamesALookAheadOtherThanTheBaselinesAndRefusesOneOutOfRange) {
  EXPECT_EQ(RuleBasedController().name(), "rule-based (path following + gap keeping; not a learned policy)");
  RuleBasedControllerDef def;
  def.lookahead = 0.18;
  EXPECT_EQ(RuleBasedController(def).name(),
            "rule-based (path following + gap keeping; look-ahead 0.18 m; not a learned policy)");
  for (double bad : {0.0, -0.1, std::nan("")}) {
    def.lookahead = bad;
    EXPECT_THROW(
        {
          try {
            RuleBasedController{def};
          } catch (const Error& e) {
            EXPECT_STREQ(e.what(), "rule-based controller: lookahead must be a number > 0");
            throw;
          }
        },
        Error);
  }
  def = {};
  def.standstill_gap = -1;
  EXPECT_EQ(ruleDefProblem(def), "standstill_gap must be a number >= 0");
  EXPECT_EQ(ruleDefProblem({}), "");
}

TEST(CoSimulation, DetectsAgentAgentOverlapThatIsSideways) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  // Two CAVs side by side on the two lanes of group [2, 1] (paths 2 and 40 start on lanelets 1 and 28...):
  // put agent 1 0.05 m to the left of agent 0, overlapping sideways; SUMO's lane-based check cannot see it.
  const int path = sim.pathIndex("path_2");
  const ReferencePath& p = sim.paths()[path];
  const Vec2 a = p.center_world.pointAt(0.4);
  const double yaw = p.center_world.headingAt(0.4);
  sim.spawnAgent(0, path, spawnState(a, yaw, 0.0));
  sim.spawnAgent(1, path, spawnState(a + 0.05 * Vec2(-std::sin(yaw), std::cos(yaw)), yaw, 0.0));
  StepOutcome out = sim.step({{0.0, 0.0}, {0.0, 0.0}});
  EXPECT_TRUE(out.collisions.agent_agent[0]);
  EXPECT_TRUE(out.collisions.agent_agent[1]);
  ASSERT_EQ(out.collisions.agent_pairs.size(), 1u);
}

TEST(CoSimulation, RejectsNonFiniteCommandsNamingTheAgent) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  const ReferencePath& p = sim.paths()[0];
  sim.spawnAgent(0, 0, spawnState(p.center_world.points()[5], p.center_world.headingAt(0.5), 0.0));
  try {
    sim.step({{std::nan(""), 0.0}});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("agent 0"), std::string::npos) << e.what();
  }
}

TEST(CoSimulation, KeepsTheRequestedNumberOfBackgroundVehicles) {
  CoSimulationDef def = cpmDef({"cpm_loops.rou.xml"});
  def.background_vehicles = 6;
  CoSimulation sim(def);
  for (int t = 0; t < 200; ++t) sim.step({});
  EXPECT_EQ(sim.background().size(), 6u);
  for (const BackgroundVehicle& b : sim.background()) {
    EXPECT_NEAR(b.box.length, 0.16, 1e-9);
    EXPECT_GT(b.velocity_world.norm(), 0.0);
  }
}

// The warm-up is the traffic's steps alone: after it the background has driven as long as in stepping the
// same count without CAVs, at the same SUMO time, and the first CAV is placed into that traffic.
TEST(CoSimulation, BackgroundWarmupIsTheTrafficsOwnStepsBeforeAnyCav) {
  CoSimulationDef def = cpmDef({"cpm_loops.rou.xml"});
  def.background_vehicles = 8;
  def.seed = 5;
  def.background_warmup_steps = -1;
  try {
    CoSimulation bad(def);
    ADD_FAILURE() << "a negative warm-up was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("warm-up"), std::string::npos) << e.what();
  }
  def.background_warmup_steps = 0;
  std::vector<std::pair<std::string, Vec2>> stepped;
  {
    CoSimulation sim(def);
    for (int t = 0; t < 120; ++t) sim.step({});
    EXPECT_NEAR(sim.sumo().time(), 6.0, 1e-9);
    for (const BackgroundVehicle& b : sim.background()) stepped.push_back({b.id, b.box.center_world});
  }
  def.background_warmup_steps = 120;
  CoSimulation warm(def);
  EXPECT_NEAR(warm.sumo().time(), 6.0, 1e-9);
  EXPECT_EQ(warm.agentCount(), 0);
  ASSERT_EQ(warm.background().size(), stepped.size());
  double moved = 0;
  for (std::size_t k = 0; k < stepped.size(); ++k) {
    EXPECT_EQ(warm.background()[k].id, stepped[k].first);
    EXPECT_NEAR((warm.background()[k].box.center_world - stepped[k].second).norm(), 0.0, 1e-9);
    moved = std::max(moved, warm.background()[k].velocity_world.norm());
  }
  EXPECT_GT(moved, 0.0);
}

TEST(SumoBridge, RefusesASecondEmbeddedSimulation) {
  CoSimulation sim(cpmDef({"cpm_loops.rou.xml"}));
  SumoConnectionDef def;
  def.net_file = kNet + "cpm.net.xml";
  EXPECT_THROW(SumoBridge::open(def), SumoError);
}

TEST(SumoBridge, ReportsAMalformedNetInOneLineNamingTheFile) {
  const std::string bad = XPMARL_BINARY_DIR "/bridge-malformed.net.xml";
  { std::ofstream(bad) << "<net><edge id=\"x\"></net>"; }
  SumoConnectionDef def;
  def.net_file = bad;
  try {
    SumoBridge::open(def);
    FAIL() << "expected SumoError";
  } catch (const SumoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bridge-malformed.net.xml"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  // The failed start released libsumo: a good network loads afterwards in the same process.
  def.net_file = kNet + "cpm.net.xml";
  EXPECT_NO_THROW(SumoBridge::open(def)->close());
}

TEST(SumoBridge, ConnectingToAMissingServerFailsWithAnError) {
  SumoConnectionDef def;
  def.mode = SumoConnectionDef::Mode::Remote;
  def.port = 1;  // nothing listens on port 1
  EXPECT_THROW(SumoBridge::open(def), SumoError);
}

}  // namespace
}  // namespace xpmarl
