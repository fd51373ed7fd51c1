#include "geometry/indexed_polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "geometry/segment_projection.h"

namespace xpmarl {
namespace {

constexpr std::size_t kBruteForceBelow = 16;  // segments: a scan is cheaper than the grid

}  // namespace

IndexedPolyline::IndexedPolyline(Polyline line, double cell) : line_(std::move(line)), cell_(cell) {
  if (!(cell > 0.0)) throw Error("IndexedPolyline: the cell size must be > 0");
  const std::vector<Vec2>& p = line_.points();
  if (p.size() < kBruteForceBelow + 1) return;
  Vec2 lo = p[0], hi = p[0];
  for (const Vec2& q : p) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  origin_ = lo;
  nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) / cell_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) / cell_)) + 1;
  auto cellRange = [&](std::size_t i, int& x0, int& x1, int& y0, int& y1) {
    const Vec2 a = p[i].cwiseMin(p[i + 1]) - origin_, b = p[i].cwiseMax(p[i + 1]) - origin_;
    x0 = std::clamp(static_cast<int>(std::floor(a.x() / cell_)), 0, nx_ - 1);
    x1 = std::clamp(static_cast<int>(std::floor(b.x() / cell_)), 0, nx_ - 1);
    y0 = std::clamp(static_cast<int>(std::floor(a.y() / cell_)), 0, ny_ - 1);
    y1 = std::clamp(static_cast<int>(std::floor(b.y() / cell_)), 0, ny_ - 1);
  };
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  int x0, x1, y0, y1;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    cellRange(i, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++count[static_cast<std::size_t>(y) * nx_ + x + 1];
  }
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  cell_start_ = count;
  cell_segments_.resize(count.back());
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    cellRange(i, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cell_segments_[count[static_cast<std::size_t>(y) * nx_ + x]++] = static_cast<std::uint32_t>(i);
  }
}

ClosestPoint IndexedPolyline::closest(const Vec2& q) const {
  if (cell_start_.empty()) return line_.closest(q);
  const std::vector<Vec2>& p = line_.points();
  std::size_t best_i = 0;
  double best_t = 0.0, best_d2 = std::numeric_limits<double>::infinity();
  // The same arithmetic as Polyline::closest, segment by segment; equal distances go to the lower segment.
  auto consider = [&](std::size_t i) {
    const SegmentProjection s = projectOntoSegment(p[i], p[i + 1], q);
    if (s.distance2 < best_d2 || (s.distance2 == best_d2 && i < best_i)) {
      best_d2 = s.distance2;
      best_i = i;
      best_t = s.t;
    }
  };
  const Vec2 r = q - origin_;
  const int cx = static_cast<int>(std::floor(r.x() / cell_)), cy = static_cast<int>(std::floor(r.y() / cell_));
  for (int ring = 0;; ++ring) {
    const int x0 = cx - ring, x1 = cx + ring, y0 = cy - ring, y1 = cy + ring;
    for (int y = std::max(y0, 0); y <= std::min(y1, ny_ - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, nx_ - 1); ++x) {
        if (y != y0 && y != y1 && x != x0 && x != x1) continue;  // inside: done in an earlier ring
        const std::size_t k = static_cast<std::size_t>(y) * nx_ + x;
        for (std::uint32_t s = cell_start_[k]; s < cell_start_[k + 1]; ++s) consider(cell_segments_[s]);
      }
    // Every segment not looked at lies outside the block of cells [x0, x1] x [y0, y1]: at least `reach` away.
    const double reach = std::min({r.x() - x0 * cell_, (x1 + 1) * cell_ - r.x(), r.y() - y0 * cell_,
                                   (y1 + 1) * cell_ - r.y()});
    const bool covers_grid = x0 <= 0 && y0 <= 0 && x1 >= nx_ - 1 && y1 >= ny_ - 1;
    if (covers_grid || best_d2 < reach * reach) break;
  }
  const Vec2 c = p[best_i] + best_t * (p[best_i + 1] - p[best_i]);
  return {(q - c).norm(), best_i, best_t, c};
}

}  // namespace xpmarl
