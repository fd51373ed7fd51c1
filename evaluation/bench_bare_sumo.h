#pragma once
// Bare SUMO through the bridge, the floor the co-simulation and decision benchmarks are compared with
// (docs/BENCHMARKS.md, issue 17): `vehicles` SUMO-driven vehicles on the loaded routes (taken in turn), topped up
// as they arrive, nothing else; only SUMO steps are timed.
#include <string>
#include <vector>

namespace xpmarl {

struct BareSumoRun {
  int steps = 0;
  double seconds = 0;        // of the SUMO steps alone
  double vehicles_mean = 0;  // SUMO-driven vehicles per step on average
};

// Throws Error (with SUMO's message) when the files do not load.
BareSumoRun runBareSumo(const std::string& net, const std::vector<std::string>& route_files,
                        const std::vector<std::string>& additional_files, int vehicles, int steps);

}  // namespace xpmarl
