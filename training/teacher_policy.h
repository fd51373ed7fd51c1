#pragma once
// A teacher as a decision policy (behaviour cloning, imitation_run.h): before each step it is given the
// commands that the teacher (a Controller, e.g. the rule-based one) chose for every agent from the environment,
// and act() returns those of the agents it is asked for. The decision pipeline propagates them into the action
// slots exactly as it propagates a policy's actions, so the observations recorded under the teacher are what the
// decision actor sees once it acts itself. Deterministic; the rows' contents are not read.
#include <vector>

#include "sim/co_simulation.h"
#include "xp/decision_policy.h"

namespace xpmarl {

class TeacherDecisionPolicy final : public DecisionPolicy {
 public:
  explicit TeacherDecisionPolicy(int observation_size) : observation_size_(observation_size) {}
  int observationSize() const override { return observation_size_; }
  // This step's commands, one per agent (agent index order).
  void setCommands(std::vector<CavCommand> commands) { commands_ = std::move(commands); }
  // Throws Error for an agent index without a command.
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override;

 private:
  int observation_size_;
  std::vector<CavCommand> commands_;
};

}  // namespace xpmarl
