#include "env/path_tracker.h"

#include "core/error.h"
#include "geometry/intersection.h"

#include <algorithm>
#include <string>

namespace xpmarl {
namespace {

Polyline padded(const Polyline& line, int capacity) {
  std::vector<Vec2> pts = line.points();
  const std::size_t target = std::max<std::size_t>(static_cast<std::size_t>(capacity), pts.size() + 1);
  pts.resize(target, line.points().back());
  return Polyline(std::move(pts));
}

bool boxCrossesSegment(const OrientedBox& box, const std::array<Vec2, 2>& segment) {
  return boxCrossesPolyline(box, Polyline({segment[0], segment[1]}));
}

}  // namespace

PathTracker::PathTracker(const ReferencePath& path, int capacity)
    : n_points_(static_cast<int>(path.center_world.size())), is_loop_(path.is_loop) {
  const std::string who = "PathTracker for path '" + path.name + "': ";
  if (n_points_ < 2) throw Error(who + "the centre line needs at least 2 points");
  if (path.corridor.left_world.empty() || path.corridor.right_world.empty())
    throw Error(who + "the shared left and right bounds must not be empty");
  const std::vector<Vec2>& c = path.center_world.points();
  const Vec2 last = c.back();
  const Vec2 step = last - c[c.size() - 2];
  if (step.norm() <= 0.0) throw Error(who + "the last centre segment has zero length, nothing to extrapolate");

  const int cap = std::max(capacity, n_points_ + kBufferSlack);
  center_buffer_ = c;
  center_buffer_.reserve(static_cast<std::size_t>(cap));
  for (int k = 1; k <= kExtensionPoints; ++k) center_buffer_.push_back(last + k * step);
  center_buffer_.resize(static_cast<std::size_t>(cap), center_buffer_.back());

  center_ = IndexedPolyline(path.center_world);
  left_ = IndexedPolyline(path.corridor.left_world);
  right_ = IndexedPolyline(path.corridor.right_world);
  left_padded_ = padded(path.corridor.left_world, cap);
  right_padded_ = padded(path.corridor.right_world, cap);
  const Polyline& l = path.corridor.left_world;
  const Polyline& r = path.corridor.right_world;
  entry_ = {l.points().front(), r.points().front()};
  exit_ = {l.points().back(), r.points().back()};
}

PathClosest PathTracker::closest(const Vec2& p_world) const {
  // Every segment >= n-1 carries the distance of segment n-2 and loses the tie to it, so the argmin over the
  // buffer equals the argmin over the n centre points alone (closest also keeps the lowest segment).
  const ClosestPoint cp = center_.closest(p_world);
  return {cp.distance, static_cast<int>(cp.segment) + 1};
}

std::array<int, 3> PathTracker::shortTermIndices(int index) const {
  if (index < 0 || index >= n_points_)
    throw Error("PathTracker::shortTermIndices: index " + std::to_string(index) + " outside [0, " +
                std::to_string(n_points_) + ")");
  std::array<int, 3> out{};
  for (int k = 0; k < kShortTermPoints; ++k) {
    int i = index + kShortTermShift + kShortTermInterval * k;
    if (is_loop_ && i >= n_points_ - 1) i = (i + 1) % n_points_;
    out[static_cast<std::size_t>(k)] = i;
  }
  return out;
}

std::array<Vec2, 3> PathTracker::shortTermPoints(int index) const {
  const std::array<int, 3> idx = shortTermIndices(index);
  return {center_buffer_[static_cast<std::size_t>(idx[0])], center_buffer_[static_cast<std::size_t>(idx[1])],
          center_buffer_[static_cast<std::size_t>(idx[2])]};
}

BoundaryDistances PathTracker::boundaryDistances(const OrientedBox& box_world) const {
  BoundaryDistances d;
  d.left = boxDistanceToPolyline(box_world, left_);
  d.right = boxDistanceToPolyline(box_world, right_);
  d.min = std::min(d.left, d.right);
  return d;
}

bool PathTracker::crossesBoundary(const OrientedBox& box_world) const {
  return boxCrossesPolyline(box_world, left_padded_) || boxCrossesPolyline(box_world, right_padded_);
}

bool PathTracker::touchesEntry(const OrientedBox& box_world) const {
  return !is_loop_ && boxCrossesSegment(box_world, entry_);
}

bool PathTracker::touchesExit(const OrientedBox& box_world) const {
  return !is_loop_ && boxCrossesSegment(box_world, exit_);
}

}  // namespace xpmarl
