#pragma once
// The paper's evaluation protocol (SPEC §6.2, §8): each model runs `runs` independent episodes of the testing
// scenario (default cpm_full: 15 agents, 1,199 recorded steps of a 1,200-step episode, colliding agents
// re-spawned), seeds 0..runs-1; per metric the single largest and smallest run are dropped and the median
// (and mean) of the rest is reported. A run is an xpmarl-sumo run (run_session.h) and a pure function of its
// model, seed and the protocol, so where it runs (which process, in which order) does not change it.
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_config.h"
#include "run_session.h"

namespace xpmarl {

class PolicySet;

struct EvalModel {
  std::string label;       // as given to --controller: NAME or NAME:POLICY
  std::string controller;  // rule, m1..m5
  std::string policy;      // m1..m5: a policy file or "random"; empty for rule
};

struct EvalProtocol {
  std::string scenario = "cpm_full";
  int runs = 32;
  int agents = 0;  // CAVs per run; 0: the scenario's (cpm_full: 15)
  int background = 0;
  bool sample_actions = false;             // learned models: sampled actions, seeded per run
  bool stale_respawn_observation = false;  // the reference's step order (SPEC §9.2), for every model
  bool zero_slots = false;  // an ablation for the models with action slots (m1, m3..m5): slots held at zero
  double rule_lookahead = 0;  // the rule-based models' pure-pursuit look-ahead in m; 0: the baseline's
  std::vector<EvalModel> models;
};
nlohmann::json toJson(const EvalProtocol& protocol);
EvalProtocol evalProtocolFromJson(const nlohmann::json& j);  // throws Error for a malformed one

// What a run gives the report: the run values of run_values.h, typed, and how the run ended. Small on
// purpose: an evaluation keeps one per run until the report (1,000s of runs).
struct EvalRun {
  std::string controller;  // the controller's name, as the run reports it
  bool learned_policy = false;
  std::optional<RunFailure> failure;  // set: the run stopped there; its values are those of the steps before
  std::vector<double> values;         // one per runValueDefs() entry, in that order
};
EvalRun evalRunOf(const RunResult& result);
// How a worker process hands a run to the parent (eval_jobs.h): the values under their runValueDefs() keys.
nlohmann::json toJson(const EvalRun& run);
EvalRun evalRunFromJson(const nlohmann::json& j);  // throws Error for a malformed one

// The configuration of run `seed` of a model.
RunConfig runConfigFor(const EvalProtocol& protocol, const EvalModel& model, std::uint64_t seed);

// Runs runs of the protocol in this process. Each model's policy file is loaded once, at construction (which
// so checks every one), and its weights are shared by all the runs of that model; the decision pipeline of
// each run is built anew from the run's seed, as xpmarl-sumo builds it.
class EvalRunner {
 public:
  explicit EvalRunner(const EvalProtocol& protocol);  // throws ConfigError listing every policy that fails
  ~EvalRunner();
  // The run's values; a run that failed part-way (run_session.h) gives those of the steps before the failure,
  // with the failure set.
  EvalRun run(int model, std::uint64_t seed) const;

 private:
  EvalProtocol protocol_;
  std::vector<std::shared_ptr<PolicySet>> policies_;  // per model; null for rule and random networks
};

// The report of a finished evaluation. results[m][seed]: model m's run `seed`.
// {"scenario", "runs", "agents", "background", "sample_actions", "stale_respawn_observation", "zero_slots",
//  "rule_lookahead" (only where set), "protocol",
//  "failed_runs" (how many in all), "metrics": [{"key", "title", "statistic", "plotted"}] (runValueDefs()),
//  "models": [{"model", "controller", "learned_policy", "runs": [{"seed", <every run value>}] (the complete runs),
//              "failed_runs": [{"seed", "step", "message"}], <statistic>: {"median", "mean"} (trimmedMedian and
//              trimmedMean over the complete runs; null if none)}]}
nlohmann::json evalReport(const EvalProtocol& protocol, const std::vector<std::vector<EvalRun>>& results);
// The medians as a Markdown table, one row per model, then a list of the failed runs if there are any.
std::string evalMarkdown(const nlohmann::json& report);
// "step N failed: <message>" for one entry of a model's "failed_runs".
std::string failedRunLine(const nlohmann::json& failed_run);
// One row per run: model, seed, every run value (runValueDefs() order).
std::string evalRunsCsv(const nlohmann::json& report);

}  // namespace xpmarl
