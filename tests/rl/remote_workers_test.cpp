// Remote workers for real (issue 19): two network namespaces joined by a veth pair, the learner in one on its
// veth address (so it needs the secret), two workers in the other. The run's weights equal those of the same
// config collected in-process; with the link cut mid-run (`ip link set down`) for longer than the task timeout
// and then restored, the tasks are re-queued, the workers connect again, and the weights are still the same.
// Skips where network namespaces cannot be made (not root, no iproute2). Addresses are from 198.18.0.0/15, the
// range reserved for tests of network devices, and exist only inside the test's own namespaces.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "train_program.h"

namespace {

using xpmarl::test::kTrain;
using xpmarl::test::readFile;

namespace fs = std::filesystem;


bool sh(const std::string& cmd) {
  const int rc = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) && WEXITSTATUS(rc) == 0;
}

pid_t start(const std::string& netns, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{"ip", "netns", "exec", netns, kTrain};
  all.insert(all.end(), args.begin(), args.end());
  return xpmarl::test::startProgram(all, log);
}

class RemoteWorkers : public ::testing::Test {
 protected:
  void SetUp() override {
    tag_ = std::to_string(::getpid() % 100000);
    a_ = "xpl_a" + tag_;
    b_ = "xpl_b" + tag_;
    if (::geteuid() != 0 || !sh("ip netns add " + a_)) GTEST_SKIP() << "cannot make network namespaces here (needs root and iproute2)";
    made_ = true;
    ASSERT_TRUE(sh("ip netns add " + b_));
    ASSERT_TRUE(sh("ip link add va" + tag_ + " type veth peer name vb" + tag_));
    ASSERT_TRUE(sh("ip link set va" + tag_ + " netns " + a_));
    ASSERT_TRUE(sh("ip link set vb" + tag_ + " netns " + b_));
    ASSERT_TRUE(sh("ip -n " + a_ + " addr add 198.18.0.1/30 dev va" + tag_));
    ASSERT_TRUE(sh("ip -n " + b_ + " addr add 198.18.0.2/30 dev vb" + tag_));
    for (const std::string& ns : {a_, b_}) ASSERT_TRUE(sh("ip -n " + ns + " link set lo up"));
    ASSERT_TRUE(sh("ip -n " + a_ + " link set va" + tag_ + " up"));
    ASSERT_TRUE(sh("ip -n " + b_ + " link set vb" + tag_ + " up"));
    base_ = fs::temp_directory_path() / ("xpmarl_remote_" + tag_);
    fs::remove_all(base_);
    fs::create_directories(base_);
    secret_ = base_ / "run.secret";
    std::ofstream(secret_) << "a secret shared by learner and workers\n";
    ::chmod(secret_.c_str(), 0600);
    cfg_ = base_ / "cfg.json";
    std::ofstream(cfg_) << R"({"model": "m1", "seed": 17, "frames_per_iteration": 1024, "fragment_steps": 128,
      "torch_threads": 1, "checkpoint_every": 100, "ppo": {"iterations": 4, "epochs": 2, "minibatch": 512}})";
    local_ = base_ / "local";
    const int rc = std::system((kTrain + " --workers 0 --config " + cfg_.string() + " --out " + local_.string() +
                                " > " + (base_ / "local.log").string() + " 2>&1")
                                   .c_str());
    ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << readFile(base_ / "local.log");
  }
  void TearDown() override {
    if (!made_) return;
    sh("ip netns del " + a_);  // takes the veth pair with it
    sh("ip netns del " + b_);
    if (!HasFailure()) fs::remove_all(base_);
  }

  // The learner in namespace a, two workers in namespace b; cut: take b's end of the link down while the
  // learner collects iteration 1, for `down_seconds`. Returns the learner's run folder.
  fs::path runRemote(const std::string& name, double down_seconds) {
    const fs::path out = base_ / name, log = base_ / (name + ".log");
    const std::string port = "47" + tag_.substr(tag_.size() > 3 ? tag_.size() - 3 : 0);
    const pid_t learner = start(a_,
                                {"--workers", "0", "--listen", "198.18.0.1:" + port, "--secret-file", secret_.string(),
                                 "--task-timeout", "2", "--config", cfg_.string(), "--out", out.string()},
                                log);
    std::vector<pid_t> workers;
    for (int w = 0; w < 2; ++w)
      workers.push_back(start(b_, {"worker", "--learner", "198.18.0.1:" + port, "--secret-file", secret_.string()},
                              base_ / (name + "_worker" + std::to_string(w) + ".log")));
    if (down_seconds > 0) {
      for (int i = 0; i < 6000; ++i) {  // until the learner collects iteration 1 (status.json, not a sleep)
        try {
          const nlohmann::json s = nlohmann::json::parse(readFile(out / "status.json"));
          if (s.at("iteration") == 1 && s.at("phase") == "rollout") break;
        } catch (const std::exception&) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      EXPECT_TRUE(sh("ip -n " + b_ + " link set vb" + tag_ + " down"));
      std::this_thread::sleep_for(std::chrono::duration<double>(down_seconds));
      EXPECT_TRUE(sh("ip -n " + b_ + " link set vb" + tag_ + " up"));
    }
    int status = 0;
    ::waitpid(learner, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(log);
    for (pid_t w : workers) ::waitpid(w, nullptr, 0);
    return out;
  }

  std::string tag_, a_, b_;
  bool made_ = false;
  fs::path base_, secret_, cfg_, local_;
};

TEST_F(RemoteWorkers, OnAnotherHostGiveTheWeightsOfLocalCollection) {
  const fs::path out = runRemote("remote", 0);
  EXPECT_TRUE(readFile(out / "final_policy.pt") == readFile(local_ / "final_policy.pt")) << "remote workers changed the weights";
  EXPECT_NE(readFile(base_ / "remote.log").find("connected from 198.18.0.2:"), std::string::npos) << readFile(base_ / "remote.log");
}

TEST_F(RemoteWorkers, ALinkCutMidRunRequeuesTheTasksAndTrainingGoesOn) {
  const fs::path out = runRemote("cut", 4.0);
  const std::string log = readFile(base_ / "cut.log");
  EXPECT_NE(log.find("no fragment within the task timeout"), std::string::npos) << log;
  EXPECT_NE(log.find("goes back to the queue"), std::string::npos) << log;
  EXPECT_TRUE(readFile(out / "final_policy.pt") == readFile(local_ / "final_policy.pt")) << "the cut changed the weights";
}

}  // namespace
