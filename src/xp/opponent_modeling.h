#pragma once
// M3 "perfect opponent modelling" (SPEC §7.5): every agent predicts its 2 observed neighbours' actions by
// running the true shared policy on their true observations.
//  pass 1: the policy on all agents with zero slots -> tentative actions;
//  pass 2: each agent's slots hold its neighbours' tentative actions (background / -1 -> zeros);
//  the executed actions are pass 2's. policy_passes = 2 (0 for no agents), max_batch = n.
// Whatever base holds in the 4 slots is ignored. Throws Error on inconsistent inputs (see action_propagator.h).
// Stochastic policies: the caller has called policy.beginStep(n) for pass 1; pass 2 calls it again, so the
// executed actions are a fresh sample, as in the reference (which samples each pass). The mode is unaffected.
#include <vector>

#include "xp/action_propagator.h"
#include "xp/decision_policy.h"
#include "xp/neighbour_graph.h"

namespace xpmarl {

PropagationResult actWithOpponentModeling(const ObservationBatch& base,
                                          const std::vector<ObservedNeighbours>& neighbours, DecisionPolicy& policy);

}  // namespace xpmarl
