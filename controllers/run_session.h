#pragma once
// One `xpmarl-sumo` run: an XpEnv on the configured scenario (a generic one from --net/--routes: testing
// rules of SPEC §3.2, i.e. an agent in a collision or at the entry/exit of an open path is re-spawned at
// once and the others keep running), `steps` control steps, metrics as in §6.2. Under training rules an
// episode that ends is followed by a full reset with episodeSeed(run seed, episode) (core/seed.h), as the
// rollout collector resets its fragments.
#include <ostream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "controller.h"
#include "env/run_metrics.h"
#include "env/scenario.h"
#include "env/xp_env.h"
#include "run_config.h"

namespace xpmarl {

struct RunResult {
  RunConfig config;  // resolved: the scenario's values filled in
  RunMetricsSummary metrics;
  std::int64_t sumo_collisions = 0;  // SUMO's own collision records (its lane-based check)
  std::int64_t respawns = 0;
  std::int64_t episodes = 0;  // full resets after the first
  double reward_sum = 0;
  // Agent-vehicle collisions by who ran into whom (collision_attribution.h): contactKindName -> count of
  // agent collision records, every kind present (0 if none).
  std::map<std::string, std::int64_t> agent_vehicle_contacts;
  double world_vehicles_mean = 0;      // SUMO-driven vehicles in the world per step (route files, --background, ...)
  double background_running_mean = 0; // of the --background vehicles asked for, driving per step
  int background_running_max = 0;
  std::string scenario;
  std::string sumo_version;
  std::string controller;
  bool learned_policy = false;
  double wall_seconds = 0;
};

// A shortfall the caller should tell the user about, or "" : --background N asked for, but SUMO found room for
// fewer than 95 % of N on average (the rest waited in its insertion queue).
std::string backgroundShortfall(const RunResult& result);

// progress: where the progress line goes (nullptr: none).
RunResult runSession(const RunConfig& config, Controller& controller, std::ostream* progress);
nlohmann::json toJson(const RunResult& result);
// The environment of a run (resolveScenario, then the co-simulation settings: SUMO connection, outputs,
// background traffic, dynamics): what runSession drives and what the Python module steps. Fills config as
// resolveScenario does.
EnvDef envDefFor(RunConfig& config);
// Fills a scenario run's agents/steps/files and the vehicle type into config (throws ConfigError for a bad
// scenario). An explicitly given value (non-zero agents/steps, non-empty files or cav_type) wins.
Scenario resolveScenario(RunConfig& config);

}  // namespace xpmarl
