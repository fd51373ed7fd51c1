#pragma once
// The road network as the environment sees it, built from whatever SUMO network is loaded: lane centre
// lines and widths, links, drivable corridors, and reference paths for routes.
// A corridor is a set of side-by-side lanes one may drive across (SPEC §1.4 "road groups"): the lanes of
// edges that share the edge parameter "xpmarl.road_group", otherwise the lanes of one edge; for
// junction-internal lanes, the connections that lead from one corridor to the same other corridor. A
// connection is one unit however many internal lanes SUMO split it into: its lanes share its whole bounds.
// A lane's shared left (right) bound is the left (right) edge of the leftmost (rightmost) lane of its corridor.
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/polyline.h"
#include "map/lane_data.h"
#include "map/reference_path.h"

namespace xpmarl {

struct MapLane {
  std::string id;
  std::string edge_id;
  int index_on_edge = 0;
  Polyline center_world;
  double width = 0;
  bool internal = false;
  std::vector<LaneLink> links;
  int corridor = -1;
};

struct RoadCorridor {
  std::vector<int> lanes_left_to_right;  // indices into RoadMap::lanes()
};

class RoadMap {
 public:
  // road_group_of_edge returns an edge's "xpmarl.road_group" parameter, or "" where it has none.
  static RoadMap build(std::vector<LaneData> lanes,
                       const std::function<std::string(const std::string& edge_id)>& road_group_of_edge);

  const std::vector<MapLane>& lanes() const { return lanes_; }
  const std::vector<RoadCorridor>& corridors() const { return corridors_; }
  int laneIndex(const std::string& lane_id) const;  // throws Error for an unknown lane
  const MapLane& lane(const std::string& lane_id) const { return lanes_[laneIndex(lane_id)]; }
  const Polyline& leftBoundary(int lane) const { return left_bounds_.at(lane); }
  const Polyline& rightBoundary(int lane) const { return right_bounds_.at(lane); }

  // The path along a route's edges (internal lanes in between included); a route whose last lane links
  // back to its first lane, or whose last edge repeats its first, is a loop. Centre-line segments longer than
  // 0.2 m are split evenly so that reference points keep lanelet-like spacing. Throws Error naming the route if consecutive edges are not linked.
  ReferencePath referencePath(const std::string& name, const std::vector<std::string>& route_edges) const;

 private:
  std::vector<int> internalChain(const std::string& via_lane) const;
  std::vector<MapLane> lanes_;
  std::vector<RoadCorridor> corridors_;
  std::vector<Polyline> left_bounds_;
  std::vector<Polyline> right_bounds_;
  std::unordered_map<std::string, int> index_;
  std::unordered_map<std::string, std::vector<int>> lanes_of_edge_;
};

}  // namespace xpmarl
