#pragma once
// The MAPPO learner of one run (SPEC §7.2, §7.3): the actors (a PolicySet), one centralised critic per PPO
// stage, one Adam optimiser per stage, and the update over one iteration's fragments.
//
// Stages: the decision stage always; the priority stage for M1/M5. Per minibatch the decision loss steps
// first, then the priority loss on the same minibatch (SPEC §7.3). Advantages: each stage's GAE with its
// own critic (default); with reference_shared_advantage both actors use the priority critic's advantage and
// the decision critic regresses on the priority critic's value targets (the reference's behaviour; without a
// priority stage the switch changes nothing). priority_lr_constant keeps the priority lr at lr_start;
// decision_next_value_zero_slots takes the decision critic's next-state values with the action slots zeroed
// (the reference's GAE reads them from the env's next observation), which matters wherever the decision
// advantage is used.
// GAE runs once per iteration before the epochs with the weights that collected the batch; the old
// log-probabilities are evaluated then too, from the stored latents (exact, no atanh round trip; with
// logprob_from_action at the round-tripped latent, as the reference). The rollout's own log-probabilities
// only serve the first_ratio_deviation check.
// Threads: with two stages and threads >= 2 the stages run side by side, each on its own thread with
// threads / 2 LibTorch threads (they share no parameters; the entropy noise of both is drawn in the
// sequential order first), so 2 threads give the same weights as 1, bit for bit. One stage uses all threads.
// Torch-free header.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fragment.h"
#include "train_config.h"

namespace xpmarl {

class PolicySet;

struct StageStats {
  double objective = 0, critic = 0, entropy = 0, grad_norm = 0;  // means over the gradient steps
  // max |ratio - 1| over the first minibatch, before any gradient step, with the ratio taken against the
  // log-probabilities the rollout's policy computed: 0 up to float rounding when the update re-evaluates the
  // observations (slots included) and latents the rollout acted on. NaN with ppo.epochs 0.
  double first_ratio_deviation = 0;
  // The actor's mean pre-tanh standard deviation (TanhNormal scale) over that minibatch: the rollout's policy.
  double scale = 0;
  // Teacher guidance (train_config.h): the teacher's weighted -log p under the actor, mean over the gradient
  // steps (before each step). NaN without guidance, and always for the priority stage.
  double teacher_nll = 0;
};

// How well the decision actor fits a teacher's commands (imitationFit()).
struct ImitationStats {
  double nll = 0;             // mean -log p of the teacher's commands per agent-step (TanhNormal, nats)
  double speed_error = 0;     // mean |mode - teacher| of the speed command, m/s
  // The same over the agent-steps where the teacher stops (commands below kStopSpeed, batch_stats.h); NaN if none.
  double stop_speed_error = 0;
  double steering_error = 0;  // the same for steering, rad
  double scale = 0;           // the decision actor's mean pre-tanh standard deviation
};

struct UpdateStats {
  StageStats decision, priority;
  double teacher_coef = 0;  // the teacher guidance weight of this update (0: none)
  double seconds = 0;
};

class MappoTrainer {
 public:
  // Seeds torch with config.seed and builds the networks; threads: LibTorch intra-op threads of the run.
  MappoTrainer(const TrainConfig& config, int n_agents, int threads);
  ~MappoTrainer();

  PolicySet& policies();
  // Fragments of one iteration, all collected with the current weights, in index order. With the config's
  // teacher_guidance every fragment must carry teacher_z; the decision loss adds the guidance term.
  UpdateStats update(const std::vector<Fragment>& batch);
  // Behaviour cloning (imitation_run.h) on fragments labelled with a teacher's commands (teacher_z,
  // fragment_collector.h): `minibatches` Adam steps at the constant rate lr on the decision actor alone, each
  // on ppo.minibatch steps (all agents of a step; the fragments may differ in agent count and length) drawn
  // without replacement from all of `data`, minimising
  // -log p of the teacher's latents (gradient clipped to ppo.max_grad_norm), each agent-step weighted 1, or
  // stop_weight where the teacher stops (a weighted mean; stop_weight 1: the plain likelihood). The critics, the
  // priority actor, the PPO optimisers and iteration() are untouched. Returns the seconds it took.
  double imitate(const std::vector<Fragment>& data, int minibatches, double lr, double stop_weight = 1.0);
  // The current decision actor against the teacher's commands in `batch`, without changing anything.
  ImitationStats imitationFit(const std::vector<Fragment>& batch);
  void endIteration();  // lr schedule step; iteration() advances
  std::int64_t iteration() const;
  double decisionLearningRate() const;
  double priorityLearningRate() const;  // 0 without a priority stage

  void saveCheckpoint(const std::string& path) const;
  void loadCheckpoint(const std::string& path);  // iteration() follows the file

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace xpmarl
