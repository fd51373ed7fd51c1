// The acting forward pass (rl/actor_forward.h) against LibTorch's (rl/networks.h + rl/tanh_normal.h), which the
// training update runs: over every shipped policy and random observations the mode actions and priority scores
// agree within 1e-6, sampled latents and log-probabilities closely; the vector and the portable kernel give the
// same bits; and a row's result does not depend on the rows that share its pass.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include <torch/torch.h>

#include "core/error.h"
#include "rl/policy_weights.h"
#include "rl/tanh_normal.h"
#include "rl/torch_policy.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shippedPolicies() {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(XPMARL_SOURCE_DIR "/models"))
    if (e.path().extension() == ".pt") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

ObservationBatch randomObservations(int rows, int width, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  ObservationBatch obs(rows, width);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < width; ++c) obs(r, c) = g(rng);
  return obs;
}

at::Tensor toTensor(const ObservationBatch& obs) {
  at::Tensor t = at::empty({obs.rows(), obs.cols()}, at::kFloat);
  for (long r = 0; r < obs.rows(); ++r)
    for (long c = 0; c < obs.cols(); ++c) t[r][c] = static_cast<float>(obs(r, c));
  return t;
}

std::vector<int> allAgents(int n) {
  std::vector<int> a(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = i;
  return a;
}

TEST(RuntimeActor, ModeActionsAndScoresEqualLibTorchsOverTheShippedPolicies) {
  const std::vector<std::string> files = shippedPolicies();
  ASSERT_GE(files.size(), 10u);
  torch::NoGradGuard no_grad;
  double worst_action = 0, worst_score = 0;
  for (const std::string& file : files) {
    PolicySet set = PolicySet::load(file);
    const int n = 15, width = set.shape().decision_obs;
    const ObservationBatch obs = randomObservations(n, width, 5);
    ActorDecisionPolicy decision(set, false, 1);
    decision.beginStep(n);
    const Eigen::MatrixX2d ours = decision.act(obs, allAgents(n));
    const NormalParams p = set.weights().decision->forward(toTensor(obs));
    const at::Tensor theirs = TanhNormal(p.loc, p.scale, set.weights().decision_box).mode().contiguous();
    for (int r = 0; r < n; ++r)
      for (int d = 0; d < 2; ++d) worst_action = std::max(worst_action, std::abs(ours(r, d) - theirs[r][d].item<double>()));
    if (!set.shape().has_priority) continue;
    ActorPriorityPolicy priority(set, false, 1);
    const ObservationBatch obs32 = obs.leftCols(32);
    const std::vector<double> scores = priority.scores(obs32);
    const NormalParams q = set.weights().priority->forward(toTensor(obs32));
    const at::Tensor ref = TanhNormal(q.loc, q.scale, set.weights().priority_box).mode().contiguous();
    for (int r = 0; r < n; ++r) worst_score = std::max(worst_score, std::abs(scores[r] - ref[r][0].item<double>()));
  }
  EXPECT_LT(worst_action, 1e-6) << files.size() << " policies";
  EXPECT_LT(worst_score, 1e-6);
  char worst[64];
  std::snprintf(worst, sizeof worst, "%.3g (scores %.3g)", worst_action, worst_score);
  RecordProperty("worst_difference", worst);
}

TEST(RuntimeActor, SampledLatentsAndLogProbsAgreeWithLibTorchs) {
  PolicySet set = PolicySet::load(XPMARL_SOURCE_DIR "/models/m1.pt");
  const int n = 15;
  const ObservationBatch obs = randomObservations(n, 36, 9);
  ActorDecisionPolicy decision(set, true, 42);
  decision.beginStep(n);
  decision.act(obs, allAgents(n));
  torch::NoGradGuard no_grad;
  const NormalParams p = set.weights().decision->forward(toTensor(obs));
  const at::Tensor noise = at::randn({n, 2}, makeTorchGenerator(42), at::kFloat);  // the policy's first draw
  const at::Tensor z = (p.loc + p.scale * noise).contiguous();
  const at::Tensor logp = TanhNormal(p.loc, p.scale, set.weights().decision_box).logProbOfLatent(z).contiguous();
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(decision.latents()[i * 2 + d], z[i][d].item<float>(), 1e-5) << i;
    EXPECT_NEAR(decision.logProbs()[i], logp[i].item<float>(), 1e-3 * (1 + std::abs(logp[i].item<float>()))) << i;
  }
}

TEST(RuntimeActor, EveryKernelGivesThePortableKernelsBits) {
  // Row counts 1-17 reach every tile shape and the rows that repeat the last; both actors reach the masked outputs.
  PolicySet set = PolicySet::load(XPMARL_SOURCE_DIR "/models/m1.pt");
  int compared = 0;
  for (const ActorNet& actor : {set.weights().decision, set.weights().priority}) {
    ActorForward portable = actorForward(actor, ActorKernel::Portable);
    for (ActorKernel kernel : {ActorKernel::Fastest, ActorKernel::Avx512, ActorKernel::Avx2}) {
      if (!ActorForward::available(kernel)) continue;
      ActorForward fast = actorForward(actor, kernel);
      const int d = fast.actionDim();
      for (int rows = 1; rows <= 17; ++rows) {
        const ObservationBatch obs = randomObservations(rows, fast.obsDim(), 3 + rows);
        std::vector<float> x(obs.data(), obs.data() + obs.size());  // row-major doubles -> floats
        std::vector<float> loc_a(rows * d), scale_a(rows * d), loc_b(rows * d), scale_b(rows * d);
        fast.forward(x.data(), rows, loc_a.data(), scale_a.data());
        portable.forward(x.data(), rows, loc_b.data(), scale_b.data());
        EXPECT_EQ(loc_a, loc_b) << rows << " rows";
        EXPECT_EQ(scale_a, scale_b) << rows << " rows";
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 2 * 17);  // at least Fastest against Portable for both actors
}

TEST(RuntimeActor, ARowsResultDoesNotDependOnTheRowsBesideIt) {
  PolicySet set = PolicySet::load(XPMARL_SOURCE_DIR "/models/m1.pt");
  ActorForward actor = actorForward(set.weights().decision);
  const int rows = 9, w = actor.obsDim();
  const ObservationBatch obs = randomObservations(rows, w, 4);
  std::vector<float> x(obs.data(), obs.data() + obs.size());
  std::vector<float> loc(rows * 2), scale(rows * 2);
  actor.forward(x.data(), rows, loc.data(), scale.data());
  for (int r = 0; r < rows; ++r) {  // each row alone, and as the second of a pair
    float l1[2], s1[2], l2[4], s2[4];
    actor.forward(&x[r * w], 1, l1, s1);
    std::vector<float> pair(2 * w);
    std::copy(x.begin() + ((r + 1) % rows) * w, x.begin() + ((r + 1) % rows + 1) * w, pair.begin());
    std::copy(x.begin() + r * w, x.begin() + (r + 1) * w, pair.begin() + w);
    actor.forward(pair.data(), 2, l2, s2);
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(l1[d], loc[r * 2 + d]) << r;
      EXPECT_EQ(l2[2 + d], loc[r * 2 + d]) << r;
      EXPECT_EQ(s1[d], scale[r * 2 + d]) << r;
    }
  }
}

TEST(RuntimeActor, ShapesThatDoNotChainAreAnError) {
  std::vector<std::pair<Eigen::MatrixXf, Eigen::VectorXf>> layers{{Eigen::MatrixXf::Zero(8, 4), Eigen::VectorXf::Zero(8)},
                                                                  {Eigen::MatrixXf::Zero(4, 5), Eigen::VectorXf::Zero(4)}};
  EXPECT_THROW(ActorForward(layers, NetworkConfig{}), Error);
  layers[1].first = Eigen::MatrixXf::Zero(3, 8);
  layers[1].second = Eigen::VectorXf::Zero(3);
  EXPECT_THROW(ActorForward(layers, NetworkConfig{}), Error);  // an odd output count has no loc/scale split
}

}  // namespace
}  // namespace xpmarl
