// Geometric collision detection for one step (DESIGN: "collisions are ours"). All boxes in the world frame.
// Agent-agent and agent-vehicle use the separating-axis test (catches containment and sideways overlaps that
// SUMO's lane-based check misses); agent-lane is the SPEC §6.1 crossing test against the agent's own corridor.
#pragma once

#include "geometry/corridor_boundaries.h"
#include "geometry/oriented_box.h"

#include <utility>
#include <vector>

namespace xpmarl {

struct CollisionReport {
  std::vector<bool> agent_agent;    // per agent: overlaps another agent
  std::vector<bool> agent_vehicle;  // per agent: overlaps a non-agent (SUMO-driven) vehicle
  std::vector<bool> agent_lane;     // per agent: box crosses its corridor's left or right boundary
  std::vector<std::pair<int, int>> agent_pairs;          // (i, j), i < j, sorted
  std::vector<std::pair<int, int>> agent_vehicle_pairs;  // (agent, vehicle index), sorted

  bool anyAgentAgent() const;
  bool anyAgentLane() const;
  bool anyAgentVehicle() const;
};

// corridors: one entry per agent (nullptr = no lane check for that agent), or empty = no lane checks at all.
// Throws Error if corridors has another size or a box is non-finite. Vehicle-vehicle pairs are not tested.
CollisionReport checkCollisions(const std::vector<OrientedBox>& agents, const std::vector<OrientedBox>& vehicles,
                                const std::vector<const CorridorBoundaries*>& corridors);

}  // namespace xpmarl
