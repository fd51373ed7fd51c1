#include "sim/cav_dynamics.h"

#include "core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace xpmarl {
namespace {

CavDynamicsDef noDrag() {
  CavDynamicsDef d;
  d.vmas_drag = false;
  return d;
}

TEST(CavDynamicsTest, RejectsInvalidDefListingAllProblems) {
  CavDynamicsDef d;
  d.dt = 0.0;
  d.drag = 1.0;
  d.vehicle.width = -0.1;
  try {
    CavDynamics dyn(d);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dt"), std::string::npos);
    EXPECT_NE(msg.find("drag"), std::string::npos);
    EXPECT_NE(msg.find("width"), std::string::npos);
  }
  CavDynamicsDef steer;
  steer.vehicle.max_steering = 1.6;
  EXPECT_THROW(CavDynamics{steer}, Error);
  EXPECT_NO_THROW(CavDynamics{CavDynamicsDef{}});
}

TEST(CavDynamicsTest, NonFiniteActionThrows) {
  const CavDynamics dyn{CavDynamicsDef{}};
  const CavState s = spawnState(Vec2(1, 1), 0.0, 0.0);
  EXPECT_THROW(dyn.step(s, std::nan(""), 0.0), Error);
  EXPECT_THROW(dyn.step(s, 0.5, HUGE_VAL), Error);
  try {
    dyn.step(s, 0.5, -HUGE_VAL);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite action"), std::string::npos);
  }
}

TEST(CavDynamicsTest, CommandsAreClamped) {
  for (bool drag : {false, true}) {
    CavDynamicsDef d;
    d.vmas_drag = drag;
    const CavDynamics dyn(d);
    const CavState s = spawnState(Vec2(0, 0), 0.4, 0.3);
    const CavState a = dyn.step(s, 7.0, 2.0);
    const CavState b = dyn.step(s, 1.0, d.vehicle.max_steering);
    EXPECT_EQ(a.pose.position_world, b.pose.position_world);
    EXPECT_EQ(a.pose.yaw, b.pose.yaw);
    EXPECT_DOUBLE_EQ(a.steering, d.vehicle.max_steering);
    EXPECT_DOUBLE_EQ(dyn.step(s, -7.0, -2.0).steering, -d.vehicle.max_steering);
  }
}

TEST(CavDynamicsTest, StraightLineWithoutDrag) {
  const CavDynamics dyn(noDrag());
  CavState s = spawnState(Vec2(0.5, 0.5), 0.25, 0.0);
  for (int k = 0; k < 40; ++k) s = dyn.step(s, 0.6, 0.0);
  EXPECT_NEAR((s.pose.position_world - Vec2(0.5, 0.5) - 40 * 0.05 * 0.6 * Vec2(std::cos(0.25), std::sin(0.25))).norm(),
              0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.pose.yaw, 0.25);
  EXPECT_NEAR(s.speed(), 0.6, 1e-14);
  EXPECT_DOUBLE_EQ(s.yaw_rate, 0.0);
}

TEST(CavDynamicsTest, ConstantSteeringTracesTheCircleWithoutDrag) {
  const CavDynamicsDef def = noDrag();
  const VehicleParams& vp = def.vehicle;
  const CavDynamics dyn(def);
  for (double delta : {0.1, -0.3, vp.max_steering}) {
    const double v = 0.8, psi0 = 0.4;
    const double beta = slipAngle(delta, vp);
    const double radius = (vp.lf + vp.lr) / (std::cos(beta) * std::tan(delta));  // signed: + = left turn
    const double h = 0.5 * v / radius * def.dt;                                 // half the yaw step
    // RK4 is Simpson's rule here, so every chord is the exact one scaled by f: the points lie on a circle
    // of radius f*R around p0 + f*(centre - p0). f - 1 is ~6e-7 at full steer.
    const double f = (2.0 + std::cos(h)) / 3.0 / (std::sin(h) / h);
    const Vec2 p0(2.0, 1.0);
    const Vec2 centre = p0 + f * radius * Vec2(-std::sin(psi0 + beta), std::cos(psi0 + beta));
    CavState s = spawnState(p0, psi0, 0.0);
    for (int k = 1; k <= 500; ++k) {
      s = dyn.step(s, v, delta);
      ASSERT_NEAR((s.pose.position_world - centre).norm(), f * std::abs(radius), 1e-9) << "delta " << delta << " step " << k;
      ASSERT_NEAR(s.pose.yaw, psi0 + k * 2.0 * h, 1e-9);
    }
    EXPECT_NEAR(f * std::abs(radius), std::abs(radius), 1e-6);  // and that circle is the closed-form one
  }
}

TEST(CavDynamicsTest, DragTransientAlternatesAndSettlesAtEightyPercent) {
  const CavDynamics dyn{CavDynamicsDef{}};
  CavState s = spawnState(Vec2(0, 0), 0.0, 0.0);
  // v_k+1 = 1 - 0.25 v_k from rest; all dyadic, so the sequence is exact.
  const double expected[] = {1.0, 0.75, 0.8125, 0.796875, 0.80078125, 0.7998046875, 0.800048828125};
  double x = 0.0;
  for (double e : expected) {
    s = dyn.step(s, 1.0, 0.0);
    x += e * 0.05;
    EXPECT_NEAR(s.velocity_world.x(), e, 1e-15);
    EXPECT_NEAR(s.pose.position_world.x(), x, 1e-14);
  }
  for (int k = 0; k < 40; ++k) s = dyn.step(s, 1.0, 0.0);
  EXPECT_NEAR(s.speed(), 0.8, 1e-12);
  // Reversing settles at -0.8 along the heading.
  CavState r = spawnState(Vec2(0, 0), 1.0, 0.0);
  for (int k = 0; k < 60; ++k) r = dyn.step(r, -1.0, 0.0);
  EXPECT_NEAR((r.velocity_world + 0.8 * Vec2(std::cos(1.0), std::sin(1.0))).norm(), 0.0, 1e-12);
}

TEST(CavDynamicsTest, DragVelocityIsNormClamped) {
  const CavDynamics dyn{CavDynamicsDef{}};
  // Reversing at 1 m/s, then full forward: dp/dt - 0.25 v = 1.25 m/s before the clamp.
  const CavState s = dyn.step(spawnState(Vec2(0, 0), 0.0, -1.0), 1.0, 0.0);
  EXPECT_NEAR(s.velocity_world.x(), 1.0, 1e-15);
  EXPECT_NEAR(s.pose.position_world.x(), 0.05, 1e-15);
}

TEST(CavDynamicsTest, DragPreservesCurvature) {
  const CavDynamics drag{CavDynamicsDef{}};
  const CavDynamics plain(noDrag());
  for (double delta : {0.2, 0.6108652381980153}) {
    CavState a = spawnState(Vec2(0, 0), 0.0, 0.0), b = a;
    for (int k = 0; k < 80; ++k) {
      a = drag.step(a, 1.0, delta);
      b = plain.step(b, 1.0, delta);
    }
    EXPECT_NEAR(a.yaw_rate, 0.8 * b.yaw_rate, 1e-12);
    EXPECT_NEAR(a.speed(), 0.8, 0.005);
    // v and w are filtered alike; the velocity lags the heading slightly, so curvature agrees to ~0.2%.
    EXPECT_NEAR((a.yaw_rate / a.speed()) / (b.yaw_rate / b.speed()), 1.0, 0.005) << delta;
  }
}

TEST(CavDynamicsTest, SpawnStateMovesAlongHeading) {
  const CavState s = spawnState(Vec2(1, 2), 0.5 * 3.14159265358979323846, 0.7);
  EXPECT_NEAR(s.velocity_world.x(), 0.0, 1e-15);
  EXPECT_NEAR(s.velocity_world.y(), 0.7, 1e-15);
  EXPECT_DOUBLE_EQ(s.yaw_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.steering, 0.0);
}

}  // namespace
}  // namespace xpmarl
