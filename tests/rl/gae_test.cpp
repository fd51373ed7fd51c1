#include "rl/gae.h"

#include <ATen/ATen.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace xpmarl {
namespace {

constexpr double kGamma = 0.99, kLambda = 0.9;  // SPEC 7.2; gamma * lambda = 0.891

void expectValues(const at::Tensor& t, std::vector<double> expected) {
  ASSERT_EQ(t.numel(), static_cast<int64_t>(expected.size()));
  const at::Tensor flat = t.reshape({-1});
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(flat[i].item<double>(), expected[i], 1e-9) << "index " << i;
}

// One trajectory of 4 steps with an episode end after step 1:
//   r = [1, 0, 2, 1], V(s_t) = [0.5, 1, 0, 2], V(s_t+1) = [1, 3, 2, 4]
class Gae : public ::testing::Test {
 protected:
  const at::Tensor kRewards = at::tensor({1.0, 0.0, 2.0, 1.0}, at::kDouble);
  const at::Tensor kValues = at::tensor({0.5, 1.0, 0.0, 2.0}, at::kDouble);
  const at::Tensor kNextValues = at::tensor({1.0, 3.0, 2.0, 4.0}, at::kDouble);
  const at::Tensor kEndAtStep1 = at::tensor({0, 1, 0, 0}).to(at::kBool);
  const at::Tensor kNone = at::zeros({4}, at::kBool);
};

TEST_F(Gae, TerminationZeroesTheNextValueAndCutsTheRecursion) {
  // delta = r + 0.99 * V' * (1 - term) - V:
  //   d0 = 1 + 0.99*1 - 0.5 = 1.49;  d1 = 0 + 0 - 1 = -1 (terminated);  d2 = 2 + 1.98 - 0 = 3.98;  d3 = 1 + 3.96 - 2 = 2.96
  // A3 = 2.96;  A2 = 3.98 + 0.891*2.96 = 6.61736;  A1 = -1 (done: no A2 term);  A0 = 1.49 + 0.891*(-1) = 0.599
  const GaeResult g = computeGae(kRewards, kValues, kNextValues, kEndAtStep1, kNone, kGamma, kLambda);
  expectValues(g.advantages, {0.599, -1.0, 6.61736, 2.96});
  expectValues(g.value_targets, {1.099, 0.0, 6.61736, 4.96});  // A + V
}

TEST_F(Gae, TruncationBootstrapsButStillCutsTheRecursion) {
  // Only d1 changes: 0 + 0.99*3 - 1 = 1.97 = A1;  A0 = 1.49 + 0.891*1.97 = 3.24527.
  const GaeResult g = computeGae(kRewards, kValues, kNextValues, kNone, kEndAtStep1, kGamma, kLambda);
  expectValues(g.advantages, {3.24527, 1.97, 6.61736, 2.96});
  expectValues(g.value_targets, {3.74527, 2.97, 6.61736, 4.96});
}

TEST_F(Gae, WithoutEpisodeEndsTheWholeBatchIsOneTrajectory) {
  // A2 = 6.61736, A1 = (0 + 2.97 - 1) + 0.891*6.61736 = 1.97 + 5.89606776 = 7.86606776,
  // A0 = 1.49 + 0.891*7.86606776 = 8.49866637416; the last step bootstraps on V(s_4) = 4.
  const GaeResult g = computeGae(kRewards, kValues, kNextValues, kNone, kNone, kGamma, kLambda);
  expectValues(g.advantages, {8.49866637416, 7.86606776, 6.61736, 2.96});
}

TEST_F(Gae, PerEnvFlagsApplyToEveryAgentAndAgentsStayIndependent) {
  // [T = 4, envs = 2, agents = 2]: env 0 agent 0 is the trajectory above, agent 1 gets twice its rewards and
  // values (GAE is linear); env 1 never ends. Flags are per env: [T, envs].
  const at::Tensor base = at::stack({kRewards, 2 * kRewards}, -1);
  const at::Tensor rewards = at::stack({base, base}, 1);
  const at::Tensor values = at::stack({at::stack({kValues, 2 * kValues}, -1), at::stack({kValues, 2 * kValues}, -1)}, 1);
  const at::Tensor next = at::stack(
      {at::stack({kNextValues, 2 * kNextValues}, -1), at::stack({kNextValues, 2 * kNextValues}, -1)}, 1);
  const at::Tensor term = at::stack({kEndAtStep1, kNone}, 1);
  const GaeResult g = computeGae(rewards, values, next, term, at::zeros({4, 2}, at::kBool), kGamma, kLambda);
  ASSERT_EQ(g.advantages.sizes(), rewards.sizes());
  expectValues(g.advantages.select(1, 0).select(1, 0), {0.599, -1.0, 6.61736, 2.96});
  expectValues(g.advantages.select(1, 0).select(1, 1), {1.198, -2.0, 13.23472, 5.92});
  expectValues(g.advantages.select(1, 1).select(1, 0), {8.49866637416, 7.86606776, 6.61736, 2.96});
}

TEST_F(Gae, DoesNotTrackGradients) {
  const at::Tensor v = kValues.clone().requires_grad_();
  const GaeResult g = computeGae(kRewards, v, kNextValues, kNone, kNone, kGamma, kLambda);
  EXPECT_FALSE(g.advantages.requires_grad());
  EXPECT_FALSE(g.value_targets.requires_grad());
}

TEST_F(Gae, RejectsInconsistentShapes) {
  EXPECT_THROW(computeGae(kRewards, kValues.reshape({2, 2}), kNextValues, kNone, kNone, kGamma, kLambda), Error);
  EXPECT_THROW(computeGae(kRewards, kValues, kNextValues, at::zeros({3}, at::kBool), kNone, kGamma, kLambda), Error);
}

}  // namespace
}  // namespace xpmarl
