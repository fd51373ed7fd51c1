#include "eval_protocol.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "controller_factory.h"
#include "core/error.h"
#include "env/observation.h"
#include "io/paths.h"
#include "learned_controllers.h"
#include "run_session.h"
#include "xp/model_variant.h"

namespace xpmarl {
namespace {

// The metrics with a median and mean in the report (the first six as before, then the reference's CD).
const std::vector<std::string>& statKeys() {
  static const std::vector<std::string> keys{"collision_rate_agent_agent", "collision_rate_agent_lane",
                                             "collision_rate_total",       "relative_average_speed",
                                             "centerline_deviation",       "collision_rate_agent_vehicle",
                                             "centerline_deviation_reference"};
  return keys;
}

// SPEC §6.2: drop the single max and min, then the median of the rest.
struct Stat {
  double median = 0, mean = 0;
};
Stat trimmed(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.size() > 2) v = std::vector<double>(v.begin() + 1, v.end() - 1);
  Stat s;
  if (v.empty()) return s;
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  for (double x : v) s.mean += x / static_cast<double>(n);
  return s;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Integers as integers, other numbers with 17 significant digits (they read back to the same double).
std::string csvNumber(const nlohmann::json& v) {
  if (v.is_number_integer()) return v.dump();
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
  return buf;
}

}  // namespace

nlohmann::json toJson(const EvalProtocol& p) {
  nlohmann::json models = nlohmann::json::array();
  for (const EvalModel& m : p.models)
    models.push_back({{"label", m.label}, {"controller", m.controller}, {"policy", m.policy}});
  return {{"scenario", p.scenario},
          {"runs", p.runs},
          {"agents", p.agents},
          {"background", p.background},
          {"sample_actions", p.sample_actions},
          {"stale_respawn_observation", p.stale_respawn_observation},
          {"zero_slots", p.zero_slots},
          {"models", models}};
}

EvalProtocol evalProtocolFromJson(const nlohmann::json& j) {
  try {
    EvalProtocol p;
    p.scenario = j.at("scenario").get<std::string>();
    p.runs = j.at("runs").get<int>();
    p.agents = j.at("agents").get<int>();
    p.background = j.at("background").get<int>();
    p.sample_actions = j.at("sample_actions").get<bool>();
    p.stale_respawn_observation = j.at("stale_respawn_observation").get<bool>();
    p.zero_slots = j.at("zero_slots").get<bool>();
    for (const auto& m : j.at("models"))
      p.models.push_back({m.at("label").get<std::string>(), m.at("controller").get<std::string>(),
                          m.at("policy").get<std::string>()});
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("evaluation protocol: ") + e.what());
  }
}

const std::vector<std::string>& runValueKeys() {
  static const std::vector<std::string> keys{"steps",
                                             "collision_rate_agent_agent",
                                             "collision_rate_agent_lane",
                                             "collision_rate_total",
                                             "collision_rate_agent_vehicle",
                                             "relative_average_speed",
                                             "centerline_deviation",
                                             "centerline_deviation_reference",
                                             "mean_speed",
                                             "mean_centerline_distance",
                                             "sumo_collisions",
                                             "respawns",
                                             "episodes",
                                             "mean_reward_per_agent_step"};
  return keys;
}

RunConfig runConfigFor(const EvalProtocol& p, const EvalModel& m, std::uint64_t seed) {
  RunConfig c;
  c.scenario = p.scenario;
  c.agents = p.agents;  // 0: the scenario's
  c.steps = 0;
  c.seed = seed;
  c.background = p.background;
  c.controller = m.controller;
  c.policy = m.policy;
  c.sample_actions = p.sample_actions && m.controller != "rule";
  c.stale_respawn_observation = p.stale_respawn_observation;
  c.zero_slots = p.zero_slots && controllerHasActionSlots(m.controller);
  c.progress = false;
  return c;
}

EvalRunner::EvalRunner(const EvalProtocol& protocol) : protocol_(protocol) {
  std::vector<std::string> problems;
  std::map<std::string, std::shared_ptr<PolicySet>> loaded;  // one load per file, whichever models share it
  for (const EvalModel& m : protocol_.models) {
    policies_.emplace_back();
    if (m.controller == "rule" || m.policy == "random") continue;
    const std::string where = "--controller " + m.label;
    const std::size_t before = problems.size();
    checkReadableFile(where + ": policy", m.policy, problems);
    if (problems.size() > before) continue;
    try {
      auto& set = loaded[m.policy];
      if (!set) set = std::make_shared<PolicySet>(PolicySet::load(m.policy));
      checkPolicyFits(parseModelVariant(m.controller), *set, m.policy);
      policies_.back() = set;
    } catch (const Error& e) {
      loaded.erase(m.policy);
      problems.push_back(where + ": " + e.what());
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
}

EvalRunner::~EvalRunner() = default;

nlohmann::json EvalRunner::run(int model, std::uint64_t seed) const {
  const EvalModel& m = protocol_.models.at(static_cast<std::size_t>(model));
  const RunConfig c = runConfigFor(protocol_, m, seed);
  const auto controller = makeController(controllerSpec(c), policies_[static_cast<std::size_t>(model)]);
  try {
    return toJson(runSession(c, *controller, nullptr));
  } catch (const RunFailed& failed) {
    return toJson(failed.partial);  // "complete": false; the report lists it and leaves it out of the statistics
  }
}

nlohmann::json evalReport(const EvalProtocol& p, const std::vector<std::vector<nlohmann::json>>& results) {
  nlohmann::json report{{"scenario", p.scenario},
                        {"runs", p.runs},
                        {"agents", p.agents},
                        {"background", p.background},
                        {"sample_actions", p.sample_actions},
                        {"stale_respawn_observation", p.stale_respawn_observation},
                        {"zero_slots", p.zero_slots},
                        {"protocol", "seeds 0..runs-1; per metric drop the max and min run, median of the rest"},
                        {"models", nlohmann::json::array()}};
  std::size_t failed_total = 0;
  for (std::size_t mi = 0; mi < p.models.size(); ++mi) {
    const std::vector<nlohmann::json>& runs = results.at(mi);
    if (runs.empty()) throw Error("evaluation: no runs of model " + p.models[mi].label);
    nlohmann::json per_run = nlohmann::json::array(), failed = nlohmann::json::array();
    std::vector<std::vector<double>> values(statKeys().size());
    for (std::size_t seed = 0; seed < runs.size(); ++seed) {
      const nlohmann::json& r = runs[seed];
      if (!r.at("complete").get<bool>()) {
        const nlohmann::json& f = r.at("failure");
        failed.push_back({{"seed", seed}, {"step", f.at("step")}, {"message", f.at("message")}});
        continue;
      }
      nlohmann::json row{{"seed", seed}};
      for (const std::string& k : runValueKeys()) row[k] = r.at(k);
      per_run.push_back(row);
      for (std::size_t k = 0; k < statKeys().size(); ++k) values[k].push_back(r.at(statKeys()[k]).get<double>());
    }
    nlohmann::json entry{{"model", p.models[mi].label},
                         {"slots_zeroed", p.zero_slots && controllerHasActionSlots(p.models[mi].controller)},
                         {"controller", runs.front().at("controller")},
                         {"learned_policy", runs.front().at("learned_policy")},
                         {"runs", per_run},
                         {"failed_runs", failed}};
    for (std::size_t k = 0; k < statKeys().size(); ++k) {
      if (values[k].empty()) {  // every run failed: there is nothing to take a median of
        entry[statKeys()[k]] = {{"median", nullptr}, {"mean", nullptr}};
        continue;
      }
      const Stat s = trimmed(values[k]);
      entry[statKeys()[k]] = {{"median", s.median}, {"mean", s.mean}};
    }
    failed_total += failed.size();
    report["models"].push_back(entry);
  }
  report["failed_runs"] = failed_total;
  return report;
}

std::string evalMarkdown(const nlohmann::json& report) {
  std::string md =
      "| model | CR A-A (%) | CR A-L (%) | CR total (%) | CR A-V (%) | rel. avg. speed (%) | CD (%) "
      "| CD, reference's definition (%) | learned |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  std::string failures;
  for (const auto& e : report.at("models")) {
    auto median = [&](const char* key, const char* format) {
      const nlohmann::json& v = e.at(key).at("median");
      if (v.is_null()) return std::string("n/a");
      char buf[40];
      std::snprintf(buf, sizeof buf, format, v.get<double>());
      return std::string(buf);
    };
    const std::string model = e.at("model").get<std::string>();
    const std::string label = model + (e.value("slots_zeroed", false) ? " (action slots held at 0)" : "");
    md += "| " + label + " | " + median("collision_rate_agent_agent", "%.3f") + " | " +
          median("collision_rate_agent_lane", "%.3f") + " | " + median("collision_rate_total", "%.3f") + " | " +
          median("collision_rate_agent_vehicle", "%.3f") + " | " + median("relative_average_speed", "%.2f") + " | " +
          median("centerline_deviation", "%.2f") + " | " + median("centerline_deviation_reference", "%.2f") + " | " +
          (e.at("learned_policy").get<bool>() ? "yes" : "no") + " |\n";
    for (const auto& f : e.at("failed_runs"))
      failures += "- " + model + " seed " + f.at("seed").dump() + ": " + failedRunLine(f) + "\n";
  }
  if (!failures.empty()) md += "\nFailed runs, not in the medians:\n" + failures;
  return md;
}

std::string failedRunLine(const nlohmann::json& f) {
  return "step " + f.at("step").dump() + " failed: " + f.at("message").get<std::string>();
}

std::string evalRunsCsv(const nlohmann::json& report) {
  std::string csv = "model,seed";
  for (const std::string& k : runValueKeys()) csv += "," + k;
  csv += "\n";
  for (const auto& e : report.at("models")) {
    const std::string model = csvField(e.at("model").get<std::string>());
    for (const auto& r : e.at("runs")) {
      csv += model + "," + r.at("seed").dump();
      for (const std::string& k : runValueKeys()) csv += "," + csvNumber(r.at(k));
      csv += "\n";
    }
  }
  return csv;
}

}  // namespace xpmarl
