#include "train_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace xpmarl {
namespace {

const std::set<std::string> kKeys = {"model",
                                     "training_mode",
                                     "initial_policy",
                                     "logprob_from_action",
                                     "stale_respawn_observation",
                                     "steering_log_across_spawns",
                                     "scenario",
                                     "scenarios",
                                     "pools",
                                     "seed",
                                     "frames_per_iteration",
                                     "fragment_steps",
                                     "reference_shared_advantage",
                                     "priority_lr_constant",
                                     "decision_next_value_zero_slots",
                                     "bootstrap_time_limit",
                                     "checkpoint_every",
                                     "torch_threads",
                                     "noise_reference_layout",
                                     "collision_penalty",
                                     "teacher_guidance",
                                     "teacher",
                                     "ppo",
                                     "network",
                                     "comment"};

std::string key(const std::string& where, const std::string& k) { return where + ": '" + k + "'"; }

void readInt(const nlohmann::json& j, const std::string& where, const char* name, int& out, int min,
             std::vector<std::string>& bad) {
  if (!j.contains(name)) return;
  const auto& v = j.at(name);
  if (!v.is_number_integer()) return bad.push_back(key(where, name) + " must be an integer");
  const auto x = v.get<long long>();
  if (x < min || x > 1'000'000'000) return bad.push_back(key(where, name) + " must be >= " + std::to_string(min));
  out = static_cast<int>(x);
}

void readBool(const nlohmann::json& j, const std::string& where, const char* name, bool& out,
              std::vector<std::string>& bad) {
  if (!j.contains(name)) return;
  if (!j.at(name).is_boolean()) return bad.push_back(key(where, name) + " must be true or false");
  out = j.at(name).get<bool>();
}

void readString(const nlohmann::json& j, const std::string& where, const char* name, std::string& out,
                std::vector<std::string>& bad) {
  if (!j.contains(name)) return;
  if (!j.at(name).is_string() || j.at(name).get<std::string>().empty())
    return bad.push_back(key(where, name) + " must be a non-empty string");
  out = j.at(name).get<std::string>();
}

void readDouble(const nlohmann::json& j, const std::string& where, const char* name, double& out, double min_exclusive,
                std::vector<std::string>& bad) {
  if (!j.contains(name)) return;
  const auto& v = j.at(name);
  if (!v.is_number() || !(v.get<double>() > min_exclusive) || !std::isfinite(v.get<double>()))
    return bad.push_back(key(where, name) + " must be a number > " + std::to_string(min_exclusive));
  out = v.get<double>();
}

// "background": N or [MIN, MAX].
void readBackground(const nlohmann::json& j, const std::string& where, int& lo, int& hi, std::vector<std::string>& bad) {
  if (!j.contains("background")) return;
  const auto& v = j.at("background");
  auto count = [](const nlohmann::json& x) { return x.is_number_integer() && x.get<long long>() >= 0 && x.get<long long>() <= 10000; };
  if (count(v)) {
    lo = hi = v.get<int>();
  } else if (v.is_array() && v.size() == 2 && count(v[0]) && count(v[1]) && v[0].get<int>() <= v[1].get<int>()) {
    lo = v[0].get<int>();
    hi = v[1].get<int>();
  } else {
    bad.push_back(key(where, "background") + " must be a vehicle count 0..10000 or [MIN, MAX] with MIN <= MAX");
  }
}

void checkKeys(const nlohmann::json& j, const std::string& where, const std::set<std::string>& known,
               std::vector<std::string>& bad) {
  for (const auto& [k, v] : j.items())
    if (!known.count(k)) {
      std::string names;
      for (const auto& n : known) names += (names.empty() ? "" : ", ") + n;
      bad.push_back(key(where, k) + " is not a known key (known: " + names + ")");
    }
}

std::vector<TrainScenario> readScenarios(const nlohmann::json& list, const std::string& where,
                                         std::vector<std::string>& bad) {
  std::vector<TrainScenario> out;
  if (!list.is_array() || list.empty()) {
    bad.push_back(key(where, "scenarios") + " must be a non-empty array of {\"scenario\", \"weight\", ...}");
    return out;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + ": 'scenarios'[" + std::to_string(i) + "]";
    const auto& e = list[i];
    if (!e.is_object()) {
      bad.push_back(at + " must be an object");
      continue;
    }
    checkKeys(e, at, {"scenario", "weight", "agents", "background", "background_warmup", "episode_steps"}, bad);
    TrainScenario s;
    if (!e.contains("scenario")) bad.push_back(at + ": 'scenario' is required");
    readString(e, at, "scenario", s.scenario, bad);
    readDouble(e, at, "weight", s.weight, 0.0, bad);
    readInt(e, at, "agents", s.agents, 1, bad);
    readBackground(e, at, s.background_min, s.background_max, bad);
    readInt(e, at, "background_warmup", s.background_warmup, 0, bad);
    readInt(e, at, "episode_steps", s.episode_steps, 2, bad);
    out.push_back(s);
  }
  return out;
}

std::vector<ScenarioPool> readPools(const nlohmann::json& list, const std::string& where, std::vector<std::string>& bad) {
  std::vector<ScenarioPool> out;
  if (!list.is_array()) {
    bad.push_back(key(where, "pools") + " must be an array of {\"type\", \"count\", \"seed\", ...}");
    return out;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + ": 'pools'[" + std::to_string(i) + "]";
    const auto& e = list[i];
    if (!e.is_object()) {
      bad.push_back(at + " must be an object");
      continue;
    }
    checkKeys(e, at, {"type", "count", "seed", "weight", "agents", "background", "background_warmup", "size",
                      "episode_steps"},
              bad);
    ScenarioPool p;
    readString(e, at, "type", p.type, bad);
    if (p.type != "grid" && p.type != "spider" && p.type != "random")
      bad.push_back(at + ": 'type' must be grid, spider or random (got '" + p.type + "')");
    readInt(e, at, "count", p.count, 1, bad);
    if (!e.contains("seed") || !e.at("seed").is_number_integer() || e.at("seed").get<long long>() < 0)
      bad.push_back(at + ": 'seed' (the first network's seed) is required, a non-negative integer");
    else
      p.seed = e.at("seed").get<std::uint64_t>();
    readDouble(e, at, "weight", p.weight, 0.0, bad);
    readInt(e, at, "agents", p.agents, 1, bad);
    readBackground(e, at, p.background_min, p.background_max, bad);
    readInt(e, at, "background_warmup", p.background_warmup, 0, bad);
    readInt(e, at, "size", p.size, 2, bad);
    readInt(e, at, "episode_steps", p.episode_steps, 2, bad);
    out.push_back(p);
  }
  return out;
}

nlohmann::json backgroundJson(int lo, int hi) {
  return lo == hi ? nlohmann::json(lo) : nlohmann::json::array({lo, hi});
}

}  // namespace

TrainConfig trainConfigFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw Error(where + ": expected a JSON object");
  std::vector<std::string> bad;
  TrainConfig c;
  checkKeys(j, where, kKeys, bad);
  readString(j, where, "model", c.model, bad);
  try {
    parseModelVariant(c.model);
  } catch (const Error&) {
    bad.push_back(key(where, "model") + " must be one of m1, m2, m3, m4, m5 (got '" + c.model + "')");
  }
  if (j.contains("scenario") && j.contains("scenarios"))
    bad.push_back(key(where, "scenario") + " and 'scenarios' exclude each other (one scenario is a mixture of one)");
  readString(j, where, "scenario", c.scenarios.front().scenario, bad);
  if (j.contains("scenarios")) c.scenarios = readScenarios(j.at("scenarios"), where, bad);
  if (j.contains("pools")) c.pools = readPools(j.at("pools"), where, bad);
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_unsigned() && !(j.at("seed").is_number_integer() && j.at("seed").get<long long>() >= 0))
      bad.push_back(key(where, "seed") + " must be a non-negative integer");
    else
      c.seed = j.at("seed").get<std::uint64_t>();
  }
  readInt(j, where, "frames_per_iteration", c.frames_per_iteration, 1, bad);
  readInt(j, where, "fragment_steps", c.fragment_steps, 2, bad);
  readString(j, where, "training_mode", c.training_mode, bad);
  if (c.training_mode == "reference") {
    c.reference_shared_advantage = true;
    c.priority_lr_constant = true;
    c.bootstrap_time_limit = false;
    c.logprob_from_action = true;
    c.stale_respawn_observation = true;
    c.steering_log_across_spawns = true;
  } else if (c.training_mode != "clean") {
    bad.push_back(key(where, "training_mode") + " must be 'reference' or 'clean' (got '" + c.training_mode + "')");
  }
  readBool(j, where, "reference_shared_advantage", c.reference_shared_advantage, bad);
  readBool(j, where, "priority_lr_constant", c.priority_lr_constant, bad);
  readBool(j, where, "decision_next_value_zero_slots", c.decision_next_value_zero_slots, bad);
  readBool(j, where, "bootstrap_time_limit", c.bootstrap_time_limit, bad);
  readBool(j, where, "logprob_from_action", c.logprob_from_action, bad);
  readBool(j, where, "stale_respawn_observation", c.stale_respawn_observation, bad);
  readBool(j, where, "steering_log_across_spawns", c.steering_log_across_spawns, bad);
  readInt(j, where, "checkpoint_every", c.checkpoint_every, 1, bad);
  readInt(j, where, "torch_threads", c.torch_threads, 1, bad);
  readBool(j, where, "noise_reference_layout", c.noise_reference_layout, bad);
  if (j.contains("collision_penalty")) {
    const auto& v = j.at("collision_penalty");
    if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() >= 1.0))
      bad.push_back(key(where, "collision_penalty") +
                    " must be a number >= 1 (SPEC 5's collision term is 1; above 1 the rest comes after the clamp)");
    else
      c.collision_penalty = v.get<double>();
  }
  if (j.contains("initial_policy")) {  // "" (fresh networks) is a valid value here
    if (!j.at("initial_policy").is_string())
      bad.push_back(key(where, "initial_policy") + " must be a string (a policy file, or \"\")");
    else
      c.initial_policy = j.at("initial_policy").get<std::string>();
  }
  if (j.contains("teacher_guidance")) {
    const auto& g = j.at("teacher_guidance");
    const std::string at = where + ": 'teacher_guidance'";
    if (!g.is_object()) {
      bad.push_back(at + " must be an object {\"coef_start\", \"coef_end\", \"stop_weight\"}");
    } else {
      checkKeys(g, at, {"coef_start", "coef_end", "stop_weight"}, bad);
      for (const auto& [name, out] : {std::pair<const char*, double*>{"coef_start", &c.teacher_guidance.coef_start},
                                      {"coef_end", &c.teacher_guidance.coef_end}}) {
        if (!g.contains(name)) continue;
        const auto& v = g.at(name);
        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 || v.get<double>() > 1000)
          bad.push_back(key(at, name) + " must be a number in [0, 1000]");
        else
          *out = v.get<double>();
      }
      readDouble(g, at, "stop_weight", c.teacher_guidance.stop_weight, 0.0, bad);
      if (!c.teacher_guidance.enabled()) bad.push_back(at + " needs 'coef_start' or 'coef_end' above 0 (or leave it out)");
    }
  }
  if (j.contains("teacher")) {
    const auto& t = j.at("teacher");
    const std::string at = where + ": 'teacher'";
    if (!t.is_object()) {
      bad.push_back(at + " must be an object {\"lookahead\"}");
    } else {
      checkKeys(t, at, {"lookahead"}, bad);
      readDouble(t, at, "lookahead", c.teacher.lookahead, 0.0, bad);
    }
  }
  for (const char* section : {"ppo", "network"}) {
    if (!j.contains(section)) continue;
    try {
      if (std::string(section) == "ppo")
        c.ppo = ppoConfigFromJson(j.at(section), where + ": ppo");
      else
        c.network = networkConfigFromJson(j.at(section), where + ": network");
    } catch (const Error& e) {
      bad.push_back(e.what());
    }
  }
  if (c.frames_per_iteration % c.fragment_steps != 0)
    bad.push_back(key(where, "frames_per_iteration") + " (" + std::to_string(c.frames_per_iteration) +
                  ") must be a multiple of 'fragment_steps' (" + std::to_string(c.fragment_steps) + ")");
  if (c.ppo.minibatch > c.frames_per_iteration || c.frames_per_iteration % c.ppo.minibatch != 0)
    bad.push_back(key(where, "ppo") + ": 'minibatch' (" + std::to_string(c.ppo.minibatch) +
                  ") must divide 'frames_per_iteration' (" + std::to_string(c.frames_per_iteration) + ")");
  if (!bad.empty()) throw ConfigError(bad);  // one line each
  return c;
}

double TeacherGuidance::coefAt(std::int64_t iteration, int iterations) const {
  if (iterations <= 1) return coef_start;
  const double t = std::clamp(static_cast<double>(iteration) / (iterations - 1), 0.0, 1.0);
  return coef_start + (coef_end - coef_start) * t;
}

TrainConfig loadTrainConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("training config '" + path + "': cannot open it");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error("training config '" + path + "': not valid JSON (" + e.what() + ")");
  }
  return trainConfigFromJson(j, "training config '" + path + "'");
}

nlohmann::json toJson(const TrainConfig& c) {
  nlohmann::json scenarios = nlohmann::json::array();
  for (const TrainScenario& s : c.scenarios) {
    nlohmann::json e = {{"scenario", s.scenario}, {"weight", s.weight}};
    if (s.agents > 0) e["agents"] = s.agents;
    if (s.background_max > 0) e["background"] = backgroundJson(s.background_min, s.background_max);
    if (s.episode_steps > 0) e["episode_steps"] = s.episode_steps;
    if (s.background_warmup > 0) e["background_warmup"] = s.background_warmup;
    scenarios.push_back(e);
  }
  nlohmann::json pools = nlohmann::json::array();
  for (const ScenarioPool& p : c.pools)
    pools.push_back({{"type", p.type},
                     {"count", p.count},
                     {"seed", p.seed},
                     {"weight", p.weight},
                     {"agents", p.agents},
                     {"background", backgroundJson(p.background_min, p.background_max)},
                     {"background_warmup", p.background_warmup},
                     {"size", p.size},
                     {"episode_steps", p.episode_steps}});
  nlohmann::json j = {{"model", c.model},
          {"seed", c.seed},
          {"frames_per_iteration", c.frames_per_iteration},
          {"fragment_steps", c.fragment_steps},
          {"training_mode", c.training_mode},
          {"initial_policy", c.initial_policy},
          {"reference_shared_advantage", c.reference_shared_advantage},
          {"priority_lr_constant", c.priority_lr_constant},
          {"decision_next_value_zero_slots", c.decision_next_value_zero_slots},
          {"logprob_from_action", c.logprob_from_action},
          {"stale_respawn_observation", c.stale_respawn_observation},
          {"steering_log_across_spawns", c.steering_log_across_spawns},
          {"bootstrap_time_limit", c.bootstrap_time_limit},
          {"checkpoint_every", c.checkpoint_every},
          {"torch_threads", c.torch_threads},
          {"noise_reference_layout", c.noise_reference_layout},
          {"collision_penalty", c.collision_penalty},
          {"ppo", toJson(c.ppo)},
          {"network", toJson(c.network)}};
  // A plain single scenario keeps the single key, as configs write it.
  const TrainScenario& first = c.scenarios.front();
  if (c.scenarios.size() == 1 && first.weight == 1 && first.agents == 0 && first.background_max == 0 &&
      first.episode_steps == 0 && first.background_warmup == 0)
    j["scenario"] = first.scenario;
  else
    j["scenarios"] = scenarios;
  if (!c.pools.empty()) j["pools"] = pools;
  if (c.teacher_guidance.enabled())
    j["teacher_guidance"] = {{"coef_start", c.teacher_guidance.coef_start},
                             {"coef_end", c.teacher_guidance.coef_end},
                             {"stop_weight", c.teacher_guidance.stop_weight}};
  if (!hasBaselineLookahead(c.teacher)) j["teacher"] = {{"lookahead", c.teacher.lookahead}};
  return j;
}

}  // namespace xpmarl
