// xpmarl-train asked to stop (SIGTERM, as a session's end or a scheduler sends it): the run ends at the end of
// the iteration it is in, with a checkpoint of it and exit 0, and --resume continues to the weights of the
// uninterrupted run. With rollout workers, the workers are stopped with it.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "train_program.h"

namespace {

using xpmarl::test::kTrain;
using xpmarl::test::readFile;
using xpmarl::test::runTrain;

namespace fs = std::filesystem;

TEST(TrainSignal, SigtermStopsAfterTheIterationWithACheckpointAndResumeEndsLikeTheWholeRun) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = fs::temp_directory_path() / ("xpmarl_signal_test_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  std::ofstream(base / "cfg.json") << R"({"model": "m2", "seed": 4, "frames_per_iteration": 256,
    "fragment_steps": 128, "torch_threads": 1, "checkpoint_every": 100,
    "ppo": {"iterations": 6, "epochs": 2, "minibatch": 128}})";
  const std::string cfg = (base / "cfg.json").string();
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg + " --out " + (base / "whole").string(), base / "whole.log"), 0)
      << readFile(base / "whole.log");

  const fs::path run = base / "stopped", log = base / "stopped.log";
  const pid_t pid = xpmarl::test::startProgram({kTrain, "--workers", "2", "--config", cfg, "--out", run.string()}, log);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (readFile(log).find("iter 1/6") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string text = readFile(log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  EXPECT_NE(text.find("stopped on request after iteration"), std::string::npos) << text;
  const nlohmann::json last = nlohmann::json::parse(readFile(run / "last_checkpoint.json"));
  const int stopped_at = last.at("iteration").get<int>();
  EXPECT_GE(stopped_at, 1);
  EXPECT_LT(stopped_at, 6) << "the signal came before the end of the run";
  EXPECT_EQ(xpmarl::test::learningColumns(run / "train.csv").size(), static_cast<std::size_t>(stopped_at + 1))
      << "every finished iteration is in the checkpoint and the log";
  EXPECT_FALSE(fs::exists(run / "final_policy.pt"));
  ASSERT_EQ(runTrain("--workers 0 --resume " + run.string(), base / "resume.log"), 0) << readFile(base / "resume.log");
  EXPECT_TRUE(readFile(run / "final_policy.pt") == readFile(base / "whole" / "final_policy.pt"))
      << "the stopped and resumed run ended with other weights";
  if (!HasFailure()) fs::remove_all(base);
}

}  // namespace
