#pragma once
// The five models of the paper (SPEC §7.5), the one variant type of the whole code base: controllers,
// training configs, rollout collection and evaluation all key on it.
//   M1 XP-MARL: learned priority scores -> rank -> decisions with propagated actions
//   M2 MAPPO: the 32-value observation, one pass
//   M3 MAPPO + perfect opponent modelling: tentative actions of all agents, then the executed pass with the
//      neighbours' tentative actions in the action slots
//   M4 XP-MARL with a fresh uniform random permutation as rank every step
//   M5 M1 with Gaussian noise on the communicated actions
#include <string>
#include <vector>

namespace xpmarl {

enum class ModelVariant { M1, M2, M3, M4, M5 };

// "m1".."m5" -> variant; throws Error naming the known keys otherwise.
ModelVariant parseModelVariant(const std::string& key);
const char* modelVariantKey(ModelVariant v);   // "m1".."m5"
const char* modelVariantName(ModelVariant v);  // "M1 XP-MARL", ...
const std::vector<ModelVariant>& allModelVariants();

bool usesActionSlots(ModelVariant v);     // all but M2: the decision actor reads 36 values
bool usesPriorityPolicy(ModelVariant v);  // M1, M5: a learned priority actor
int decisionObservationSize(ModelVariant v);  // 36 or 32 (SPEC §4.4)

}  // namespace xpmarl
