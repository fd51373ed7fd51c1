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

namespace {
// One polyline segment [a, b] against the box with corners v and bounds box_bounds.
bool boxCrossesSegment(const std::array<Vec2, 4>& v, const Aabb& box_bounds, const Vec2& a, const Vec2& b) {
  const Aabb seg_bounds{a.cwiseMin(b), a.cwiseMax(b)};
  if (!box_bounds.overlaps(seg_bounds)) return false;
  for (std::size_t e = 0; e < 4; ++e)
    if (segmentsIntersect(v[e], v[(e + 1) % 4], a, b)) return true;
  return false;
}
}  // namespace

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
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    if (boxCrossesSegment(v, box_bounds, pts[i], pts[i + 1])) return true;
  return false;
}

bool boxCrossesPolyline(const OrientedBox& box, const IndexedPolyline& line) {
  const std::vector<Vec2>& pts = line.polyline().points();
  if (pts.size() < 2) return boxCrossesPolyline(box, line.polyline());
  const std::array<Vec2, 4> v = box.vertices();
  const Aabb box_bounds = boundsOf(v);
  return line.anySegmentNear(box_bounds.lo, box_bounds.hi,
                             [&](std::size_t i) { return boxCrossesSegment(v, box_bounds, pts[i], pts[i + 1]); });
}

namespace {
// SPEC §4.4 idx 8/9 from the distances of the box's centre and its four corners, in that order.
std::array<Vec2, 5> boxQueryPoints(const OrientedBox& box) {
  const std::array<Vec2, 4> v = box.vertices();
  return {box.center_world, v[0], v[1], v[2], v[3]};
}

double boxDistanceFrom(const OrientedBox& box, const std::array<double, 5>& dist) {
  double d = dist[0] - 0.5 * box.width;
  for (std::size_t k = 1; k < dist.size(); ++k) d = std::min(d, dist[k]);
  return d;
}
}  // namespace

double boxDistanceToPolyline(const OrientedBox& box, const Polyline& line) {
  const std::array<Vec2, 5> q = boxQueryPoints(box);
  std::array<double, 5> dist;
  for (std::size_t k = 0; k < q.size(); ++k) dist[k] = line.distance(q[k]);
  return boxDistanceFrom(box, dist);
}

double boxDistanceToPolyline(const OrientedBox& box, const IndexedPolyline& line) {
  const std::array<Vec2, 5> q = boxQueryPoints(box);  // one joint query for the five points
  std::array<double, 5> dist;
  line.distances(q.data(), q.size(), dist.data());
  return boxDistanceFrom(box, dist);
}

}  // namespace xpmarl
