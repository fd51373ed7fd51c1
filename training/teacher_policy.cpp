#include "teacher_policy.h"

#include <string>

#include "core/error.h"

namespace xpmarl {

Eigen::MatrixX2d TeacherDecisionPolicy::act(const ObservationBatch& /*rows*/, const std::vector<int>& agents) {
  Eigen::MatrixX2d out(static_cast<long>(agents.size()), 2);
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const int i = agents[k];
    if (i < 0 || i >= static_cast<int>(commands_.size()))
      throw Error("teacher: no command for agent " + std::to_string(i) + " (" + std::to_string(commands_.size()) +
                  " given this step)");
    out(static_cast<long>(k), 0) = commands_[static_cast<std::size_t>(i)].speed;
    out(static_cast<long>(k), 1) = commands_[static_cast<std::size_t>(i)].steering;
  }
  return out;
}

}  // namespace xpmarl
