#pragma once
// One training run as data (DESIGN "Configs are data"): the model variant, the scenario, the batch layout,
// PPO and network settings, seeds and the switches that choose between the reference's behaviour and a
// clean one. Torch-free. JSON keys are the field names; see docs/TRAINING.md.
//
// Batch layout: an iteration collects frames_per_iteration env-steps as fragments of fragment_steps steps.
// Fragment f of iteration k is a pure function of (weights, seed, k, f): its env reset seeds and its
// sampling noise derive from those numbers only, so a run does not depend on which process collects which
// fragment, and a resumed run repeats exactly what the uninterrupted one would have done.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "rl/mappo_config.h"
#include "rule_based_controller.h"
#include "xp/model_variant.h"

namespace xpmarl {

// One member of a training mixture: a scenario, how often fragments draw it, and what changes in it.
struct TrainScenario {
  std::string scenario = "cpm_intersection";  // a scenario name (sumo_net/scenarios) or a JSON file
  double weight = 1;                          // relative draw probability (> 0)
  int agents = 0;                             // CAVs; 0: the scenario's. Every member needs the same count
                                              // (the centralised critic reads all agents' observations)
  int background_min = 0, background_max = 0; // SUMO-driven vehicles (--background style), drawn uniformly
                                              // per fragment from [min, max]
  int episode_steps = 0;                      // 0: the scenario's (cpm_full's 1,200 would be played on past
                                              // every fragment's end for the episode statistics)
  int background_warmup = 0;                  // SUMO steps the traffic runs alone in each fragment's fresh SUMO
                                              // before the agents spawn (CoSimulationDef::background_warmup_steps)
};

// Generated networks in training: `count` xpmarl-generate scenarios of one type, seeds seed .. seed+count-1,
// made once in the run folder at the start of a run (scenario_pool.h) and then members of the mixture, each
// with weight weight / count.
struct ScenarioPool {
  std::string type = "grid";  // grid, spider, random
  int count = 1;
  std::uint64_t seed = 0;
  double weight = 1;
  int agents = 4;
  int background_min = 0, background_max = 0;
  int size = 4;               // xpmarl-generate --size
  int episode_steps = 128;    // xpmarl-generate --steps
  int background_warmup = 0;  // as TrainScenario's
};

// Teacher guidance (issue 16): the rule-based controller (controllers/rule_based_controller.h) labels every
// state the policy visits in training with its own commands (the policy still drives; fragment.h teacher_z),
// and the decision actor's loss adds coef * the teacher's weighted -log p (each agent-step weighted 1, or
// stop_weight where the teacher stops; MappoTrainer::imitate's weighting). coef goes linearly from coef_start at
// iteration 0 to coef_end at the last of ppo.iterations. Off (no labels, no term) while both are 0.
struct TeacherGuidance {
  double coef_start = 0, coef_end = 0;
  double stop_weight = 1;
  bool enabled() const { return coef_start > 0 || coef_end > 0; }
  double coefAt(std::int64_t iteration, int iterations) const;
};

struct TrainConfig {
  std::string model = "m1";                    // m1..m5 (SPEC §7.5)
  // The mixture fragments draw their scenario from (scenario_mixture.h); a config's single "scenario" key is a
  // mixture of one. Generated pools are added to it at the start of a run (expandPools), so a run folder's
  // config.json lists every member with its files.
  std::vector<TrainScenario> scenarios{TrainScenario{}};
  std::vector<ScenarioPool> pools;             // not yet generated (empty in a run folder's config.json)
  std::uint64_t seed = 0;                      // run seed: network init, minibatch order, every fragment
  int frames_per_iteration = 4096;             // env-steps per iteration (each carries all agents)
  int fragment_steps = 128;                    // env-steps per fragment (SPEC §7.2: 32 envs x 128)
  // "reference": follow SigmaRL 1.2.0 / TorchRL 0.2.1 wherever the parity audit found a difference
  // (docs/TRAINING-PARITY.md); "clean": our own choices. The mode sets six of the switches below; a switch given
  // in the file overrides it (for ablations).
  std::string training_mode = "clean";
  bool reference_shared_advantage = false;     // both actors on the priority critic's advantage (SPEC §7.3);
                                               // reference: true
  bool priority_lr_constant = false;           // the priority stage keeps lr_start (only the decision
                                               // optimiser is decayed); reference: true
  bool decision_next_value_zero_slots = false; // the decision critic's next-state values see the action slots
                                               // as the env wrote them (zeros), its current values the filled
                                               // ones, as the reference's GAE for M1/M5 without the shared
                                               // advantage (an ablation; not set by a mode)
  bool bootstrap_time_limit = true;            // time-limit ends bootstrap V(s_T); reference: false (terminated)
  bool logprob_from_action = false;            // log-probs at atanh(clamp(stored action)) as TorchRL's
                                               // TanhNormal computes them; clean: at the stored latent
  bool stale_respawn_observation = false;      // a re-spawned agent acts once on its pre-reset observation
  bool steering_log_across_spawns = false;     // the steering-change log survives spawns (EnvDef)
  int checkpoint_every = 10;                   // iterations between checkpoints (also on a new best)
  int torch_threads = 2;                       // LibTorch intra-op threads of the learner
  bool noise_reference_layout = false;         // M5: the reference's noise layout quirk (SPEC §7.5)
  // What a step in a collision (agent-agent, with a SUMO vehicle, or with a lane bound) costs the agent in the
  // rewards the PPO update learns from. SPEC §5: 1, as the -1 collision term inside the [-1, 1] clamp. Above 1
  // the rest (collision_penalty - 1) is subtracted after the clamp, so that a collision can cost more than one
  // step's clamp allows. The logged episode rewards (train.csv, best.json) stay SPEC §5's.
  double collision_penalty = 1.0;
  std::string initial_policy;                  // a policy file the actors start from (e.g. an imported SigmaRL
                                               // policy); empty: fresh networks from the seed. With
                                               // ppo.epochs 0 a run only measures the policy's episodes.
  TeacherGuidance teacher_guidance;            // "teacher_guidance": {"coef_start", "coef_end", "stop_weight"}
  // The rule-based controller that teaches: teacher_guidance's labeller and xpmarl-imitate's teacher.
  // "teacher": {"lookahead": M} (the other fields keep the baseline's values); written to a run folder's
  // config.json only where it differs from the baseline, the rule-based controller of xpmarl-sumo --controller rule.
  RuleBasedControllerDef teacher;
  PpoConfig ppo;
  NetworkConfig network;

  ModelVariant variant() const { return parseModelVariant(model); }
  int fragmentsPerIteration() const { return frames_per_iteration / fragment_steps; }
};

// Reads and validates a config file; every problem (unknown key, wrong type, bad value) is collected and
// thrown as one ConfigError, a line per problem naming the file and the key.
TrainConfig loadTrainConfig(const std::string& path);
TrainConfig trainConfigFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json toJson(const TrainConfig& c);

}  // namespace xpmarl
