#pragma once
// Generalised advantage estimation (SPEC 7.2: gamma 0.99, lambda 0.9, once per iteration, no gradient,
// no advantage normalisation), with torchrl's done semantics:
//   delta_t = r_t + gamma * (1 - terminated_t) * V(s_{t+1}) - V(s_t)
//   A_t     = delta_t + gamma * lambda * (1 - done_t) * A_{t+1},   done_t = terminated_t or truncated_t
//   value target_t = A_t + V(s_t)
// A terminated step has no future: its next value is zeroed. A truncated step (time limit) bootstraps on
// V(s_{t+1}) of the observation *before* the reset. Both stop the recursion, so nothing leaks across
// episodes. The last step of the batch bootstraps on next_values[T-1] like any unfinished step.
//
// The reference (VMAS 1.4.1 under torchrl 0.2.1) has no truncation signal: its step-limit end is reported
// as "terminated" like a collision, so its value at an episode's end is never bootstrapped. A faithful
// trainer therefore passes every episode end as terminated; a "clean" one passes time limits as truncated.
//
// Time is axis 0: rewards, values, next_values are [T, ...] (e.g. [T, n_agents] or [T, envs, n_agents]).
// The flags are bool or 0/1 tensors of shape [T] or [T, ...]; missing trailing axes are broadcast, so a
// per-env flag [T, envs] applies to all agents of [T, envs, n_agents].
#include <ATen/core/Tensor.h>

namespace xpmarl {

struct GaeResult {
  at::Tensor advantages;     // [T, ...]
  at::Tensor value_targets;  // [T, ...] = advantages + values
};

// Throws Error on inconsistent shapes.
GaeResult computeGae(const at::Tensor& rewards, const at::Tensor& values, const at::Tensor& next_values,
                     const at::Tensor& terminated, const at::Tensor& truncated, double gamma, double lambda);

}  // namespace xpmarl
