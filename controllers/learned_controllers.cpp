#include "learned_controllers.h"

#include "core/error.h"

namespace xpmarl {
namespace {

std::shared_ptr<PolicySet> loadOrCreate(const LearnedControllerDef& def) {
  if (def.policy != "random") return loadPolicyFor(def.variant, def.policy);
  return std::make_shared<PolicySet>(
      PolicySet::random(decisionObservationSize(def.variant), usesPriorityPolicy(def.variant), def.seed));
}

}  // namespace

std::shared_ptr<PolicySet> loadPolicyFor(ModelVariant variant, const std::string& path) {
  auto set = std::make_shared<PolicySet>(PolicySet::load(path));
  checkPolicyFits(variant, *set, path);
  return set;
}

void checkPolicyFits(ModelVariant variant, const PolicySet& set, const std::string& path) {
  const PolicyShape shape = set.shape();
  const int width = decisionObservationSize(variant);
  const std::string model = modelVariantName(variant);
  if (shape.decision_obs != width)
    throw Error("policy file '" + path + "': its decision actor reads " + std::to_string(shape.decision_obs) +
                " values, " + model + " needs " + std::to_string(width));
  if (usesPriorityPolicy(variant) && !shape.has_priority)
    throw Error("policy file '" + path + "': " + model + " needs a priority actor, the file has none");
}

LearnedController::LearnedController(const LearnedControllerDef& def)
    : LearnedController(def, loadOrCreate(def)) {}

LearnedController::LearnedController(const LearnedControllerDef& def, std::shared_ptr<PolicySet> policies)
    : def_(def), policies_(std::move(policies)) {
  const DecisionSeeds seeds = decisionSeeds(def.seed);
  decision_ = std::make_unique<ActorDecisionPolicy>(*policies_, def.sample_actions, seeds.decision);
  if (usesPriorityPolicy(def.variant))
    priority_ = std::make_unique<ActorPriorityPolicy>(*policies_, def.sample_actions, seeds.priority);
  DecisionPipelineDef p;
  p.variant = def.variant;
  p.level_batched = def.level_batched;
  p.noise.reference_layout_quirk = def.noise_reference_layout;
  p.zero_slots = def.zero_slots;
  pipeline_ = std::make_unique<DecisionPipeline>(p, *decision_, priority_.get(), def.seed);
}

std::string LearnedController::name() const {
  std::string n = modelVariantName(def_.variant);
  if (def_.sample_actions) n += ", sampled actions";
  if (def_.zero_slots) n += ", action slots held at zero (ablation)";
  if (def_.policy == "random") return n + " with randomly initialised, untrained networks (not a trained policy)";
  return n + " (policy " + def_.policy + ")";
}

std::vector<CavCommand> LearnedController::act(const XpEnv& env) {
  return act(env.last().observations, env.last().neighbours);
}

std::vector<CavCommand> LearnedController::act(const ObservationMatrix& observations,
                                               const std::vector<std::array<int, 2>>& neighbours) {
  last_ = pipeline_->decide(observations, neighbours);
  std::vector<CavCommand> commands(last_.actions.rows());
  for (long i = 0; i < last_.actions.rows(); ++i) commands[i] = {last_.actions(i, 0), last_.actions(i, 1)};
  return commands;
}

}  // namespace xpmarl
