#pragma once
// Internal to src/xp: the input checks shared by action propagation and opponent modelling.
#include <vector>

#include "xp/decision_policy.h"
#include "xp/neighbour_graph.h"

namespace xpmarl {
namespace detail {

constexpr int kActionSlots = 4;  // [v_nb1, delta_nb1, v_nb2, delta_nb2], the last entries of a row

// Throws Error (listing every problem) unless base has one row per neighbour entry, is as wide as the policy's
// observation with room for the 4 slots, and every neighbour index lies in [-1, n).
void checkPropagationInputs(const char* who, const ObservationBatch& base,
                            const std::vector<ObservedNeighbours>& neighbours, const DecisionPolicy& policy);

// Throws Error unless the policy answered one action row per requested agent.
void checkPolicyAnswer(const char* who, const Eigen::MatrixX2d& actions, std::size_t n_requested);

}  // namespace detail
}  // namespace xpmarl
