#pragma once
// One `xpmarl-sumo` run: an XpEnv on the configured scenario (a generic one from --net/--routes: testing
// rules of SPEC §3.2, i.e. an agent in a collision or at the entry/exit of an open path is re-spawned at
// once and the others keep running), `steps` control steps, metrics as in §6.2. Under training rules an
// episode that ends is followed by a full reset with episodeSeed(run seed, episode) (core/seed.h), as the
// rollout collector resets its fragments.
//
// A run that fails part-way (SUMO throws: a vehicle removed by another TraCI client, a route SUMO rejects at
// insertion; a command that is not finite; an output that cannot be written) ends with RunFailed: the FCD
// (SUMO is closed, so its XML is complete up to the last full step), the events CSV (a last "failed" row) and
// the result of the steps before the failure are kept, and what() is one line naming the step.
#include <map>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "controller.h"
#include "core/error.h"
#include "env/run_metrics.h"
#include "env/scenario.h"
#include "env/xp_env.h"
#include "run_config.h"

namespace xpmarl {

struct RunFailure {
  int step = 0;         // the control step that failed; steps 0..step-1 are complete and in the metrics
  std::string message;  // the cause: SUMO's message with the call and the vehicle, or our own
};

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
  std::optional<RunFailure> failure;  // set: the run stopped there (metrics JSON: "complete": false)
};

// The run failed at failure->step; partial holds the result of the steps before it.
struct RunFailed : Error {
  explicit RunFailed(RunResult partial);
  RunResult partial;
};

// A shortfall the caller should tell the user about, or "" : --background N asked for, but SUMO found room for
// fewer than 95 % of N on average (the rest waited in its insertion queue).
std::string backgroundShortfall(const RunResult& result);

// progress: where the progress line goes (nullptr: none). Throws RunFailed for a failure after the start
// (errors while SUMO loads or the outputs open are plain Errors: nothing has run).
RunResult runSession(const RunConfig& config, Controller& controller, std::ostream* progress);
nlohmann::json toJson(const RunResult& result);
// {"step", "message"}: how a failed run's failure reads in every JSON that carries it.
nlohmann::json toJson(const RunFailure& failure);
RunFailure runFailureFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception for a malformed one
// The environment of a run (resolveScenario, then the co-simulation settings: SUMO connection, outputs,
// background traffic, dynamics): what runSession drives and what the Python module steps. Fills config as
// resolveScenario does.
EnvDef envDefFor(RunConfig& config);
// Fills a scenario run's agents/steps/files and the vehicle type into config (throws ConfigError for a bad
// scenario). An explicitly given value (non-zero agents/steps, non-empty files or cav_type) wins.
Scenario resolveScenario(RunConfig& config);

}  // namespace xpmarl
