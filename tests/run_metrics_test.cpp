#include "env/run_metrics.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"

namespace xpmarl {
namespace {

// A report for n agents with the given kinds of collision (agents 0 and 1 collide with each other, agent 2
// leaves its lane, agent 0 touches background vehicle 0).
CollisionReport report(int n, bool agent_agent, bool agent_lane, bool agent_vehicle = false) {
  CollisionReport r;
  r.agent_agent.assign(n, false);
  r.agent_lane.assign(n, false);
  r.agent_vehicle.assign(n, false);
  if (agent_agent) {
    r.agent_agent[0] = r.agent_agent[1] = true;
    r.agent_pairs = {{0, 1}};
  }
  if (agent_lane) r.agent_lane[2] = true;
  if (agent_vehicle) {
    r.agent_vehicle[0] = true;
    r.agent_vehicle_pairs = {{0, 0}};
  }
  return r;
}

const std::vector<double> kZeros3{0.0, 0.0, 0.0};

TEST(RunMetricsTest, ZeroStepsGivesZeros) {
  const RunMetricsSummary s = RunMetrics().summary();
  EXPECT_EQ(s.steps, 0);
  EXPECT_EQ(s.collision_rate_agent_agent, 0.0);
  EXPECT_EQ(s.collision_rate_agent_lane, 0.0);
  EXPECT_EQ(s.collision_rate_agent_vehicle, 0.0);
  EXPECT_EQ(s.collision_rate_total, 0.0);
  EXPECT_EQ(s.relative_average_speed, 0.0);
  EXPECT_EQ(s.centerline_deviation, 0.0);
  EXPECT_EQ(s.mean_speed, 0.0);
  EXPECT_EQ(s.mean_centerline_distance, 0.0);
}

TEST(RunMetricsTest, OneAgentAgentStepOfFourIs25Percent) {
  RunMetrics m;
  m.record(report(3, true, false), kZeros3, kZeros3);
  for (int k = 0; k < 3; ++k) m.record(report(3, false, false), kZeros3, kZeros3);
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.steps, 4);
  EXPECT_EQ(s.collision_rate_agent_agent, 25.0);
  EXPECT_EQ(s.collision_rate_agent_lane, 0.0);
  EXPECT_EQ(s.collision_rate_agent_vehicle, 0.0);
  EXPECT_EQ(s.collision_rate_total, 25.0);
}

TEST(RunMetricsTest, EveryRateAndTotalCountsBothKinds) {
  RunMetrics m;
  m.record(report(3, true, false), kZeros3, kZeros3);        // agent-agent
  m.record(report(3, false, true), kZeros3, kZeros3);        // agent-lane
  m.record(report(3, true, true, true), kZeros3, kZeros3);   // both (+ vehicle): counts twice in the total
  m.record(report(3, false, false, true), kZeros3, kZeros3);  // agent-vehicle only: not in the total
  m.record(report(3, false, false), kZeros3, kZeros3);
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.steps, 5);
  EXPECT_DOUBLE_EQ(s.collision_rate_agent_agent, 40.0);
  EXPECT_DOUBLE_EQ(s.collision_rate_agent_lane, 40.0);
  EXPECT_DOUBLE_EQ(s.collision_rate_agent_vehicle, 40.0);
  EXPECT_DOUBLE_EQ(s.collision_rate_total, 80.0);
  EXPECT_EQ(s.collision_rate_total, s.collision_rate_agent_agent + s.collision_rate_agent_lane);
}

TEST(RunMetricsTest, OneStepWithBothKindsIs200PercentTotal) {
  RunMetrics m;
  m.record(report(3, true, true), kZeros3, kZeros3);
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.collision_rate_agent_agent, 100.0);
  EXPECT_EQ(s.collision_rate_agent_lane, 100.0);
  EXPECT_EQ(s.collision_rate_total, 200.0);
}

TEST(RunMetricsTest, SeveralCollidingAgentsInOneStepCountOnce) {
  CollisionReport r = report(4, true, true);
  r.agent_agent = {true, true, true, true};
  r.agent_pairs = {{0, 1}, {2, 3}};
  r.agent_lane = {true, true, true, false};
  RunMetrics m;
  m.record(r, std::vector<double>(4, 0.0), std::vector<double>(4, 0.0));
  m.record(report(4, false, false), std::vector<double>(4, 0.0), std::vector<double>(4, 0.0));
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.collision_rate_agent_agent, 50.0);
  EXPECT_EQ(s.collision_rate_agent_lane, 50.0);
  EXPECT_EQ(s.collision_rate_total, 100.0);
}

TEST(RunMetricsTest, RelativeSpeedUsesTheReferenceSpeed) {
  RunMetrics m;
  m.record(report(3, false, false), {0.5, 0.25, 0.75}, kZeros3);
  m.record(report(3, false, false), {1.0, 0.0, 0.5}, kZeros3);
  const RunMetricsSummary s = m.summary();
  // mean over steps and agents: (0.5 + 0.25 + 0.75 + 1 + 0 + 0.5) / 6 = 0.5
  EXPECT_EQ(s.mean_speed, 0.5);
  EXPECT_DOUBLE_EQ(s.relative_average_speed, 100.0 * 0.5 / 0.82);
  EXPECT_NEAR(s.relative_average_speed, 60.97560975609756, 1e-12);
  EXPECT_EQ(s.centerline_deviation, 0.0);

  RunMetrics at_reference;
  at_reference.record(report(3, false, false), {0.82, 0.82, 0.82}, kZeros3);
  EXPECT_DOUBLE_EQ(at_reference.summary().relative_average_speed, 100.0);
}

TEST(RunMetricsTest, CenterlineDeviationUsesTheVehicleWidth) {
  RunMetrics m;
  m.record(report(3, false, false), kZeros3, {0.02, 0.04, 0.0});
  m.record(report(3, false, false), kZeros3, {0.01, 0.03, 0.02});
  const RunMetricsSummary s = m.summary();
  // (0.02 + 0.04 + 0 + 0.01 + 0.03 + 0.02) / 6 = 0.02 m = 25 % of 0.08 m
  EXPECT_NEAR(s.mean_centerline_distance, 0.02, 1e-15);
  EXPECT_NEAR(s.centerline_deviation, 25.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.centerline_deviation, 100.0 * s.mean_centerline_distance / 0.08);
  EXPECT_EQ(s.relative_average_speed, 0.0);
}

// The reference evaluation's number: d / 0.45 m (its observation value) divided by the width again.
TEST(RunMetricsTest, ReferenceCenterlineDeviationDividesByTheObservationScaleToo) {
  RunMetrics m;
  m.record(report(2, false, false), {0.0, 0.0}, {0.018, 0.018});
  const RunMetricsSummary s = m.summary();
  EXPECT_NEAR(s.centerline_deviation, 22.5, 1e-12);
  EXPECT_NEAR(s.centerline_deviation_reference, 50.0, 1e-12);  // 0.018 / 0.45 / 0.08
  EXPECT_DOUBLE_EQ(s.centerline_deviation_reference, s.centerline_deviation / 0.45);
}

TEST(RunMetricsTest, CustomDivisors) {
  RunMetricsDef def;
  def.reference_speed = 2.0;
  def.vehicle_width = 0.5;
  RunMetrics m(def);
  m.record(report(3, false, false), {1.0, 1.0, 1.0}, {0.25, 0.25, 0.25});
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.relative_average_speed, 50.0);
  EXPECT_EQ(s.centerline_deviation, 50.0);
}

TEST(RunMetricsTest, AveragesArePerAgentSampleAcrossChangingAgentCounts) {
  RunMetrics m;
  m.record(CollisionReport{}, {}, {});  // a step without agents counts as a step but adds no samples
  m.record(report(3, false, false), {0.3, 0.3, 0.3}, {0.01, 0.01, 0.01});
  m.record(CollisionReport{}, {0.7}, {0.05});
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.steps, 3);
  EXPECT_NEAR(s.mean_speed, (0.9 + 0.7) / 4, 1e-15);
  EXPECT_NEAR(s.mean_centerline_distance, 0.08 / 4, 1e-15);
  EXPECT_NEAR(s.centerline_deviation, 25.0, 1e-12);

  RunMetrics empty_agents;
  empty_agents.record(CollisionReport{}, {}, {});
  const RunMetricsSummary e = empty_agents.summary();
  EXPECT_EQ(e.steps, 1);
  EXPECT_EQ(e.mean_speed, 0.0);
  EXPECT_EQ(e.relative_average_speed, 0.0);
  EXPECT_EQ(e.centerline_deviation, 0.0);
}

TEST(RunMetricsTest, MismatchedSizesThrowAndRecordNothing) {
  RunMetrics m;
  m.record(report(3, true, false), {0.5, 0.5, 0.5}, kZeros3);
  EXPECT_THROW(m.record(report(3, true, true), {0.1, 0.2}, kZeros3), Error);
  EXPECT_THROW(m.record(report(3, true, true), {0.1, 0.2, 0.3}, {0.0}), Error);
  const RunMetricsSummary s = m.summary();
  EXPECT_EQ(s.steps, 1);
  EXPECT_EQ(s.collision_rate_agent_agent, 100.0);
  EXPECT_EQ(s.collision_rate_agent_lane, 0.0);
  EXPECT_EQ(s.mean_speed, 0.5);
}

}  // namespace
}  // namespace xpmarl
