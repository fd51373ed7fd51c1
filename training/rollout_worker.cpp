#include "rollout_worker.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <ostream>
#include <thread>

#include <boost/asio.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "fragment_collector.h"
#include "rl/torch_policy.h"
#include "rollout_auth.h"
#include "rollout_protocol.h"
#include "rollout_socket.h"

namespace xpmarl {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;

struct Frame {
  MessageType type;
  std::string body;
};

// One frame; nullopt when the learner closed the connection between frames.
std::optional<Frame> readFrame(tcp::socket& socket) {
  std::array<std::uint8_t, kFrameHeader> header{};
  boost::system::error_code ec;
  asio::read(socket, asio::buffer(header), ec);
  if (ec == asio::error::eof) return std::nullopt;
  if (ec) throw boost::system::system_error(ec);
  const FrameHeader h = decodeHeader(header.data());
  Frame f{h.type, std::string(h.length, '\0')};
  asio::read(socket, asio::buffer(f.body));
  return f;
}

// One connection: connect (retrying until the deadline), the handshake, then tasks until the learner says Done
// (true) or the connection is lost (false: the caller connects again). A learner that closes the connection
// without Done has dropped this worker (a task timeout, its restart): its run goes on, so connect again.
bool serve(const std::string& host, const std::string& port, const std::string& learner, const std::string& secret,
           std::chrono::steady_clock::time_point deadline, std::ostream& log) {
  asio::io_context io;
  tcp::socket socket(io);
  for (;;) {
    boost::system::error_code ec;
    tcp::resolver resolver(io);
    const auto endpoints = resolver.resolve(host, port, ec);
    if (!ec) asio::connect(socket, endpoints, ec);
    if (!ec) break;
    if (std::chrono::steady_clock::now() > deadline) throw Error("cannot connect to " + learner + ": " + ec.message());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  tuneRolloutSocket(socket.native_handle());
  std::optional<TrainConfig> config;
  std::unique_ptr<FragmentCollector> collector;
  std::optional<PolicySet> policy;
  std::uint64_t version = 0;
  bool said_hello = false;
  try {
    if (!secret.empty()) {
      const std::optional<Frame> challenge = readFrame(socket);
      if (!challenge) throw Error("the learner closed the connection before its challenge");
      if (challenge->type != MessageType::Challenge || challenge->body.size() != kNonceBytes)
        throw Error("the learner did not open with a challenge (it has no --secret-file?)");
      asio::write(socket, asio::buffer(encodeFrame(MessageType::Response, handshakeResponse(secret, challenge->body))));
    }
    asio::write(socket, asio::buffer(encodeFrame(
                            MessageType::Hello, encodeHello({kProtocolVersion, static_cast<std::uint32_t>(::getpid())}))));
    said_hello = true;
    for (;;) {
      const std::optional<Frame> f = readFrame(socket);
      if (!f && !config)
        throw Error("the learner closed the connection before sending its config (a wrong --secret-file? the "
                    "learner's log says why)");
      if (!f) {
        log << "xpmarl-train worker " << ::getpid() << ": the learner closed the connection; connecting again\n";
        return false;
      }
      if (f->type == MessageType::Done) return true;
      if (f->type == MessageType::Config) {
        nlohmann::json j;
        try {
          j = nlohmann::json::parse(f->body);
        } catch (const nlohmann::json::exception& e) {
          throw ProtocolError(std::string("config: not JSON (") + e.what() + ")");
        }
        config = trainConfigFromJson(j, "the learner's config");
        useTorchThreads(1);
        collector = std::make_unique<FragmentCollector>(*config);
      } else if (f->type == MessageType::Weights) {
        auto [v, bytes] = decodeWeights(f->body);
        policy.emplace(PolicySet::fromBytes(bytes, "the learner's weights"));
        version = v;
      } else if (f->type == MessageType::Task) {
        const Task t = decodeTask(f->body);
        if (!collector || !policy || t.version != version)
          throw ProtocolError("a task for weights version " + std::to_string(t.version) + " this worker does not hold");
        const Fragment fragment = collector->collect(*policy, version, t.iteration, t.index);
        asio::write(socket, asio::buffer(encodeFrame(MessageType::Fragment, encodeFragment(fragment))));
      } else if (f->type == MessageType::Challenge) {
        throw Error("the learner asks for a shared secret: give --secret-file FILE");
      } else {
        throw ProtocolError("unexpected message type " + std::to_string(static_cast<int>(f->type)) + " from the learner");
      }
    }
  } catch (const boost::system::system_error& e) {
    // The link failed under an established session (reset, broken pipe): the learner has put our task back;
    // connect again. Failing before the hello is the learner refusing us: not worth retrying.
    if (!said_hello) throw Error("the learner closed the connection during the handshake (" + std::string(e.what()) + ")");
    log << "xpmarl-train worker " << ::getpid() << ": lost the learner (" << e.what() << "); connecting again\n";
    return false;
  }
}

}  // namespace

int runRolloutWorker(const std::string& learner, const std::string& secret_file, std::ostream& log) {
  try {
    const std::string secret = secret_file.empty() ? "" : readSecretFile(secret_file);
    const auto [host, port] = splitHostPort(learner, "--learner");
    for (;;) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      if (serve(host, port, learner, secret, deadline, log)) return 0;
    }
  } catch (const std::exception& e) {
    log << "xpmarl-train worker " << ::getpid() << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace xpmarl
