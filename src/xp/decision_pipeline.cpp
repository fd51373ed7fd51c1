#include "xp/decision_pipeline.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/seed.h"
#include "env/observation.h"
#include "xp/action_propagator.h"
#include "xp/neighbour_graph.h"
#include "xp/opponent_modeling.h"
#include "xp/priority_ranker.h"

namespace xpmarl {

DecisionSeeds decisionSeeds(std::uint64_t seed) {
  return {deriveSeed(seed, {1}), deriveSeed(seed, {2}), deriveSeed(seed, {3}), deriveSeed(seed, {4})};
}

DecisionPipeline::DecisionPipeline(const DecisionPipelineDef& def, DecisionPolicy& decision,
                                   PriorityPolicy* priority, std::uint64_t seed)
    : def_(def), decision_(decision), priority_(priority) {
  const std::string model = modelVariantName(def.variant);
  if (decision.observationSize() != decisionObservationSize(def.variant))
    throw Error(model + ": the decision policy reads " + std::to_string(decision.observationSize()) +
                " values, the model needs " + std::to_string(decisionObservationSize(def.variant)));
  if (usesPriorityPolicy(def.variant) && !priority) throw Error(model + " needs a priority policy");
  if (!usesPriorityPolicy(def.variant)) priority_ = nullptr;
  if (def.zero_slots && def.variant == ModelVariant::M2) throw Error("M2 has no action slots to hold at zero");
  const DecisionSeeds seeds = decisionSeeds(seed);
  if (def.variant == ModelVariant::M4) random_rank_ = std::make_unique<RandomPriority>(seeds.rank);
  if (def.variant == ModelVariant::M5) noise_ = std::make_unique<SlotNoise>(def.noise, seeds.noise);
}

Decision DecisionPipeline::decide(const ObservationBatch& observations,
                                  const std::vector<std::array<int, 2>>& neighbours) {
  const int n = static_cast<int>(observations.rows());
  if (observations.cols() != kObservationSize)
    throw Error("decide: observations have " + std::to_string(observations.cols()) + " columns, expected " +
                std::to_string(kObservationSize));
  if (static_cast<int>(neighbours.size()) != n)
    throw Error("decide: " + std::to_string(neighbours.size()) + " neighbour entries for " + std::to_string(n) +
                " agents");
  decision_.beginStep(n);
  Decision d;
  PropagationResult r;
  if (def_.variant == ModelVariant::M2) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    r.actions = decision_.act(observations, all);
    r.observations = observations;
    r.policy_passes = 1;
  } else {
    ObservationBatch base = ObservationBatch::Zero(n, kXpObservationSize);
    base.leftCols(kObservationSize) = observations;
    // Without neighbours nothing is propagated: every slot stays zero.
    const std::vector<ObservedNeighbours> agents =
        def_.zero_slots ? std::vector<ObservedNeighbours>(n) : agentNeighbours(neighbours, n);
    if (def_.variant == ModelVariant::M3) {
      r = actWithOpponentModeling(base, agents, decision_);
    } else {
      d.rank = random_rank_ ? random_rank_->rank(n) : rankByPriority(priority_->scores(observations));
      const SlotNoise* noise = def_.zero_slots ? nullptr : noise_.get();
      if (noise) noise_->beginStep(n);
      r = def_.level_batched ? propagateLevelBatched(base, agents, d.rank, decision_, noise)
                             : propagateSequential(base, agents, d.rank, decision_, noise);
    }
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(r.actions(i, 0)) || !std::isfinite(r.actions(i, 1)))
      throw Error("the policy returned a non-finite action for agent " + std::to_string(i));
  d.actions = std::move(r.actions);
  d.observations = std::move(r.observations);
  d.policy_passes = r.policy_passes;
  return d;
}

}  // namespace xpmarl
