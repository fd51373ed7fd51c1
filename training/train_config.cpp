#include "train_config.h"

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

}  // namespace

TrainConfig trainConfigFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw Error(where + ": expected a JSON object");
  std::vector<std::string> bad;
  TrainConfig c;
  for (const auto& [k, v] : j.items())
    if (!kKeys.count(k)) {
      std::string known;
      for (const auto& n : kKeys) known += (known.empty() ? "" : ", ") + n;
      bad.push_back(key(where, k) + " is not a known key (known: " + known + ")");
    }
  readString(j, where, "model", c.model, bad);
  try {
    parseModelVariant(c.model);
  } catch (const Error&) {
    bad.push_back(key(where, "model") + " must be one of m1, m2, m3, m4, m5 (got '" + c.model + "')");
  }
  readString(j, where, "scenario", c.scenario, bad);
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
  if (j.contains("initial_policy")) {  // "" (fresh networks) is a valid value here
    if (!j.at("initial_policy").is_string())
      bad.push_back(key(where, "initial_policy") + " must be a string (a policy file, or \"\")");
    else
      c.initial_policy = j.at("initial_policy").get<std::string>();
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
  return {{"model", c.model},
          {"scenario", c.scenario},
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
          {"ppo", toJson(c.ppo)},
          {"network", toJson(c.network)}};
}

}  // namespace xpmarl
