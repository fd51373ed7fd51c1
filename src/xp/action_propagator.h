#pragma once
// Action propagation (SPEC §7.4): agents decide in rank order, and an agent's last 4 observation entries
// [v_nb1, delta_nb1, v_nb2, delta_nb2] (raw m/s, rad, not normalised) hold the actions its 2 observed
// neighbours have already chosen. A neighbour that has not acted yet (lower priority), a background vehicle
// or an empty slot (-1) contributes zeros; there is no mask bit (§9.1.7). Whatever base holds in the 4 slots
// is ignored and overwritten.
//
// Two evaluation orders with identical results (bit for bit, given the DecisionPolicy contract):
//  - propagateSequential: one policy pass per agent, in rank order (what the reference code does);
//  - propagateLevelBatched: dependency levels, all agents of one level in one batched pass; the number of
//    passes is the longest chain of higher-ranked observed neighbours + 1.
// noise (M5): if given, the caller has called noise->beginStep(n_agents) for this step; each agent's slots
// get its pre-drawn noise after they are filled (see communication_noise.h).
// All functions throw Error on inconsistent sizes, a rank that is not a permutation, or a neighbour index
// outside [-1, n). An agent listed as its own neighbour sees zeros (it never ranks above itself).
#include <vector>

#include <Eigen/Core>

#include "xp/communication_noise.h"
#include "xp/decision_policy.h"
#include "xp/neighbour_graph.h"

namespace xpmarl {

struct PropagationResult {
  Eigen::MatrixX2d actions;     // one [speed, steering] row per agent, agent-index order
  ObservationBatch observations;  // base with the slots each agent actually saw (noise included)
  int policy_passes = 0;        // calls of DecisionPolicy::act
  int max_batch = 0;            // most rows in one call
};

PropagationResult propagateSequential(const ObservationBatch& base, const std::vector<ObservedNeighbours>& neighbours,
                                      const std::vector<int>& rank, DecisionPolicy& policy,
                                      const SlotNoise* noise = nullptr);

PropagationResult propagateLevelBatched(const ObservationBatch& base,
                                        const std::vector<ObservedNeighbours>& neighbours,
                                        const std::vector<int>& rank, DecisionPolicy& policy,
                                        const SlotNoise* noise = nullptr);

// level[a] = 0 if none of a's observed neighbours ranks higher than a, else 1 + the largest level of its
// higher-ranked observed neighbours. Agent-index order.
std::vector<int> dependencyLevels(const std::vector<ObservedNeighbours>& neighbours, const std::vector<int>& rank);

}  // namespace xpmarl
