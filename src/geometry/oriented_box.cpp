#include "geometry/oriented_box.h"

namespace xpmarl {

std::array<Vec2, 4> OrientedBox::vertices() const {
  // One sin/cos pair for all four corners: this sits in the inner loop of collision checking.
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const Vec2 along = 0.5 * length * Vec2(c, s);
  const Vec2 across = 0.5 * width * Vec2(-s, c);
  return {center_world + along + across, center_world + along - across, center_world - along - across,
          center_world - along + across};
}

Vec2 OrientedBox::frontBumper() const {
  return center_world + 0.5 * length * Vec2(std::cos(yaw), std::sin(yaw));
}

}  // namespace xpmarl
