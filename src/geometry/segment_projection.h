#pragma once
// The nearest point of segment a-b to q, as the one piece of arithmetic that Polyline::closest and
// IndexedPolyline::closest share (they must agree bit for bit): t in [0, 1] along the segment (0 for a
// degenerate one) and the squared distance from q to a + t (b - a).
#include <algorithm>

#include "geometry/vec2.h"

namespace xpmarl {

struct SegmentProjection {
  double t = 0.0, distance2 = 0.0;
};

inline SegmentProjection projectOntoSegment(const Vec2& a, const Vec2& b, const Vec2& q) {
  const double ax = a.x(), ay = a.y();
  const double dx = b.x() - ax, dy = b.y() - ay;
  const double px = q.x() - ax, py = q.y() - ay;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
  const double ex = px - t * dx, ey = py - t * dy;
  return {t, ex * ex + ey * ey};
}

}  // namespace xpmarl
