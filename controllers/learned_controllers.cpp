#include "learned_controllers.h"

#include <cmath>

#include "geometry/error.h"
#include "xp/action_propagator.h"
#include "xp/opponent_modeling.h"
#include "xp/priority_ranker.h"

namespace xpmarl {
namespace {

bool usesActionSlots(ModelVariant v) { return v != ModelVariant::M2; }
bool usesPriorityPolicy(ModelVariant v) { return v == ModelVariant::M1 || v == ModelVariant::M5; }

PolicySet loadOrCreate(const LearnedControllerDef& def) {
  const int width = usesActionSlots(def.variant) ? kXpObservationSize : kObservationSize;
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

ModelVariant parseModelVariant(const std::string& name) {
  if (name == "m1") return ModelVariant::M1;
  if (name == "m2") return ModelVariant::M2;
  if (name == "m3") return ModelVariant::M3;
  if (name == "m4") return ModelVariant::M4;
  if (name == "m5") return ModelVariant::M5;
  throw Error("unknown model variant '" + name + "' (m1..m5)");
}

const char* modelVariantName(ModelVariant v) {
  switch (v) {
    case ModelVariant::M1: return "M1 XP-MARL";
    case ModelVariant::M2: return "M2 MAPPO";
    case ModelVariant::M3: return "M3 MAPPO + perfect opponent modelling";
    case ModelVariant::M4: return "M4 XP-MARL with random priorities";
    case ModelVariant::M5: return "M5 XP-MARL with communication noise";
  }
  return "?";
}

LearnedController::LearnedController(const LearnedControllerDef& def) : def_(def), policies_(loadOrCreate(def)) {
  decision_ = std::make_unique<TorchDecisionPolicy>(policies_, def.sample_actions, def.seed);
  if (usesPriorityPolicy(def.variant))
    priority_ = std::make_unique<TorchPriorityPolicy>(policies_, def.sample_actions, def.seed ^ 0x9e3779b9ULL);
  if (def.variant == ModelVariant::M4) random_priority_ = std::make_unique<RandomPriority>(def.seed);
  if (def.variant == ModelVariant::M5) {
    CommunicationNoiseDef noise;
    noise.reference_layout_quirk = def.noise_reference_layout;
    noise_ = std::make_unique<SlotNoise>(noise, def.seed ^ 0x5eedULL);
  }
}

std::string LearnedController::name() const {
  std::string n = modelVariantName(def_.variant);
  if (def_.sample_actions) n += ", sampled actions";
  if (def_.policy == "random") return n + " with randomly initialised, untrained networks (not a trained policy)";
  return n + " (policy " + def_.policy + ")";
}

std::vector<CavCommand> LearnedController::act(const XpEnv& env) {
  const EnvStep& s = env.last();
  const int n = env.agentCount();
  decision_->beginStep(n);
  PropagationResult r;
  last_rank_.clear();
  if (def_.variant == ModelVariant::M2) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    r.actions = decision_->act(s.observations, all);
    r.observations = s.observations;
    r.policy_passes = 1;
  } else {
    ObservationBatch base = ObservationBatch::Zero(n, kXpObservationSize);
    base.leftCols(kObservationSize) = s.observations;
    const std::vector<ObservedNeighbours> neighbours = agentNeighbours(s.neighbours, n);
    if (def_.variant == ModelVariant::M3) {
      r = actWithOpponentModeling(base, neighbours, *decision_);
    } else {
      last_rank_ = def_.variant == ModelVariant::M4 ? random_priority_->rank(n)
                                                   : rankByPriority(priority_->scores(s.observations));
      if (noise_) noise_->beginStep(n);
      r = def_.level_batched ? propagateLevelBatched(base, neighbours, last_rank_, *decision_, noise_.get())
                             : propagateSequential(base, neighbours, last_rank_, *decision_, noise_.get());
    }
  }
  last_observations_ = r.observations;
  last_passes_ = r.policy_passes;
  std::vector<CavCommand> commands(n);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(r.actions(i, 0)) || !std::isfinite(r.actions(i, 1)))
      throw Error("the policy returned a non-finite action for agent " + std::to_string(i));
    commands[i] = {r.actions(i, 0), r.actions(i, 1)};
  }
  return commands;
}

}  // namespace xpmarl
