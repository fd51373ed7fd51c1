// xpmarl-train with rollout worker processes: a worker killed mid-iteration is replaced, its fragment is
// collected again, and the run ends with the same weights as in-process collection; malformed, oversized and
// unexpected frames close only the offending connection. Runs the built binary.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "rollout_protocol.h"

namespace {

namespace fs = std::filesystem;

const std::string kTrain = XPMARL_BINARY_DIR "/xpmarl-train";
const char* kConfig = R"({"model": "m1", "seed": 3, "frames_per_iteration": 512, "fragment_steps": 128,
  "torch_threads": 1, "checkpoint_every": 100, "ppo": {"iterations": 3, "epochs": 2, "minibatch": 256}})";

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("xpmarl_workers_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "config_in.json") << kConfig;
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& args, const fs::path& log) {
  const int rc = std::system((kTrain + " " + args + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Runs the tiny config in-process and with 2 workers under a test hook (environment variable `hook` = 2:
// act on one connected worker after 2 fragments). Returns the workers run's log; `same_weights` tells
// whether both runs ended with identical weights.
struct HookedRun {
  int rc = -1;
  std::string log;
  bool same_weights = false;
};
HookedRun runLocallyAndWithAWorkerHook(const fs::path& d, const char* hook, const std::string& worker_args) {
  HookedRun r;
  const std::string cfg = (d / "config_in.json").string();
  if (run("--workers 0 --config " + cfg + " --out " + (d / "local").string(), d / "local.log") != 0) {
    r.log = read(d / "local.log");
    return r;
  }
  ::setenv(hook, "2", 1);
  r.rc = run("--workers 2 " + worker_args + " --config " + cfg + " --out " + (d / "workers").string(), d / "workers.log");
  ::unsetenv(hook);
  r.log = read(d / "workers.log");
  const std::string a = read(d / "local" / "final_policy.pt"), b = read(d / "workers" / "final_policy.pt");
  r.same_weights = !a.empty() && a == b;
  return r;
}

TEST(TrainWorkers, AWorkerKilledMidIterationIsReplacedAndTheRunMatchesInProcessCollection) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path d = freshDir("kill");
  const HookedRun r = runLocallyAndWithAWorkerHook(d, "XPMARL_TEST_KILL_WORKER_AFTER", "");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.log.find("killed by signal 9; starting a new one"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("goes back to the queue"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("iter 3/3"), std::string::npos) << r.log;
  EXPECT_TRUE(r.same_weights) << "worker collection changed the weights";
  if (!HasFailure()) fs::remove_all(d);
}

TEST(TrainWorkers, AHungWorkerTimesOutIsReplacedAndTheRunMatchesInProcessCollection) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path d = freshDir("hang");
  // SIGSTOP: the worker keeps its connection open but never answers.
  const HookedRun r = runLocallyAndWithAWorkerHook(d, "XPMARL_TEST_STOP_WORKER_AFTER", "--task-timeout 3");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.log.find("no fragment within the task timeout of 3 s"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("killed by signal 9; starting a new one"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("iter 3/3"), std::string::npos) << r.log;
  EXPECT_TRUE(r.same_weights) << "the timed-out worker changed the weights";
  if (!HasFailure()) fs::remove_all(d);
}

int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(s);
  return ntohs(a.sin_port);
}

// Connects (retrying while the learner starts), sends bytes, waits until the learner closes the connection.
bool sendAndExpectClose(int port, const std::string& bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
      ::send(s, bytes.data(), bytes.size(), MSG_NOSIGNAL);
      char buf[4096];
      timeval tv{10, 0};
      ::setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
      ssize_t r;
      while ((r = ::recv(s, buf, sizeof buf, 0)) > 0) {
      }  // what the learner sends a fake worker (config, weights, a task), then 0: closed by the learner
      ::close(s);
      return r == 0;
    }
    ::close(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

std::string header(std::uint8_t type, std::uint32_t length) {
  std::string h = "XPMT";
  h.push_back(static_cast<char>(type));
  h.append(reinterpret_cast<const char*>(&length), 4);
  return h;
}

TEST(TrainWorkers, BadFramesCloseOnlyThatConnection) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path d = freshDir("frames");
  const int port = freePort();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = ::open((d / "learner.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    const std::string listen = "127.0.0.1:" + std::to_string(port);
    const std::string cfg = (d / "config_in.json").string(), out = (d / "run").string();
    ::execl(kTrain.c_str(), kTrain.c_str(), "--workers", "1", "--listen", listen.c_str(), "--config", cfg.c_str(),
            "--out", out.c_str(), (char*)nullptr);
    ::_exit(127);
  }
  EXPECT_TRUE(sendAndExpectClose(port, "GARBAGE!!"));
  EXPECT_TRUE(sendAndExpectClose(port, header(5, 0xFFFFFFFFu)));
  EXPECT_TRUE(sendAndExpectClose(port, header(5, 4) + "abcd"));  // a fragment before any hello
  std::string hello = header(1, 8);
  const std::uint32_t hv[2] = {xpmarl::kProtocolVersion, 4242};
  hello.append(reinterpret_cast<const char*>(hv), 8);
  EXPECT_TRUE(sendAndExpectClose(port, hello + header(5, 5) + "short"));  // a truncated fragment
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string log = read(d / "learner.log");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;
  for (const char* reason : {"bad magic", "frame too large", "a fragment before the hello",
                             "truncated message (fragment header)"})
    EXPECT_NE(log.find(reason), std::string::npos) << "no '" << reason << "' in:\n" << log;
  EXPECT_NE(log.find("iter 3/3"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(d / "run" / "final_policy.pt"));
  if (!HasFailure()) fs::remove_all(d);
}

}  // namespace
