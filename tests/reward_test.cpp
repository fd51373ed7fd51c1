#include "env/reward.h"

#include "env/path_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xpmarl {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// At rest on a straight +x path, short-term points 0.16/0.32/0.48 m ahead, far from everything: every term 0.
RewardInput quiet() {
  RewardInput in;
  in.short_term_prev_world = {Vec2(0.16, 0), Vec2(0.32, 0), Vec2(0.48, 0)};
  in.boundary_distance_min = 0.1;
  return in;
}

double g(double x, double x0, double x1) {
  const double xc = std::min(std::max(x, x0), x1);
  return (std::exp(-(xc - x0) / (x1 - x0)) - std::exp(-1.0)) / (1.0 - std::exp(-1.0));
}

TEST(RewardTest, DefaultsMatchTheSpec) {
  const RewardDef d;
  EXPECT_DOUBLE_EQ(d.progress, 0.10);
  EXPECT_DOUBLE_EQ(d.speed, 0.05);
  EXPECT_DOUBLE_EQ(d.reach_goal, 0.0);
  EXPECT_DOUBLE_EQ(d.near_boundary, -0.20);
  EXPECT_NEAR(d.near_boundary_x1, 0.9 * (0.15 - 0.08) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(d.near_agents, -0.20);
  EXPECT_NEAR(d.near_agents_x0, (0.16 + 0.08) / 2, 1e-15);
  EXPECT_NEAR(d.near_agents_x1, 0.16 + 0.08, 1e-15);
  EXPECT_DOUBLE_EQ(d.deviation, -0.02);
  EXPECT_NEAR(d.deviation_scale, (0.15 - 0.08) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(d.steering_change, -0.02);
  EXPECT_NEAR(d.steering_dead_zone, 10 * kDeg, 1e-15);
  EXPECT_NEAR(d.steering_divisor, 2 * 35 * kDeg - 2 * 10 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(d.collision_agent, -1.0);
  EXPECT_DOUBLE_EQ(d.collision_lane, -1.0);
  EXPECT_DOUBLE_EQ(d.time, 0.05);
  EXPECT_DOUBLE_EQ(d.v_max, 1.0);
  EXPECT_DOUBLE_EQ(d.dt, 0.05);
  // linspace(1, 0.2, 3) = [1, 0.6, 0.2], normalised by 1.8.
  EXPECT_NEAR(d.short_term_weights[0], 1.0 / 1.8, 1e-15);
  EXPECT_NEAR(d.short_term_weights[1], 0.6 / 1.8, 1e-15);
  EXPECT_NEAR(d.short_term_weights[2], 0.2 / 1.8, 1e-15);
  EXPECT_NEAR(d.short_term_weights[0], 0.5556, 1e-4);
  EXPECT_NEAR(d.short_term_weights[1], 0.3333, 1e-4);
  EXPECT_NEAR(d.short_term_weights[2], 0.1111, 1e-4);
}

TEST(RewardTest, ShapingFunction) {
  EXPECT_DOUBLE_EQ(shaping(0.12, 0.12, 0.24), 1.0);
  EXPECT_NEAR(shaping(0.24, 0.12, 0.24), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(shaping(-5.0, 0.12, 0.24), 1.0);
  EXPECT_NEAR(shaping(9.0, 0.12, 0.24), 0.0, 1e-15);
  EXPECT_NEAR(shaping(0.18, 0.12, 0.24), (std::exp(-0.5) - std::exp(-1.0)) / (1 - std::exp(-1.0)), 1e-15);
}

TEST(RewardTest, QuietStateGivesZero) {
  const RewardTerms r = computeReward(quiet());
  EXPECT_EQ(r.progress, 0.0);
  EXPECT_EQ(r.speed, 0.0);
  EXPECT_EQ(r.near_boundary, 0.0);
  EXPECT_EQ(r.near_agents, 0.0);
  EXPECT_EQ(r.deviation, 0.0);
  EXPECT_EQ(r.steering_change, 0.0);
  EXPECT_EQ(r.collision_agent, 0.0);
  EXPECT_EQ(r.collision_lane, 0.0);
  EXPECT_EQ(r.time, 0.0);  // v_proj = 0 -> sign -1, but |v| = 0
  EXPECT_EQ(r.total, 0.0);
}

TEST(RewardTest, ProgressAndSpeedForward) {
  RewardInput in = quiet();
  in.position_world = Vec2(0.04, 0.0);
  in.velocity_world = Vec2(0.8, 0.0);
  const RewardTerms r = computeReward(in);
  // sum_k w_k (0.04 * d_k) / (1 * 0.05) * 0.1, d = 0.16, 0.32, 0.48.
  const double wd = (1.0 * 0.16 + 0.6 * 0.32 + 0.2 * 0.48) / 1.8;
  EXPECT_NEAR(r.progress, 0.04 * wd / 0.05 * 0.1, 1e-15);
  const double v_proj = 0.8 * (0.16 + 0.32 + 0.48) / 3;
  EXPECT_NEAR(r.speed, v_proj * 0.05, 1e-15);
  EXPECT_NEAR(r.time, 0.8 * 0.05, 1e-15);
  EXPECT_NEAR(r.total, r.progress + r.speed + r.time, 1e-15);
}

TEST(RewardTest, SpeedTermDoublesAndTimeTurnsNegativeWhenNotMovingAlongThePath) {
  RewardInput in = quiet();
  in.position_world = Vec2(-0.04, 0.0);
  in.velocity_world = Vec2(-0.8, 0.0);
  RewardTerms r = computeReward(in);
  const double v_proj = -0.8 * (0.16 + 0.32 + 0.48) / 3;
  EXPECT_NEAR(r.speed, 2.0 * v_proj * 0.05, 1e-15);
  EXPECT_LT(r.progress, 0.0);
  EXPECT_NEAR(r.time, -0.8 * 0.05, 1e-15);
  // Sideways: v_proj = 0 counts as "not forward" (factor 2 on a zero term, time sign -1).
  in.position_world = Vec2(0.0, 0.02);
  in.velocity_world = Vec2(0.0, 0.4);
  r = computeReward(in);
  EXPECT_EQ(r.speed, 0.0);
  EXPECT_EQ(r.progress, 0.0);
  EXPECT_NEAR(r.time, -0.4 * 0.05, 1e-15);
}

TEST(RewardTest, ProgressUsesThePreviousPositionAndPreviousShortTermPoints) {
  RewardInput in;
  in.position_prev_world = Vec2(1.0, 1.0);
  in.position_world = Vec2(1.0, 1.03);
  in.short_term_prev_world = {Vec2(1.0, 1.16), Vec2(1.1, 1.3), Vec2(1.3, 1.4)};
  in.boundary_distance_min = 1.0;
  const RewardTerms r = computeReward(in);
  const double dots[3] = {0.03 * 0.16, 0.03 * 0.3, 0.03 * 0.4};
  EXPECT_NEAR(r.progress, (5 * dots[0] + 3 * dots[1] + 1 * dots[2]) / 9.0 / 0.05 * 0.1, 1e-15);
}

TEST(RewardTest, NearBoundary) {
  RewardInput in = quiet();
  in.boundary_distance_min = 0.0315;
  EXPECT_NEAR(computeReward(in).near_boundary, 0.0, 1e-15);
  in.boundary_distance_min = 0.2;
  EXPECT_EQ(computeReward(in).near_boundary, 0.0);
  in.boundary_distance_min = 0.0;
  EXPECT_DOUBLE_EQ(computeReward(in).near_boundary, -0.20);
  in.boundary_distance_min = -0.03;  // overlapping the bound
  EXPECT_DOUBLE_EQ(computeReward(in).near_boundary, -0.20);
  in.boundary_distance_min = 0.01;
  EXPECT_NEAR(computeReward(in).near_boundary, -0.20 * g(0.01, 0.0, 0.0315), 1e-15);
}

TEST(RewardTest, NearAgentsSumsOverAgents) {
  RewardInput in = quiet();
  in.distances_to_other_agents = {0.24, 0.5, 6.02};
  EXPECT_NEAR(computeReward(in).near_agents, 0.0, 1e-15);
  in.distances_to_other_agents = {0.12};
  EXPECT_DOUBLE_EQ(computeReward(in).near_agents, -0.20);
  in.distances_to_other_agents = {0.05, 0.10, 1.0};
  EXPECT_DOUBLE_EQ(computeReward(in).near_agents, -0.40);
  in.distances_to_other_agents = {0.15, 0.20};
  EXPECT_NEAR(computeReward(in).near_agents, -0.20 * (g(0.15, 0.12, 0.24) + g(0.20, 0.12, 0.24)), 1e-15);
}

TEST(RewardTest, DeviationIsNotClamped) {
  RewardInput in = quiet();
  in.center_distance = 0.035;
  EXPECT_NEAR(computeReward(in).deviation, -0.02, 1e-15);
  in.center_distance = 0.35;
  EXPECT_NEAR(computeReward(in).deviation, -0.20, 1e-15);
  in.center_distance = 3.5;
  EXPECT_NEAR(computeReward(in).deviation, -2.0, 1e-13);
  EXPECT_DOUBLE_EQ(computeReward(in).total, -1.0);
}

TEST(RewardTest, SteeringChangeDeadZone) {
  RewardInput in = quiet();
  in.steering_latest = 0.3;
  in.steering_second_latest = 0.3 - 10 * kDeg;
  EXPECT_NEAR(computeReward(in).steering_change, 0.0, 1e-15);
  in.steering_second_latest = 0.3 - 4 * kDeg;
  EXPECT_EQ(computeReward(in).steering_change, 0.0);
  in.steering_latest = 20 * kDeg;
  in.steering_second_latest = -10 * kDeg;  // 30 deg change: 20 deg beyond the dead zone
  EXPECT_NEAR(computeReward(in).steering_change, -0.02 * 20.0 / 50.0, 1e-15);
  std::swap(in.steering_latest, in.steering_second_latest);
  EXPECT_NEAR(computeReward(in).steering_change, -0.008, 1e-15);
  in.steering_latest = 35 * kDeg;
  in.steering_second_latest = -35 * kDeg;  // the largest possible change: 60 deg beyond, over a 50 deg divisor
  EXPECT_NEAR(computeReward(in).steering_change, -0.02 * 60.0 / 50.0, 1e-15);
}

TEST(RewardTest, CollisionsSaturateTheTotal) {
  // Forward at 0.8 m/s (+0.07 or so from the positive terms) while crossing the bound (d_b < 0).
  RewardInput in = quiet();
  in.position_world = Vec2(0.04, 0.0);
  in.velocity_world = Vec2(0.8, 0.0);
  in.boundary_distance_min = -0.01;
  in.collision_lane = true;
  RewardTerms r = computeReward(in);
  EXPECT_EQ(r.collision_lane, -1.0);
  EXPECT_EQ(r.collision_agent, 0.0);
  EXPECT_LT(r.progress + r.speed + r.time + r.near_boundary + r.collision_lane, -1.0);
  EXPECT_EQ(r.total, -1.0);
  // Agent-agent: overlapping boxes are closer than 0.12 m centre to centre.
  in = quiet();
  in.position_world = Vec2(0.04, 0.0);
  in.velocity_world = Vec2(0.8, 0.0);
  in.distances_to_other_agents = {0.09};
  in.collision_agent = true;
  r = computeReward(in);
  EXPECT_EQ(r.collision_agent, -1.0);
  EXPECT_EQ(r.total, -1.0);
  in.collision_lane = true;
  EXPECT_EQ(computeReward(in).total, -1.0);
  // A collision with nothing else going on is -1 on its own.
  in = quiet();
  in.collision_agent = true;
  EXPECT_EQ(computeReward(in).total, -1.0);
}

TEST(RewardTest, TotalIsClampedAboveAndReachGoalIsWeighted) {
  RewardInput in = quiet();
  in.position_world = Vec2(3.0, 0.0);  // an impossible jump, only to exceed +1
  in.reached_exit = true;
  RewardTerms r = computeReward(in);
  EXPECT_EQ(r.reach_goal, 0.0);  // weight 0 in the SPEC
  EXPECT_GT(r.progress, 1.0);
  EXPECT_EQ(r.total, 1.0);
  RewardDef def;
  def.reach_goal = 0.5;
  in.position_world = Vec2(0.0, 0.0);
  r = computeReward(in, def);
  EXPECT_EQ(r.reach_goal, 0.5);
  EXPECT_DOUBLE_EQ(r.total, 0.5);
}

// SPEC §9.1 item 3: at 0.8 m/s along a path with 0.08 m spacing, progress ~0.02, speed ~0.013, time ~0.04 per
// step. Short-term points come from a real PathTracker (s+2, s+4, s+6). The SPEC's figures assume the points
// 0.16/0.32/0.48 m ahead, which holds just past a centre point; averaged over a segment they lie 0.12/0.28/0.44 m
// ahead and progress/speed are lower (docs/SPEC-DIFFERENCES.md, "Rewards").
ReferencePath straightPath(double spacing, int n) {
  ReferencePath path;
  path.name = "sanity";
  std::vector<Vec2> c, l, rb;
  for (int i = 0; i < n; ++i) {
    c.emplace_back(spacing * i, 0.0);
    l.emplace_back(spacing * i, 0.15);
    rb.emplace_back(spacing * i, -0.15);
  }
  path.center_world = Polyline(c);
  path.corridor.left_world = Polyline(l);
  path.corridor.right_world = Polyline(rb);
  return path;
}

RewardTerms stepAlong(const PathTracker& tracker, double x_prev, double v) {
  RewardInput in;
  in.position_prev_world = Vec2(x_prev, 0.0);
  in.position_world = in.position_prev_world + Vec2(v * 0.05, 0.0);
  in.velocity_world = Vec2(v, 0.0);
  in.short_term_prev_world = tracker.shortTermPoints(tracker.closest(in.position_prev_world).index);
  in.boundary_distance_min = tracker.boundaryDistances(OrientedBox{in.position_world, 0.0, 0.16, 0.08}).min;
  in.center_distance = tracker.distanceToCenterLine(in.position_world);
  return computeReward(in);
}

TEST(RewardTest, SanityNumbersAlongAPathWithEightCentimetreSpacing) {
  const PathTracker tracker(straightPath(0.08, 40));
  // Just past centre point 10: d_k = 0.16, 0.32, 0.48 m (less 0.08 mm).
  RewardTerms r = stepAlong(tracker, 0.08 * 10.001, 0.8);
  EXPECT_NEAR(r.progress, 0.02, 0.001);   // 0.1 * 0.8 * 0.2489
  EXPECT_NEAR(r.speed, 0.013, 0.0005);    // 0.05 * 0.8 * 0.32
  EXPECT_NEAR(r.time, 0.04, 1e-12);
  EXPECT_EQ(r.near_boundary, 0.0);
  EXPECT_EQ(r.deviation, 0.0);
  EXPECT_NEAR(r.total, r.progress + r.speed + r.time, 1e-15);

  // Averaged over one segment (10 evenly spaced positions, mean fraction 0.5): d_k = 0.12, 0.28, 0.44 m.
  double progress = 0, speed = 0;
  int n = 0;
  for (int k = 0; k < 10; ++k, ++n) {
    r = stepAlong(tracker, 0.08 * (10 + 0.05 + 0.1 * k), 0.8);
    EXPECT_GT(r.progress, 0.013);
    EXPECT_LT(r.progress, 0.0201);
    progress += r.progress;
    speed += r.speed;
  }
  EXPECT_NEAR(progress / n, 0.1 * 0.8 * (5 * 0.12 + 3 * 0.28 + 1 * 0.44) / 9, 1e-12);  // 0.0167
  EXPECT_NEAR(speed / n, 0.05 * 0.8 * 0.28, 1e-12);                                     // 0.0112
}

}  // namespace
}  // namespace xpmarl
