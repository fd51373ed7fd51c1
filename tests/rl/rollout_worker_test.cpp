// The worker's side of a closed connection (training/rollout_worker.h): a learner that closes the stream
// without Done has dropped the worker (a task timeout; its run goes on), so the worker connects again; Done
// ends it with exit 0. A fake learner on loopback plays both, with the real `xpmarl-train worker`.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "rollout_protocol.h"
#include "train_config.h"
#include "train_program.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

// Accepts one connection within `seconds` (-1: none came).
int acceptWithin(int listener, int seconds) {
  pollfd p{listener, POLLIN, 0};
  if (::poll(&p, 1, seconds * 1000) != 1) return -1;
  return ::accept(listener, nullptr, nullptr);
}

// Reads exactly n bytes (false: the stream ended or timed out first).
bool recvAll(int fd, std::string& out, std::size_t n) {
  out.assign(n, '\0');
  for (std::size_t got = 0; got < n;) {
    const ssize_t k = ::recv(fd, out.data() + got, n - got, 0);
    if (k <= 0) return false;
    got += static_cast<std::size_t>(k);
  }
  return true;
}

// Reads the worker's first frame; true when it is a Hello of this protocol.
bool readsHello(int fd) {
  timeval tv{10, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string header, body;
  if (!recvAll(fd, header, kFrameHeader)) return false;
  const FrameHeader h = decodeHeader(reinterpret_cast<const std::uint8_t*>(header.data()));
  if (!recvAll(fd, body, h.length)) return false;
  return h.type == MessageType::Hello && decodeHello(body).version == kProtocolVersion;
}

TEST(RolloutWorker, ADroppedWorkerConnectsAgainAndDoneEndsIt) {
  ASSERT_TRUE(fs::exists(xpmarl::test::kTrain)) << xpmarl::test::kTrain << " is not built";
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(listener, 4), 0);
  socklen_t len = sizeof a;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&a), &len);
  const std::string learner = "127.0.0.1:" + std::to_string(ntohs(a.sin_port));
  const fs::path log = fs::temp_directory_path() / ("xpmarl_rollout_worker_" + std::to_string(::getpid()) + ".log");
  const pid_t worker = xpmarl::test::startProgram({xpmarl::test::kTrain, "worker", "--learner", learner}, log);

  const int first = acceptWithin(listener, 20);
  ASSERT_GE(first, 0) << "the worker did not connect";
  EXPECT_TRUE(readsHello(first));
  const std::string config = encodeFrame(MessageType::Config, toJson(TrainConfig{}).dump());
  ::send(first, config.data(), config.size(), MSG_NOSIGNAL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::close(first);  // dropped after the config, no Done: the run goes on without this connection
  const int second = acceptWithin(listener, 20);
  EXPECT_GE(second, 0) << "the worker did not connect again:\n" << xpmarl::test::readFile(log);
  if (second >= 0) {
    EXPECT_TRUE(readsHello(second));
    const std::string done = encodeFrame(MessageType::Done, "");
    ::send(second, done.data(), done.size(), MSG_NOSIGNAL);
    ::close(second);
  }
  int status = -1;
  for (int i = 0; i < 200 && ::waitpid(worker, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (::waitpid(worker, &status, WNOHANG) == 0) {  // still running after 10 s: not ended by Done
    ::kill(worker, SIGKILL);
    ::waitpid(worker, &status, 0);
    ADD_FAILURE() << "Done did not end the worker:\n" << xpmarl::test::readFile(log);
  } else {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << xpmarl::test::readFile(log);
  }
  EXPECT_NE(xpmarl::test::readFile(log).find("the learner closed the connection; connecting again"),
            std::string::npos)
      << xpmarl::test::readFile(log);
  ::close(listener);
  fs::remove(log);
}

}  // namespace
}  // namespace xpmarl
