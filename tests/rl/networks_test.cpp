#include "rl/networks.h"

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <torch/nn/modules/linear.h>

#include "core/error.h"

namespace xpmarl {
namespace {

TEST(BiasedSoftplus, IsOneAtRawZeroAndNeverBelowTheMinimum) {
  const NetworkConfig c;  // biased_softplus_1.0, offset 0.01, min 1e-4
  EXPECT_NEAR(biasedSoftplusScale(at::zeros({1}, at::kDouble), c).item<double>(), 1.0, 1e-12);
  EXPECT_NEAR(biasedSoftplusScale(at::zeros({1}), c).item<float>(), 1.0f, 1e-6f);
  const at::Tensor raw = at::linspace(-1000, 50, 2001);
  const at::Tensor s = biasedSoftplusScale(raw, c);
  EXPECT_GE(s.min().item<float>(), 0.01f - 1e-7f);  // the offset bounds it first
  EXPECT_TRUE((s.slice(0, 1) >= s.slice(0, 0, -1)).all().item<bool>());  // monotone
  NetworkConfig no_offset = c;
  no_offset.scale_offset = 0.0;
  EXPECT_NEAR(biasedSoftplusScale(at::zeros({1}, at::kDouble), no_offset).item<double>(), 1.0, 1e-12);
  EXPECT_FLOAT_EQ(biasedSoftplusScale(at::full({1}, -1000.0f), no_offset).item<float>(), 1e-4f);  // the clamp
}

TEST(ActorNet, MapsEachAgentsObservationToLocAndScaleWithSharedWeights) {
  seedTorch(1);
  ActorNet actor(36, 2, NetworkConfig{});
  int64_t n = 0;
  for (const at::Tensor& p : actor->parameters()) n += p.numel();
  EXPECT_EQ(n, (36 * 256 + 256) + (256 * 256 + 256) + (256 * 4 + 4));
  const at::Tensor obs = at::randn({5, 4, 36});
  const NormalParams p = actor->forward(obs);
  EXPECT_EQ(p.loc.sizes(), (at::IntArrayRef{5, 4, 2}));
  EXPECT_EQ(p.scale.sizes(), (at::IntArrayRef{5, 4, 2}));
  EXPECT_GT(p.scale.min().item<float>(), 0.0f);
  const NormalParams alone = actor->forward(obs[2][3]);  // shared parameters: same net for every agent
  EXPECT_TRUE(at::allclose(alone.loc, p.loc[2][3]));
  EXPECT_THROW(actor->forward(at::zeros({4, 32})), Error);
}

TEST(ActorNet, OutputLayoutIsLocsThenRawScales) {
  NetworkConfig c;
  c.depth = 0;  // a single Linear, so the output is its bias when the input is zero
  ActorNet actor(3, 2, c);
  {
    at::NoGradGuard no_grad;
    at::Tensor out = actor->named_parameters()["layers.0.bias"];  // a handle to the parameter
    out.copy_(at::tensor({0.3f, -0.2f, 0.0f, 2.0f}));
  }
  const NormalParams p = actor->forward(at::zeros({3}));
  EXPECT_FLOAT_EQ(p.loc[0].item<float>(), 0.3f);
  EXPECT_FLOAT_EQ(p.loc[1].item<float>(), -0.2f);
  EXPECT_NEAR(p.scale[0].item<float>(), 1.0f, 1e-6f);
  EXPECT_NEAR(p.scale[1].item<float>(), biasedSoftplusScale(at::full({1}, 2.0f), c).item<float>(), 1e-6f);
}

TEST(CentralCritic, SeesAllAgentsAndGivesEveryAgentTheSameValue) {
  seedTorch(2);
  CentralCritic critic(4, 36, NetworkConfig{});
  EXPECT_EQ(critic->parameters().front().size(1), 4 * 36);  // SPEC 4.6: 144 inputs for M1
  at::Tensor obs = at::randn({5, 4, 36});
  const at::Tensor v = critic->forward(obs);
  ASSERT_EQ(v.sizes(), (at::IntArrayRef{5, 4}));
  for (int a = 1; a < 4; ++a) EXPECT_TRUE(at::equal(v.select(1, a), v.select(1, 0)));
  obs[0][3][7] += 1.0f;  // another agent's observation changes agent 0's value
  EXPECT_NE(critic->forward(obs)[0][0].item<float>(), v[0][0].item<float>());
  EXPECT_THROW(critic->forward(at::zeros({5, 3, 36})), Error);
}

TEST(Networks, SameSeedSameInitialWeights) {
  seedTorch(9);
  ActorNet a(8, 2, NetworkConfig{});
  seedTorch(9);
  ActorNet b(8, 2, NetworkConfig{});
  ActorNet c(8, 2, NetworkConfig{});
  const auto pa = a->parameters(), pb = b->parameters(), pc = c->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(at::equal(pa[i], pb[i]));
  EXPECT_FALSE(at::equal(pa[0], pc[0]));
  // torch's default Linear init: U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases.
  EXPECT_LE(pa[0].abs().max().item<float>(), 1.0f / std::sqrt(8.0f));
}

TEST(Networks, ThreadCountIsSetExplicitly) {
  configureTorchThreads(2);
  EXPECT_EQ(at::get_num_threads(), 2);
  EXPECT_EQ(at::get_num_interop_threads(), 2);
  configureTorchThreads(1);  // intra-op may change later; inter-op is fixed after the first call
  EXPECT_EQ(at::get_num_threads(), 1);
  EXPECT_EQ(at::get_num_interop_threads(), 2);
  EXPECT_THROW(configureTorchThreads(0), Error);
}

TEST(NetworkConfigJson, RoundTripsAndRejectsUnknownKeys) {
  NetworkConfig c;
  c.hidden = 64;
  c.scale_offset = 0.1;
  EXPECT_EQ(toJson(networkConfigFromJson(toJson(c))), toJson(c));
  try {
    networkConfigFromJson(nlohmann::json{{"hidden", 64}, {"width", 3}});
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("network: 'width' is not a known key"), std::string::npos) << e.what();
  }
  EXPECT_THROW(networkConfigFromJson(nlohmann::json{{"hidden", 2.5}}), Error);
}

TEST(ActionBoxJson, RoundTripsAndValidates) {
  const ActionBox b = ActionBox::cpmDecision();
  EXPECT_NEAR(b.high[1], 0.6108652, 1e-7);
  const ActionBox back = actionBoxFromJson(toJson(b));
  EXPECT_EQ(back.low, b.low);
  EXPECT_EQ(back.high, b.high);
  EXPECT_THROW(actionBoxFromJson(nlohmann::json{{"low", {0.0}}, {"high", {0.0}}}), Error);
  EXPECT_THROW(actionBoxFromJson(nlohmann::json{{"low", {0.0}}, {"high", {1.0, 2.0}}}), Error);
  EXPECT_THROW(actionBoxFromJson(nlohmann::json{{"low", {0.0}}, {"high", {1.0}}, {"mid", 1}}), Error);
  EXPECT_THROW(actionBoxFromJson(nlohmann::json{{"low", {0.0}}}), Error);
}

}  // namespace
}  // namespace xpmarl
