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
};

}  // namespace xpmarl
