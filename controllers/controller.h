#pragma once
// A CAV controller strategy: given the environment after its last step (observations, neighbours, the
// co-simulation behind it), one command per agent. Learned policies and the
// rule-based baseline share this interface; isLearned() keeps them apart in every report.
#include <string>
#include <vector>

#include "env/xp_env.h"

namespace xpmarl {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual bool isLearned() const = 0;
  virtual std::vector<CavCommand> act(const XpEnv& env) = 0;
  // What the decision policy saw in the last act() (32 values, or 36 with the action slots) and the
  // priority rank used (rank[0] acted first; empty without priorities). For --obs-output.
  virtual const ObservationMatrix& lastDecisionObservations() const = 0;
  virtual const std::vector<int>& lastRank() const = 0;
};

}  // namespace xpmarl
