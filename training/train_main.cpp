// xpmarl-train: MAPPO training of the XP-MARL variants M1..M5 on the SUMO co-simulation (SPEC §7).
//   xpmarl-train --config FILE --out DIR [--threads N] [--stop-after K] [--workers N] [--listen A:P]
//                [--task-timeout S]
//   xpmarl-train --resume DIR [--threads N] [--stop-after K] [--workers N] [--listen A:P] [--task-timeout S]
//   xpmarl-train worker --learner HOST:PORT
// SIGTERM or SIGINT: stops at the end of the current iteration with a checkpoint (exit 0; --resume continues);
// a second one ends it at once.
// Exit codes: 0 done, 2 bad input or a failure the project reports (one line on stderr), 3 an internal error.
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "cli.h"
#include "core/error.h"
#include "rollout_worker.h"
#include "train_config.h"
#include "train_run.h"

namespace {

// The one process-wide flag a signal handler may set: SIGTERM or SIGINT asks the run to stop at the end of its
// iteration, with a checkpoint (train_run.h); a second one ends the process at once.
volatile std::sig_atomic_t g_stop_requested = 0;

void onStopSignal(int sig) {
  if (g_stop_requested) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_stop_requested = 1;
}

int train(int argc, char** argv) {
  std::string config_path, out, resume, learner, worker_secret;
  xpmarl::TrainOptions options;
  options.progress = &std::cout;
  options.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  CLI::App app("MAPPO training of the XP-MARL variants M1..M5 on the SUMO co-simulation. A new run needs --config "
               "and --out; --resume continues one.",
               "xpmarl-train");
  xpmarl::configureApp(app);
  CLI::Option* config_option =
      app.add_option("--config", config_path, "training config (training/configs/m1.json ... m5.json)")
          ->type_name("FILE")
          ->check(xpmarl::inputFile());
  CLI::Option* out_option =
      app.add_option("--out", out,
                     "new run directory (config.json, run.json, train.csv, checkpoints, best_policy.pt)")
          ->type_name("DIR");
  app.add_option("--resume", resume, "continue the run in DIR from its last checkpoint")
      ->type_name("DIR")
      ->check(xpmarl::existingDirectory())
      ->excludes(config_option)
      ->excludes(out_option);
  app.add_option("--threads", options.threads, "LibTorch threads (default: the config's torch_threads)")
      ->type_name("N")
      ->default_str("")
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--stop-after", options.stop_after,
                 "stop once K iterations are done, with a checkpoint (the lr schedule keeps the config's horizon; "
                 "--resume continues); -1: run to the end")
      ->type_name("K")
      ->transform(xpmarl::integerAtLeast(-1));
  app.add_option("--workers", options.workers,
                 "rollout worker processes (default: the number of cores); 0: collect in this process")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(0));
  app.add_option("--listen", options.listen,
                 "the learner's address for workers (default 127.0.0.1:0, a free port); workers on other machines "
                 "run `xpmarl-train worker --learner A:P`")
      ->type_name("A:P")
      ->check(xpmarl::hostPort());
  app.add_option("--task-timeout", options.task_timeout,
                 "a worker that holds one fragment task longer than S seconds is dropped (a started one is killed "
                 "and restarted) and the task is collected again")
      ->type_name("S")
      ->transform(xpmarl::numberAbove(0));
  app.add_option("--secret-file", options.secret_file,
                 "the run's shared secret (required with a --listen address beyond loopback): every connection must "
                 "answer a challenge with it; not readable by others (create: (umask 077; head -c 32 /dev/urandom | "
                 "base64 > FILE))")
      ->type_name("FILE")
      ->check(xpmarl::inputFile());
  app.add_option("--handshake-timeout", options.handshake_timeout,
                 "a new connection that has not said hello (after the challenge, with a secret) within S seconds is "
                 "closed (default 10)")
      ->type_name("S")
      ->transform(xpmarl::numberAbove(0));
  app.add_option("--worker-wait", options.worker_wait,
                 "the run fails (exit 2) once no rollout worker has been connected for S seconds while it needs "
                 "fragments, instead of waiting forever for workers that do not come (default 600)")
      ->type_name("S")
      ->transform(xpmarl::numberAbove(0));
  CLI::App* worker = app.add_subcommand("worker", "a rollout worker: collects fragments for a learner until it is done");
  worker->add_option("--learner", learner, "the learner's --listen address")
      ->type_name("HOST:PORT")
      ->required()
      ->check(xpmarl::hostPort());
  worker->add_option("--secret-file", worker_secret, "the learner's --secret-file (the same secret)")
      ->type_name("FILE")
      ->check(xpmarl::inputFile());
  app.require_subcommand(0, 1);
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;

  if (worker->parsed()) return xpmarl::runRolloutWorker(learner, worker_secret, std::cerr);
  std::error_code self_ec;
  options.program = std::filesystem::read_symlink("/proc/self/exe", self_ec).string();
  if (self_ec) options.program = argv[0];
  for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);
  options.stop_requested = &g_stop_requested;
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGINT, onStopSignal);
  if (!resume.empty()) {
    options.out_dir = resume;
    xpmarl::resumeTraining(options);
  } else {
    if (config_path.empty() || out.empty())
      throw xpmarl::ConfigError({"a new run needs --config FILE and --out DIR (or --resume DIR; see --help)"});
    options.out_dir = out;
    const xpmarl::TrainConfig config = xpmarl::loadTrainConfig(config_path);
    if (!xpmarl::hasBaselineLookahead(config.teacher) && !config.teacher_guidance.enabled())
      throw xpmarl::ConfigError({config_path + ": 'teacher' is set, but without 'teacher_guidance' no training run "
                                 "uses it (it is xpmarl-imitate's teacher): add 'teacher_guidance' or leave it out"});
    xpmarl::startTraining(config, options);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-train", [&] { return train(argc, argv); }, 3);
}
