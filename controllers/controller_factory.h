#pragma once
// The one controller factory (DESIGN "Program code stays with its program"): a controller name and a policy
// -> a Controller. xpmarl-sumo, xpmarl-eval and the Python module xpmarl_sumo build their controllers here
// and nowhere else, so a controller named the same acts the same from every entry point.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "controller.h"

namespace xpmarl {

class PolicySet;

// The names a controller is known by: rule (the rule-based baseline), m1 .. m5 (xp/model_variant.h).
const std::vector<std::string>& knownControllers();
// "" for a known controller name, else "unknown controller 'NAME' (known: rule, m1, ..., m5)".
std::string controllerNameProblem(const std::string& name);
// m1, m3, m4, m5: the decision actor reads the 4 action slots (36 values). False for rule and m2.
bool controllerHasActionSlots(const std::string& name);

struct ControllerSpec {
  std::string name = "m1";         // knownControllers()
  std::string policy = "random";   // m1..m5: a policy file, or "random" (untrained networks); rule: ignored
  std::uint64_t seed = 0;          // the decision pipeline's seed (sampling, M4 ranks, M5 noise)
  bool level_batched = true;       // false: one policy pass per agent in rank order (same actions)
  bool sample_actions = false;     // draw actions and scores (seeded) instead of the mode
  bool noise_reference_layout = false;  // M5: the reference code's noise layout
  bool zero_slots = false;         // an ablation for the models with action slots
  double rule_lookahead = 0;       // rule: its pure-pursuit look-ahead in m; 0: the baseline's (rule_based_controller.h)
};

// Throws Error for an unknown name or a policy file that does not fit the model. `weights`: already loaded
// weights for spec.policy (loadPolicyFor), shared with other controllers; null: load spec.policy here.
std::unique_ptr<Controller> makeController(const ControllerSpec& spec,
                                           std::shared_ptr<PolicySet> weights = nullptr);

}  // namespace xpmarl
