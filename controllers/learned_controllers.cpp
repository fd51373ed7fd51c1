#include "learned_controllers.h"

#include "geometry/error.h"

namespace xpmarl {
namespace {

PolicySet loadOrCreate(const LearnedControllerDef& def) {
  const int width = decisionObservationSize(def.variant);
  if (def.policy == "random") return PolicySet::random(width, usesPriorityPolicy(def.variant), def.seed);
  PolicySet set = PolicySet::load(def.policy);
  const PolicyShape shape = set.shape();
  const std::string model = modelVariantName(def.variant);
  if (shape.decision_obs != width)
    throw Error("policy file '" + def.policy + "': its decision actor reads " + std::to_string(shape.decision_obs) +
                " values, " + model + " needs " + std::to_string(width));
  if (usesPriorityPolicy(def.variant) && !shape.has_priority)
    throw Error("policy file '" + def.policy + "': " + model + " needs a priority actor, the file has none");
  return set;
}

}  // namespace

LearnedController::LearnedController(const LearnedControllerDef& def) : def_(def), policies_(loadOrCreate(def)) {
  const DecisionSeeds seeds = decisionSeeds(def.seed);
  decision_ = std::make_unique<TorchDecisionPolicy>(policies_, def.sample_actions, seeds.decision);
  if (usesPriorityPolicy(def.variant))
    priority_ = std::make_unique<TorchPriorityPolicy>(policies_, def.sample_actions, seeds.priority);
  DecisionPipelineDef p;
  p.variant = def.variant;
  p.level_batched = def.level_batched;
  p.noise.reference_layout_quirk = def.noise_reference_layout;
  pipeline_ = std::make_unique<DecisionPipeline>(p, *decision_, priority_.get(), def.seed);
}

std::string LearnedController::name() const {
  std::string n = modelVariantName(def_.variant);
  if (def_.sample_actions) n += ", sampled actions";
  if (def_.policy == "random") return n + " with randomly initialised, untrained networks (not a trained policy)";
  return n + " (policy " + def_.policy + ")";
}

std::vector<CavCommand> LearnedController::act(const XpEnv& env) {
  last_ = pipeline_->decide(env.last().observations, env.last().neighbours);
  std::vector<CavCommand> commands(last_.actions.rows());
  for (long i = 0; i < last_.actions.rows(); ++i) commands[i] = {last_.actions(i, 0), last_.actions(i, 1)};
  return commands;
}

}  // namespace xpmarl
