#pragma once
// Settings of the MAPPO learner (SPEC 7.1, 7.2), as plain data: no LibTorch here, so configuration and
// training-loop code that never touches a tensor can include it.
//
// JSON: every struct reads from an object whose keys are the field names below. Unknown keys, wrong types
// and out-of-range values are all collected and thrown together as one Error naming each key; missing keys
// keep their defaults. toJson writes every field, so a resolved config can be written next to a run.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace xpmarl {

// PPO settings (SPEC 7.2, config.json 2024).
struct PpoConfig {
  double lr_start = 2e-4, lr_end = 1e-5;  // Adam learning rate, linear decay from lr_start towards lr_end
  int iterations = 250;                   // collection + update rounds; the lr schedule's horizon
  int epochs = 60;                        // passes over each collected batch
  int minibatch = 512;                    // env-steps per gradient step
  double clip = 0.2, gamma = 0.99, lambda = 0.9, entropy_coef = 1e-4, critic_coef = 1.0, max_grad_norm = 1.0;
  bool decay_lr = true;  // false: lr stays lr_start (the reference's priority optimiser, SPEC 7.3)
  // Each minibatch's advantages shifted and scaled to mean 0, standard deviation 1 before the clipped
  // objective (torchrl's ClipPPOLoss(normalize_advantage=True)); the reference leaves it off (SPEC 7.2).
  bool normalize_advantage = false;
};

// Actor / critic MLPs and the scale mapping of the actor's output (SPEC 7.1).
struct NetworkConfig {
  int hidden = 256;                  // units per hidden layer
  int depth = 2;                     // hidden layers (Tanh after each)
  double scale_bias_softplus = 1.0;  // sigma at raw scale 0 ("biased_softplus_1.0")
  double scale_min = 1e-4;           // sigma is clamped to >= this
  double scale_offset = 0.01;        // sigma = softplus(raw + b) + scale_offset
};

// The box an action lives in: one [low, high] interval per dimension, low < high, in the action's units.
struct ActionBox {
  std::vector<double> low, high;

  int dims() const { return static_cast<int>(low.size()); }
  // CPM decision action: [speed m/s in [-1, 1], steering rad in [-35 deg, 35 deg]] (SPEC 2.2).
  static ActionBox cpmDecision();
  // Priority score: one value in (-1, 1) (SPEC 7.1).
  static ActionBox priorityScore();
};

// Empty when the values are usable; otherwise one message per problem, each naming the field.
std::vector<std::string> problems(const PpoConfig& c);
std::vector<std::string> problems(const NetworkConfig& c);
std::vector<std::string> problems(const ActionBox& b);

// Throw Error listing every unknown key, wrong type and invalid value, prefixed with `where` (e.g. "ppo").
PpoConfig ppoConfigFromJson(const nlohmann::json& j, const std::string& where = "ppo");
NetworkConfig networkConfigFromJson(const nlohmann::json& j, const std::string& where = "network");
// {"low": [...], "high": [...]}; both keys required.
ActionBox actionBoxFromJson(const nlohmann::json& j, const std::string& where = "action_box");

nlohmann::json toJson(const PpoConfig& c);
nlohmann::json toJson(const NetworkConfig& c);
nlohmann::json toJson(const ActionBox& b);

}  // namespace xpmarl
