// The two bounds of the drivable corridor of one agent's path (SPEC §1.4 "shared" bounds), world frame.
// Left/right are relative to the travel direction along the path.
#pragma once

#include "geometry/indexed_polyline.h"
#include "geometry/polyline.h"

namespace xpmarl {

struct CorridorBoundaries {
  Polyline left_world;
  Polyline right_world;
};

// The same two bounds, each with its grid, for the crossing test of every step (built once per path).
struct IndexedCorridor {
  IndexedCorridor() = default;
  explicit IndexedCorridor(const CorridorBoundaries& c) : left(c.left_world), right(c.right_world) {}
  IndexedPolyline left, right;
};

}  // namespace xpmarl
