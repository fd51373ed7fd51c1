#include "rollout_server.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <boost/asio.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "env/xp_env.h"
#include "fragment_collector.h"
#include "rl/torch_policy.h"
#include "rollout_auth.h"
#include "rollout_protocol.h"
#include "rollout_socket.h"

namespace xpmarl {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;
namespace fs = std::filesystem;

void closeOnExec(int fd) { ::fcntl(fd, F_SETFD, ::fcntl(fd, F_GETFD) | FD_CLOEXEC); }

struct Connection {
  explicit Connection(tcp::socket s) : socket(std::move(s)) {}
  tcp::socket socket;
  std::array<std::uint8_t, kFrameHeader> header{};
  std::string body;
  std::deque<std::string> out;
  bool writing = false, open = true, hello = false, authenticated = false;
  std::string nonce;  // the challenge sent to it
  std::chrono::steady_clock::time_point accepted = std::chrono::steady_clock::now();
  std::int64_t sent_version = -1;
  int task = -1;
  std::chrono::steady_clock::time_point task_started;
  std::uint32_t pid = 0;
  std::string peer;
};
using ConnPtr = std::shared_ptr<Connection>;

constexpr std::uint32_t kMaxHandshakeFrame = 4096;  // a hello is 8 bytes, a handshake response 32

}  // namespace

struct RolloutServer::Impl {
  TrainConfig config;
  RolloutServerDef def;
  std::ostream* log;
  std::string secret;  // empty: no handshake
  std::string config_frame;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  asio::steady_timer timer{io};
  std::vector<ConnPtr> conns;
  std::set<pid_t> children;
  int restarts = 0, port = 0;
  int restarts_without_progress = 0;  // worker deaths since the last fragment arrived
  // The iteration being collected.
  bool active = false;
  std::uint64_t version = 0;
  int iteration = 0, received = 0;
  std::string weights_frame;
  std::deque<int> pending;
  std::vector<std::optional<Fragment>> results;

  void say(const std::string& s) {
    if (log) *log << "rollout: " << s << std::endl;
  }

  void startAccept() {
    acceptor.async_accept([this](const boost::system::error_code& ec, tcp::socket s) {
      if (ec) {
        if (ec != asio::error::operation_aborted) say("accept failed: " + ec.message());
        return;
      }
      closeOnExec(s.native_handle());
      try {
        tuneRolloutSocket(s.native_handle());
      } catch (const Error& e) {
        say(e.what());
        startAccept();
        return;
      }
      auto c = std::make_shared<Connection>(std::move(s));
      boost::system::error_code e2;
      const auto ep = c->socket.remote_endpoint(e2);
      c->peer = e2 ? "?" : ep.address().to_string() + ":" + std::to_string(ep.port());
      const auto waiting = std::count_if(conns.begin(), conns.end(), [](const ConnPtr& o) { return o->open && !o->hello; });
      conns.push_back(c);
      if (waiting >= def.max_pending_handshakes) {
        close(c, "too many connections waiting for their handshake (" + std::to_string(waiting) + ")");
      } else {
        c->authenticated = secret.empty();
        if (!secret.empty()) {
          c->nonce = randomNonce();
          send(c, encodeFrame(MessageType::Challenge, c->nonce));
        }
        readHeader(c);
      }
      startAccept();
    });
  }

  void readHeader(const ConnPtr& c) {
    asio::async_read(c->socket, asio::buffer(c->header), [this, c](const boost::system::error_code& ec, std::size_t) {
      if (ec) {
        close(c, ec == asio::error::eof ? "the peer closed the connection" : ec.message());
        if (ec == asio::error::eof) reapExiting(static_cast<pid_t>(c->pid));
        return;
      }
      FrameHeader h;
      try {
        h = decodeHeader(c->header.data());
      } catch (const ProtocolError& e) {
        return close(c, e.what());
      }
      if (!c->hello && h.length > kMaxHandshakeFrame)
        return close(c, "a first frame of " + std::to_string(h.length) + " bytes (at most " +
                            std::to_string(kMaxHandshakeFrame) + " before the hello)");
      c->body.assign(h.length, '\0');
      asio::async_read(c->socket, asio::buffer(c->body), [this, c, h](const boost::system::error_code& ec2, std::size_t) {
        if (ec2) return close(c, "connection lost inside a frame (" + ec2.message() + ")");
        handle(c, h.type);
        if (c->open) readHeader(c);
      });
    });
  }

  void handle(const ConnPtr& c, MessageType type) {
    try {
      if (!c->authenticated) {
        if (type != MessageType::Response)
          throw ProtocolError("the first frame is not the handshake response (type " +
                              std::to_string(static_cast<int>(type)) + "; a worker without --secret-file?)");
        if (!handshakeResponseMatches(secret, c->nonce, c->body))
          throw ProtocolError("wrong handshake response (not the run's secret, or an answer to another challenge)");
        c->authenticated = true;
      } else if (type == MessageType::Response) {
        throw ProtocolError("an unexpected handshake response");
      } else if (type == MessageType::Hello) {
        if (c->hello) throw ProtocolError("a second hello");
        c->pid = decodeHello(c->body).pid;
        c->hello = true;
        say("worker pid " + std::to_string(c->pid) + " connected from " + c->peer);
        send(c, config_frame);
        dispatch(c);
      } else if (type == MessageType::Fragment) {
        if (!c->hello) throw ProtocolError("a fragment before the hello");
        if (c->task < 0) throw ProtocolError("a fragment nobody asked for");
        Fragment f = decodeFragment(c->body);
        if (f.policy_version != version || f.iteration != iteration || f.index != c->task)
          throw ProtocolError("a fragment for version " + std::to_string(f.policy_version) + ", iteration " +
                              std::to_string(f.iteration) + ", index " + std::to_string(f.index) + "; asked for " +
                              std::to_string(version) + ", " + std::to_string(iteration) + ", " + std::to_string(c->task));
        if (f.steps != config.fragment_steps) throw ProtocolError("a fragment of the wrong length");
        results[c->task] = std::move(f);
        c->task = -1;
        ++received;
        restarts_without_progress = 0;
        dispatch(c);
      } else {
        throw ProtocolError("unexpected message type " + std::to_string(static_cast<int>(type)) + " from a worker");
      }
    } catch (const std::exception& e) {
      close(c, e.what());
    }
    c->body.clear();
  }

  void send(const ConnPtr& c, const std::string& frame) {
    c->out.push_back(frame);
    if (!c->writing) write(c);
  }
  void write(const ConnPtr& c) {
    c->writing = true;
    asio::async_write(c->socket, asio::buffer(c->out.front()), [this, c](const boost::system::error_code& ec, std::size_t) {
      if (ec) return close(c, "write failed (" + ec.message() + ")");
      c->out.pop_front();
      if (!c->out.empty() && c->open)
        write(c);
      else
        c->writing = false;
    });
  }

  void close(const ConnPtr& c, const std::string& reason) {
    if (!c->open) return;
    c->open = false;
    say("closing the connection of " + (c->pid ? "worker pid " + std::to_string(c->pid) : std::string("a peer")) +
        " (" + c->peer + "): " + reason);
    if (c->task >= 0 && active && !results[c->task]) {
      say("fragment " + std::to_string(c->task) + " of iteration " + std::to_string(iteration) +
          " goes back to the queue (its partial data is dropped)");
      pending.push_front(c->task);
    }
    c->task = -1;
    boost::system::error_code ignored;
    c->socket.close(ignored);
    dispatchAll();
  }

  void dispatch(const ConnPtr& c) {
    if (!active || !c->open || !c->hello || c->task >= 0 || pending.empty()) return;
    if (c->sent_version != static_cast<std::int64_t>(version)) {
      send(c, weights_frame);
      c->sent_version = static_cast<std::int64_t>(version);
    }
    c->task = pending.front();
    c->task_started = std::chrono::steady_clock::now();
    pending.pop_front();
    send(c, encodeFrame(MessageType::Task, encodeTask({version, iteration, c->task})));
  }
  void dispatchAll() {
    for (const ConnPtr& c : std::vector<ConnPtr>(conns)) dispatch(c);
  }

  void spawn() {
    const std::string learner = "127.0.0.1:" + std::to_string(port);
    const pid_t pid = ::fork();
    if (pid < 0) throw Error("cannot start a rollout worker (fork failed)");
    if (pid == 0) {
      // A group of its own: a Ctrl-C at the learner's terminal asks the learner to stop (train_main.cpp), not
      // the workers, whose lifetime the learner manages.
      ::setpgid(0, 0);
      if (def.secret_file.empty())
        ::execl(def.program.c_str(), def.program.c_str(), "worker", "--learner", learner.c_str(), (char*)nullptr);
      else
        ::execl(def.program.c_str(), def.program.c_str(), "worker", "--learner", learner.c_str(), "--secret-file",
                def.secret_file.c_str(), (char*)nullptr);
      ::_exit(127);
    }
    children.insert(pid);
  }

  // A worker we started has ended with `status` (reaped): say how, and start another.
  void replace(pid_t pid, int status) {
    children.erase(pid);
    std::string how = WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                          : "exited with status " + std::to_string(WEXITSTATUS(status));
    say("worker pid " + std::to_string(pid) + " " + how + "; starting a new one");
    ++restarts;
    ++restarts_without_progress;
    spawn();
  }

  // A worker of ours whose end closed its connection is exiting: its exit status follows the socket's close
  // within microseconds, so it is reaped and replaced now (waiting up to 50 ms) rather than at the next tick,
  // which a short run may not reach.
  void reapExiting(pid_t pid) {
    if (pid <= 0 || !children.count(pid)) return;
    for (int i = 0; i < 50; ++i) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) return replace(pid, status);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  void reap() {
    for (pid_t pid : std::set<pid_t>(children)) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) replace(pid, status);
    }
    conns.erase(std::remove_if(conns.begin(), conns.end(), [](const ConnPtr& c) { return !c->open; }), conns.end());
  }

  // A connection that has not said hello within the handshake timeout is dropped.
  void expireHandshakes() {
    const auto now = std::chrono::steady_clock::now();
    for (const ConnPtr& c : std::vector<ConnPtr>(conns))
      if (c->open && !c->hello &&
          std::chrono::duration<double>(now - c->accepted).count() > def.handshake_timeout_seconds) {
        std::ostringstream reason;
        reason << "no hello within the handshake timeout of " << def.handshake_timeout_seconds << " s";
        close(c, reason.str());
      }
  }

  // A connection that has held its task too long is dropped; a worker we started is killed and replaced at
  // once (a stopped or hung process cannot be trusted to recover by itself; SIGKILL ends even a stopped one, so
  // the wait is short).
  void expireTasks() {
    if (!active) return;
    const auto now = std::chrono::steady_clock::now();
    for (const ConnPtr& c : std::vector<ConnPtr>(conns)) {
      if (!c->open || c->task < 0) continue;
      if (std::chrono::duration<double>(now - c->task_started).count() <= def.task_timeout_seconds) continue;
      const pid_t pid = static_cast<pid_t>(c->pid);
      std::ostringstream reason;
      reason << "no fragment within the task timeout of " << def.task_timeout_seconds << " s";
      close(c, reason.str());
      if (pid > 0 && children.count(pid) && ::kill(pid, SIGKILL) == 0) {
        int status = 0;
        if (::waitpid(pid, &status, 0) == pid) replace(pid, status);
      }
    }
  }

  void tick() {
    timer.expires_after(std::chrono::milliseconds(200));
    timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      expireTasks();
      expireHandshakes();
      reap();
      tick();
    });
  }
};

RolloutServer::RolloutServer(const TrainConfig& config, const RolloutServerDef& def, std::ostream* log)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.config = config;
  m.def = def;
  m.log = log;
  if (!(def.task_timeout_seconds > 0)) throw Error("--task-timeout: expected seconds > 0");
  if (!(def.handshake_timeout_seconds > 0)) throw Error("--handshake-timeout: expected seconds > 0");
  if (!(def.worker_wait_seconds > 0)) throw Error("--worker-wait: expected seconds > 0");
  if (!def.secret_file.empty()) m.secret = readSecretFile(def.secret_file);
  m.config_frame = encodeFrame(MessageType::Config, toJson(config).dump());
  const auto [host, port] = splitHostPort(def.listen, "--listen");
  tcp::resolver resolver(m.io);
  boost::system::error_code ec;
  const auto endpoints = resolver.resolve(host, port, ec);
  if (ec || endpoints.empty()) throw Error("--listen '" + def.listen + "': " + ec.message());
  const tcp::endpoint ep = *endpoints.begin();
  if (m.secret.empty() && !isLoopbackAddress(ep.address().to_string()))
    throw Error("--listen '" + def.listen + "': not a loopback address, so workers must prove they know the run's "
                "secret: give --secret-file FILE (create one with: (umask 077; head -c 32 /dev/urandom | base64 > FILE))");
  m.acceptor.open(ep.protocol());
  m.acceptor.set_option(tcp::acceptor::reuse_address(true));
  m.acceptor.bind(ep, ec);
  if (ec) throw Error("--listen '" + def.listen + "': cannot bind (" + ec.message() + ")");
  m.acceptor.listen();
  closeOnExec(m.acceptor.native_handle());
  m.port = m.acceptor.local_endpoint().port();
  m.say("listening on " + ep.address().to_string() + ":" + std::to_string(m.port));
  m.startAccept();
  m.tick();
  for (int i = 0; i < def.workers; ++i) m.spawn();
}

RolloutServer::~RolloutServer() {
  Impl& m = *impl_;
  boost::system::error_code ignored;
  m.acceptor.close(ignored);
  // Done tells each worker that the run is over (it exits; without it a closed stream means "connect again").
  // Without blocking: a worker that does not read finds out when it cannot connect again.
  const std::string done = encodeFrame(MessageType::Done, "");
  for (const ConnPtr& c : m.conns) {
    if (c->open && c->hello && !c->writing) {
      c->socket.non_blocking(true, ignored);
      c->socket.write_some(asio::buffer(done), ignored);
      c->socket.shutdown(tcp::socket::shutdown_send, ignored);
    }
    c->socket.close(ignored);
  }
  // SIGKILL: a stopped or hung worker would never act on SIGTERM, and waitpid would wait forever.
  for (pid_t pid : m.children) ::kill(pid, SIGKILL);
  for (pid_t pid : m.children) ::waitpid(pid, nullptr, 0);
}

int RolloutServer::port() const { return impl_->port; }
int RolloutServer::restarts() const { return impl_->restarts; }

std::vector<Fragment> RolloutServer::collect(const PolicySet& policies, std::uint64_t version, int iteration) {
  Impl& m = *impl_;
  m.weights_frame = encodeFrame(MessageType::Weights, encodeWeights(version, policies.bytes()));
  m.version = version;
  m.iteration = iteration;
  const int fragments = m.config.fragmentsPerIteration();
  m.pending.clear();
  for (int f = 0; f < fragments; ++f) m.pending.push_back(f);
  m.results.assign(fragments, std::nullopt);
  m.received = 0;
  m.active = true;
  m.dispatchAll();
  auto last_connected = std::chrono::steady_clock::now();
  while (m.received < fragments) {
    m.io.run_one();  // returns at least every tick (200 ms)
    if (m.restarts_without_progress > 3 * std::max(1, m.def.workers) + 2)
      throw Error("rollout workers keep dying without delivering a fragment (" +
                  std::to_string(m.restarts_without_progress) + " restarts); see their messages above");
    const auto now = std::chrono::steady_clock::now();
    if (std::any_of(m.conns.begin(), m.conns.end(), [](const ConnPtr& c) { return c->open && c->hello; })) {
      last_connected = now;
    } else if (std::chrono::duration<double>(now - last_connected).count() > m.def.worker_wait_seconds) {
      std::ostringstream what;
      what << "no rollout worker connected to port " << m.port << " for " << m.def.worker_wait_seconds
           << " s (--worker-wait) while iteration " << iteration << " needs " << (fragments - m.received)
           << " more fragments; start workers with `xpmarl-train worker --learner ADDR:" << m.port << "`";
      throw Error(what.str());
    }
  }
  m.active = false;
  std::vector<Fragment> out;
  out.reserve(fragments);
  for (auto& r : m.results) out.push_back(std::move(*r));
  return out;
}

}  // namespace xpmarl
