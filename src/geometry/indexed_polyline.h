#pragma once
// A polyline with a uniform grid over its segments, for nearest-point queries that are exactly
// Polyline::closest (same segment, same t, same distance, ties to the lowest segment) but look only at the
// segments near the query point: several queries per agent and step run on paths of ~180 points
// (docs/BENCHMARKS.md). Immutable; copies are independent values.
#include <cstdint>
#include <vector>

#include "geometry/polyline.h"

namespace xpmarl {

class IndexedPolyline {
 public:
  IndexedPolyline() = default;
  // cell: grid cell size in metres (> 0).
  explicit IndexedPolyline(Polyline line, double cell = 0.2);

  const Polyline& polyline() const { return line_; }
  // Polyline::closest(p), bit for bit.
  ClosestPoint closest(const Vec2& p) const;
  double distance(const Vec2& p) const { return closest(p).distance; }

 private:
  Polyline line_;
  double cell_ = 0.2;
  Vec2 origin_ = Vec2::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR: segments of cell (x, y) are cell_segments_[start[k], start[k+1])
  std::vector<std::uint32_t> cell_segments_;
};

}  // namespace xpmarl
