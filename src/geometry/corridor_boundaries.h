// The two bounds of the drivable corridor of one agent's path (SPEC §1.4 "shared" bounds), world frame.
// Left/right are relative to the travel direction along the path.
#pragma once

#include "geometry/polyline.h"

namespace xpmarl {

struct CorridorBoundaries {
  Polyline left_world;
  Polyline right_world;
};

}  // namespace xpmarl
