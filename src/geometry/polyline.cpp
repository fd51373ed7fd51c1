#include "geometry/polyline.h"

#include "core/error.h"
#include "geometry/segment_projection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace xpmarl {
namespace {

constexpr double kClosedTol = 1e-9;
constexpr double kMaxMiterRatio = 4.0;

Vec2 leftNormal(const Vec2& d) { return Vec2(-d.y(), d.x()); }

}  // namespace

Polyline::Polyline(std::vector<Vec2> points) : points_(std::move(points)) {
  cumulative_.reserve(points_.size());
  double s = 0.0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (i > 0) s += (points_[i] - points_[i - 1]).norm();
    cumulative_.push_back(s);
  }
}

bool Polyline::isClosed() const {
  return points_.size() >= 3 && (points_.front() - points_.back()).norm() <= kClosedTol;
}

ClosestPoint Polyline::closest(const Vec2& p) const {
  if (points_.empty()) throw Error("Polyline::closest on an empty polyline");
  if (points_.size() == 1) return {(p - points_[0]).norm(), 0, 0.0, points_[0]};
  // Hot path (several calls per agent and step): squared distances, one square root at the end.
  std::size_t best_i = 0;
  double best_t = 0.0, best_d2 = std::numeric_limits<double>::infinity();
  const std::size_t segments = points_.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const SegmentProjection s = projectOntoSegment(points_[i], points_[i + 1], p);
    if (s.distance2 < best_d2) {  // strict: ties keep the lowest segment
      best_d2 = s.distance2;
      best_i = i;
      best_t = s.t;
    }
  }
  const Vec2 q = points_[best_i] + best_t * (points_[best_i + 1] - points_[best_i]);
  return {(p - q).norm(), best_i, best_t, q};
}

double Polyline::arcLength(const ClosestPoint& c) const {
  if (points_.empty()) throw Error("Polyline::arcLength on an empty polyline");
  if (c.segment + 1 >= points_.size()) return cumulative_.back();
  const double seg_len = cumulative_[c.segment + 1] - cumulative_[c.segment];
  return cumulative_[c.segment] + c.t * seg_len;
}

std::size_t Polyline::segmentAt(double s) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  std::size_t i = it == cumulative_.begin() ? 0 : static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  i = std::min(i, points_.size() - 2);
  // At the very end the last segment may be degenerate: step back to one with a direction.
  while (i > 0 && cumulative_[i + 1] - cumulative_[i] <= 0.0) --i;
  return i;
}

Vec2 Polyline::pointAt(double s) const {
  if (points_.empty()) throw Error("Polyline::pointAt on an empty polyline");
  if (points_.size() == 1) return points_[0];
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segmentAt(s);
  const double seg_len = cumulative_[i + 1] - cumulative_[i];
  if (seg_len <= 0.0) return points_[i];
  const double t = std::clamp((s - cumulative_[i]) / seg_len, 0.0, 1.0);
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

double Polyline::headingAt(double s) const {
  if (points_.empty()) throw Error("Polyline::headingAt on an empty polyline");
  if (points_.size() == 1 || length() <= 0.0) return 0.0;
  std::size_t i = segmentAt(std::clamp(s, 0.0, length()));
  // A degenerate segment at the start or middle: use the next one that has a direction.
  while (i + 2 < points_.size() && cumulative_[i + 1] - cumulative_[i] <= 0.0) ++i;
  const Vec2 d = points_[i + 1] - points_[i];
  return std::atan2(d.y(), d.x());
}

Polyline Polyline::offset(double lateral) const {
  if (points_.size() < 2 || length() <= 0.0) throw Error("Polyline::offset needs a polyline of non-zero length");
  const std::size_t n = points_.size();
  // Unit left normal per segment; a degenerate segment borrows its neighbour's normal.
  std::vector<Vec2> normals(n - 1, Vec2::Zero());
  std::vector<bool> valid(n - 1, false);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2 d = points_[i + 1] - points_[i];
    if (d.norm() > 0.0) {
      normals[i] = leftNormal(d.normalized());
      valid[i] = true;
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (!valid[i] && valid[i - 1]) { normals[i] = normals[i - 1]; valid[i] = true; }
  for (std::size_t i = n - 1; i-- > 0;)
    if (!valid[i] && i + 1 < n - 1 && valid[i + 1]) { normals[i] = normals[i + 1]; valid[i] = true; }

  auto miter = [lateral](const Vec2& n_in, const Vec2& n_out) -> Vec2 {
    const Vec2 sum = n_in + n_out;
    if (sum.norm() < 1e-12) return lateral * n_in;  // full reversal: no meaningful miter
    const Vec2 m = sum.normalized();
    const double ratio = std::min(1.0 / m.dot(n_in), kMaxMiterRatio);
    return lateral * ratio * m;
  };

  const bool closed = isClosed();
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 shift;
    if (i == 0 || i == n - 1) {
      shift = closed ? miter(normals[n - 2], normals[0]) : lateral * normals[i == 0 ? 0 : n - 2];
    } else {
      shift = miter(normals[i - 1], normals[i]);
    }
    out[i] = points_[i] + shift;
  }
  return Polyline(std::move(out));
}

Polyline Polyline::concatenate(const std::vector<Polyline>& parts, double dedup_tol) {
  std::vector<Vec2> out;
  for (const Polyline& part : parts) {
    for (std::size_t i = 0; i < part.size(); ++i) {
      if (i == 0 && !out.empty() && (part.points_[0] - out.back()).norm() <= dedup_tol) continue;
      out.push_back(part.points_[i]);
    }
  }
  return Polyline(std::move(out));
}

}  // namespace xpmarl
