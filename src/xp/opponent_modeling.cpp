#include "xp/opponent_modeling.h"

#include <numeric>

#include "xp/propagation_inputs.h"

namespace xpmarl {

PropagationResult actWithOpponentModeling(const ObservationBatch& base,
                                          const std::vector<ObservedNeighbours>& neighbours, DecisionPolicy& policy) {
  static constexpr const char* kWho = "actWithOpponentModeling";
  detail::checkPropagationInputs(kWho, base, neighbours, policy);
  const Eigen::Index n = base.rows();
  PropagationResult r;
  r.observations = base;
  r.actions = Eigen::MatrixX2d::Zero(n, 2);
  if (n == 0) return r;
  std::vector<int> agents(static_cast<std::size_t>(n));
  std::iota(agents.begin(), agents.end(), 0);

  r.observations.rightCols(detail::kActionSlots).setZero();
  const Eigen::MatrixX2d tentative = policy.act(r.observations, agents);
  detail::checkPolicyAnswer(kWho, tentative, agents.size());

  for (Eigen::Index a = 0; a < n; ++a)
    for (int k = 0; k < 2; ++k) {
      const int j = neighbours[a].agent[k];
      if (j < 0) continue;  // background vehicle or no vehicle: slots stay zero
      const Eigen::Index c = base.cols() - detail::kActionSlots + 2 * k;
      r.observations(a, c) = tentative(j, 0);
      r.observations(a, c + 1) = tentative(j, 1);
    }
  // The executed pass draws its own noise: the tentative actions model the neighbours' policy, not the very
  // sample they will execute (the reference samples each pass afresh).
  policy.beginStep(static_cast<int>(n));
  r.actions = policy.act(r.observations, agents);
  detail::checkPolicyAnswer(kWho, r.actions, agents.size());
  r.policy_passes = 2;
  r.max_batch = static_cast<int>(n);
  return r;
}

}  // namespace xpmarl
