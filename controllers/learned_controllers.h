#pragma once
// The five model variants (xp/model_variant.h) as controller strategies over learned (or randomly initialised)
// policies: the decision pipeline of src/xp (the same code training collects its rollouts with) on the actors
// of rl/torch_policy.h (the forward pass of rl/actor_forward.h). Actions are the policies' deterministic mode (evaluation) unless sample_actions. SUMO-driven
// background vehicles are observed neighbours with zero action slots.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "controller.h"
#include "rl/torch_policy.h"
#include "xp/decision_pipeline.h"

namespace xpmarl {

struct LearnedControllerDef {
  ModelVariant variant = ModelVariant::M1;
  std::string policy = "random";  // a policy file, or "random": freshly initialised, untrained networks
  std::uint64_t seed = 0;         // the pipeline's seed (decisionSeeds): sampling, M4 ranks, M5 noise
  bool level_batched = true;      // false: one policy pass per agent in rank order (same actions)
  bool noise_reference_layout = false;  // M5: reproduce the reference's noise layout and placeholder noise
  bool sample_actions = false;    // draw actions and priority scores from the policies (seeded) instead of the mode
  bool zero_slots = false;        // an ablation: the decision actor's action slots held at zero (not M2)
};

// Loads a policy file for `variant` and checks that it fits (checkPolicyFits). Throws Error naming the file.
std::shared_ptr<PolicySet> loadPolicyFor(ModelVariant variant, const std::string& path);
// Throws Error naming `path` unless the weights fit `variant`: the decision actor's observation width, and a
// priority actor where the model needs one.
void checkPolicyFits(ModelVariant variant, const PolicySet& set, const std::string& path);

class LearnedController final : public Controller {
 public:
  // Loads def.policy (or creates random networks from def.seed). Throws Error for a policy that does not fit.
  explicit LearnedController(const LearnedControllerDef& def);
  // Drives with already loaded weights (loadPolicyFor), shared with other controllers: an evaluation loads a
  // model once for all its runs. The weights are only read; def.policy names them in name().
  LearnedController(const LearnedControllerDef& def, std::shared_ptr<PolicySet> policies);
  std::string name() const override;
  bool isLearned() const override { return def_.policy != "random"; }
  std::vector<CavCommand> act(const XpEnv& env) override;
  // The same decision on observations and neighbours given directly (the env's last() ones, e.g. handed
  // through the Python module): observations agents x 32 (SPEC §4.4), neighbours as in EnvStep.
  std::vector<CavCommand> act(const ObservationMatrix& observations, const std::vector<std::array<int, 2>>& neighbours);
  const ObservationMatrix& lastDecisionObservations() const override { return last_.observations; }
  const std::vector<int>& lastRank() const override { return last_.rank; }
  int lastPolicyPasses() const { return last_.policy_passes; }

 private:
  LearnedControllerDef def_;
  std::shared_ptr<PolicySet> policies_;
  std::unique_ptr<ActorDecisionPolicy> decision_;
  std::unique_ptr<ActorPriorityPolicy> priority_;
  std::unique_ptr<DecisionPipeline> pipeline_;
  Decision last_;
};

}  // namespace xpmarl
