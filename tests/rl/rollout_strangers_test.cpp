// Who may connect to a learner (issue 19): a learner with a secret, two workers, and strangers on the
// same port: a peer without the secret, one with a wrong secret, a replayed handshake, an oversized first frame,
// a silent peer and 200 rapid connects. Each is closed with its logged reason, and the run ends with the
// weights of the undisturbed in-process run. Without a secret the learner refuses a non-loopback address.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rollout_auth.h"
#include "rollout_protocol.h"

#include "train_program.h"

namespace xpmarl {
namespace {

using xpmarl::test::kTrain;
using xpmarl::test::readFile;
using xpmarl::test::runTrain;

namespace fs = std::filesystem;

const std::string kSecret = "the run's secret: 0123456789abcdef";

int connectTo(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

void sendAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The learner's challenge: its first frame.
std::string readChallenge(int fd) {
  std::string frame(kFrameHeader + kNonceBytes, '\0');
  std::size_t got = 0;
  while (got < frame.size()) {
    const ssize_t n = ::recv(fd, frame.data() + got, frame.size() - got, 0);
    if (n <= 0) return "";
    got += static_cast<std::size_t>(n);
  }
  const FrameHeader h = decodeHeader(reinterpret_cast<const std::uint8_t*>(frame.data()));
  if (h.type != MessageType::Challenge || h.length != kNonceBytes) return "";
  return frame.substr(kFrameHeader);
}

// True when the learner closed the connection (EOF) within the receive timeout.
bool closedByLearner(int fd) {
  char buf[256];
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n == 0) return true;
    if (n < 0) return false;
  }
}

std::string hello() { return encodeFrame(MessageType::Hello, encodeHello({kProtocolVersion, 4242})); }

TEST(RolloutStrangers, AreClosedWithAReasonAndTheRunGoesOnUnharmed) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = fs::temp_directory_path() / ("xpmarl_strangers_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const fs::path secret = base / "run.secret", open_secret = base / "open.secret";
  std::ofstream(secret) << kSecret << "\n";
  std::ofstream(open_secret) << kSecret << "\n";
  ::chmod(secret.c_str(), 0600);
  ::chmod(open_secret.c_str(), 0644);
  const fs::path cfg = base / "cfg.json";
  std::ofstream(cfg) << R"({"model": "m2", "seed": 9, "frames_per_iteration": 512, "fragment_steps": 128,
    "torch_threads": 1, "checkpoint_every": 100, "ppo": {"iterations": 6, "epochs": 2, "minibatch": 256}})";

  // Refused before anything starts: beyond loopback without a secret, and a secret others can read.
  EXPECT_EQ(runTrain("--workers 1 --listen 0.0.0.0:0 --config " + cfg.string() + " --out " + (base / "x").string(),
                     base / "x.log"),
            2);
  EXPECT_NE(readFile(base / "x.log").find("not a loopback address"), std::string::npos) << readFile(base / "x.log");
  EXPECT_NE(readFile(base / "x.log").find("--secret-file"), std::string::npos);
  EXPECT_EQ(runTrain("--workers 1 --secret-file " + open_secret.string() + " --config " + cfg.string() + " --out " +
                         (base / "y").string(),
                     base / "y.log"),
            2);
  EXPECT_NE(readFile(base / "y.log").find("readable by others"), std::string::npos) << readFile(base / "y.log");

  const fs::path quiet = base / "quiet";
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + quiet.string(), base / "quiet.log"), 0)
      << readFile(base / "quiet.log");

  // The learner waits for remote workers, which the test starts only once the strangers are done: the run
  // cannot end (and close its port) while they are still knocking, however fast the machine.
  const fs::path busy = base / "busy", log = base / "busy.log";
  const pid_t learner = xpmarl::test::startProgram(
      {kTrain, "--workers", "0", "--listen", "127.0.0.1:0", "--secret-file", secret.string(), "--handshake-timeout",
       "1", "--worker-wait", "60", "--config", cfg.string(), "--out", busy.string()},
      log);
  int port = 0;
  const std::regex listening("rollout: listening on 127\\.0\\.0\\.1:([0-9]+)");
  for (int i = 0; i < 600 && port == 0; ++i) {
    std::smatch m;
    const std::string text = readFile(log);
    if (std::regex_search(text, m, listening)) port = std::stoi(m[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(port, 0) << readFile(log);

  {  // a worker without the secret: says hello first
    const int fd = connectTo(port);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(readChallenge(fd).size(), kNonceBytes);
    sendAll(fd, hello());
    EXPECT_TRUE(closedByLearner(fd));
    ::close(fd);
  }
  std::string recorded;
  {  // the right secret, once: its answer is recorded
    const int fd = connectTo(port);
    const std::string nonce = readChallenge(fd);
    recorded = encodeFrame(MessageType::Response, handshakeResponse(kSecret, nonce));
    sendAll(fd, recorded);
    ::close(fd);
  }
  {  // the recorded answer replayed on a new connection
    const int fd = connectTo(port);
    ASSERT_EQ(readChallenge(fd).size(), kNonceBytes);
    sendAll(fd, recorded);
    EXPECT_TRUE(closedByLearner(fd));
    ::close(fd);
  }
  {  // a wrong secret
    const int fd = connectTo(port);
    const std::string nonce = readChallenge(fd);
    sendAll(fd, encodeFrame(MessageType::Response, handshakeResponse("not the secret, but 16+ bytes", nonce)));
    EXPECT_TRUE(closedByLearner(fd));
    ::close(fd);
  }
  {  // an oversized first frame: only its header is sent
    const int fd = connectTo(port);
    readChallenge(fd);
    std::string header = encodeFrame(MessageType::Response, std::string(kResponseBytes, 'x')).substr(0, kFrameHeader);
    const std::uint32_t huge = 8u << 20;
    std::memcpy(&header[5], &huge, 4);
    sendAll(fd, header);
    EXPECT_TRUE(closedByLearner(fd));
    ::close(fd);
  }
  {  // a silent peer: closed after the 1 s handshake timeout
    const int fd = connectTo(port);
    readChallenge(fd);
    EXPECT_TRUE(closedByLearner(fd));
    ::close(fd);
  }
  int connected = 0;
  for (int i = 0; i < 200; ++i) {  // rapid connects
    const int fd = connectTo(port);
    connected += fd >= 0;
    if (fd >= 0) ::close(fd);
  }
  EXPECT_GT(connected, 0);

  std::vector<pid_t> workers;
  for (int w = 0; w < 2; ++w)
    workers.push_back(xpmarl::test::startProgram({kTrain, "worker", "--learner", "127.0.0.1:" + std::to_string(port),
                                                  "--secret-file", secret.string()},
                                                 base / ("worker" + std::to_string(w) + ".log")));
  int status = 0;
  ASSERT_EQ(::waitpid(learner, &status, 0), learner);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(log);
  for (const pid_t w : workers) {
    int worker_status = 0;
    ASSERT_EQ(::waitpid(w, &worker_status, 0), w);
    EXPECT_TRUE(WIFEXITED(worker_status) && WEXITSTATUS(worker_status) == 0);
  }
  const std::string text = readFile(log);
  for (const char* reason :
       {"the first frame is not the handshake response", "wrong handshake response", "a first frame of 8388608 bytes",
        "no hello within the handshake timeout of 1 s"})
    EXPECT_NE(text.find(reason), std::string::npos) << reason << "\n" << text;
  EXPECT_GE(std::count(text.begin(), text.end(), '\n'), 5);
  EXPECT_TRUE(readFile(busy / "final_policy.pt") == readFile(quiet / "final_policy.pt"))
      << "strangers changed the run's weights";
  if (!HasFailure()) fs::remove_all(base);
}

}  // namespace
}  // namespace xpmarl
