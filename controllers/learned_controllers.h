#pragma once
// The five model variants of SPEC §7.5 as controller strategies over learned (or randomly initialised)
// policies:
//   M1 XP-MARL: learned priority scores -> rank -> decisions by dependency level with propagated actions
//   M2 MAPPO: the 32-value observation, one pass
//   M3 perfect opponent modelling: tentative actions of all agents, then the executed pass with the
//      neighbours' tentative actions in the slots
//   M4 XP-MARL with a fresh uniform random permutation as rank every step
//   M5 M1 with Gaussian noise on communicated actions (10 % of each action's maximum as the standard
//      deviation; the paper says "variance", the reference code uses it as the standard deviation)
// Actions are the policies' deterministic mode (evaluation). SUMO-driven background vehicles are observed
// neighbours with zero action slots.
#include <cstdint>
#include <memory>
#include <string>

#include "controller.h"
#include "rl/torch_policy.h"
#include "xp/communication_noise.h"
#include "xp/random_priority.h"

namespace xpmarl {

enum class ModelVariant { M1, M2, M3, M4, M5 };

struct LearnedControllerDef {
  ModelVariant variant = ModelVariant::M1;
  std::string policy = "random";  // a policy file, or "random": freshly initialised, untrained networks
  std::uint64_t seed = 0;
  bool level_batched = true;      // false: one policy pass per agent in rank order (same actions)
  bool noise_reference_layout = false;  // M5: reproduce the reference's noise layout and placeholder noise
  bool sample_actions = false;    // draw actions and priority scores from the policies (seeded) instead of the mode
};

class LearnedController final : public Controller {
 public:
  explicit LearnedController(const LearnedControllerDef& def);  // throws Error for a policy that does not fit
  std::string name() const override;
  bool isLearned() const override { return def_.policy != "random"; }
  std::vector<CavCommand> act(const XpEnv& env) override;
  const ObservationMatrix& lastDecisionObservations() const override { return last_observations_; }
  const std::vector<int>& lastRank() const override { return last_rank_; }
  int lastPolicyPasses() const { return last_passes_; }

 private:
  LearnedControllerDef def_;
  PolicySet policies_;
  std::unique_ptr<TorchDecisionPolicy> decision_;
  std::unique_ptr<TorchPriorityPolicy> priority_;
  std::unique_ptr<RandomPriority> random_priority_;
  std::unique_ptr<SlotNoise> noise_;
  ObservationMatrix last_observations_;
  std::vector<int> last_rank_;
  int last_passes_ = 0;
};

// "m1".."m5" -> variant; throws Error otherwise.
ModelVariant parseModelVariant(const std::string& name);
const char* modelVariantName(ModelVariant v);

}  // namespace xpmarl
