#include "sim/collision_checker.h"

#include "core/error.h"
#include "geometry/intersection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace xpmarl {
namespace {

OrientedBox cav(double x, double y, double yaw = 0.0) { return OrientedBox{Vec2(x, y), yaw, 0.16, 0.08}; }

// A straight 0.15 m corridor along +x centred on y = 0.
CorridorBoundaries straightCorridor() {
  return CorridorBoundaries{Polyline({Vec2(-1, 0.075), Vec2(3, 0.075)}), Polyline({Vec2(-1, -0.075), Vec2(3, -0.075)})};
}

TEST(CollisionCheckerTest, EmptyScene) {
  const CollisionReport r = checkCollisions({}, {}, {});
  EXPECT_FALSE(r.anyAgentAgent());
  EXPECT_FALSE(r.anyAgentLane());
  EXPECT_FALSE(r.anyAgentVehicle());
}

TEST(CollisionCheckerTest, AgentPairsAndFlags) {
  const std::vector<OrientedBox> agents{cav(0, 0), cav(1, 1), cav(0.1, 0.03, 0.3), cav(1, 1.05, 1.0), cav(5, 5)};
  const CollisionReport r = checkCollisions(agents, {}, {});
  ASSERT_EQ(r.agent_pairs.size(), 2u);
  EXPECT_EQ(r.agent_pairs[0], std::make_pair(0, 2));
  EXPECT_EQ(r.agent_pairs[1], std::make_pair(1, 3));
  EXPECT_EQ(r.agent_agent, (std::vector<bool>{true, true, true, true, false}));
  EXPECT_FALSE(r.anyAgentVehicle());
}

TEST(CollisionCheckerTest, AgentVehiclePairsIgnoreVehicleVehicle) {
  const std::vector<OrientedBox> agents{cav(0, 0), cav(2, 0)};
  const std::vector<OrientedBox> vehicles{OrientedBox{Vec2(3, 3), 0.0, 4.5, 1.8}, OrientedBox{Vec2(3, 3), 0.2, 4.5, 1.8},
                                          cav(2.05, 0.07, 0.1)};
  const CollisionReport r = checkCollisions(agents, vehicles, {});
  ASSERT_EQ(r.agent_vehicle_pairs.size(), 1u);
  EXPECT_EQ(r.agent_vehicle_pairs[0], std::make_pair(1, 2));
  EXPECT_EQ(r.agent_vehicle, (std::vector<bool>{false, true}));
  EXPECT_FALSE(r.anyAgentAgent());
}

TEST(CollisionCheckerTest, AgentInsideLargeVehicleIsDetected) {
  const CollisionReport r = checkCollisions({cav(0.3, 0.1, 0.5)}, {OrientedBox{Vec2(0, 0), 0.0, 4.5, 1.8}}, {});
  EXPECT_TRUE(r.anyAgentVehicle());
}

TEST(CollisionCheckerTest, LaneCrossingPerAgentCorridor) {
  const CorridorBoundaries corridor = straightCorridor();
  const std::vector<OrientedBox> agents{cav(0.5, 0.0), cav(1.0, 0.06), cav(1.5, -0.2), cav(2.0, 0.06)};
  // Agent 2 sits wholly beyond the right bound (centre off the road) without touching it: SPEC §6.1 counts
  // crossings only, so it is NOT a lane collision. Agent 3 crosses but has no corridor to check.
  const CollisionReport r = checkCollisions(agents, {}, {&corridor, &corridor, &corridor, nullptr});
  EXPECT_EQ(r.agent_lane, (std::vector<bool>{false, true, false, false}));
  EXPECT_TRUE(r.anyAgentLane());
}

TEST(CollisionCheckerTest, RejectsBadInput) {
  const CorridorBoundaries corridor = straightCorridor();
  EXPECT_THROW(checkCollisions({cav(0, 0), cav(1, 1)}, {}, {&corridor}), Error);
  EXPECT_THROW(checkCollisions({cav(std::numeric_limits<double>::quiet_NaN(), 0)}, {}, {}), Error);
  EXPECT_THROW(checkCollisions({cav(0, 0)}, {cav(0, std::numeric_limits<double>::infinity())}, {}), Error);
}

TEST(CollisionCheckerTest, SweepMatchesBruteForceOnDenseScene) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(0.0, 4.5), y(0.0, 4.0), yaw(-3.2, 3.2);
  std::vector<OrientedBox> agents, vehicles;
  for (int i = 0; i < 200; ++i) agents.push_back(cav(x(rng), y(rng), yaw(rng)));
  for (int i = 0; i < 200; ++i) vehicles.push_back(OrientedBox{Vec2(x(rng), y(rng)), yaw(rng), 0.3, 0.12});
  const CollisionReport r = checkCollisions(agents, vehicles, {});

  std::vector<std::pair<int, int>> aa, av;
  for (int i = 0; i < 200; ++i) {
    for (int j = i + 1; j < 200; ++j)
      if (boxesOverlap(agents[i], agents[j])) aa.emplace_back(i, j);
    for (int j = 0; j < 200; ++j)
      if (boxesOverlap(agents[i], vehicles[j])) av.emplace_back(i, j);
  }
  EXPECT_FALSE(aa.empty());
  EXPECT_FALSE(av.empty());
  EXPECT_EQ(r.agent_pairs, aa);
  EXPECT_EQ(r.agent_vehicle_pairs, av);
}

}  // namespace
}  // namespace xpmarl
