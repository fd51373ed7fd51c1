// A rectangle in the world frame: centre, yaw (heading of the +length axis), full length and width in metres.
#pragma once

#include "geometry/vec2.h"

#include <array>
#include <cmath>

namespace xpmarl {

struct OrientedBox {
  Vec2 center_world{0.0, 0.0};
  double yaw = 0.0;
  double length = 0.0;
  double width = 0.0;

  // Corners in the world frame, in SPEC §2.1 order relative to the centre in the body frame:
  // (+L/2,+W/2), (+L/2,-W/2), (-L/2,-W/2), (-L/2,+W/2) -- front-left, front-right, rear-right, rear-left.
  std::array<Vec2, 4> vertices() const;
  // Middle of the front edge: centre + L/2 along the heading.
  Vec2 frontBumper() const;
  // Radius of the circle around the centre that contains the box (half the diagonal).
  double boundingRadius() const { return 0.5 * std::hypot(length, width); }
};

}  // namespace xpmarl
