// The five model variants on the real CPM network with LibTorch actors (randomly initialised here; the
// mechanics, not the driving, are under test).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>

#include "learned_controllers.h"

namespace xpmarl {
namespace {

const std::string kScenarios = XPMARL_SOURCE_DIR "/sumo_net/scenarios";

EnvDef fullMap(int agents, int background = 0) {
  EnvDef def;
  def.scenario = loadScenario("cpm_full", kScenarios);
  def.scenario.agents = agents;
  def.cosim.background_vehicles = background;
  return def;
}

LearnedControllerDef variant(ModelVariant v, std::uint64_t seed = 1) {
  LearnedControllerDef d;
  d.variant = v;
  d.seed = seed;
  return d;
}

class EveryVariant : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(EveryVariant, DrivesAFewHundredStepsWithActionsInTheBox) {
  XpEnv env(fullMap(15));
  env.reset(7);
  LearnedController controller(variant(GetParam()));
  EXPECT_FALSE(controller.isLearned());
  EXPECT_NE(controller.name().find("untrained"), std::string::npos);
  for (int t = 0; t < 300; ++t) {
    const std::vector<CavCommand> a = controller.act(env);
    ASSERT_EQ(a.size(), 15u);
    for (const CavCommand& c : a) {
      ASSERT_TRUE(std::isfinite(c.speed) && std::isfinite(c.steering));
      ASSERT_LE(std::abs(c.speed), 1.0);
      ASSERT_LE(std::abs(c.steering), 0.6109);
    }
    const int width = GetParam() == ModelVariant::M2 ? kObservationSize : kXpObservationSize;
    ASSERT_EQ(controller.lastDecisionObservations().cols(), width);
    env.step(a);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryVariant,
                         ::testing::Values(ModelVariant::M1, ModelVariant::M2, ModelVariant::M3, ModelVariant::M4,
                                           ModelVariant::M5));

TEST(LearnedController, LevelBatchedActionsAreBitIdenticalToSequential) {
  XpEnv env(fullMap(15, 5));
  env.reset(3);
  LearnedControllerDef batched = variant(ModelVariant::M1, 4), sequential = batched;
  sequential.level_batched = false;
  LearnedController a(batched), b(sequential);
  int fewer_passes = 0;
  for (int t = 0; t < 120; ++t) {
    const std::vector<CavCommand> x = a.act(env), y = b.act(env);
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_EQ(x[i].speed, y[i].speed) << "step " << t << " agent " << i;
      ASSERT_EQ(x[i].steering, y[i].steering) << "step " << t << " agent " << i;
    }
    ASSERT_TRUE(a.lastDecisionObservations() == b.lastDecisionObservations());
    EXPECT_EQ(b.lastPolicyPasses(), 15);
    fewer_passes += a.lastPolicyPasses() < 15;
    env.step(x);
  }
  EXPECT_GT(fewer_passes, 100);
}

TEST(LearnedController, PropagatedSlotsHoldHigherRankedNeighboursActionsAndZerosOtherwise) {
  XpEnv env(fullMap(15, 10));
  env.reset(5);
  LearnedController c(variant(ModelVariant::M1, 2));
  int checked_zero = 0, checked_action = 0, background_slots = 0;
  for (int t = 0; t < 60; ++t) {
    const std::vector<CavCommand> a = c.act(env);
    const std::vector<int>& rank = c.lastRank();
    std::vector<int> position(15);
    for (int k = 0; k < 15; ++k) position[rank[k]] = k;
    const ObservationMatrix& obs = c.lastDecisionObservations();
    for (int i = 0; i < 15; ++i)
      for (int k = 0; k < 2; ++k) {
        const int j = env.last().neighbours[i][k];
        const double v = obs(i, 32 + 2 * k), d = obs(i, 33 + 2 * k);
        if (j >= 15 || j < 0 || position[j] > position[i]) {
          EXPECT_EQ(v, 0.0);
          EXPECT_EQ(d, 0.0);
          ++checked_zero;
          background_slots += j >= 15;
        } else {
          EXPECT_EQ(v, a[j].speed);
          EXPECT_EQ(d, a[j].steering);
          ++checked_action;
        }
      }
    env.step(a);
  }
  EXPECT_GT(checked_zero, 0);
  EXPECT_GT(checked_action, 0);
  EXPECT_GT(background_slots, 0);
}

TEST(LearnedController, OpponentModellingMakesTwoPasses) {
  XpEnv env(fullMap(8));
  env.reset(1);
  LearnedController c(variant(ModelVariant::M3));
  c.act(env);
  EXPECT_EQ(c.lastPolicyPasses(), 2);
  EXPECT_TRUE(c.lastRank().empty());
}

TEST(LearnedController, RandomPrioritiesChangeEveryStep) {
  XpEnv env(fullMap(15));
  env.reset(1);
  LearnedController c(variant(ModelVariant::M4));
  c.act(env);
  const std::vector<int> first = c.lastRank();
  c.act(env);
  EXPECT_NE(first, c.lastRank());
}

TEST(LearnedController, CommunicationNoisePerturbsOnlyCommunicatedSlots) {
  XpEnv env(fullMap(15));
  env.reset(2);
  LearnedController c(variant(ModelVariant::M5, 3));
  double abs_sum = 0;
  int communicated = 0;
  for (int t = 0; t < 40; ++t) {
    const std::vector<CavCommand> a = c.act(env);
    std::vector<int> position(15);
    for (int k = 0; k < 15; ++k) position[c.lastRank()[k]] = k;
    const ObservationMatrix& obs = c.lastDecisionObservations();
    for (int i = 0; i < 15; ++i)
      for (int k = 0; k < 2; ++k) {
        const int j = env.last().neighbours[i][k];
        if (j < 0 || j >= 15 || position[j] > position[i]) {
          EXPECT_EQ(obs(i, 32 + 2 * k), 0.0);  // placeholders stay zero (clean layout)
        } else {
          abs_sum += std::abs(obs(i, 32 + 2 * k) - a[j].speed);
          ++communicated;
        }
      }
    env.step(a);
  }
  ASSERT_GT(communicated, 20);
  // Mean |N(0, 0.1)| = 0.1 * sqrt(2/pi) = 0.0798.
  EXPECT_NEAR(abs_sum / communicated, 0.0798, 0.03);
}

TEST(PolicyFile, SaveAndLoadGiveTheSameActions) {
  const std::string path = XPMARL_BINARY_DIR "/test-policy-m1.pt";
  PolicySet::random(kXpObservationSize, true, 11).save(path);
  XpEnv env(fullMap(15));
  env.reset(4);
  LearnedControllerDef from_file = variant(ModelVariant::M1, 11);
  from_file.policy = path;
  LearnedControllerDef fresh = variant(ModelVariant::M1, 11);
  LearnedController a(from_file), b(fresh);
  EXPECT_TRUE(a.isLearned());
  const std::vector<CavCommand> x = a.act(env), y = b.act(env);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i].speed, y[i].speed);
  // M2 needs a 32-value decision actor: the M1 file is refused with a reason.
  LearnedControllerDef wrong = variant(ModelVariant::M2);
  wrong.policy = path;
  try {
    LearnedController bad(wrong);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs 32"), std::string::npos) << e.what();
  }
}

TEST(PolicyFile, PythonTorchLoadReadsIt) {
  if (std::system("/usr/bin/python3 -c 'import torch' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "Python torch is not installed (apt-get install python3-torch): export not checked";
  const std::string path = XPMARL_BINARY_DIR "/test-policy-py.pt";
  PolicySet::random(kObservationSize, false, 5).save(path);
  const std::string cmd = "/usr/bin/python3 -c \"import torch; d = torch.load('" + path +
                          "'); assert d['decision.layers.0.weight'].shape == (256, 32), d.keys()\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace xpmarl
