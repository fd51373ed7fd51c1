#pragma once
// Collects fragments on one environment (one SUMO per process) with SAMPLED actions through the decision
// pipeline of src/xp, the code xpmarl-sumo's learned controllers run (xp/decision_pipeline.h).
// Fragment (iteration k, index f) has the seed deriveSeed(run seed, {k, f}): its episodes reset with
// episodeSeed(that seed, e) and its pipeline is seeded with it, exactly as `xpmarl-sumo --seed <that seed>
// --sample-actions` under training rules, so the executed trajectory is that run's (tested). The observations
// a bootstrap value needs at an episode's or the fragment's end are chosen by a second pipeline with its own
// stream, which leaves the executed trajectory untouched. The fragment is a pure function of the weights
// and (run seed, k, f). Its scenario is drawn from the config's mixture (scenario_mixture.h): the collector
// keeps one environment (one SUMO per process) and builds it anew when a fragment draws another member, and for
// every fragment with SUMO-driven vehicles (their state would otherwise carry over from the previous fragment).
#include <cstdint>
#include <memory>
#include <string>

#include "env/xp_env.h"
#include "fragment.h"
#include "train_config.h"

namespace xpmarl {

class PolicySet;

class FragmentCollector {
 public:
  // Loads every member's scenario (throws ConfigError as trainingEnvDefs) and starts the first member's SUMO.
  explicit FragmentCollector(const TrainConfig& config);
  ~FragmentCollector();
  Fragment collect(PolicySet& policies, std::uint64_t policy_version, int iteration, int index);
  std::string sumoVersion() const;
  int agentCount() const;  // the same for every member

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The seed of fragment (iteration, index) of a run.
std::uint64_t fragmentSeed(std::uint64_t run_seed, int iteration, int index);

}  // namespace xpmarl
