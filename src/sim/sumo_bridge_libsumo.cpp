// Embedded SUMO (libsumo). The process-wide "one simulation at a time" rule of libsumo lives here only.
#include <libsumo/libsumo.h>

#include <algorithm>
#include <atomic>
#include <set>

#include "sim/sumo_bridge_backends.h"

namespace sumo_api = libsumo;
#define XPMARL_BRIDGE_CLASS LibsumoBridge
namespace xpmarl {
namespace {
std::atomic<bool> g_embedded_alive{false};
}
}  // namespace xpmarl
#include "sim/sumo_bridge_impl.inl"

namespace xpmarl {

void LibsumoBridge::onClosed() { g_embedded_alive = false; }

std::unique_ptr<SumoBridge> openLibsumo(const std::vector<std::string>& args) {
  if (g_embedded_alive.exchange(true))
    throw SumoError("embedded SUMO: a simulation is already running in this process (libsumo allows one)");
  try {
    sumo_api::Simulation::start(args);
  } catch (const std::exception& e) {
    g_embedded_alive = false;
    throw SumoError(e.what());
  }
  auto bridge = std::make_unique<LibsumoBridge>();
  bridge->markOpen();
  return bridge;
}

}  // namespace xpmarl
