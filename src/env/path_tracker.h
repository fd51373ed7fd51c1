// One agent's path buffers as SigmaRL keeps them (SPEC §1.8): the long-term centre line followed by 6
// extrapolated points and padding, the shared left/right bounds padded by their last point, and the entry/exit
// segments. Queries answer the SPEC's closest-point, short-term-path, distance and crossing questions.
// World frame, metres. Built once per spawn; immutable afterwards.
#pragma once

#include "geometry/indexed_polyline.h"
#include "geometry/oriented_box.h"
#include "geometry/polyline.h"
#include "geometry/vec2.h"
#include "map/reference_path.h"

#include <array>
#include <vector>

namespace xpmarl {

// Result of PathTracker::closest: perpendicular distance (m) to the centre line and the SPEC's "nearest point is
// always ahead" index s + 1, where s is the argmin segment. index is in [1, numPoints() - 1].
struct PathClosest {
  double distance = 0.0;
  int index = 0;
};

// SPEC §4.4 idx 8/9: min over {CG distance - W/2, the 4 vertex distances}, per shared bound; `min` is the
// minimum of all ten values, the d_b of the near-boundary reward (SPEC §5).
struct BoundaryDistances {
  double left = 0.0;
  double right = 0.0;
  double min = 0.0;
};

class PathTracker {
 public:
  static constexpr int kShortTermPoints = 3;    // n_short
  static constexpr int kShortTermInterval = 2;  // sample interval
  static constexpr int kShortTermShift = 1;     // first point at (s + 1) + shift
  static constexpr int kExtensionPoints = kShortTermPoints * kShortTermInterval;  // 6
  static constexpr int kBufferSlack = kExtensionPoints + 2;                       // capacity = max points + 8

  // capacity: buffer size in points; SigmaRL sizes it max(points of the active path set) + 8. Values below
  // numPoints() + 8 are raised to that. Throws Error for a centre line with fewer than 2 points, a zero-length
  // last segment (no extrapolation direction) or empty bounds.
  explicit PathTracker(const ReferencePath& path, int capacity = 0);

  int numPoints() const { return n_points_; }  // n_points_long_term: centre points (loops incl. the closing dup)
  bool isLoop() const { return is_loop_; }
  int capacity() const { return static_cast<int>(center_buffer_.size()); }

  // numPoints() centre points, then point k = last + k * (last - second_to_last) for k = 1..6, then the 6th
  // extrapolated point repeated up to capacity(). Loops are extended too, as in the reference, but the loop wrap
  // rule never reads the extension.
  const std::vector<Vec2>& centerBuffer() const { return center_buffer_; }
  // Shared bounds, each padded to capacity() by repeating its last point (at least one padding point).
  const Polyline& leftBoundary() const { return left_padded_; }
  const Polyline& rightBoundary() const { return right_padded_; }
  // [shared-left[0], shared-right[0]] and [shared-left[last], shared-right[last]].
  const std::array<Vec2, 2>& entrySegment() const { return entry_; }
  const std::array<Vec2, 2>& exitSegment() const { return exit_; }

  // Clamped perpendicular distance to every buffer segment; segments >= numPoints() - 1 take the distance of
  // segment numPoints() - 2, so extension and padding never win; argmin s with ties to the lowest s.
  PathClosest closest(const Vec2& p_world) const;
  // Buffer indices (s+1)+1, +3, +5 for index = s+1. Loops: any index >= n-1 becomes (index+1) mod n, skipping
  // the duplicated closing point. Open paths read into the extension. Throws Error unless 0 <= index < n.
  std::array<int, 3> shortTermIndices(int index) const;
  std::array<Vec2, 3> shortTermPoints(int index) const;

  double distanceToCenterLine(const Vec2& p_world) const { return closest(p_world).distance; }
  BoundaryDistances boundaryDistances(const OrientedBox& box_world) const;

  // SPEC §6.1: the box crosses its shared left or right bound (whole padded polylines).
  bool crossesBoundary(const OrientedBox& box_world) const;
  // SPEC §6.1 entry/exit contact. Always false on a loop: the reference checks these only when no path in the
  // env is a loop, and CPM envs never mix loops with open paths.
  bool touchesEntry(const OrientedBox& box_world) const;
  bool touchesExit(const OrientedBox& box_world) const;

 private:
  int n_points_ = 0;
  bool is_loop_ = false;
  std::vector<Vec2> center_buffer_;
  IndexedPolyline center_;      // the numPoints() centre points only (what closest() can ever return)
  IndexedPolyline left_, right_;  // unpadded shared bounds: padding adds only zero-length segments at the last point
  Polyline left_padded_, right_padded_;
  std::array<Vec2, 2> entry_, exit_;
};

}  // namespace xpmarl
