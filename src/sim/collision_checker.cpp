#include "sim/collision_checker.h"

#include "core/error.h"
#include "geometry/intersection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace xpmarl {
namespace {

bool finiteBox(const OrientedBox& b) {
  return b.center_world.allFinite() && std::isfinite(b.yaw) && std::isfinite(b.length) && std::isfinite(b.width);
}

void requireFinite(const std::vector<OrientedBox>& boxes, const char* what) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (!finiteBox(boxes[i])) throw Error(std::string("checkCollisions: non-finite ") + what + " box " + std::to_string(i));
}

}  // namespace

bool CollisionReport::anyAgentAgent() const { return !agent_pairs.empty(); }
bool CollisionReport::anyAgentVehicle() const { return !agent_vehicle_pairs.empty(); }
bool CollisionReport::anyAgentLane() const { return std::find(agent_lane.begin(), agent_lane.end(), true) != agent_lane.end(); }

CollisionReport checkCollisions(const std::vector<OrientedBox>& agents, const std::vector<OrientedBox>& vehicles,
                                const std::vector<const CorridorBoundaries*>& corridors) {
  if (!corridors.empty() && corridors.size() != agents.size())
    throw Error("checkCollisions: " + std::to_string(corridors.size()) + " corridors for " +
                std::to_string(agents.size()) + " agents");
  requireFinite(agents, "agent");
  requireFinite(vehicles, "vehicle");

  const std::size_t na = agents.size();
  CollisionReport r;
  r.agent_agent.assign(na, false);
  r.agent_vehicle.assign(na, false);
  r.agent_lane.assign(na, false);

  // Sort-and-sweep along x on bounding circles: only boxes whose x-extents overlap reach the circle test,
  // and only circle hits reach SAT. Indices >= na are vehicles.
  const std::size_t n = na + vehicles.size();
  auto box = [&](std::size_t k) -> const OrientedBox& { return k < na ? agents[k] : vehicles[k - na]; };
  std::vector<double> radius(n), lo(n);
  for (std::size_t k = 0; k < n; ++k) {
    radius[k] = box(k).boundingRadius();
    lo[k] = box(k).center_world.x() - radius[k];
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo[a] < lo[b]; });

  for (std::size_t oi = 0; oi < n; ++oi) {
    const std::size_t a = order[oi];
    const double hi_a = box(a).center_world.x() + radius[a];
    for (std::size_t oj = oi + 1; oj < n && lo[order[oj]] <= hi_a; ++oj) {
      const std::size_t b = order[oj];
      if (a >= na && b >= na) continue;  // vehicle-vehicle is SUMO's business
      const double reach = radius[a] + radius[b];
      if ((box(a).center_world - box(b).center_world).squaredNorm() > reach * reach) continue;
      if (!boxesOverlap(box(a), box(b))) continue;
      const std::size_t i = std::min(a, b);
      const std::size_t j = std::max(a, b);
      if (j < na) {
        r.agent_agent[i] = r.agent_agent[j] = true;
        r.agent_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      } else {
        r.agent_vehicle[i] = true;
        r.agent_vehicle_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j - na));
      }
    }
  }
  std::sort(r.agent_pairs.begin(), r.agent_pairs.end());
  std::sort(r.agent_vehicle_pairs.begin(), r.agent_vehicle_pairs.end());

  for (std::size_t i = 0; i < corridors.size(); ++i) {
    const CorridorBoundaries* c = corridors[i];
    if (c == nullptr) continue;
    r.agent_lane[i] = boxCrossesPolyline(agents[i], c->left_world) || boxCrossesPolyline(agents[i], c->right_world);
  }
  return r;
}

}  // namespace xpmarl
