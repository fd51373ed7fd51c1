#include "sim/bicycle_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xpmarl {
namespace {

constexpr double kDt = 0.05;

TEST(BicycleModelTest, StraightLine) {
  const VehicleParams vp;
  const PoseIncrement inc = rk4Increment(Pose{Vec2(1, 2), 0.3}, 0.7, 0.0, kDt, vp);
  EXPECT_NEAR(inc.dp_world.x(), 0.7 * kDt * std::cos(0.3), 1e-15);
  EXPECT_NEAR(inc.dp_world.y(), 0.7 * kDt * std::sin(0.3), 1e-15);
  EXPECT_DOUBLE_EQ(inc.dyaw, 0.0);
}

TEST(BicycleModelTest, SlipAngleUsesRearRatio) {
  VehicleParams vp;
  EXPECT_NEAR(slipAngle(0.5, vp), std::atan(0.5 * std::tan(0.5)), 1e-15);
  vp.lf = 0.06;
  vp.lr = 0.10;
  EXPECT_NEAR(slipAngle(0.5, vp), std::atan(std::tan(0.5) * 0.10 / 0.16), 1e-15);
}

TEST(BicycleModelTest, RotationMatchesClosedFormExactly) {
  const VehicleParams vp;
  const double v = 0.9, delta = 0.4;
  const double beta = slipAngle(delta, vp);
  const PoseIncrement inc = rk4Increment(Pose{Vec2::Zero(), 0.2}, v, delta, kDt, vp);
  // psi_dot does not depend on the state, so RK4 integrates the yaw exactly.
  EXPECT_NEAR(inc.dyaw, v / 0.16 * std::cos(beta) * std::tan(delta) * kDt, 1e-15);
}

TEST(BicycleModelTest, DisplacementIsSimpsonChordOfTheArc) {
  // With psi linear in t, RK4 on x, y is Simpson's rule: the chord direction is exact and its length is off by
  // the factor (2 + cos(h)) / 3 / (sin(h) / h), h = half the yaw step. Pin that, not a loose tolerance.
  const VehicleParams vp;
  const double v = 1.0, delta = vp.max_steering, psi = -0.7;
  const double beta = slipAngle(delta, vp);
  const double w = v / 0.16 * std::cos(beta) * std::tan(delta);
  const PoseIncrement inc = rk4Increment(Pose{Vec2(3, 1), psi}, v, delta, kDt, vp);
  const double h = 0.5 * w * kDt;
  const double exact_chord = v / w * 2.0 * std::sin(h);
  const double simpson = (2.0 + std::cos(h)) / 3.0 / (std::sin(h) / h);
  const Vec2 dir(std::cos(psi + beta + h), std::sin(psi + beta + h));
  EXPECT_NEAR((inc.dp_world - exact_chord * simpson * dir).norm(), 0.0, 1e-15);
  EXPECT_NEAR(simpson - 1.0, std::pow(h, 4) / 180.0, 1e-9);  // ~6e-7 at full steer
}

TEST(BicycleModelTest, ReverseAndMirrorSymmetry) {
  const VehicleParams vp;
  const PoseIncrement fwd = rk4Increment(Pose{Vec2::Zero(), 0.0}, 0.5, 0.3, kDt, vp);
  const PoseIncrement rev = rk4Increment(Pose{Vec2::Zero(), 0.0}, -0.5, 0.3, kDt, vp);
  const PoseIncrement mir = rk4Increment(Pose{Vec2::Zero(), 0.0}, 0.5, -0.3, kDt, vp);
  EXPECT_NEAR(rev.dyaw, -fwd.dyaw, 1e-15);
  EXPECT_LT(rev.dp_world.x(), 0.0);
  EXPECT_NEAR(mir.dp_world.x(), fwd.dp_world.x(), 1e-15);
  EXPECT_NEAR(mir.dp_world.y(), -fwd.dp_world.y(), 1e-15);
  EXPECT_NEAR(mir.dyaw, -fwd.dyaw, 1e-15);
  EXPECT_GT(fwd.dp_world.y(), 0.0);  // positive steering turns left
}

}  // namespace
}  // namespace xpmarl
