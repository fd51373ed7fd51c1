#include "rl/ppo_loss.h"

#include <cmath>

#include <ATen/ATen.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "rl/networks.h"
#include "rl/tanh_normal.h"

namespace xpmarl {
namespace {

// d objective / d logp_new for one sample with ratio r and advantage a.
double objectiveGradient(double r, double a) {
  const at::Tensor logp_new = at::full({1}, std::log(r), at::kDouble).requires_grad_();
  const at::Tensor logp_old = at::zeros({1}, at::kDouble);
  clippedSurrogateLoss(logp_new, logp_old, at::full({1}, a, at::kDouble), 0.2).backward();
  return logp_new.grad().item<double>();
}

TEST(PpoLoss, ClippedObjectiveHasNoGradientBeyondTheClipInTheAdvantagesDirection) {
  EXPECT_EQ(objectiveGradient(1.5, 2.0), 0.0);   // r > 1 + eps, A > 0: no more push up
  EXPECT_EQ(objectiveGradient(0.5, -2.0), 0.0);  // r < 1 - eps, A < 0: no more push down
  // Inside the range, or outside against the advantage, d(-r A)/d logp = -r A.
  EXPECT_DOUBLE_EQ(objectiveGradient(1.1, 2.0), -1.1 * 2.0);
  EXPECT_DOUBLE_EQ(objectiveGradient(0.9, -2.0), 0.9 * 2.0);
  EXPECT_DOUBLE_EQ(objectiveGradient(0.5, 2.0), -0.5 * 2.0);
  EXPECT_DOUBLE_EQ(objectiveGradient(1.5, -2.0), 1.5 * 2.0);
}

TEST(PpoLoss, ComponentsFollowTorchrlsClipPpoLoss) {
  PpoConfig c;
  c.entropy_coef = 0.5;
  c.critic_coef = 2.0;
  const at::Tensor logp = at::zeros({2, 2}, at::kDouble);
  const at::Tensor adv = at::tensor({1.0, -1.0, 2.0, 0.0}, at::kDouble).reshape({2, 2});
  const at::Tensor entropy = at::tensor({1.0, 2.0, 3.0, 4.0}, at::kDouble).reshape({2, 2});
  const at::Tensor values = at::tensor({0.0, 0.0, 0.0, 0.0}, at::kDouble).reshape({2, 2});
  const at::Tensor targets = at::tensor({0.5, -0.5, 2.0, -2.0}, at::kDouble).reshape({2, 2});
  const PpoLossTerms t = ppoLoss(logp, logp, adv, entropy, values, targets, c);
  EXPECT_DOUBLE_EQ(t.objective.item<double>(), -0.5);                    // -mean(A) at r = 1
  EXPECT_DOUBLE_EQ(t.critic.item<double>(), 2.0 * (0.125 + 0.125 + 1.5 + 1.5) / 4);  // smooth-L1, beta 1
  EXPECT_DOUBLE_EQ(t.entropy.item<double>(), -0.5 * 2.5);
  EXPECT_DOUBLE_EQ(t.total.item<double>(), -0.5 + 1.625 - 1.25);
  EXPECT_THROW(ppoLoss(logp, logp.reshape({4}), adv, entropy, values, targets, c), Error);
}

// normalize_advantage: the objective sees (A - mean) / std over the whole minibatch, so it no longer depends on
// the advantages' offset or scale; off (the reference), it is the plain objective.
TEST(PpoLoss, NormalizedAdvantagesMakeTheObjectiveIndependentOfOffsetAndScale) {
  const at::Tensor adv = at::tensor({1.0, -1.0, 2.0, 0.0}, at::kDouble).reshape({2, 2});
  const at::Tensor n = normalizedAdvantages(adv);
  EXPECT_NEAR(n.mean().item<double>(), 0.0, 1e-15);
  EXPECT_NEAR(n.std().item<double>(), 1.0, 1e-12);
  EXPECT_NEAR(n[1][0].item<double>(), (2.0 - 0.5) / std::sqrt(5.0 / 3.0), 1e-12);  // unbiased std, as torch's
  PpoConfig c;
  c.normalize_advantage = true;
  const at::Tensor logp_old = at::zeros({2, 2}, at::kDouble);
  const at::Tensor logp_new = at::tensor({0.1, -0.3, 0.05, 0.25}, at::kDouble).reshape({2, 2});
  const at::Tensor z = at::zeros({2, 2}, at::kDouble);
  auto objective = [&](const at::Tensor& a) { return ppoLoss(logp_new, logp_old, a, z, z, z, c).objective.item<double>(); };
  const double base = objective(adv);
  EXPECT_NEAR(objective(adv * 7.0 - 30.0), base, 1e-12);  // all negative, much larger: the same objective
  EXPECT_DOUBLE_EQ(base, clippedSurrogateLoss(logp_new, logp_old, n, 0.2).item<double>());
  c.normalize_advantage = false;
  EXPECT_DOUBLE_EQ(objective(adv), clippedSurrogateLoss(logp_new, logp_old, adv, 0.2).item<double>());
  EXPECT_NE(objective(adv * 7.0 - 30.0), objective(adv));
}

TEST(PpoLoss, AFewAdamStepsLowerTheLossOnAFixedBatch) {
  seedTorch(11);
  NetworkConfig net;
  net.hidden = 32;
  const int n_agents = 3, obs_dim = 6, batch = 64;
  ActorNet actor(obs_dim, 2, net);
  CentralCritic critic(n_agents, obs_dim, net);
  const ActionBox box = ActionBox::cpmDecision();
  const at::Tensor obs = at::randn({batch, n_agents, obs_dim});
  const at::Tensor adv = at::randn({batch, n_agents});
  const at::Tensor targets = at::randn({batch, 1}).expand({batch, n_agents});
  at::Tensor actions, logp_old;
  {
    at::NoGradGuard no_grad;
    const NormalParams p = actor->forward(obs);
    const TanhNormal dist(p.loc, p.scale, box);
    actions = dist.sample();
    logp_old = dist.logProb(actions);
  }
  PpoConfig c;
  c.lr_start = 1e-3;
  std::vector<at::Tensor> params = actor->parameters();
  for (const at::Tensor& p : critic->parameters()) params.push_back(p);
  PpoOptimizer opt(params, c);
  auto loss = [&] {
    const NormalParams p = actor->forward(obs);
    const TanhNormal dist(p.loc, p.scale, box);
    at::Generator g = makeTorchGenerator(5);  // the same entropy sample every time
    return ppoLoss(dist.logProb(actions), logp_old, adv, dist.entropyEstimate(g), critic->forward(obs), targets, c);
  };
  const PpoLossTerms before = loss();
  for (int i = 0; i < 10; ++i) EXPECT_GT(opt.step(loss().total), 0.0);
  const PpoLossTerms after = loss();
  EXPECT_LT(after.total.item<double>(), before.total.item<double>() - 0.05);
  EXPECT_LT(after.objective.item<double>(), before.objective.item<double>());
  EXPECT_LT(after.critic.item<double>(), before.critic.item<double>());
}

TEST(PpoLoss, NonFiniteLossThrowsWithoutTouchingTheParameters) {
  const at::Tensor w = at::ones({2}).requires_grad_();
  PpoOptimizer opt({w}, PpoConfig{});
  EXPECT_THROW(opt.step((w * std::numeric_limits<float>::quiet_NaN()).sum()), Error);
  EXPECT_THROW(opt.step((w * std::numeric_limits<float>::infinity()).sum()), Error);
  EXPECT_TRUE(at::equal(w, at::ones({2})));
}

TEST(PpoLoss, GradientNormIsClippedToOne) {
  const at::Tensor w = at::zeros({2}, at::kDouble).requires_grad_();
  PpoOptimizer opt({w}, PpoConfig{});
  EXPECT_NEAR(opt.step((w * at::tensor({30.0, 40.0}, at::kDouble)).sum()), 50.0, 1e-12);  // norm before clipping
  EXPECT_NEAR(w.grad().norm().item<double>(), 1.0, 1e-6);  // torch scales by max_norm / (norm + 1e-6)
}

TEST(PpoLoss, LearningRateDecaysLinearlyAfterEachIteration) {
  const PpoConfig c;
  EXPECT_DOUBLE_EQ(scheduledLearningRate(c, 0), 2e-4);
  EXPECT_DOUBLE_EQ(scheduledLearningRate(c, 125), 1e-5 + 1.9e-4 * 0.5);        // 1.05e-4
  EXPECT_DOUBLE_EQ(scheduledLearningRate(c, 249), 1e-5 + 1.9e-4 * (1.0 / 250));  // 1.076e-5
  const at::Tensor w = at::zeros({1}).requires_grad_();
  PpoOptimizer decaying({w}, c);
  PpoConfig constant_config = c;
  constant_config.decay_lr = false;
  PpoOptimizer constant({w}, constant_config);
  EXPECT_DOUBLE_EQ(decaying.learningRate(), 2e-4);
  for (int k = 0; k < 125; ++k) decaying.endIteration(), constant.endIteration();
  EXPECT_EQ(decaying.iteration(), 125);
  EXPECT_NEAR(decaying.learningRate(), 1.05e-4, 1e-18);
  for (int k = 125; k < 249; ++k) decaying.endIteration(), constant.endIteration();
  EXPECT_NEAR(decaying.learningRate(), 1.076e-5, 1e-18);
  EXPECT_DOUBLE_EQ(constant.learningRate(), 2e-4);  // the priority optimiser's lr never moves
}

TEST(PpoConfigJson, RoundTripsAndNamesUnknownKeysAndBadValues) {
  PpoConfig c;
  c.epochs = 7;
  c.decay_lr = false;
  c.lr_end = 3e-6;
  c.normalize_advantage = true;
  const PpoConfig back = ppoConfigFromJson(toJson(c));
  EXPECT_EQ(toJson(back), toJson(c));
  EXPECT_EQ(back.epochs, 7);
  EXPECT_FALSE(back.decay_lr);
  EXPECT_TRUE(back.normalize_advantage);
  EXPECT_FALSE(PpoConfig{}.normalize_advantage);  // the reference's (SPEC 7.2)
  EXPECT_EQ(ppoConfigFromJson(nlohmann::json::object()).minibatch, 512);  // missing keys keep defaults
  try {
    ppoConfigFromJson(nlohmann::json{{"epochs", 3}, {"learning_rate", 1e-3}, {"clip", 1.5}, {"gamma", "high"}});
    FAIL() << "expected Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'learning_rate' is not a known key"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'gamma' must be a number"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'clip' must be in (0, 1)"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace xpmarl
