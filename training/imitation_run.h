#pragma once
// Behaviour cloning of a teacher (xpmarl-imitate): a start for a training run from a controller that already
// drives, the rule-based controller, which stops behind what it follows where no policy trained from scratch
// does (docs/RESULTS.md "Waiting against crashing"). The result is a policy file for a training config's
// initial_policy; the fine-tuning is an ordinary xpmarl-train run.
//
// Iteration k: config.fragmentsPerIteration() fragments of the config's mixture labelled with the teacher's
// commands (fragment_collector.h). In the first `student_drives_from` iterations the teacher drives; after
// them the policy drives (sampled, as in training) and the teacher only labels the states it reaches (DAgger
// with beta 1, then 0: a clone trained only on the teacher's own states drifts off them and never learns to
// come back). Every batch is kept; the update (MappoTrainer::imitate) draws its minibatches from all of them,
// `epochs` times one batch's worth of minibatches per iteration. For M1/M5 the slots hold the commands of the
// higher-ranked observed agents, ranked by the sampled priority actor. The actors start as a training run of
// the same config starts (its seed and network settings); the fragments are those of a run with the seed
// deriveSeed(config.seed, {kImitationStream}), so they are not the fine-tuning run's own. Only the decision
// actor learns (the priority actor has no teacher and stays as initialised). The mixture's members may differ
// in their agent counts (scenario_mixture.h, AgentCounts::Mixed), e.g. 4-agent members beside cpm_full with 15
// agents: a policy's decision actor reads one agent's observation whatever the count.
//
// Files in DIR (created; must not hold an imitation already):
//   policy.pt        the actors after the last iteration (atomic; written at the end)
//   imitation.csv    one row per iteration: who drove, the episodes of that iteration's fragments and the fit
//                    of the weights BEFORE its update (so a row measures the fit on fragments not yet trained on)
//   config.json      the training config (pools expanded as in a training run, pools/ beside it)
//   imitation.json   teacher, iterations, epochs, lr, seeds, agents per member, SUMO version, command line
// A pure function of (config, options) for a given thread count. Minutes long, so not resumable.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "train_config.h"

namespace xpmarl {

constexpr std::uint64_t kImitationStream = 0x696d6974ULL;

struct ImitationOptions {
  std::string out_dir;
  int iterations = 20;  // >= 1
  int epochs = 10;      // one batch's worth of minibatches, times this, per iteration; >= 1
  int student_drives_from = 1;  // the first iteration in which the policy drives (>= iterations: never)
  double stop_weight = 1;       // the weight of the agent-steps where the teacher stops (MappoTrainer::imitate)
  double lr = 1e-3;     // Adam, constant, > 0
  int threads = 0;      // > 0 overrides config.torch_threads
  std::string command_line;
  std::ostream* progress = nullptr;  // one line per iteration
};

// Returns the iterations done. Throws Error (or ConfigError) naming the file or field.
int runImitation(const TrainConfig& config, const ImitationOptions& options);

}  // namespace xpmarl
