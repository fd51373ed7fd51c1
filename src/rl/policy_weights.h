#pragma once
// What a PolicySet holds (torch side; for the trainer and torch_policy.cpp only).
#include "rl/actor_forward.h"
#include "rl/networks.h"

namespace xpmarl {

struct PolicyWeights {
  ActorNet decision{nullptr};
  ActorNet priority{nullptr};  // null unless XP-MARL with a learned priority policy (M1, M5)
  ActionBox decision_box = ActionBox::cpmDecision();
  ActionBox priority_box = ActionBox::priorityScore();
};

// The acting forward pass of an actor (actor_forward.h): a copy of its weights as they are now.
ActorForward actorForward(const ActorNet& actor, ActorKernel kernel = ActorKernel::Fastest);

}  // namespace xpmarl
