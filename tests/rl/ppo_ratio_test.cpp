// The PPO ratio starts at 1 (issue 15): at the first minibatch of an update, before any gradient step, the
// log-probabilities the update computes from the stored observations (action slots included) and latents equal
// the ones the rollout's policy computed when it acted, for both stages of M1..M5 (to 1e-5 for fresh networks;
// a trained, peaked policy to float32 rounding, below). A fragment whose stored
// observations are not what the actor saw (here: M1's propagated slots wiped) must show up as a deviation.
#include <gtest/gtest.h>

#include <cmath>

#include "env/observation.h"
#include "fragment_collector.h"
#include "mappo_trainer.h"
#include "rl/torch_policy.h"

namespace xpmarl {
namespace {

TrainConfig smallConfig(ModelVariant v) {
  TrainConfig cfg;
  cfg.model = modelVariantKey(v);
  cfg.seed = 5;
  cfg.fragment_steps = 64;
  cfg.frames_per_iteration = 128;
  cfg.ppo.epochs = 1;
  cfg.ppo.minibatch = 64;
  return cfg;
}

std::vector<Fragment> collectTwo(const TrainConfig& cfg, MappoTrainer& trainer) {
  FragmentCollector collector(cfg);
  return {collector.collect(trainer.policies(), 0, 0, 0), collector.collect(trainer.policies(), 0, 0, 1)};
}

class PpoRatio : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(PpoRatio, StartsAtOneForBothStages) {
  const ModelVariant v = GetParam();
  const TrainConfig cfg = smallConfig(v);
  MappoTrainer trainer(cfg, 4, 1);
  const std::vector<Fragment> batch = collectTwo(cfg, trainer);
  ASSERT_EQ(batch.front().decision_logp.size(), static_cast<std::size_t>(64 * 4));
  const UpdateStats u = trainer.update(batch);
  EXPECT_LT(u.decision.first_ratio_deviation, 1e-5) << modelVariantKey(v);
  if (usesPriorityPolicy(v)) {
    EXPECT_LT(u.priority.first_ratio_deviation, 1e-5) << modelVariantKey(v);
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, PpoRatio,
                         ::testing::Values(ModelVariant::M1, ModelVariant::M2, ModelVariant::M3, ModelVariant::M4,
                                           ModelVariant::M5),
                         [](const auto& info) { return std::string(modelVariantKey(info.param)); });

// A trained policy is peaked (small scales), so float32 rounding of loc and scale, which differs between the
// rollout's 4-row passes and the update's 256-row minibatch, moves a log-prob by up to ~1e-4 (measured with
// models/m1.pt: 5-7e-5 per iteration, docs/TRAINING-PARITY.md); far below the clip (0.2), far above what a
// fresh network shows, and far below what a wrong observation gives (the test below).
TEST(PpoRatioCheck, ATrainedPolicyDeviatesOnlyByFloatRounding) {
  TrainConfig cfg = smallConfig(ModelVariant::M1);
  cfg.initial_policy = XPMARL_SOURCE_DIR "/models/m1.pt";
  MappoTrainer trainer(cfg, 4, 1);
  const UpdateStats u = trainer.update(collectTwo(cfg, trainer));
  EXPECT_LT(u.decision.first_ratio_deviation, 5e-4);
  EXPECT_LT(u.priority.first_ratio_deviation, 5e-4);
}

TEST(PpoRatioCheck, SeesStoredObservationsThatAreNotWhatTheActorSaw) {
  const TrainConfig cfg = smallConfig(ModelVariant::M1);
  MappoTrainer trainer(cfg, 4, 1);
  std::vector<Fragment> batch = collectTwo(cfg, trainer);
  int filled = 0;
  for (Fragment& f : batch)
    for (std::size_t row = 0; row < f.decision_obs.size() / kXpObservationSize; ++row)
      for (int c = kObservationSize; c < kXpObservationSize; ++c) {
        float& slot = f.decision_obs[row * kXpObservationSize + c];
        filled += slot != 0.f;
        slot = 0.f;
      }
  ASSERT_GT(filled, 0) << "no propagated action in the fragments: the check would prove nothing";
  const UpdateStats u = trainer.update(batch);
  EXPECT_GT(u.decision.first_ratio_deviation, 1e-3);
  EXPECT_LT(u.priority.first_ratio_deviation, 1e-5);  // the priority stage's inputs are untouched
}

}  // namespace
}  // namespace xpmarl
