// 2-D vectors and planar frame helpers. Angles in radians, counter-clockwise positive.
// A yaw of 0 points along +x of the world frame.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace xpmarl {

using Vec2 = Eigen::Vector2d;

// v rotated counter-clockwise by angle.
inline Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// A world point in the frame of an observer at origin_world with heading yaw (SPEC §4.3):
// a rotation by -yaw of (point - origin). The yaw need not be wrapped.
inline Vec2 toEgo(const Vec2& point_world, const Vec2& origin_world, double yaw) {
  return rotate(point_world - origin_world, -yaw);
}

// angle mapped to (-pi, pi]. Non-finite input yields NaN.
inline double wrapAngle(double angle) {
  constexpr double kPi = 3.14159265358979323846;
  double r = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

}  // namespace xpmarl
