// The PPO ratio starts at 1 (issue 15): at the first minibatch of an update, before any gradient step, the
// log-probabilities the update computes from the stored observations (action slots included) and latents equal
// the ones the rollout's policy computed when it acted, for both stages of M1..M5. A fragment whose stored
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
