// xpmarl-train killed at any point (issue 19): SIGKILL during a rollout, during the PPO update, while a
// checkpoint is written and before the first checkpoint; each time `--resume` ends with the final weights and
// the train.csv of the uninterrupted run, bit for bit. A torn newest checkpoint is detected and the previous one
// used, with a one-line warning. Where the learner is comes from its status.json, not from sleeps.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "train_program.h"

namespace {

using xpmarl::test::kTrain;
using xpmarl::test::learningColumns;
using xpmarl::test::readFile;
using xpmarl::test::runTrain;

namespace fs = std::filesystem;

// Polls DIR/status.json until the learner reports `phase` at `iteration`, then SIGKILLs it. False if the
// learner ended first or 120 s passed.
bool killAt(pid_t pid, const fs::path& dir, int iteration, const std::string& phase) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    try {
      const nlohmann::json s = nlohmann::json::parse(readFile(dir / "status.json"));
      if (s.at("iteration") == iteration && s.at("phase") == phase) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
      }
    } catch (const std::exception&) {  // not written yet
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return false;
}

class TrainKill : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = fs::temp_directory_path() / ("xpmarl_kill_test_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_);
    cfg_ = base_ / "cfg.json";
    std::ofstream(cfg_) << R"({"model": "m1", "seed": 13, "frames_per_iteration": 512, "fragment_steps": 128,
      "torch_threads": 1, "checkpoint_every": 1, "training_mode": "reference",
      "ppo": {"iterations": 4, "epochs": 4, "minibatch": 256}})";
    reference_ = base_ / "uninterrupted";
    ASSERT_EQ(runTrain("--workers 0 --config " + cfg_.string() + " --out " + reference_.string(), base_ / "ref.log"), 0)
        << readFile(base_ / "ref.log");
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

  // Kills a fresh run at (iteration, phase), resumes it, and compares it with the uninterrupted run.
  void killAndResume(const std::string& name, int iteration, const std::string& phase) {
    const fs::path dir = base_ / name;
    const pid_t pid = xpmarl::test::startProgram({kTrain, "--workers", "0", "--config", cfg_.string(), "--out", dir.string()},
                                                 base_ / (name + ".log"));
    ASSERT_TRUE(killAt(pid, dir, iteration, phase)) << "never saw iteration " << iteration << " " << phase << "\n"
                                                    << readFile(base_ / (name + ".log"));
    ASSERT_EQ(runTrain("--workers 0 --resume " + dir.string(), base_ / (name + "-resume.log")), 0)
        << readFile(base_ / (name + "-resume.log"));
    expectSameRun(dir);
  }

  void expectSameRun(const fs::path& dir) {
    const std::string w = readFile(reference_ / "final_policy.pt");
    ASSERT_FALSE(w.empty());
    EXPECT_TRUE(readFile(dir / "final_policy.pt") == w) << dir << ": other final weights";
    EXPECT_EQ(readFile(dir / "best_policy.pt"), readFile(reference_ / "best_policy.pt")) << dir;
    EXPECT_EQ(learningColumns(dir / "train.csv"), learningColumns(reference_ / "train.csv")) << dir;
    for (const auto& e : fs::directory_iterator(dir))  // a write the kill cut short was redone
      EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }

  static fs::path base_, cfg_, reference_;
};

fs::path TrainKill::base_, TrainKill::cfg_, TrainKill::reference_;

TEST_F(TrainKill, DuringARollout) { killAndResume("rollout", 2, "rollout"); }
TEST_F(TrainKill, DuringThePpoUpdate) { killAndResume("update", 2, "update"); }
TEST_F(TrainKill, WhileACheckpointIsWritten) { killAndResume("checkpoint", 2, "checkpoint"); }
TEST_F(TrainKill, BeforeTheFirstCheckpoint) { killAndResume("first", 0, "update"); }

TEST_F(TrainKill, ATornCheckpointFallsBackToThePreviousOneWithAWarning) {
  const fs::path dir = base_ / "torn";
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg_.string() + " --out " + dir.string() + " --stop-after 3",
                     base_ / "torn1.log"),
            0);
  const fs::path newest = dir / "checkpoint_000003.pt";
  ASSERT_TRUE(fs::exists(newest));
  fs::resize_file(newest, fs::file_size(newest) / 2);
  ASSERT_EQ(runTrain("--workers 0 --resume " + dir.string(), base_ / "torn2.log"), 0) << readFile(base_ / "torn2.log");
  const std::string log = readFile(base_ / "torn2.log");
  EXPECT_NE(log.find("xpmarl-train: warning: "), std::string::npos) << log;
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  EXPECT_NE(log.find("resuming from the previous checkpoint 'checkpoint_000002.pt'"), std::string::npos) << log;
  expectSameRun(dir);
}

}  // namespace
