// The learner-worker sockets notice a dead link (training/rollout_socket.h): the options are really set.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include "core/error.h"
#include "rollout_socket.h"

namespace xpmarl {
namespace {

int option(int fd, int level, int name) {
  int value = -1;
  socklen_t size = sizeof value;
  EXPECT_EQ(::getsockopt(fd, level, name, &value, &size), 0);
  return value;
}

TEST(RolloutSocket, KeepAliveAndUserTimeoutEndASilentDeadLinkWithinSeconds) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(option(fd, SOL_SOCKET, SO_KEEPALIVE), 0) << "the kernel's default is off: the test would prove nothing";
  tuneRolloutSocket(fd);
  EXPECT_NE(option(fd, IPPROTO_TCP, TCP_NODELAY), 0);
  EXPECT_NE(option(fd, SOL_SOCKET, SO_KEEPALIVE), 0);
  const int idle = option(fd, IPPROTO_TCP, TCP_KEEPIDLE), interval = option(fd, IPPROTO_TCP, TCP_KEEPINTVL),
            count = option(fd, IPPROTO_TCP, TCP_KEEPCNT);
  EXPECT_LE(idle + interval * count, 15) << "a dead peer is noticed within 15 s of silence";
  EXPECT_GT(idle, 0);
  EXPECT_EQ(option(fd, IPPROTO_TCP, TCP_USER_TIMEOUT), 15000);
  ::close(fd);
}

TEST(RolloutSocket, ANonSocketIsAnErrorNamingTheOption) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  try {
    tuneRolloutSocket(pipe_fds[0]);
    ADD_FAILURE() << "a pipe took TCP options";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("setsockopt TCP_NODELAY"), std::string::npos) << e.what();
  }
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
}

}  // namespace
}  // namespace xpmarl
