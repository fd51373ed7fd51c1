#pragma once
// One lane of a loaded SUMO network as the road map needs it: id, edge, centre-line shape (world frame),
// width, and its outgoing links. Internal (junction) lanes have ids starting with ':'.
#include <string>
#include <vector>

#include "geometry/vec2.h"

namespace xpmarl {

struct LaneLink {
  std::string to_lane;   // the approached ordinary lane
  std::string via_lane;  // the first junction-internal lane in between ("" if none)
};

struct LaneData {
  std::string id;
  std::string edge_id;
  std::vector<Vec2> shape_world;
  double width = 0;
  double length = 0;
  bool internal = false;
  std::vector<LaneLink> links;
};

}  // namespace xpmarl
