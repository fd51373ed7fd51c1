#pragma once
// Who each agent observes (SPEC §4.4): the agent indices of its 2 observed neighbours, in observation order
// (nearest first). The same indices drive the observation, action propagation and opponent modelling (§9.1.6).
#include <array>
#include <vector>

namespace xpmarl {

struct ObservedNeighbours {
  // -1: the slot holds a background (SUMO-driven) vehicle or no vehicle at all; its action slots stay zero.
  std::array<int, 2> agent{-1, -1};
};

// The environment's neighbours (indices into the world's vehicles: agents 0..n_agents-1 first, then
// background vehicles; -1 for none) as agent indices.
inline std::vector<ObservedNeighbours> agentNeighbours(const std::vector<std::array<int, 2>>& vehicle_neighbours,
                                                       int n_agents) {
  std::vector<ObservedNeighbours> out(vehicle_neighbours.size());
  for (std::size_t i = 0; i < vehicle_neighbours.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      const int j = vehicle_neighbours[i][k];
      out[i].agent[k] = j >= 0 && j < n_agents ? j : -1;
    }
  return out;
}

}  // namespace xpmarl
