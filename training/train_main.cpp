// xpmarl-train: MAPPO training of the XP-MARL variants M1..M5 on the SUMO co-simulation (SPEC §7).
//   xpmarl-train --config training/configs/m1.json --out runs/m1 [--threads N] [--stop-after K]
//   xpmarl-train --resume runs/m1 [--threads N] [--stop-after K]
#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

#include <filesystem>
#include <thread>

#include "geometry/error.h"
#include "io/option_int.h"
#include "rollout_server.h"
#include "train_config.h"
#include "train_run.h"

namespace {

constexpr const char* kUsage =
    "usage: xpmarl-train --config FILE --out DIR [--threads N] [--stop-after K]\n"
    "       xpmarl-train --resume DIR [--threads N] [--stop-after K]\n"
    "       xpmarl-train worker --learner HOST:PORT\n"
    "  --config FILE    training config (training/configs/m1.json ... m5.json)\n"
    "  --out DIR        new run directory (config.json, run.json, train.csv, checkpoints, best_policy.pt)\n"
    "  --resume DIR     continue the run in DIR from its last checkpoint\n"
    "  --threads N      LibTorch threads (default: the config's torch_threads)\n"
    "  --stop-after K   stop once K iterations are done, with a checkpoint (the lr schedule keeps the\n"
    "                   config's horizon; --resume continues)\n"
    "  --workers N      rollout worker processes (default: the number of cores); 0: collect in this process\n"
    "  --listen A:P     the learner's address for workers (default 127.0.0.1:0, a free port); workers on other\n"
    "                   machines run `xpmarl-train worker --learner A:P`\n"
    "  --task-timeout S a worker that holds one fragment task longer than S seconds (default 300) is dropped\n"
    "                   (a started one is killed and restarted) and the task is collected again\n";

}  // namespace

int main(int argc, char** argv) {
  std::string config_path, out, resume;
  xpmarl::TrainOptions options;
  options.progress = &std::cout;
  if (argc >= 2 && std::string(argv[1]) == "worker") {
    if (argc != 4 || std::string(argv[2]) != "--learner") {
      std::cerr << "usage: xpmarl-train worker --learner HOST:PORT\n";
      return 2;
    }
    try {
      return xpmarl::runRolloutWorker(argv[3], std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "xpmarl-train worker: " << e.what() << "\n";
      return 2;
    }
  }
  options.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::error_code self_ec;
  options.program = std::filesystem::read_symlink("/proc/self/exe", self_ec).string();
  if (self_ec) options.program = argv[0];
  if (const char* k = std::getenv("XPMARL_TEST_KILL_WORKER_AFTER")) options.test_signal_worker_after = std::atoi(k);
  if (const char* k = std::getenv("XPMARL_TEST_STOP_WORKER_AFTER")) {
    options.test_signal_worker_after = std::atoi(k);
    options.test_signal = SIGSTOP;
  }
  for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw xpmarl::Error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--config") config_path = value();
      else if (a == "--out") out = value();
      else if (a == "--resume") resume = value();
      else if (a == "--threads") options.threads = xpmarl::parseOptionInt(a, value(), 1);
      else if (a == "--stop-after") options.stop_after = xpmarl::parseOptionInt(a, value(), 0);
      else if (a == "--workers") options.workers = xpmarl::parseOptionInt(a, value(), 0);
      else if (a == "--listen") options.listen = value();
      else if (a == "--task-timeout") options.task_timeout = xpmarl::parseOptionInt(a, value(), 1);
      else if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      } else
        throw xpmarl::Error("unknown argument '" + a + "'");
    }
    if (!resume.empty()) {
      if (!config_path.empty() || !out.empty()) throw xpmarl::Error("--resume DIR takes no --config or --out");
      options.out_dir = resume;
      xpmarl::resumeTraining(options);
    } else {
      if (config_path.empty() || out.empty()) throw xpmarl::Error("--config FILE and --out DIR are required");
      options.out_dir = out;
      xpmarl::startTraining(xpmarl::loadTrainConfig(config_path), options);
    }
  } catch (const xpmarl::Error& e) {
    std::cerr << "xpmarl-train: " << e.what() << "\n";
    if (argc <= 1) std::cerr << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "xpmarl-train: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
