#pragma once
// Collects fragments on one environment (one SUMO per process) with SAMPLED actions, mirroring how
// controllers/learned_controllers.cpp acts at evaluation (which uses the mode):
//   M1/M5: priority scores sampled from the priority actor -> rank -> level-batched action propagation
//          (M5: communication noise on the slots); M4: a random permutation; M3: opponent modelling;
//   M2: one pass on the 32-value observation.
// Fragment (iteration k, index f) starts with a full reset; episodes that end inside it are followed by a
// reset with the next derived seed. All randomness (reset seeds, action and score noise, M4 ranks, M5
// noise) derives from (run seed, k, f), so the fragment is a pure function of the weights and these numbers.
#include <memory>
#include <string>

#include "fragment.h"
#include "train_config.h"

namespace xpmarl {

class PolicySet;
struct EnvDef;

class FragmentCollector {
 public:
  FragmentCollector(const TrainConfig& config, const EnvDef& env);
  ~FragmentCollector();
  Fragment collect(PolicySet& policies, std::uint64_t policy_version, int iteration, int index);
  std::string sumoVersion() const;
  int agentCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace xpmarl
