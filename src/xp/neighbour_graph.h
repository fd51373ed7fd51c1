#pragma once
// Who each agent observes (SPEC §4.4): the agent indices of its 2 observed neighbours, in observation order
// (nearest first). The same indices drive the observation, action propagation and opponent modelling (§9.1.6).
#include <array>

namespace xpmarl {

struct ObservedNeighbours {
  // -1: the slot holds a background (SUMO-driven) vehicle or no vehicle at all; its action slots stay zero.
  std::array<int, 2> agent{-1, -1};
};

}  // namespace xpmarl
