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

namespace {

namespace fs = std::filesystem;

const std::string kTrain = XPMARL_BINARY_DIR "/xpmarl-train";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// train.csv without its 4 timing columns.
std::vector<std::string> learningColumns(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::size_t cut = line.size();
    for (int k = 0; k < 4 && cut != std::string::npos; ++k) cut = line.rfind(',', cut - 1);
    rows.push_back(line.substr(0, cut));
  }
  return rows;
}

int runToEnd(const std::vector<std::string>& args, const fs::path& log) {
  std::string cmd = kTrain;
  for (const std::string& a : args) cmd += " '" + a + "'";
  const int rc = std::system((cmd + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(kTrain.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kTrain.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// Polls DIR/status.json until the learner reports `phase` at `iteration`, then SIGKILLs it. False if the
// learner ended first or 120 s passed.
bool killAt(pid_t pid, const fs::path& dir, int iteration, const std::string& phase) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    try {
      const nlohmann::json s = nlohmann::json::parse(read(dir / "status.json"));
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
    ASSERT_EQ(runToEnd({"--workers", "0", "--config", cfg_.string(), "--out", reference_.string()}, base_ / "ref.log"), 0)
        << read(base_ / "ref.log");
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

  // Kills a fresh run at (iteration, phase), resumes it, and compares it with the uninterrupted run.
  void killAndResume(const std::string& name, int iteration, const std::string& phase) {
    const fs::path dir = base_ / name;
    const pid_t pid = start({"--workers", "0", "--config", cfg_.string(), "--out", dir.string()}, base_ / (name + ".log"));
    ASSERT_TRUE(killAt(pid, dir, iteration, phase)) << "never saw iteration " << iteration << " " << phase << "\n"
                                                    << read(base_ / (name + ".log"));
    ASSERT_EQ(runToEnd({"--workers", "0", "--resume", dir.string()}, base_ / (name + "-resume.log")), 0)
        << read(base_ / (name + "-resume.log"));
    expectSameRun(dir);
  }

  void expectSameRun(const fs::path& dir) {
    const std::string w = read(reference_ / "final_policy.pt");
    ASSERT_FALSE(w.empty());
    EXPECT_TRUE(read(dir / "final_policy.pt") == w) << dir << ": other final weights";
    EXPECT_EQ(read(dir / "best_policy.pt"), read(reference_ / "best_policy.pt")) << dir;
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
  ASSERT_EQ(runToEnd({"--workers", "0", "--config", cfg_.string(), "--out", dir.string(), "--stop-after", "3"},
                     base_ / "torn1.log"),
            0);
  const fs::path newest = dir / "checkpoint_000003.pt";
  ASSERT_TRUE(fs::exists(newest));
  fs::resize_file(newest, fs::file_size(newest) / 2);
  ASSERT_EQ(runToEnd({"--workers", "0", "--resume", dir.string()}, base_ / "torn2.log"), 0) << read(base_ / "torn2.log");
  const std::string log = read(base_ / "torn2.log");
  EXPECT_NE(log.find("xpmarl-train: warning: "), std::string::npos) << log;
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  EXPECT_NE(log.find("resuming from the previous checkpoint 'checkpoint_000002.pt'"), std::string::npos) << log;
  expectSameRun(dir);
}

}  // namespace
