// The environment on the real CPM network: episode rules per scenario, observations with background
// vehicles, rewards in the loop, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "core/error.h"
#include "env/xp_env.h"

namespace xpmarl {
namespace {

const std::string kScenarios = XPMARL_SOURCE_DIR "/sumo_net/scenarios";

EnvDef envDef(const std::string& scenario, int background = 0) {
  EnvDef def;
  def.scenario = loadScenario(scenario, kScenarios);
  def.cosim.background_vehicles = background;
  return def;
}

std::vector<CavCommand> constant(int n, double v, double delta) { return std::vector<CavCommand>(n, {v, delta}); }

TEST(XpEnv, ResetGivesObservationsOfTheSpecSizeWithSpacedAgents) {
  XpEnv env(envDef("cpm_intersection"));
  const EnvStep& s = env.reset(3);
  ASSERT_EQ(s.observations.rows(), 4);
  ASSERT_EQ(s.observations.cols(), kObservationSize);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      EXPECT_GE((env.sim().agentState(i).pose.position_world - env.sim().agentState(j).pose.position_world).norm(),
                0.2147);
  // Observation idx 0 is |v|; the speed starts in [0, 1).
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(s.observations(i, 0), env.sim().agentState(i).speed(), 1e-12);
    EXPECT_LT(s.observations(i, 0), 1.0);
  }
}

TEST(XpEnv, TrainingRulesEndTheEpisodeOnACollisionWithATotalRewardOfMinusOne) {
  XpEnv env(envDef("cpm_intersection"));
  env.reset(1);
  // Full speed with full left steering: someone leaves the corridor within a few steps.
  for (int t = 0; t < 100; ++t) {
    const EnvStep& s = env.step(constant(4, 1.0, 0.6));
    if (!s.done) continue;
    EXPECT_FALSE(s.truncated);
    bool any = false;
    for (int i = 0; i < 4; ++i) {
      const bool hit = s.collisions.agent_agent[i] || s.collisions.agent_lane[i];
      any |= hit;
      if (hit) {
        EXPECT_DOUBLE_EQ(s.rewards[i], -1.0);
      }
      EXPECT_FALSE(s.respawned[i]);  // training: the whole episode ends, nobody is re-spawned
    }
    EXPECT_TRUE(any);
    return;
  }
  FAIL() << "no collision in 100 steps of full steering";
}

TEST(XpEnv, TrainingEpisodesAreTruncatedAfter127Steps) {
  XpEnv env(envDef("cpm_intersection"));
  env.reset(2);
  int steps = 0;
  bool truncated = false;
  // Standing still never collides once the agents are spaced: the step limit ends the episode.
  for (; steps < 200 && !truncated; ++steps) {
    const EnvStep& s = env.step(constant(4, 0.0, 0.0));
    ASSERT_TRUE(!s.done || s.truncated) << "collision while standing still at step " << steps;
    truncated = s.truncated;
  }
  EXPECT_TRUE(truncated);
  EXPECT_EQ(steps, 127);
}

TEST(XpEnv, TestingRulesRespawnCollidingAgentsAndKeepTheOthers) {
  EnvDef def = envDef("cpm_full");
  def.scenario.agents = 6;
  XpEnv env(def);
  env.reset(5);
  int respawns = 0;
  for (int t = 0; t < 300; ++t) {
    std::vector<CavCommand> a = constant(6, 0.5, 0.0);
    a[0] = {1.0, 0.6};  // agent 0 steers off its corridor again and again
    std::vector<Vec2> before;
    for (int i = 1; i < 6; ++i) before.push_back(env.sim().agentState(i).pose.position_world);
    const EnvStep& s = env.step(a);
    EXPECT_FALSE(s.done) << "testing episodes end only at the step limit";
    if (s.respawned[0]) {
      ++respawns;
      EXPECT_TRUE(s.collisions.agent_lane[0] || s.collisions.agent_agent[0] || s.collisions.agent_vehicle[0]);
    }
    for (int i = 1; i < 6; ++i)
      if (!s.respawned[i]) {
        EXPECT_LT((env.sim().agentState(i).pose.position_world - before[i - 1]).norm(), 0.06);
      }
  }
  EXPECT_GT(respawns, 2);
}

// SPEC §9.2: the reference observes before the re-spawns of a step. Both orders agree until the first
// re-spawn; at that step the stale order still shows the pre-reset state, the default the re-spawned one.
TEST(XpEnv, StaleRespawnObservationKeepsThePreResetStateForOneStep) {
  EnvDef fresh_def = envDef("cpm_full");
  fresh_def.scenario.agents = 4;
  EnvDef stale_def = fresh_def;
  stale_def.stale_respawn_observation = true;
  XpEnv fresh(fresh_def);
  fresh.reset(5);
  const EnvStep first_fresh = fresh.last();
  bool respawned = false;
  std::vector<EnvStep> fresh_steps;
  for (int t = 0; t < 300 && !respawned; ++t) {
    std::vector<CavCommand> a = constant(4, 0.5, 0.0);
    a[0] = {1.0, 0.6};
    fresh_steps.push_back(fresh.step(a));
    respawned = fresh_steps.back().respawned[0];
  }
  ASSERT_TRUE(respawned);
  fresh.sim().sumo().close();
  XpEnv stale(stale_def);
  stale.reset(5);
  ASSERT_EQ(stale.last().observations, first_fresh.observations);
  for (std::size_t t = 0; t < fresh_steps.size(); ++t) {
    std::vector<CavCommand> a = constant(4, 0.5, 0.0);
    a[0] = {1.0, 0.6};
    const EnvStep& s = stale.step(a);
    ASSERT_EQ(s.respawned, fresh_steps[t].respawned) << "step " << t;
    if (t + 1 < fresh_steps.size()) {
      ASSERT_EQ(s.observations, fresh_steps[t].observations) << "step " << t;
    } else {
      EXPECT_NE(s.observations.row(0), fresh_steps[t].observations.row(0));
      // The rows of the agents that were not re-spawned and do not see agent 0 agree.
      for (int i = 1; i < 4; ++i) {
        const bool sees_0 = s.neighbours[i][0] == 0 || s.neighbours[i][1] == 0 ||
                            fresh_steps[t].neighbours[i][0] == 0 || fresh_steps[t].neighbours[i][1] == 0;
        if (!sees_0) {
          EXPECT_EQ(s.observations.row(i), fresh_steps[t].observations.row(i)) << "agent " << i;
        }
      }
    }
  }
}

TEST(XpEnv, BackgroundVehiclesAreObservedAsNeighbours) {
  EnvDef def = envDef("cpm_full", 30);
  def.scenario.agents = 4;
  XpEnv env(def);
  env.reset(0);
  bool saw_background = false;
  for (int t = 0; t < 200 && !saw_background; ++t) {
    const EnvStep& s = env.step(constant(4, 0.3, 0.0));
    for (const auto& nb : s.neighbours)
      for (int j : nb) saw_background |= j >= env.agentCount();
  }
  EXPECT_TRUE(saw_background);
  EXPECT_EQ(env.sim().background().size(), 30u);
}

TEST(XpEnv, RewardsRiseWhenDrivingAlongThePath) {
  EnvDef def = envDef("cpm_full");
  def.scenario.agents = 1;
  XpEnv env(def);
  env.reset(4);
  double standing = 0, driving = 0;
  for (int t = 0; t < 20; ++t) standing += env.step(constant(1, 0.0, 0.0)).rewards[0];
  for (int t = 0; t < 20; ++t) {
    // Steer towards the first short-term reference point (ego frame, observation idx 1-2).
    const double x = env.last().observations(0, 1), y = env.last().observations(0, 2);
    driving += env.step({{0.5, std::clamp(std::atan2(y, x), -0.6, 0.6)}}).rewards[0];
  }
  EXPECT_GT(driving, standing + 0.1);
}

TEST(XpEnv, SameSeedAndActionsGiveTheSameObservations) {
  auto roll = [](std::uint64_t seed) {
    XpEnv env(envDef("cpm_intersection"));
    env.reset(seed);
    for (int t = 0; t < 60; ++t) env.step(constant(4, 0.4, 0.1));
    return env.last().observations;
  };
  const ObservationMatrix a = roll(9);
  EXPECT_TRUE(a.isApprox(roll(9), 0.0));
  EXPECT_FALSE(a.isApprox(roll(10), 1e-6));
}

TEST(Scenario, BadScenarioFilesNameTheFieldAndFile) {
  const std::string path = XPMARL_BINARY_DIR "/bad-scenario.json";
  { std::ofstream(path) << R"({"name": "x", "net": "missing.net.xml", "agents": -3, "rules": "sometimes"})"; }
  try {
    loadScenario(path, kScenarios);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems.size(), 3u);  // routes missing, agents out of range, rules unknown
    for (const auto& p : e.problems) EXPECT_NE(p.find("bad-scenario.json"), std::string::npos) << p;
  }
  EXPECT_THROW(loadScenario("no_such_scenario", kScenarios), ConfigError);
}

}  // namespace
}  // namespace xpmarl

namespace xpmarl {
namespace {

// Regression: SUMO 1.15 segfaulted (MSLane::succLinkSec in planMove) within a few thousand steps of random
// actions while CAV routes repeated edges (several laps of a loop in one route).
TEST(XpEnv, RandomActionsWithManyRespawnsKeepSumoAlive) {
  XpEnv env(envDef("cpm_full"));
  env.reset(1000);
  std::mt19937_64 rng(1000);
  std::uniform_real_distribution<double> speed(-1.0, 1.0), steer(-0.6109, 0.6109);
  std::vector<CavCommand> a(env.agentCount());
  int respawns = 0;
  for (int t = 0; t < 15000; ++t) {
    for (auto& x : a) x = {speed(rng), steer(rng)};
    for (bool r : env.step(a).respawned) respawns += r;
  }
  EXPECT_GT(respawns, 1000);
}

TEST(XpEnv, CavsDriveManyLapsOnRoutesWithoutRepeatedEdges) {
  EnvDef def = envDef("cpm_full");
  def.scenario.agents = 1;
  XpEnv env(def);
  env.reset(2);
  const ReferencePath& path = env.sim().paths()[env.sim().agentPath(0)];
  double travelled = 0;
  for (int t = 0; t < 2000; ++t) {
    // Follow the first short-term point (ego frame) at a moderate speed.
    const double x = env.last().observations(0, 1), y = env.last().observations(0, 2);
    const EnvStep& s = env.step({{0.6, std::clamp(std::atan2(y, x), -0.6, 0.6)}});
    ASSERT_FALSE(s.respawned[0]) << "left the path at step " << t;
    travelled += s.speeds[0] * 0.05;
  }
  EXPECT_GT(travelled, 2.0 * path.center_world.length());  // more than two laps
  const auto ids = env.sim().sumo().vehicleIds();
  EXPECT_NE(std::find(ids.begin(), ids.end(), env.sim().agentSumoId(0)), ids.end()) << "SUMO let the CAV arrive";
}

}  // namespace
}  // namespace xpmarl
