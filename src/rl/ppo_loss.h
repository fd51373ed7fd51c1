#pragma once
// The clipped PPO loss (torchrl 0.2.1 ClipPPOLoss as SigmaRL configures it, SPEC 7.2) and the optimiser
// that applies it (Adam, global grad-norm clip, linear lr decay per iteration).
//
// Per-sample tensors share one shape [...] (e.g. [minibatch, n_agents]); each term is a mean over it:
//   objective = -mean(min(r A, clip(r, 1 - eps, 1 + eps) A)),  r = exp(logp_new - logp_old)
//               (A normalised to mean 0, std 1 over the minibatch first when config.normalize_advantage)
//   critic    = critic_coef * mean(smooth_l1(V, value_target)),  smooth-L1 with beta 1
//   entropy   = -entropy_coef * mean(entropy estimate)
//   total     = objective + critic + entropy
// The clip is applied to log r in [log(1 - eps), log(1 + eps)], as torchrl does; the gradient of the
// objective w.r.t. logp_new is therefore zero wherever the clipped branch is the smaller one.
#include <cstdint>
#include <memory>
#include <vector>

#include <ATen/core/Tensor.h>

#include "rl/mappo_config.h"

namespace torch::optim {
class Adam;
}

namespace xpmarl {

struct PpoLossTerms {
  at::Tensor objective, critic, entropy, total;  // scalars; total carries the gradient
};

at::Tensor clippedSurrogateLoss(const at::Tensor& logp_new, const at::Tensor& logp_old,
                                const at::Tensor& advantages, double clip);
// (A - mean(A)) / max(std(A), 1e-6) over all of A's elements (torchrl's normalize_advantage); detached.
at::Tensor normalizedAdvantages(const at::Tensor& advantages);
at::Tensor criticLoss(const at::Tensor& values, const at::Tensor& value_targets, double critic_coef);

// logp_old, advantages and value_targets are data (detached here); logp_new, entropy and values carry the
// gradients to the actor and critic. Throws Error on shape mismatches.
PpoLossTerms ppoLoss(const at::Tensor& logp_new, const at::Tensor& logp_old, const at::Tensor& advantages,
                     const at::Tensor& entropy, const at::Tensor& values, const at::Tensor& value_targets,
                     const PpoConfig& config);

// lr of iteration k: lr_end + (lr_start - lr_end) (1 - k / iterations), k = 0 .. iterations - 1; lr_start
// for every k when config.decay_lr is false (SigmaRL never decays the priority optimiser).
double scheduledLearningRate(const PpoConfig& config, std::int64_t k);

// Adam over one set of parameters (e.g. actor + critic of one PPO stage).
class PpoOptimizer {
 public:
  PpoOptimizer(std::vector<at::Tensor> parameters, const PpoConfig& config);
  ~PpoOptimizer();
  PpoOptimizer(const PpoOptimizer&) = delete;
  PpoOptimizer& operator=(const PpoOptimizer&) = delete;

  // One gradient step: zero the gradients, backward(loss), clip the global norm to max_grad_norm, Adam step.
  // Returns the gradient norm before clipping. Throws Error, without stepping, if the loss or the
  // gradient norm is NaN/Inf (the reference asserts on that).
  double step(const at::Tensor& loss);
  // Call after each iteration: advances k and sets the lr of iteration k (no change if !decay_lr).
  void endIteration();

  std::int64_t iteration() const { return iteration_; }
  // For resuming: set k (the lr follows).
  void setIteration(std::int64_t k);
  double learningRate() const;
  const std::vector<at::Tensor>& parameters() const { return parameters_; }
  torch::optim::Adam& adam() { return *adam_; }

 private:
  std::vector<at::Tensor> parameters_;
  PpoConfig config_;
  std::unique_ptr<torch::optim::Adam> adam_;
  std::int64_t iteration_ = 0;
};

}  // namespace xpmarl
