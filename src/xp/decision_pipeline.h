#pragma once
// The one decision pipeline (DESIGN "One decision pipeline"): observations -> priority scores -> rank ->
// decisions with propagated actions, for every model variant (SPEC §7.4, §7.5). xpmarl-sumo's learned
// controllers and xpmarl-train's rollout collector both call decide(); training reads the latents it stores
// from its (sampling) policies afterwards, so the two cannot drift apart.
//
// Per step: decision.beginStep(n); then
//   M2: one pass on the 32-value observations;
//   M3: opponent modelling (two passes, opponent_modeling.h);
//   M1/M5: priority scores from the priority policy, rank = argsort descending; M4: a fresh random
//          permutation; then action propagation (level-batched by default, or sequential: same actions),
//          M5 with communication noise on the slots.
// Randomness: the pipeline owns M4's permutation stream and M5's slot noise, seeded from its seed through
// decisionSeeds(); build the decision and priority policies with the seeds decisionSeeds() gives for the same
// seed, and a pipeline is a pure function of (weights, seed, the observations it was given).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "xp/communication_noise.h"
#include "xp/decision_policy.h"
#include "xp/model_variant.h"
#include "xp/priority_policy.h"
#include "xp/random_priority.h"

namespace xpmarl {

struct DecisionPipelineDef {
  ModelVariant variant = ModelVariant::M1;
  bool level_batched = true;     // false: one policy pass per agent in rank order (same actions)
  CommunicationNoiseDef noise;   // M5
  // An ablation (M1, M3-M5): the decision actor's 4 action slots are held at zero, as if no neighbour had
  // communicated; priorities and rank are still computed. Measures what a policy owes to propagated actions.
  bool zero_slots = false;
};

// The random streams of one pipeline (decision and priority sampling, M4 ranks, M5 slot noise).
struct DecisionSeeds {
  std::uint64_t decision = 0, priority = 0, rank = 0, noise = 0;
};
DecisionSeeds decisionSeeds(std::uint64_t seed);

struct Decision {
  Eigen::MatrixX2d actions;       // one [speed (m/s), steering (rad)] row per agent
  ObservationBatch observations;  // what each agent's decision actor saw: 32 values (M2) or 36 with the slots
  std::vector<int> rank;          // M1, M4, M5: rank[0] acted first; empty otherwise
  int policy_passes = 0;
};

class DecisionPipeline {
 public:
  // priority: required for M1/M5 (throws Error otherwise) and ignored for the others. The decision policy's
  // width must fit the variant (decisionObservationSize). The policies must outlive the pipeline.
  DecisionPipeline(const DecisionPipelineDef& def, DecisionPolicy& decision, PriorityPolicy* priority,
                   std::uint64_t seed);

  // observations: agents x 32 (SPEC §4.4); neighbours: per agent its 2 observed vehicles as indices into the
  // world's vehicles (agents first, then background vehicles; -1 for none). Throws Error for inconsistent
  // sizes or a non-finite action.
  Decision decide(const ObservationBatch& observations, const std::vector<std::array<int, 2>>& neighbours);

  const DecisionPipelineDef& def() const { return def_; }

 private:
  DecisionPipelineDef def_;
  DecisionPolicy& decision_;
  PriorityPolicy* priority_;
  std::unique_ptr<RandomPriority> random_rank_;
  std::unique_ptr<SlotNoise> noise_;
};

}  // namespace xpmarl
