#pragma once
// Private to the bridge: the two back ends behind SumoBridge::open.
#include <memory>
#include <string>
#include <vector>

#include "sim/sumo_bridge.h"

namespace xpmarl {

// Starts the embedded simulation with a full SUMO command line (args[0] is ignored by libsumo).
std::unique_ptr<SumoBridge> openLibsumo(const std::vector<std::string>& args);
// Starts `args[0]` (sumo or sumo-gui) as a TraCI server and connects to it.
std::unique_ptr<SumoBridge> startLibtraci(const std::vector<std::string>& args, int port);
// Connects to a SUMO server that is already running.
std::unique_ptr<SumoBridge> connectLibtraci(const std::string& host, int port, int client_order);

}  // namespace xpmarl
