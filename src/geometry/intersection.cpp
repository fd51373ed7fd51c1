#include "geometry/intersection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace xpmarl {
namespace {

// Sign of the cross product (b - a) x (c - a): +1 left turn, -1 right turn, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double cross = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return (cross > 0.0) - (cross < 0.0);
}

// For collinear a, b, p: p lies within the bounding box of [a, b].
bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
         p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
}

struct Interval {
  double lo, hi;
};

Interval project(const std::array<Vec2, 4>& vertices, const Vec2& axis) {
  Interval r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& v : vertices) {
    const double p = v.dot(axis);
    r.lo = std::min(r.lo, p);
    r.hi = std::max(r.hi, p);
  }
  return r;
}

struct Aabb {
  Vec2 lo, hi;
  bool overlaps(const Aabb& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};

Aabb boundsOf(const std::array<Vec2, 4>& vertices) {
  Aabb b{vertices[0], vertices[0]};
  for (const Vec2& v : vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

}  // namespace

bool segmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const int o1 = orientation(a0, a1, b0);
  const int o2 = orientation(a0, a1, b1);
  const int o3 = orientation(b0, b1, a0);
  const int o4 = orientation(b0, b1, a1);
  if (o1 != o2 && o3 != o4) return true;
  // Collinear cases (also covers degenerate point segments).
  if (o1 == 0 && onSegment(a0, a1, b0)) return true;
  if (o2 == 0 && onSegment(a0, a1, b1)) return true;
  if (o3 == 0 && onSegment(b0, b1, a0)) return true;
  if (o4 == 0 && onSegment(b0, b1, a1)) return true;
  return false;
}

bool boxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const std::array<Vec2, 4> va = a.vertices();
  const std::array<Vec2, 4> vb = b.vertices();
  const std::array<Vec2, 4> axes{Vec2(std::cos(a.yaw), std::sin(a.yaw)), Vec2(-std::sin(a.yaw), std::cos(a.yaw)),
                                 Vec2(std::cos(b.yaw), std::sin(b.yaw)), Vec2(-std::sin(b.yaw), std::cos(b.yaw))};
  for (const Vec2& axis : axes) {
    const Interval pa = project(va, axis);
    const Interval pb = project(vb, axis);
    if (pa.hi < pb.lo || pb.hi < pa.lo) return false;  // a separating axis exists
  }
  return true;
}

bool boxCrossesPolyline(const OrientedBox& box, const Polyline& line) {
  if (line.empty()) return false;
  const std::array<Vec2, 4> v = box.vertices();
  const Aabb box_bounds = boundsOf(v);
  const std::vector<Vec2>& pts = line.points();
  if (pts.size() == 1) {
    for (std::size_t e = 0; e < 4; ++e)
      if (segmentsIntersect(v[e], v[(e + 1) % 4], pts[0], pts[0])) return true;
    return false;
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Aabb seg_bounds{pts[i].cwiseMin(pts[i + 1]), pts[i].cwiseMax(pts[i + 1])};
    if (!box_bounds.overlaps(seg_bounds)) continue;
    for (std::size_t e = 0; e < 4; ++e)
      if (segmentsIntersect(v[e], v[(e + 1) % 4], pts[i], pts[i + 1])) return true;
  }
  return false;
}

namespace {
template <typename Line>
double boxDistance(const OrientedBox& box, const Line& line) {
  double d = line.distance(box.center_world) - 0.5 * box.width;
  for (const Vec2& v : box.vertices()) d = std::min(d, line.distance(v));
  return d;
}
}  // namespace

double boxDistanceToPolyline(const OrientedBox& box, const Polyline& line) { return boxDistance(box, line); }
double boxDistanceToPolyline(const OrientedBox& box, const IndexedPolyline& line) { return boxDistance(box, line); }

}  // namespace xpmarl
