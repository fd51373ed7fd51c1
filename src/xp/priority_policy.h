#pragma once
// The priority policy as the xp layer sees it (SPEC §7.3): one score per agent from its 32-value
// observation; the rank is the argsort of the scores, descending (priority_ranker.h).
#include <vector>

#include "xp/decision_policy.h"

namespace xpmarl {

class PriorityPolicy {
 public:
  virtual ~PriorityPolicy() = default;
  virtual int observationSize() const = 0;  // 32
  virtual std::vector<double> scores(const ObservationBatch& observations) = 0;  // one per row
};

}  // namespace xpmarl
