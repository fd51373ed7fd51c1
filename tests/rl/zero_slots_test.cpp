// The slot ablation (DecisionPipelineDef::zero_slots, `--zero-slots`): the decision actor sees its 4 action
// slots held at zero. That is the same as a policy whose first layer ignores the slots (their weight columns
// zeroed) driving with propagation on; and it differs from the unablated policy wherever slots were filled.
#include <gtest/gtest.h>

#include <random>

#include <torch/torch.h>

#include "core/error.h"
#include "env/observation.h"
#include "rl/policy_weights.h"
#include "rl/torch_policy.h"
#include "xp/decision_pipeline.h"

namespace xpmarl {
namespace {

struct Inputs {
  ObservationBatch observations;
  std::vector<std::array<int, 2>> neighbours;
};

// 6 agents in a ring: each observes the next two, so every agent but the top-ranked has slots to fill.
Inputs ring() {
  Inputs in;
  const int n = 6;
  in.observations = ObservationBatch(n, kObservationSize);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < kObservationSize; ++c) in.observations(i, c) = u(rng);
  for (int i = 0; i < n; ++i) in.neighbours.push_back({(i + 1) % n, (i + 2) % n});
  return in;
}

Decision decide(PolicySet& set, ModelVariant v, bool zero_slots, const Inputs& in) {
  ActorDecisionPolicy decision(set, false, decisionSeeds(3).decision);
  std::unique_ptr<ActorPriorityPolicy> priority;
  if (usesPriorityPolicy(v)) priority = std::make_unique<ActorPriorityPolicy>(set, false, decisionSeeds(3).priority);
  DecisionPipelineDef def;
  def.variant = v;
  def.zero_slots = zero_slots;
  DecisionPipeline pipeline(def, decision, priority.get(), 3);
  return pipeline.decide(in.observations, in.neighbours);
}

class ZeroSlots : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(ZeroSlots, EqualsAPolicyBlindToItsSlots) {
  const ModelVariant v = GetParam();
  const Inputs in = ring();
  PolicySet policy = PolicySet::random(kXpObservationSize, usesPriorityPolicy(v), 8);
  PolicySet blind = PolicySet::random(kXpObservationSize, usesPriorityPolicy(v), 8);  // same seed: same weights
  {
    torch::NoGradGuard no_grad;
    at::Tensor w = blind.weights().decision->named_parameters()["layers.0.weight"];
    w.narrow(1, kObservationSize, kXpObservationSize - kObservationSize).zero_();
  }
  const Decision ablated = decide(policy, v, true, in);
  const Decision reference = decide(blind, v, false, in);
  const Decision full = decide(policy, v, false, in);

  double filled = 0, moved = 0;
  for (int i = 0; i < 6; ++i) {
    for (int c = kObservationSize; c < kXpObservationSize; ++c) {
      EXPECT_EQ(ablated.observations(i, c), 0.0) << "agent " << i << " slot " << c;
      filled += std::abs(full.observations(i, c));
    }
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(ablated.actions(i, k), reference.actions(i, k), 1e-6) << "agent " << i;
      moved += std::abs(ablated.actions(i, k) - full.actions(i, k));
    }
  }
  EXPECT_EQ(ablated.rank, full.rank);  // the ranking is not ablated
  EXPECT_GT(filled, 0.0) << "without the ablation some slots must be filled";
  EXPECT_GT(moved, 1e-6) << "the filled slots should change some action";
}

INSTANTIATE_TEST_SUITE_P(ModelsWithSlots, ZeroSlots,
                         ::testing::Values(ModelVariant::M1, ModelVariant::M3, ModelVariant::M4, ModelVariant::M5),
                         [](const auto& info) { return std::string(modelVariantKey(info.param)); });

TEST(ZeroSlots, M2HasNoSlotsToZero) {
  PolicySet set = PolicySet::random(kObservationSize, false, 1);
  ActorDecisionPolicy decision(set, false, 1);
  DecisionPipelineDef def;
  def.variant = ModelVariant::M2;
  def.zero_slots = true;
  EXPECT_THROW(DecisionPipeline(def, decision, nullptr, 1), Error);
}

}  // namespace
}  // namespace xpmarl
