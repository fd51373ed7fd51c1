#pragma once
// The policy file and the actors that act from it, behind the torch-free policy interfaces of src/xp.
// This header includes no torch: controllers and programs use it without compiling LibTorch.
//
// Policy file: the actors' weights as one torch::pickle_save dict {name: float32 tensor}, which Python
// reads with torch.load(path): "decision.layers.<i>.weight|bias" and, for XP-MARL (M1/M5), the priority
// actor under "priority.layers...". The architecture (observation width, hidden size, depth) is read from
// the shapes; the scale mapping is the SPEC §7.1 default. Loading validates names and shapes and throws
// Error naming the file for a missing, truncated or foreign file. PolicySet keeps the weights as LibTorch
// modules (what training updates).
//
// Acting: ActorDecisionPolicy and ActorPriorityPolicy copy the weights at construction and run the forward
// pass of actor_forward.h (no LibTorch per step): the one forward pass of xpmarl-sumo, xpmarl-eval, the
// Python module and the rollout collector. Evaluation (SPEC §7.1): actions are the TanhNormal mode. Sampling
// mode draws each agent's standard normal noise once per step in beginStep() (LibTorch's generator, seeded), so
// an agent's action depends only on its own row and index; a pass computes only the rows it is given, and a
// row's arithmetic never depends on which rows share the pass, so sequential and level-batched propagation
// give bit-identical actions.
#include <cstdint>
#include <memory>
#include <string>

#include "xp/decision_policy.h"
#include "xp/priority_policy.h"

namespace xpmarl {

struct PolicyWeights;  // the actors (opaque here)

struct PolicyShape {
  int decision_obs = 0;  // 32 (M2) or 36 (M1, M3, M4, M5)
  bool has_priority = false;
};

class PolicySet {
 public:
  static PolicySet load(const std::string& path);
  // The policy file's bytes (what save writes) and back; `name` stands for the file in error messages.
  static PolicySet fromBytes(const std::string& bytes, const std::string& name);
  std::string bytes() const;
  // Freshly initialised actors (LibTorch default init) from a seed: for --policy random, and training.
  static PolicySet random(int decision_obs, bool with_priority, std::uint64_t seed);
  PolicySet(PolicySet&&) noexcept;
  PolicySet& operator=(PolicySet&&) noexcept;
  ~PolicySet();

  PolicyShape shape() const;
  void save(const std::string& path) const;  // atomically
  PolicyWeights& weights() { return *weights_; }

 private:
  explicit PolicySet(std::unique_ptr<PolicyWeights> w);
  std::unique_ptr<PolicyWeights> weights_;
};

class ActorDecisionPolicy final : public DecisionPolicy {
 public:
  // sample: draw actions (training); otherwise the mode (evaluation).
  ActorDecisionPolicy(PolicySet& set, bool sample, std::uint64_t seed);
  int observationSize() const override;
  // Fixes this step's batch (n agents) and, when sampling, draws each agent's noise.
  void beginStep(int n_agents) override;
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override;
  // [n_agents * 2] pre-tanh latents of this step's actions (the last pass that served each agent), agent-major:
  // what training stores to evaluate log-probabilities exactly.
  const std::vector<float>& latents() const;
  // [n_agents] log-probabilities of those latents under the pass that chose them (exact, at the latent):
  // what the PPO ratio's first step is checked against.
  const std::vector<float>& logProbs() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

class ActorPriorityPolicy final : public PriorityPolicy {
 public:
  ActorPriorityPolicy(PolicySet& set, bool sample, std::uint64_t seed);  // throws if the set has none
  int observationSize() const override;
  std::vector<double> scores(const ObservationBatch& observations) override;
  const std::vector<float>& latents() const;   // [n_agents] pre-tanh latents of the last scores
  const std::vector<float>& logProbs() const;  // [n_agents] their log-probabilities (exact, at the latent)

 private:
  struct State;
  std::shared_ptr<State> state_;
};

// Sets LibTorch's thread counts once (Debian's LibTorch otherwise uses 1 thread here).
void useTorchThreads(int n);

}  // namespace xpmarl
