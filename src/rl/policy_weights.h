#pragma once
// What a PolicySet holds (torch side; for the trainer and torch_policy.cpp only).
#include "rl/networks.h"

namespace xpmarl {

struct PolicyWeights {
  ActorNet decision{nullptr};
  ActorNet priority{nullptr};  // null unless XP-MARL with a learned priority policy (M1, M5)
  ActionBox decision_box = ActionBox::cpmDecision();
  ActionBox priority_box = ActionBox::priorityScore();
};

}  // namespace xpmarl
