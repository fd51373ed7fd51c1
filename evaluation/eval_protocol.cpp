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
#include "run_values.h"
#include "seed_statistics.h"
#include "xp/model_variant.h"

namespace xpmarl {
namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Counts as integers, other values with 17 significant digits (they read back to the same double).
std::string csvNumber(const RunValueDef& def, double v) {
  char buf[40];
  if (def.integer)
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  else
    std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

nlohmann::json jsonValue(const RunValueDef& def, double v) {
  return def.integer ? nlohmann::json(static_cast<std::int64_t>(v)) : nlohmann::json(v);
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
          {"rule_lookahead", p.rule_lookahead},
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
    p.rule_lookahead = j.at("rule_lookahead").get<double>();
    for (const auto& m : j.at("models"))
      p.models.push_back({m.at("label").get<std::string>(), m.at("controller").get<std::string>(),
                          m.at("policy").get<std::string>()});
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("evaluation protocol: ") + e.what());
  }
}

EvalRun evalRunOf(const RunResult& result) {
  return {result.controller, result.learned_policy, result.failure, runValuesOf(result)};
}

nlohmann::json toJson(const EvalRun& run) {
  nlohmann::json values;
  for (std::size_t k = 0; k < runValueDefs().size(); ++k) values[runValueDefs()[k].key] = run.values.at(k);
  return {{"controller", run.controller},
          {"learned_policy", run.learned_policy},
          {"failure", run.failure ? toJson(*run.failure) : nlohmann::json(nullptr)},
          {"values", values}};
}

EvalRun evalRunFromJson(const nlohmann::json& j) {
  try {
    EvalRun run;
    run.controller = j.at("controller").get<std::string>();
    run.learned_policy = j.at("learned_policy").get<bool>();
    if (!j.at("failure").is_null())
      run.failure = runFailureFromJson(j.at("failure"));
    for (const RunValueDef& d : runValueDefs()) run.values.push_back(j.at("values").at(d.key).get<double>());
    return run;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("evaluation run: ") + e.what());
  }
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
  c.rule_lookahead = m.controller == "rule" ? p.rule_lookahead : 0;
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

EvalRun EvalRunner::run(int model, std::uint64_t seed) const {
  const EvalModel& m = protocol_.models.at(static_cast<std::size_t>(model));
  const RunConfig c = runConfigFor(protocol_, m, seed);
  const auto controller = makeController(controllerSpec(c), policies_[static_cast<std::size_t>(model)]);
  try {
    return evalRunOf(runSession(c, *controller, nullptr));
  } catch (const RunFailed& failed) {
    return evalRunOf(failed.partial);  // the report lists it and leaves it out of the statistics
  }
}

nlohmann::json evalReport(const EvalProtocol& p, const std::vector<std::vector<EvalRun>>& results) {
  const std::vector<RunValueDef>& defs = runValueDefs();
  nlohmann::json report{{"scenario", p.scenario},
                        {"runs", p.runs},
                        {"agents", p.agents},
                        {"background", p.background},
                        {"sample_actions", p.sample_actions},
                        {"stale_respawn_observation", p.stale_respawn_observation},
                        {"zero_slots", p.zero_slots},
                        {"protocol", "seeds 0..runs-1; per metric drop the max and min run, median of the rest"},
                        {"metrics", runValueDefsJson()},
                        {"models", nlohmann::json::array()}};
  if (p.rule_lookahead > 0) report["rule_lookahead"] = p.rule_lookahead;
  std::size_t failed_total = 0;
  for (std::size_t mi = 0; mi < p.models.size(); ++mi) {
    const std::vector<EvalRun>& runs = results.at(mi);
    if (runs.empty()) throw Error("evaluation: no runs of model " + p.models[mi].label);
    nlohmann::json per_run = nlohmann::json::array(), failed = nlohmann::json::array();
    std::vector<std::vector<double>> values(defs.size());
    for (std::size_t seed = 0; seed < runs.size(); ++seed) {
      const EvalRun& r = runs[seed];
      if (r.failure) {
        nlohmann::json entry = toJson(*r.failure);
        entry["seed"] = seed;
        failed.push_back(entry);
        continue;
      }
      nlohmann::json row{{"seed", seed}};
      for (std::size_t k = 0; k < defs.size(); ++k) {
        row[defs[k].key] = jsonValue(defs[k], r.values.at(k));
        values[k].push_back(r.values[k]);
      }
      per_run.push_back(row);
    }
    nlohmann::json entry{{"model", p.models[mi].label},
                         {"slots_zeroed", p.zero_slots && controllerHasActionSlots(p.models[mi].controller)},
                         {"controller", runs.front().controller},
                         {"learned_policy", runs.front().learned_policy},
                         {"runs", per_run},
                         {"failed_runs", failed}};
    for (std::size_t k = 0; k < defs.size(); ++k) {
      if (!defs[k].statistic) continue;
      if (values[k].empty()) {  // every run failed: there is nothing to take a median of
        entry[defs[k].key] = {{"median", nullptr}, {"mean", nullptr}};
        continue;
      }
      entry[defs[k].key] = {{"median", trimmedMedian(values[k])}, {"mean", trimmedMean(values[k])}};
    }
    failed_total += failed.size();
    report["models"].push_back(entry);
  }
  report["failed_runs"] = failed_total;
  return report;
}

std::string evalMarkdown(const nlohmann::json& report) {
  std::string head = "| model |", rule = "|---|";
  for (const RunValueDef& d : runValueDefs())
    if (d.heading) {
      head += std::string(" ") + d.heading + " |";
      rule += "---|";
    }
  std::string md = head + " learned |\n" + rule + "---|\n";
  std::string failures;
  for (const auto& e : report.at("models")) {
    const std::string model = e.at("model").get<std::string>();
    md += "| " + model + (e.value("slots_zeroed", false) ? " (action slots held at 0)" : "") + " |";
    for (const RunValueDef& d : runValueDefs()) {
      if (!d.heading) continue;
      const nlohmann::json& v = e.at(d.key).at("median");
      char buf[40] = "n/a";
      if (!v.is_null()) std::snprintf(buf, sizeof buf, d.format, v.get<double>());
      md += std::string(" ") + buf + " |";
    }
    md += std::string(" ") + (e.at("learned_policy").get<bool>() ? "yes" : "no") + " |\n";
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
  for (const RunValueDef& d : runValueDefs()) csv += std::string(",") + d.key;
  csv += "\n";
  for (const auto& e : report.at("models")) {
    const std::string model = csvField(e.at("model").get<std::string>());
    for (const auto& r : e.at("runs")) {
      csv += model + "," + r.at("seed").dump();
      for (const RunValueDef& d : runValueDefs()) csv += "," + csvNumber(d, r.at(d.key).get<double>());
      csv += "\n";
    }
  }
  return csv;
}

}  // namespace xpmarl
