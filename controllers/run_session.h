#pragma once
// One `xpmarl-sumo` run: SUMO started as configured, agents spawned as in SPEC §3.1 (minimum spacing
// 0.2147 m), `steps` control steps with the testing rules of §3.2 (an agent in a collision, or touching
// the entry/exit of an open path, is re-spawned at once; the others keep running), metrics as in §6.2.
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "controller.h"
#include "env/run_metrics.h"
#include "io/run_config.h"

namespace xpmarl {

struct RunResult {
  RunMetricsSummary metrics;
  std::int64_t sumo_collisions = 0;  // SUMO's own collision records (its lane-based check)
  std::int64_t sumo_teleports = 0;
  std::int64_t respawns = 0;
  std::string sumo_version;
  std::string controller;
  bool learned_policy = false;
  double wall_seconds = 0;
};

// progress: where the progress line goes (nullptr: none).
RunResult runSession(const RunConfig& config, Controller& controller, std::ostream* progress);
nlohmann::json toJson(const RunResult& result, const RunConfig& config);

}  // namespace xpmarl
