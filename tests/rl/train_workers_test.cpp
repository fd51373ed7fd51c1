// xpmarl-train with rollout worker processes: a worker killed mid-iteration is replaced, its fragment is
// collected again, and the run ends with the same weights as in-process collection; a stopped (hung) worker
// times out the same way; malformed, oversized and unexpected frames close only the offending connection, and
// a learner fuzzed on loopback with hundreds of random and mutated frames rejects each and trains on unchanged;
// a learner that no worker joins fails after --worker-wait.
// Runs the built binary; the tests find the learner's workers themselves (/proc) and signal them.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rollout_protocol.h"

#include "train_program.h"

namespace {

using xpmarl::test::kTrain;
using xpmarl::test::readFile;
using xpmarl::test::runTrain;

namespace fs = std::filesystem;

const char* kConfig = R"({"model": "m1", "seed": 3, "frames_per_iteration": 512, "fragment_steps": 128,
  "torch_threads": 1, "checkpoint_every": 100, "ppo": {"iterations": 3, "epochs": 2, "minibatch": 256}})";

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("xpmarl_workers_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "config_in.json") << kConfig;
  return d;
}

// Starts xpmarl-train with `args` (its output into `log`) and returns its pid.
pid_t startTrain(std::vector<std::string> args, const fs::path& log) {
  args.insert(args.begin(), kTrain);
  return xpmarl::test::startProgram(args, log);
}

int waitExit(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool waitForText(const fs::path& log, const std::string& text, int seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (readFile(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Fields of /proc/PID/stat after the command name (which may hold blanks): [0] state, [1] ppid, ...
std::vector<std::string> procStat(pid_t pid) {
  const std::string text = readFile(fs::path("/proc") / std::to_string(pid) / "stat");
  std::vector<std::string> fields;
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return fields;
  std::istringstream in(text.substr(close + 1));
  for (std::string f; in >> f;) fields.push_back(f);
  return fields;
}

// The rollout workers that the learner started and that have connected (its log's "worker pid P connected"
// lines): a worker still starting holds no task, so signalling it would test nothing.
std::vector<pid_t> connectedWorkersOf(pid_t learner, const fs::path& log) {
  std::vector<pid_t> out;
  const std::string text = readFile(log), key = "worker pid ";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    std::size_t digits = 0;
    const pid_t pid = static_cast<pid_t>(std::stol(text.substr(at + key.size()), &digits));
    if (text.compare(at + key.size() + digits, 10, " connected") != 0) continue;
    const auto f = procStat(pid);
    if (f.size() > 1 && std::stol(f[1]) == learner) out.push_back(pid);
  }
  return out;
}

long cpuTicks(pid_t pid) {  // utime + stime
  const auto f = procStat(pid);
  return f.size() > 12 ? std::stol(f[11]) + std::stol(f[12]) : -1;
}

// Runs the tiny config in-process, then with 2 workers, and sends `signal` to one of the connected workers
// from outside once the learner has logged its first iteration: with SIGKILL at the moment the worker
// computes (it then holds a task of the second iteration), with SIGSTOP at once (a stopped worker keeps its
// connection, so it is given a task it never answers). Returns the workers run's log; `same_weights` tells
// whether both runs ended with identical weights.
struct SignalledRun {
  int rc = -1;
  std::string log;
  bool same_weights = false;
};
SignalledRun runLocallyAndSignalAWorker(const fs::path& d, int signal, const std::vector<std::string>& worker_args) {
  SignalledRun r;
  const std::string cfg = (d / "config_in.json").string();
  if (runTrain("--workers 0 --config " + cfg + " --out " + (d / "local").string(), d / "local.log") != 0) {
    r.log = readFile(d / "local.log");
    return r;
  }
  std::vector<std::string> args{"--workers", "2", "--config", cfg, "--out", (d / "workers").string()};
  args.insert(args.end(), worker_args.begin(), worker_args.end());
  const fs::path log = d / "workers.log";
  const pid_t learner = startTrain(args, log);
  if (waitForText(log, "iter 1/3", 300)) {
    const std::vector<pid_t> workers = connectedWorkersOf(learner, log);
    if (!workers.empty()) {
      const pid_t victim = workers.front();
      if (signal == SIGKILL) {
        const long idle = cpuTicks(victim);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (cpuTicks(victim) == idle && std::chrono::steady_clock::now() < deadline)
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      ::kill(victim, signal);
    }
  }
  r.rc = waitExit(learner);
  r.log = readFile(log);
  const std::string a = readFile(d / "local" / "final_policy.pt"), b = readFile(d / "workers" / "final_policy.pt");
  r.same_weights = !a.empty() && a == b;
  return r;
}

TEST(TrainWorkers, AWorkerKilledMidIterationIsReplacedAndTheRunMatchesInProcessCollection) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path d = freshDir("kill");
  const SignalledRun r = runLocallyAndSignalAWorker(d, SIGKILL, {});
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
  const SignalledRun r = runLocallyAndSignalAWorker(d, SIGSTOP, {"--task-timeout", "3"});
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.log.find("no fragment within the task timeout of 3 s"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("killed by signal 9; starting a new one"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("iter 3/3"), std::string::npos) << r.log;
  EXPECT_TRUE(r.same_weights) << "the timed-out worker changed the weights";
  if (!HasFailure()) fs::remove_all(d);
}

// Only remote workers (--workers 0 with a --listen address) and none comes: the run ends after --worker-wait
// with exit 2 and a line that says so, instead of waiting forever. A worker that did connect and left counts
// from when it left (the same clock), which the link-cut test of remote_workers_test.cpp lives with.
TEST(TrainWorkers, ALearnerThatNoWorkerJoinsFailsAfterTheWorkerWait) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path d = freshDir("alone");
  const auto start = std::chrono::steady_clock::now();
  const int rc = runTrain("--workers 0 --listen 127.0.0.1:0 --worker-wait 1.5 --config " +
                              (d / "config_in.json").string() + " --out " + (d / "run").string(),
                          d / "alone.log");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string log = readFile(d / "alone.log");
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("no rollout worker connected to port "), std::string::npos) << log;
  EXPECT_NE(log.find("for 1.5 s (--worker-wait) while iteration 0 needs 4 more fragments"), std::string::npos) << log;
  EXPECT_GE(seconds, 1.5);
  EXPECT_LT(seconds, 60) << "the learner waited far beyond --worker-wait";
  EXPECT_NE(runTrain("--workers 0 --listen 127.0.0.1:0 --worker-wait 0 --config " + (d / "config_in.json").string() +
                         " --out " + (d / "zero").string(),
                     d / "zero.log"),
            0);
  EXPECT_NE(readFile(d / "zero.log").find("--worker-wait"), std::string::npos) << readFile(d / "zero.log");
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
  const std::string log = readFile(d / "learner.log");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;
  for (const char* reason : {"bad magic", "frame too large", "a fragment before the hello",
                             "truncated message (fragment header)"})
    EXPECT_NE(log.find(reason), std::string::npos) << "no '" << reason << "' in:\n" << log;
  EXPECT_NE(log.find("iter 3/3"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(d / "run" / "final_policy.pt"));
  if (!HasFailure()) fs::remove_all(d);
}

// What a fuzzing peer sends: random bytes; a well-formed header (any type, any length up to 4 KiB) over random
// or short bodies; a valid hello with bytes flipped; a valid hello followed by a random "fragment" (the learner
// has handed that peer a task by then, so the fragment decoder itself reads the random body).
std::string fuzzFrame(std::mt19937& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  auto bytes = [&](std::size_t n) {
    std::string s(n, '\0');
    for (char& c : s) c = static_cast<char>(byte(rng));
    return s;
  };
  const std::string hello = xpmarl::encodeFrame(xpmarl::MessageType::Hello, xpmarl::encodeHello({}));
  switch (rng() % 4) {
    case 0:
      return bytes(1 + rng() % 200);
    case 1: {
      const std::uint32_t length = rng() % 4097;
      return header(static_cast<std::uint8_t>(rng() % 8), length) + bytes(rng() % 2 ? length : rng() % (length + 1));
    }
    case 2: {
      std::string m = hello;
      for (int k = 1 + rng() % 3; k > 0; --k) m[rng() % m.size()] = static_cast<char>(byte(rng));
      return m;
    }
    default: {
      const std::uint32_t length = rng() % 4097;
      return hello + header(5, length) + bytes(length);
    }
  }
}

// Connects, sends `bytes`, ends its side of the stream and waits (at most 10 s) until the learner closes
// the connection (an orderly close or a reset).
bool fuzzOnce(int port, const std::string& bytes) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bool closed = false;
  if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    ::send(s, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    ::shutdown(s, SHUT_WR);
    timeval tv{10, 0};
    ::setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    char buf[4096];
    ssize_t r;
    while ((r = ::recv(s, buf, sizeof buf, 0)) > 0) {
    }
    // A close with our bytes still unread in the learner's buffer arrives as a reset; a timeout is EAGAIN.
    closed = r == 0 || (r < 0 && errno == ECONNRESET);
  }
  ::close(s);
  return closed;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A learner that waits for remote workers (--workers 0 --listen) is fuzzed before any real worker exists: 300
// connections with random and mutated frames, each of which it must close with a logged reason. Then a real
// worker connects and the run ends with the weights of in-process collection: nothing a fuzzer sent got in.
TEST(TrainWorkers, ALearnerFuzzedOnLoopbackRejectsEveryBadFrameAndTrainsOnUnchanged) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path d = freshDir("fuzz");
  const std::string cfg = (d / "config_in.json").string();
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg + " --out " + (d / "local").string(), d / "local.log"), 0)
      << readFile(d / "local.log");
  const int port = freePort();
  const std::string address = "127.0.0.1:" + std::to_string(port);
  const fs::path log = d / "learner.log";
  const pid_t learner =
      startTrain({"--workers", "0", "--listen", address, "--config", cfg, "--out", (d / "remote").string()}, log);
  ASSERT_GT(learner, 0);
  bool listening = false;  // the learner is up once a plain connection is accepted and closed
  for (int k = 0; k < 200 && !listening; ++k) {
    listening = fuzzOnce(port, "x");
    if (!listening) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(listening) << readFile(log);
  std::mt19937 rng(20261216);
  constexpr int kFrames = 300;
  int closed = 0;
  for (int k = 0; k < kFrames; ++k) closed += fuzzOnce(port, fuzzFrame(rng));
  EXPECT_EQ(closed, kFrames) << "connections the learner did not close within 10 s";
  const pid_t worker = startTrain({"worker", "--learner", address}, d / "worker.log");
  const int rc = waitExit(learner);
  waitExit(worker);
  const std::string text = readFile(log);
  ASSERT_EQ(rc, 0) << text;
  EXPECT_GE(count(text, "closing the connection of"), static_cast<std::size_t>(kFrames + 1)) << text;
  EXPECT_EQ(count(text, "): \n"), 0u) << "a connection closed without a reason:\n" << text;
  const std::string a = readFile(d / "local" / "final_policy.pt"), b = readFile(d / "remote" / "final_policy.pt");
  EXPECT_TRUE(!a.empty() && a == b) << "the fuzzed run ended with other weights than in-process collection";
  if (!HasFailure()) fs::remove_all(d);
}

}  // namespace
