#include "rl/ppo_loss.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <ATen/ATen.h>
#include <torch/types.h>  // clip_grad.h needs it first
#include <torch/nn/utils/clip_grad.h>
#include <torch/optim/adam.h>

#include "core/error.h"

namespace xpmarl {
namespace {

void checkSameShape(const at::Tensor& reference, std::initializer_list<std::pair<const char*, const at::Tensor*>> ts) {
  for (const auto& [name, t] : ts)
    if (!t->sizes().equals(reference.sizes()))
      throw Error(std::string("PPO loss: '") + name + "' has shape " + c10::str(t->sizes()) + ", expected " +
                  c10::str(reference.sizes()));
}

}  // namespace

at::Tensor clippedSurrogateLoss(const at::Tensor& logp_new, const at::Tensor& logp_old,
                                const at::Tensor& advantages, double clip) {
  const at::Tensor log_ratio = logp_new - logp_old.detach();
  const at::Tensor adv = advantages.detach();
  const at::Tensor gain = at::min(log_ratio.exp() * adv,
                                  log_ratio.clamp(std::log1p(-clip), std::log1p(clip)).exp() * adv);
  return -gain.mean();
}

at::Tensor normalizedAdvantages(const at::Tensor& advantages) {
  const at::Tensor a = advantages.detach();
  if (a.numel() < 2) return a - a.mean();  // one sample has no spread to scale by
  return (a - a.mean()) / a.std().clamp_min(1e-6);
}

at::Tensor criticLoss(const at::Tensor& values, const at::Tensor& value_targets, double critic_coef) {
  return critic_coef * at::smooth_l1_loss(values, value_targets.detach(), at::Reduction::Mean, 1.0);
}

PpoLossTerms ppoLoss(const at::Tensor& logp_new, const at::Tensor& logp_old, const at::Tensor& advantages,
                     const at::Tensor& entropy, const at::Tensor& values, const at::Tensor& value_targets,
                     const PpoConfig& config) {
  checkSameShape(logp_new, {{"logp_old", &logp_old}, {"advantages", &advantages}, {"entropy", &entropy}});
  checkSameShape(values, {{"value_targets", &value_targets}});
  PpoLossTerms t;
  t.objective = clippedSurrogateLoss(logp_new, logp_old,
                                     config.normalize_advantage ? normalizedAdvantages(advantages) : advantages,
                                     config.clip);
  t.critic = criticLoss(values, value_targets, config.critic_coef);
  t.entropy = -config.entropy_coef * entropy.mean();
  t.total = t.objective + t.critic + t.entropy;
  return t;
}

double scheduledLearningRate(const PpoConfig& config, std::int64_t k) {
  if (!config.decay_lr) return config.lr_start;
  k = std::clamp<std::int64_t>(k, 0, config.iterations);  // past the horizon the lr stays at lr_end
  return config.lr_end +
         (config.lr_start - config.lr_end) * (1.0 - static_cast<double>(k) / static_cast<double>(config.iterations));
}

PpoOptimizer::PpoOptimizer(std::vector<at::Tensor> parameters, const PpoConfig& config)
    : parameters_(std::move(parameters)), config_(config) {
  const std::vector<std::string> bad = problems(config);
  if (!bad.empty()) throw Error("PPO optimiser: " + bad.front());
  if (parameters_.empty()) throw Error("PPO optimiser: no parameters to optimise");
  // torch.optim.Adam defaults, as SigmaRL uses them: betas (0.9, 0.999), eps 1e-8, no weight decay.
  adam_ = std::make_unique<torch::optim::Adam>(parameters_, torch::optim::AdamOptions(config.lr_start));
  setIteration(0);
}

PpoOptimizer::~PpoOptimizer() = default;

double PpoOptimizer::step(const at::Tensor& loss) {
  if (loss.numel() != 1) throw Error("PPO optimiser: the loss must be a scalar, got " + c10::str(loss.sizes()));
  const double value = loss.item<double>();
  if (!std::isfinite(value)) throw Error("PPO optimiser: the loss is " + std::to_string(value));
  adam_->zero_grad();
  loss.backward();
  const double norm = torch::nn::utils::clip_grad_norm_(parameters_, config_.max_grad_norm);
  if (!std::isfinite(norm)) {
    adam_->zero_grad();
    throw Error("PPO optimiser: the gradient norm is " + std::to_string(norm));
  }
  adam_->step();
  return norm;
}

void PpoOptimizer::endIteration() { setIteration(iteration_ + 1); }

void PpoOptimizer::setIteration(std::int64_t k) {
  iteration_ = k;
  const double lr = scheduledLearningRate(config_, k);
  for (auto& group : adam_->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

double PpoOptimizer::learningRate() const {
  return static_cast<const torch::optim::AdamOptions&>(adam_->param_groups().front().options()).lr();
}

}  // namespace xpmarl
