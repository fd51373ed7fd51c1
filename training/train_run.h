#pragma once
// One training run in its output directory: the iteration loop (collect -> select best -> update ->
// log -> checkpoint), and resuming it.
//
// Files in DIR:
//   config.json            the resolved training config (what --resume reads back)
//   run.json               SUMO version, seeds, threads, command line, start time
//   train.csv              one row per iteration (see docs/TRAINING.md for the columns)
//   checkpoint_<k>.pt      full learner state after k iterations (the two newest are kept), written atomically
//   last_checkpoint.json   {"file", "iteration", "best_reward", "best_iteration"}: what --resume continues from
//   best_policy.pt         the policy file (xpmarl-sumo --controller m1 --policy FILE; Python torch.load)
//                          of the iteration with the highest mean episode reward: the weights that COLLECTED
//                          that iteration's episodes (the reward was measured with them)
//   best.json              {"iteration", "mean_episode_reward", ...} of best_policy.pt
//   final_policy.pt        the policy after the last iteration
#include <csignal>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "train_config.h"

namespace xpmarl {

struct TrainOptions {
  std::string out_dir;
  int stop_after = -1;       // stop (with a checkpoint) once this many iterations are done; -1: run to the end
  int threads = 0;           // >0 overrides config.torch_threads
  std::string command_line;  // recorded in run.json
  std::ostream* progress = nullptr;  // a log: one progress line per iteration (io/progress.h), rollout messages
  // Rollouts: workers > 0 starts that many worker processes (fork/exec of `program worker --learner ...`);
  // workers == 0 with an empty listen collects in this process; a listen address alone waits for remote
  // workers. The batch is the same either way (train_config.h).
  int workers = 0;
  std::string listen;                 // ADDR:PORT (default 127.0.0.1:0 when workers > 0)
  std::string program;                // this executable
  double task_timeout = 300;          // seconds a worker may hold one task (--task-timeout)
  std::string secret_file;            // --secret-file: required to listen beyond loopback (rollout_auth.h)
  double handshake_timeout = 10;      // seconds a new connection has to say hello (--handshake-timeout)
  double worker_wait = 600;           // seconds a collection may go without any connected worker (--worker-wait)
  // Set (to non-zero) from outside, e.g. by a signal handler: the run stops at the end of the iteration it is
  // in, with a checkpoint, as with --stop-after. Null: never.
  const volatile std::sig_atomic_t* stop_requested = nullptr;
};

// Starts a new run in options.out_dir (created; must not hold a run already). Returns the iterations done.
int startTraining(const TrainConfig& config, const TrainOptions& options);
// Continues the run in options.out_dir from its last checkpoint.
int resumeTraining(const TrainOptions& options);

}  // namespace xpmarl
