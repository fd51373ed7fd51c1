#include "map/road_map.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace xpmarl {
namespace {

int laneIndexOnEdge(const std::string& lane_id) {
  std::size_t u = lane_id.rfind('_');
  if (u == std::string::npos) return 0;
  try {
    return std::stoi(lane_id.substr(u + 1));
  } catch (const std::exception&) {
    return 0;
  }
}

// Mean signed lateral offset of `other`'s points from `reference` (+ = left of its direction).
double meanLateralOffset(const Polyline& reference, const Polyline& other) {
  if (reference.size() < 2 || other.empty()) return 0;
  double sum = 0;
  for (const Vec2& p : other.points()) {
    ClosestPoint c = reference.closest(p);
    const Vec2& a = reference.points()[c.segment];
    const Vec2& b = reference.points()[c.segment + 1];
    Vec2 d = b - a;
    Vec2 r = p - a;
    double side = d.x() * r.y() - d.y() * r.x();
    sum += side >= 0 ? c.distance : -c.distance;
  }
  return sum / static_cast<double>(other.size());
}

// Reference points are taken every 2nd centre-line point (SPEC §1.8), which assumes lanelet-like spacing
// (CPM: 0.08 m median, 0.19 m max). Longer segments, as in generated SUMO networks, are split evenly.
constexpr double kMaxPointSpacing = 0.2;
constexpr double kMinLaneLength = 1e-3;
constexpr double kDedupTolerance = 1e-4;  // SPEC §1.5

Polyline subdivided(const Polyline& line, double max_spacing) {
  const auto& p = line.points();
  if (p.size() < 2) return line;
  std::vector<Vec2> out{p.front()};
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double len = (p[i] - p[i - 1]).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / max_spacing - 1e-9)));
    for (int k = 1; k <= pieces; ++k) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * (double(k) / pieces));
  }
  return Polyline(std::move(out));
}

}  // namespace

RoadMap RoadMap::build(std::vector<LaneData> lanes,
                       const std::function<std::string(const std::string&)>& road_group_of_edge) {
  std::sort(lanes.begin(), lanes.end(), [](const LaneData& a, const LaneData& b) { return a.id < b.id; });
  RoadMap map;
  for (LaneData& d : lanes) {
    if (d.shape_world.size() < 2) throw Error("SUMO lane '" + d.id + "' has fewer than 2 shape points");
    MapLane lane;
    lane.id = d.id;
    lane.edge_id = d.edge_id;
    lane.index_on_edge = laneIndexOnEdge(d.id);
    lane.center_world = Polyline(std::move(d.shape_world));
    lane.width = d.width;
    lane.internal = d.internal;
    lane.links = std::move(d.links);
    map.index_.emplace(lane.id, static_cast<int>(map.lanes_.size()));
    map.lanes_of_edge_[lane.edge_id].push_back(static_cast<int>(map.lanes_.size()));
    map.lanes_.push_back(std::move(lane));
  }
  for (auto& [edge, ids] : map.lanes_of_edge_)
    std::sort(ids.begin(), ids.end(), [&](int a, int b) {
      return map.lanes_[a].index_on_edge < map.lanes_[b].index_on_edge;
    });

  // Corridor keys: ordinary lanes by road group (or edge); the internal lanes of a connection by (from
  // corridor, to corridor). A connection is one unit however many internal lanes SUMO split it into (netconvert
  // splits long left turns at an internal junction): its lanes share the bounds of the whole connection.
  std::vector<std::string> key(map.lanes_.size());
  std::vector<int> connection_of(map.lanes_.size(), -1);
  std::vector<std::vector<int>> connections;
  std::map<std::string, std::string> group_of_edge;
  for (std::size_t i = 0; i < map.lanes_.size(); ++i) {
    const MapLane& lane = map.lanes_[i];
    if (lane.internal) continue;
    auto it = group_of_edge.find(lane.edge_id);
    if (it == group_of_edge.end()) it = group_of_edge.emplace(lane.edge_id, road_group_of_edge(lane.edge_id)).first;
    key[i] = it->second.empty() ? "edge:" + lane.edge_id : "group:" + it->second;
  }
  for (std::size_t i = 0; i < map.lanes_.size(); ++i) {
    const MapLane& lane = map.lanes_[i];
    if (lane.internal) continue;
    for (const LaneLink& link : lane.links) {
      if (link.via_lane.empty()) continue;
      auto to = map.index_.find(link.to_lane);
      if (to == map.index_.end()) continue;
      std::vector<int> chain;
      for (int l : map.internalChain(link.via_lane))
        if (key[l].empty()) chain.push_back(l);
      if (chain.empty()) continue;
      for (int l : chain) {
        key[l] = key[i] + ">" + key[to->second];
        connection_of[l] = static_cast<int>(connections.size());
      }
      connections.push_back(std::move(chain));
    }
  }
  // The units a corridor is made of: an ordinary lane, or a whole connection, with its joined centre line.
  struct Unit {
    std::vector<int> lanes;
    Polyline center;
    double width = 0;
  };
  std::vector<std::vector<Unit>> units;
  std::map<std::string, int> corridor_of_key;
  for (std::size_t i = 0; i < map.lanes_.size(); ++i) {
    const int c = connection_of[i];
    if (c >= 0 && connections[c].front() != static_cast<int>(i)) continue;  // listed with its connection
    const std::string k = key[i].empty() ? "lane:" + map.lanes_[i].id : key[i];
    auto [it, fresh] = corridor_of_key.emplace(k, static_cast<int>(units.size()));
    if (fresh) units.emplace_back();
    Unit u;
    u.lanes = c >= 0 ? connections[c] : std::vector<int>{static_cast<int>(i)};
    std::vector<Polyline> parts;
    for (int l : u.lanes) parts.push_back(map.lanes_[l].center_world);
    u.center = Polyline::concatenate(parts, kDedupTolerance);
    u.width = map.lanes_[i].width;
    units[it->second].push_back(std::move(u));
  }
  map.left_bounds_.resize(map.lanes_.size());
  map.right_bounds_.resize(map.lanes_.size());
  map.corridors_.resize(units.size());
  for (std::size_t c = 0; c < units.size(); ++c) {
    std::vector<Unit>& us = units[c];
    const Polyline ref = us.front().center;
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < us.size(); ++k) order.push_back({-meanLateralOffset(ref, us[k].center), k});
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const Unit& leftmost = us[order.front().second];
    const Unit& rightmost = us[order.back().second];
    // A zero-length unit (SUMO makes some at straight joints) has its bounds on its single point.
    auto side = [](const Unit& u, double lateral) {
      return u.center.length() > 1e-9 ? u.center.offset(lateral) : u.center;
    };
    const Polyline left = side(leftmost, leftmost.width / 2);
    const Polyline right = side(rightmost, -rightmost.width / 2);
    for (const auto& [offset, k] : order)
      for (int l : us[k].lanes) {
        map.corridors_[c].lanes_left_to_right.push_back(l);
        map.lanes_[l].corridor = static_cast<int>(c);
        map.left_bounds_[l] = left;
        map.right_bounds_[l] = right;
      }
  }
  return map;
}

int RoadMap::laneIndex(const std::string& lane_id) const {
  auto it = index_.find(lane_id);
  if (it == index_.end()) throw Error("unknown SUMO lane '" + lane_id + "'");
  return it->second;
}

std::vector<int> RoadMap::internalChain(const std::string& via_lane) const {
  std::vector<int> chain;
  std::string current = via_lane;
  while (!current.empty()) {
    auto it = index_.find(current);
    if (it == index_.end() || !lanes_[it->second].internal) break;
    if (std::find(chain.begin(), chain.end(), it->second) != chain.end()) break;
    chain.push_back(it->second);
    const MapLane& lane = lanes_[it->second];
    if (lane.links.empty()) break;
    current = lane.links.front().via_lane.empty() ? lane.links.front().to_lane : lane.links.front().via_lane;
  }
  return chain;
}

ReferencePath RoadMap::referencePath(const std::string& name, const std::vector<std::string>& edges_in) const {
  if (edges_in.empty()) throw Error("route '" + name + "' has no edges");
  // A route that ends on its first edge again is the closed loop of the edges before.
  std::vector<std::string> route_edges = edges_in;
  const bool closed_by_repeat = route_edges.size() > 1 && route_edges.back() == route_edges.front();
  if (closed_by_repeat) route_edges.pop_back();
  for (const std::string& e : route_edges)
    if (!lanes_of_edge_.count(e)) throw Error("route '" + name + "': unknown edge '" + e + "'");

  // One lane per edge such that each links to the next (a CAV follows lanes; it cannot change lanes inside
  // an edge): the lanes of each edge reachable from the first edge's, then a sequence back from the last edge,
  // lowest lane index first, preferring one whose last lane links back to its first (a loop).
  auto linkTo = [&](int from, int to) -> const LaneLink* {
    for (const LaneLink& link : lanes_[from].links)
      if (link.to_lane == lanes_[to].id) return &link;
    return nullptr;
  };
  const std::size_t K = route_edges.size();
  std::vector<std::vector<int>> reach(K);
  reach[0] = lanes_of_edge_.at(route_edges[0]);
  for (std::size_t k = 1; k < K; ++k) {
    for (int to : lanes_of_edge_.at(route_edges[k]))
      for (int from : reach[k - 1])
        if (linkTo(from, to)) {
          reach[k].push_back(to);
          break;
        }
    if (reach[k].empty())
      throw Error("route '" + name + "': edge '" + route_edges[k - 1] + "' has no link to edge '" + route_edges[k] +
                  "'" + (lanes_of_edge_.at(route_edges[k - 1]).size() > 1 ? " from the lanes the route reaches" : ""));
  }
  std::vector<int> chosen;
  for (int last : reach[K - 1]) {
    std::vector<int> seq(K);
    seq[K - 1] = last;
    for (std::size_t k = K - 1; k > 0; --k)
      for (int from : reach[k - 1])
        if (linkTo(from, seq[k])) {
          seq[k - 1] = from;
          break;
        }
    const bool closes = linkTo(seq.back(), seq.front()) != nullptr;
    if (chosen.empty() || closes) chosen = seq;
    if (closes) break;
  }
  std::vector<const LaneLink*> links;
  for (std::size_t k = 0; k + 1 < K; ++k) links.push_back(linkTo(chosen[k], chosen[k + 1]));

  ReferencePath path;
  path.name = name;
  path.edges = route_edges;
  const LaneLink* closing = nullptr;
  for (const LaneLink& link : lanes_[chosen.back()].links)
    if (link.to_lane == lanes_[chosen.front()].id) closing = &link;
  path.is_loop = closing != nullptr;
  if (closed_by_repeat && !closing)
    throw Error("route '" + name + "': edge '" + route_edges.back() + "' has no link to edge '" +
                route_edges.front() + "'");

  std::vector<int> sequence;      // every lane in driving order, internal ones included
  std::vector<int> sequence_edge;  // the route edge each belongs to (internal lanes: the edge before them)
  std::vector<bool> continues_connection;  // an internal lane after another of the same connection
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    sequence.push_back(chosen[k]);
    sequence_edge.push_back(static_cast<int>(k));
    continues_connection.push_back(false);
    const LaneLink* next = k + 1 < chosen.size() ? links[k] : closing;
    if (next && !next->via_lane.empty()) {
      bool first = true;
      for (int l : internalChain(next->via_lane)) {
        sequence.push_back(l);
        sequence_edge.push_back(static_cast<int>(k));
        continues_connection.push_back(!first);
        first = false;
      }
    }
  }
  // Centre line and spans together: a span runs from where its lane's first point lands on the joined
  // centre line to its lane's last point, so straight jumps between lanes that do not touch count too.
  std::vector<Vec2> center;
  std::vector<Polyline> lefts, rights;
  auto append = [&](const std::vector<Vec2>& points) {
    for (const Vec2& p : points)
      if (center.empty() || (p - center.back()).norm() > kDedupTolerance) center.push_back(p);
  };
  std::vector<std::pair<std::size_t, std::size_t>> span_points;  // first/last point index per lane
  std::vector<int> span_lanes, span_edges;
  bool bounds_of_connection_added = false;
  for (std::size_t q = 0; q < sequence.size(); ++q) {
    const int l = sequence[q];
    // A junction lane of (almost) no length, as at the joints of consecutive lanes, adds nothing to the
    // centre line, and its bounds would be a single point cutting across the corridor.
    if (lanes_[l].center_world.length() < kMinLaneLength) continue;
    const std::size_t first = center.empty() ? 0 : center.size() - 1;
    append(lanes_[l].center_world.points());
    span_points.push_back({first, center.size() - 1});
    span_lanes.push_back(l);
    span_edges.push_back(sequence_edge[q]);
    // The lanes of one connection share its whole bounds: add them once.
    if (continues_connection[q] && bounds_of_connection_added) continue;
    bounds_of_connection_added = lanes_[l].internal;
    lefts.push_back(left_bounds_[l]);
    rights.push_back(right_bounds_[l]);
  }
  if (span_lanes.empty()) throw Error("route '" + name + "' has no lane of non-zero length");
  if (path.is_loop) {
    append({lanes_[chosen.front()].center_world.points().front()});
    lefts.push_back(Polyline({left_bounds_[chosen.front()].points().front()}));
    rights.push_back(Polyline({right_bounds_[chosen.front()].points().front()}));
  }
  const std::size_t raw_points = center.size();
  const Polyline joined(std::move(center));
  path.corridor.left_world = Polyline::concatenate(lefts, kDedupTolerance);
  path.corridor.right_world = Polyline::concatenate(rights, kDedupTolerance);
  for (std::size_t k = 0; k < span_lanes.size(); ++k)
    path.spans.push_back({span_lanes[k], span_edges[k], joined.arcLengthAtVertex(span_points[k].first),
                          joined.arcLengthAtVertex(span_points[k].second)});
  if (path.is_loop && raw_points > 1) path.spans.back().s_end = joined.length();
  path.center_world = subdivided(joined, kMaxPointSpacing);
  return path;
}

}  // namespace xpmarl
