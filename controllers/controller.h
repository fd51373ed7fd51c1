#pragma once
// A CAV controller strategy: given the current world, one command per agent. Learned policies and the
// rule-based baseline share this interface; isLearned() keeps them apart in every report.
#include <string>
#include <vector>

#include "sim/co_simulation.h"

namespace xpmarl {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual bool isLearned() const = 0;
  virtual std::vector<CavCommand> act(const CoSimulation& world) = 0;
};

}  // namespace xpmarl
