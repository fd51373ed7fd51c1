#include "rl/tanh_normal.h"

#include <cmath>

#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>

#include "core/error.h"

namespace xpmarl {

at::Generator makeTorchGenerator(std::uint64_t seed) { return at::make_generator<at::CPUGeneratorImpl>(seed); }

TanhNormal::TanhNormal(at::Tensor loc, at::Tensor scale, const ActionBox& box)
    : loc_(std::move(loc)), scale_(std::move(scale)) {
  const std::vector<std::string> bad = problems(box);
  if (!bad.empty()) throw Error("TanhNormal: invalid action box: " + bad.front());
  if (loc_.dim() < 1 || loc_.size(-1) != box.dims() || !loc_.sizes().equals(scale_.sizes()))
    throw Error("TanhNormal: loc " + c10::str(loc_.sizes()) + " and scale " + c10::str(scale_.sizes()) +
                " must have the same shape ending in the box's " + std::to_string(box.dims()) + " dimensions");
  std::vector<double> mid(box.low.size()), half(box.low.size());
  double log_half_sum = 0;
  for (size_t i = 0; i < mid.size(); ++i) {
    mid[i] = 0.5 * (box.high[i] + box.low[i]);
    half[i] = 0.5 * (box.high[i] - box.low[i]);
    log_half_sum += std::log(half[i]);
  }
  const auto opts = loc_.options().requires_grad(false);
  mid_ = at::tensor(mid, at::TensorOptions().dtype(at::kDouble)).to(opts);
  half_ = at::tensor(half, at::TensorOptions().dtype(at::kDouble)).to(opts);
  log_half_sum_ = at::scalar_tensor(log_half_sum, opts);
}

at::Tensor TanhNormal::toAction(const at::Tensor& z) const { return at::tanh(z) * half_ + mid_; }

at::Tensor TanhNormal::toLatent(const at::Tensor& action) const {
  const double eps = action.scalar_type() == at::kDouble ? 1e-15 : 1e-6;  // finfo(dtype).resolution
  return at::atanh(((action - mid_) / half_).clamp(-1.0 + eps, 1.0 - eps));
}

at::Tensor TanhNormal::mode() const { return toAction(loc_); }

at::Tensor TanhNormal::rsampleLatent(c10::optional<at::Generator> generator) const {
  const at::Tensor noise = at::randn(loc_.sizes(), generator, loc_.options().requires_grad(false));
  return loc_ + scale_ * noise;
}

at::Tensor TanhNormal::sample(c10::optional<at::Generator> generator) const {
  at::NoGradGuard no_grad;
  return toAction(rsampleLatent(generator));
}

at::Tensor TanhNormal::logProbOfLatent(const at::Tensor& z) const {
  static const double kLogSqrt2Pi = 0.5 * std::log(2.0 * M_PI);
  static const double kLog2 = std::log(2.0);
  const at::Tensor normal = -0.5 * ((z - loc_) / scale_).pow(2) - at::log(scale_) - kLogSqrt2Pi;
  const at::Tensor log_dtanh = 2.0 * (kLog2 - z - at::softplus(-2.0 * z));
  return (normal - log_dtanh).sum(-1) - log_half_sum_;
}

at::Tensor TanhNormal::logProb(const at::Tensor& action) const { return logProbOfLatent(toLatent(action)); }

at::Tensor TanhNormal::entropyEstimate(c10::optional<at::Generator> generator) const {
  return -logProbOfLatent(rsampleLatent(generator));
}

at::Tensor TanhNormal::entropyEstimateFromNoise(const at::Tensor& eps) const {
  return -logProbOfLatent(loc_ + scale_ * eps);
}

}  // namespace xpmarl
