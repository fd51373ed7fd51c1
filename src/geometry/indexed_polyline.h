#pragma once
// A polyline with a uniform grid over its segments, for nearest-point queries that are exactly
// Polyline::closest (same segment, same t, same distance, ties to the lowest segment) but look only at the
// segments near the query point: several queries per agent and step run on paths of ~180 points
// (docs/BENCHMARKS.md). Immutable; copies are independent values.
#include <algorithm>
#include <cmath>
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
  // out[k] = distance(q[k]) bit for bit, for n <= kMaxJointPoints points near each other (an agent's box: its
  // centre and corners): one walk over the grid around q[0] serves them all. Throws Error for a larger n.
  static constexpr std::size_t kMaxJointPoints = 8;
  void distances(const Vec2* q, std::size_t n, double* out) const;
  // Calls visit(i) for segments i until it returns true, and says whether it did: every segment whose bounding
  // box meets the box [lo, hi] is among them (some segments come more than once, in no particular order).
  template <typename Visit>
  bool anySegmentNear(const Vec2& lo, const Vec2& hi, Visit visit) const;

 private:
  struct Nearest {
    std::size_t segment = 0;
    double t = 0.0, d2 = 0.0;
  };
  // The argmin segment of every q[k] (ties to the lowest segment), from rings of cells around q[0]'s cell; only
  // for an indexed line (cell_start_ not empty).
  void nearest(const Vec2* q, std::size_t n, Nearest* out) const;
  Vec2 pointOf(const Nearest& b) const;

  Polyline line_;
  double cell_ = 0.2;
  Vec2 origin_ = Vec2::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR: segments of cell (x, y) are cell_segments_[start[k], start[k+1])
  std::vector<std::uint32_t> cell_segments_;
};

template <typename Visit>
bool IndexedPolyline::anySegmentNear(const Vec2& lo, const Vec2& hi, Visit visit) const {
  const std::size_t segments = line_.size() < 2 ? 0 : line_.size() - 1;
  if (cell_start_.empty() || !lo.allFinite() || !hi.allFinite()) {
    for (std::size_t i = 0; i < segments; ++i)
      if (visit(i)) return true;
    return false;
  }
  // The cells a segment is filed under cover its bounding box (the constructor's floor of (corner - origin) /
  // cell), so a segment whose box meets [lo, hi] is filed under a cell of [lo, hi]'s range.
  auto cellOf = [&](double v, double o, int n) { return std::clamp(static_cast<int>(std::floor((v - o) / cell_)), 0, n - 1); };
  const int x0 = cellOf(lo.x(), origin_.x(), nx_), x1 = cellOf(hi.x(), origin_.x(), nx_);
  const int y0 = cellOf(lo.y(), origin_.y(), ny_), y1 = cellOf(hi.y(), origin_.y(), ny_);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
      for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s)
        if (visit(static_cast<std::size_t>(cell_segments_[s]))) return true;
    }
  return false;
}

}  // namespace xpmarl
