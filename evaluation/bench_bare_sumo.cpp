#include "bench_bare_sumo.h"

#include <chrono>

#include "sim/sumo_bridge.h"

namespace xpmarl {

BareSumoRun runBareSumo(const std::string& net, const std::vector<std::string>& route_files,
                        const std::vector<std::string>& additional_files, int vehicles, int steps) {
  SumoConnectionDef def;
  def.net_file = net;
  def.route_files = route_files;
  def.additional_files = additional_files;
  auto sumo = SumoBridge::open(def);
  const std::vector<std::string> routes = sumo->routeIds();
  int serial = 0;
  auto add = [&] {
    sumo->addVehicle("bg" + std::to_string(serial), routes[serial % routes.size()], "cpm_lab", "random_free", 0.0);
    ++serial;
  };
  for (int i = 0; i < vehicles; ++i) add();
  double driving = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 0; t < steps; ++t) {
    sumo->step();
    for (std::size_t k = sumo->arrivedIds().size(); k > 0; --k) add();  // a vehicle at its route's end: replaced
    driving += static_cast<double>(sumo->vehicleIds().size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sumo->close();
  return {steps, seconds, driving / steps};
}

}  // namespace xpmarl
