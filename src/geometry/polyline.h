// An open polyline in one frame (the caller's; usually world). Points are kept exactly as given;
// cumulative arc lengths are cached at construction. Arc length s is measured in metres from points()[0].
// Queries on an empty polyline throw Error; a single point is a degenerate polyline of length 0.
#pragma once

#include "geometry/vec2.h"

#include <cstddef>
#include <vector>

namespace xpmarl {

// Nearest point of a polyline to a query point: on segment `segment` (points[segment] -> points[segment+1]),
// at fraction t in [0,1] along it.
struct ClosestPoint {
  double distance;
  std::size_t segment;
  double t;
  Vec2 point;
};

class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Vec2> points);

  const std::vector<Vec2>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  // True if the last point coincides with the first (within 1e-9 m) and there are at least 3 points.
  bool isClosed() const;

  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  // Arc length at points()[i].
  double arcLengthAtVertex(std::size_t i) const { return cumulative_.at(i); }

  // Minimum over all segments of the clamped projection; ties go to the lowest segment index.
  ClosestPoint closest(const Vec2& p) const;
  double distance(const Vec2& p) const { return closest(p).distance; }
  double arcLength(const ClosestPoint& c) const;

  // Point at arc length s, s clamped to [0, length()].
  Vec2 pointAt(double s) const;
  // Yaw of the segment containing s (s clamped). At an interior vertex the following segment is used;
  // zero-length segments are skipped. A polyline of zero length has heading 0.
  double headingAt(double s) const;

  // Parallel curve at signed lateral distance, + = left of the travel direction. Same number of points;
  // interior vertices (and the join of a closed polyline) use miter joins, limited to 4 * |lateral| so that
  // near-reversals do not shoot out spikes.
  Polyline offset(double lateral) const;

  // Joins polylines in order; a first point within dedup_tol of the previous last point is dropped.
  static Polyline concatenate(const std::vector<Polyline>& parts, double dedup_tol = 1e-4);

 private:
  std::size_t segmentAt(double s) const;  // index of the segment holding s (requires size() >= 2)

  std::vector<Vec2> points_;
  std::vector<double> cumulative_;  // cumulative_[i] = arc length at points_[i]
};

}  // namespace xpmarl
