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
//
// With a teacher every step is labelled with the teacher's commands for the state: their latents in teacher_z,
// clamped to |tanh z| <= kTeacherTanhLimit so that commands on the box's edge (the rule-based controller's cruise
// speed is the speed bound) keep finite latents. Who drives: the teacher (behaviour cloning, imitation_run.h: its
// commands are executed and the pipeline propagates them into the action slots; M1/M5 rank by the sampled
// priority actor as usual; decision_z is then teacher_z and decision_logp 0), or the policy (sampled actions
// executed and propagated as without a teacher, decision_z and decision_logp as without one; the teacher only
// labels the states the policy reaches: DAgger, and the config's teacher_guidance, for which the collector labels
// with its own rule-based controller when collect() is given no teacher). The rest of the fragment is as
// without a teacher; labelling consumes no random numbers, so a labelled fragment equals the unlabelled one.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "env/xp_env.h"
#include "fragment.h"
#include "scenario_mixture.h"
#include "train_config.h"

namespace xpmarl {

class Controller;
class PolicySet;

constexpr double kTeacherTanhLimit = 0.995;  // |z| <= atanh(0.995) = 2.99

class FragmentCollector {
 public:
  // Loads every member's scenario (throws ConfigError as trainingEnvDefs, which `counts` is passed to) and starts
  // the first member's SUMO.
  explicit FragmentCollector(const TrainConfig& config, AgentCounts counts = AgentCounts::Same);
  ~FragmentCollector();
  Fragment collect(PolicySet& policies, std::uint64_t policy_version, int iteration, int index,
                   Controller* teacher = nullptr, bool teacher_drives = true);
  std::string sumoVersion() const;
  std::vector<int> agentCounts() const;  // every member's, in member order (all equal with AgentCounts::Same)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The seed of fragment (iteration, index) of a run.
std::uint64_t fragmentSeed(std::uint64_t run_seed, int iteration, int index);

}  // namespace xpmarl
