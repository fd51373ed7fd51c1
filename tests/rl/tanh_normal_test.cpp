#include "rl/tanh_normal.h"

#include <cmath>

#include <ATen/ATen.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace xpmarl {
namespace {

// A deliberately asymmetric box so the affine part (mid != 0, half != 1) is exercised.
ActionBox skewedBox() { return ActionBox{{-0.5}, {2.0}}; }

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(TanhNormal, LogProbMatchesTheDerivativeOfTheCdf) {
  // P(A <= a) = Phi((atanh((a - mid)/half) - loc)/scale); its derivative is the density with both Jacobians.
  const double loc = 0.3, scale = 0.7, mid = 0.75, half = 1.25;
  const TanhNormal dist(at::full({1}, loc, at::kDouble), at::full({1}, scale, at::kDouble), skewedBox());
  auto cdf = [&](double a) { return normalCdf((std::atanh((a - mid) / half) - loc) / scale); };
  for (double a : {-0.45, -0.2, 0.1, 0.75, 1.3, 1.9, 1.99}) {
    const double h = 1e-6;
    const double numeric = (cdf(a + h) - cdf(a - h)) / (2 * h);
    const double analytic = std::exp(dist.logProb(at::full({1}, a, at::kDouble)).item<double>());
    EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, numeric)) << "a = " << a;
  }
}

TEST(TanhNormal, DensityIntegratesToOneOverTheBox) {
  // CPM decision box (speed, steering); two independent dimensions, midpoint rule on a 1500 x 1500 grid.
  const ActionBox box = ActionBox::cpmDecision();
  const TanhNormal dist(at::tensor({0.4, -0.3}, at::kDouble), at::tensor({0.5, 1.2}, at::kDouble), box);
  const int n = 1500;
  const at::Tensor u = (at::arange(n, at::kDouble) + 0.5) / n;  // (0, 1)
  const at::Tensor v = box.low[0] + u * (box.high[0] - box.low[0]);
  const at::Tensor d = box.low[1] + u * (box.high[1] - box.low[1]);
  const auto grid = at::meshgrid({v, d}, "ij");
  const at::Tensor actions = at::stack({grid[0], grid[1]}, -1);  // [n, n, 2]
  const double cell = (box.high[0] - box.low[0]) * (box.high[1] - box.low[1]) / (double(n) * n);
  const double mass = dist.logProb(actions).exp().sum().item<double>() * cell;
  EXPECT_NEAR(mass, 1.0, 2e-3);
}

TEST(TanhNormal, ModeIsTheTransformOfLoc) {
  const ActionBox box = ActionBox::cpmDecision();
  const TanhNormal dist(at::tensor({0.0f, 0.5f}), at::tensor({1.0f, 1.0f}), box);
  const at::Tensor m = dist.mode();
  EXPECT_FLOAT_EQ(m[0].item<float>(), 0.0f);
  EXPECT_FLOAT_EQ(m[1].item<float>(), static_cast<float>(std::tanh(0.5) * 35.0 * M_PI / 180.0));
  const TanhNormal skewed(at::zeros({1}), at::ones({1}), skewedBox());
  EXPECT_FLOAT_EQ(skewed.mode().item<float>(), 0.75f);  // loc 0 -> the box's centre
}

TEST(TanhNormal, SamplesAreInsideTheBoxAndReproducibleWithASeededGenerator) {
  const TanhNormal dist(at::zeros({1000, 1}), at::full({1000, 1}, 3.0), skewedBox());
  at::Generator g1 = makeTorchGenerator(42), g2 = makeTorchGenerator(42);
  const at::Tensor a = dist.sample(g1), b = dist.sample(g2);
  EXPECT_TRUE(at::equal(a, b));
  EXPECT_FALSE(a.requires_grad());
  EXPECT_GE(a.min().item<float>(), -0.5f);
  EXPECT_LE(a.max().item<float>(), 2.0f);
  EXPECT_TRUE(at::isfinite(dist.logProb(a)).all().item<bool>());  // even at samples that round onto the edge
}

TEST(TanhNormal, InverseTransformRoundTripsAndClampsTheEdges) {
  const TanhNormal dist(at::zeros({5, 2}), at::ones({5, 2}), ActionBox::cpmDecision());
  const at::Tensor z = at::linspace(-3, 3, 10).reshape({5, 2});
  EXPECT_TRUE(at::allclose(dist.toLatent(dist.toAction(z)), z, 1e-4, 1e-4));
  const at::Tensor edges = at::tensor({1.0, 0.6108652}, at::kFloat).expand({5, 2});
  const at::Tensor back = dist.toLatent(edges);
  EXPECT_TRUE(at::isfinite(back).all().item<bool>());
  EXPECT_TRUE(at::isfinite(dist.logProb(-edges)).all().item<bool>());
}

TEST(TanhNormal, StableJacobianStaysFiniteFarInTheTails) {
  // Naively log(1 - tanh(20)^2) = log(0) in float32; the stable form gives about -38.6.
  const TanhNormal dist(at::zeros({1}), at::full({1}, 10.0f), ActionBox::priorityScore());
  const float lp = dist.logProbOfLatent(at::full({1}, 20.0f)).item<float>();
  EXPECT_TRUE(std::isfinite(lp));
  const double expected = -0.5 * 4.0 - std::log(10.0) - 0.5 * std::log(2 * M_PI) - 2 * (std::log(2.0) - 20.0);
  EXPECT_NEAR(lp, expected, 1e-3);
}

TEST(TanhNormal, EntropyEstimateIsUnbiasedAndDifferentiable) {
  // Reference entropy by quadrature in z: H = -integral N(z) log p(T(z)) dz.
  const at::Tensor loc = at::full({1}, 0.2, at::kDouble).requires_grad_(), scale = at::full({1}, 0.8, at::kDouble);
  const TanhNormal dist(loc, scale, skewedBox());
  const at::Tensor z = at::linspace(0.2 - 8 * 0.8, 0.2 + 8 * 0.8, 20001, at::kDouble).unsqueeze(-1);
  const at::Tensor lp = dist.logProbOfLatent(z).detach();
  const at::Tensor pz = at::exp(-0.5 * ((z.squeeze(-1) - 0.2) / 0.8).pow(2)) / (0.8 * std::sqrt(2 * M_PI));
  const double reference = -(pz * lp).sum().item<double>() * (16 * 0.8 / 20000);

  const TanhNormal many(loc.expand({200000, 1}), scale.expand({200000, 1}), skewedBox());
  at::Generator g = makeTorchGenerator(3);
  const at::Tensor h = many.entropyEstimate(g);
  EXPECT_NEAR(h.mean().item<double>(), reference, 5e-3);
  h.mean().backward();
  ASSERT_TRUE(loc.grad().defined());
  EXPECT_TRUE(std::isfinite(loc.grad().item<double>()));
}

TEST(TanhNormal, RejectsMismatchedShapes) {
  EXPECT_THROW(TanhNormal(at::zeros({3}), at::ones({3}), ActionBox::cpmDecision()), Error);
  EXPECT_THROW(TanhNormal(at::zeros({2}), at::ones({1, 2}), ActionBox::cpmDecision()), Error);
  EXPECT_THROW(TanhNormal(at::zeros({1}), at::ones({1}), ActionBox{{1.0}, {1.0}}), Error);
}

}  // namespace
}  // namespace xpmarl
