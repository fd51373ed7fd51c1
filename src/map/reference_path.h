#pragma once
// A vehicle's long-term path through the network, built from a route: the lane centre lines it follows
// (ordinary and junction-internal, in order), the shared left/right bounds of the corridors it passes
// (SPEC §1.4/§1.5), and which lane each stretch belongs to (for placing the vehicle in SUMO).
// World frame, metres. A loop path repeats its first centre point at the end (SPEC §1.5 is_loop).
#include <string>
#include <vector>

#include "geometry/corridor_boundaries.h"
#include "geometry/polyline.h"

namespace xpmarl {

struct PathLaneSpan {
  int lane = -1;        // index into RoadMap::lanes()
  int edge = -1;        // index into ReferencePath::edges of the lane's edge (internal lanes: the edge before)
  double s_begin = 0;   // arc length range on center_world
  double s_end = 0;
};

struct ReferencePath {
  std::string name;
  std::vector<std::string> edges;  // the route's ordinary edges, one lap for a loop
  bool is_loop = false;
  Polyline center_world;
  CorridorBoundaries corridor;  // shared left/right bounds along the path
  std::vector<PathLaneSpan> spans;

  // The span holding arc length s (clamped to the path).
  const PathLaneSpan& spanAt(double s) const;
};

}  // namespace xpmarl
