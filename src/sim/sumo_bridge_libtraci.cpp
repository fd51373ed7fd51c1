// SUMO over TraCI (libtraci): a server started here (sumo / sumo-gui) or one already running elsewhere.
#include <libsumo/libtraci.h>

#include <algorithm>
#include <csignal>
#include <set>

#include "sim/sumo_bridge_backends.h"

namespace sumo_api = libtraci;
#define XPMARL_BRIDGE_CLASS LibtraciBridge
#include "sim/sumo_bridge_impl.inl"

namespace xpmarl {
namespace {
constexpr int kStartRetries = 10;   // about 10 s: enough for sumo-gui to come up, bounded when it cannot
constexpr int kConnectRetries = 2;  // a server that is already running answers at once
}  // namespace

void LibtraciBridge::onClosed() {}

std::unique_ptr<SumoBridge> startLibtraci(const std::vector<std::string>& args, int port) {
  std::signal(SIGPIPE, SIG_IGN);
  try {
    sumo_api::Simulation::start(args, port > 0 ? port : -1, kStartRetries);
  } catch (const std::exception& e) {
    throw SumoError(std::string("could not start '") + args.front() + "': " + e.what());
  }
  auto bridge = std::make_unique<LibtraciBridge>();
  bridge->markOpen();
  return bridge;
}

std::unique_ptr<SumoBridge> connectLibtraci(const std::string& host, int port, int client_order) {
  // A server that goes away must surface as an error on the next call, not kill the process with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  const std::string where = host + ":" + std::to_string(port);
  try {
    sumo_api::Simulation::init(port, kConnectRetries, host);
  } catch (const std::exception& e) {
    throw SumoError("could not connect to SUMO at " + where + ": " + e.what());
  }
  try {
    if (client_order > 0) sumo_api::Simulation::setOrder(client_order);
  } catch (const std::exception& e) {
    throw SumoError("SUMO at " + where + " refused execution order " + std::to_string(client_order) + ": " + e.what());
  }
  auto bridge = std::make_unique<LibtraciBridge>();
  bridge->markOpen();
  return bridge;
}

}  // namespace xpmarl
