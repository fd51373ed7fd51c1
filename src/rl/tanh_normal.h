#pragma once
// torchrl's TanhNormal over a box (SPEC 7.1; tanh_loc = false, no upscale):
//   z ~ N(loc, scale) per dimension,  a = tanh(z) * half + mid,  half = (high - low)/2, mid = (high + low)/2.
// Dimensions are independent and the last axis is the event axis: log-probs and entropies are summed over
// it, so loc/scale [..., d] give log-probs [...]. Actions are in the box's units (m/s, rad).
//
// log p(a) = log N(z; loc, scale) - sum_d [log(1 - tanh^2 z_d) + log half_d], with the stable form
// log(1 - tanh^2 z) = 2 (log 2 - z - softplus(-2 z)). Going back from an action, a is first clamped to
// tanh(z) in [-1 + eps, 1 - eps] (eps = 1e-6 for float32, torchrl's SafeTanhTransform) so atanh stays finite.
//
// Entropy has no closed form. Like torchrl's ClipPPOLoss (samples_mc_entropy = 1) we use the one-sample
// Monte-Carlo estimate -log p(a) of a reparameterised sample a = T(loc + scale * eps): unbiased for the
// entropy, and differentiable in loc and scale through the sample. We evaluate it from z directly, with no
// tanh/atanh round trip, so samples deep in the tails are not distorted by the clamp below.
#include <cstdint>

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>
#include <c10/util/Optional.h>

#include "rl/mappo_config.h"

namespace xpmarl {

// A CPU generator of its own (for a component's random engine), seeded deterministically.
at::Generator makeTorchGenerator(std::uint64_t seed);

class TanhNormal {
 public:
  // loc, scale: [..., d] with d = box.dims(); scale > 0. The box is broadcast over the leading axes.
  TanhNormal(at::Tensor loc, at::Tensor scale, const ActionBox& box);

  // Deterministic action: the transform of loc, [..., d].
  at::Tensor mode() const;
  // A sample from the distribution, [..., d], without gradient. No generator: the global torch generator.
  at::Tensor sample(c10::optional<at::Generator> generator = c10::nullopt) const;
  // A reparameterised sample: the returned latent z [..., d] carries the gradient to loc and scale.
  at::Tensor rsampleLatent(c10::optional<at::Generator> generator = c10::nullopt) const;

  // log p(a) of actions in the box, [...].
  at::Tensor logProb(const at::Tensor& action) const;
  // log p(T(z)) of latents, [...]; exact (no clamping), differentiable in z, loc and scale.
  at::Tensor logProbOfLatent(const at::Tensor& z) const;
  // One-sample Monte-Carlo entropy estimate, [...], differentiable (see above).
  at::Tensor entropyEstimate(c10::optional<at::Generator> generator = c10::nullopt) const;
  // The same estimate from given standard normals eps [..., d] (drawn by the caller, e.g. ahead of time).
  at::Tensor entropyEstimateFromNoise(const at::Tensor& eps) const;

  // The transform a = T(z) and its inverse z = T^-1(a) (with the clamp above).
  at::Tensor toAction(const at::Tensor& z) const;
  at::Tensor toLatent(const at::Tensor& action) const;

  const at::Tensor& loc() const { return loc_; }
  const at::Tensor& scale() const { return scale_; }

 private:
  at::Tensor loc_, scale_, mid_, half_, log_half_sum_;
};

}  // namespace xpmarl
