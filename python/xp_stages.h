#pragma once
// XP-MARL's two stages for Python policies, on the C++ code the controllers run (src/xp): priority scores ->
// rank (rankByPriority), then decisions in rank order with the action slots filled from higher-ranked
// observed neighbours (propagateLevelBatched, or propagateSequential: the same actions).
// A Python decision policy is a callable policy(rows, agents) -> actions: rows float32 (k, 36), agents the k
// agents those rows belong to, actions (k, 2) [speed m/s, steering rad]. It must honour the DecisionPolicy
// contract (xp/decision_policy.h): an agent's action depends only on its own row.
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "xp/decision_policy.h"
#include "xp/neighbour_graph.h"

namespace xpmarl {

class PythonDecisionPolicy final : public DecisionPolicy {
 public:
  // names: empty -> the callable gets agent indices, else names[agent].
  PythonDecisionPolicy(pybind11::object policy, int observation_size, std::vector<std::string> names = {});
  int observationSize() const override { return observation_size_; }
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override;

 private:
  pybind11::object policy_;
  int observation_size_;
  std::vector<std::string> names_;
};

struct PropagationOutcome {
  Eigen::MatrixX2d actions;
  ObservationBatch observations;  // what each agent's policy saw, slots filled
};

// base: agents x 32 or x 36 (the slots are overwritten); neighbours: per agent its 2 observed neighbours as
// agent indices (-1: a SUMO vehicle or none). Throws Error for inconsistent inputs.
PropagationOutcome propagateWithPython(const ObservationBatch& base, const std::vector<ObservedNeighbours>& neighbours,
                                       const std::vector<int>& rank, PythonDecisionPolicy& policy, bool sequential);

}  // namespace xpmarl
