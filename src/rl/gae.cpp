#include "rl/gae.h"

#include <string>

#include <ATen/ATen.h>

#include "core/error.h"

namespace xpmarl {
namespace {

// [T] or [T, ...] flags -> 0/1 in the rewards' dtype, with trailing singleton axes to broadcast.
at::Tensor flagsLike(const char* name, const at::Tensor& flags, const at::Tensor& rewards) {
  const bool prefix = flags.dim() >= 1 && flags.dim() <= rewards.dim() &&
                      rewards.sizes().slice(0, flags.dim()).equals(flags.sizes());
  if (!prefix)
    throw Error(std::string("GAE: '") + name + "' has shape " + c10::str(flags.sizes()) +
                ", which is not a leading part of the rewards' shape " + c10::str(rewards.sizes()));
  std::vector<int64_t> shape(flags.sizes().begin(), flags.sizes().end());
  shape.resize(rewards.dim(), 1);
  return flags.to(rewards.scalar_type()).reshape(shape);
}

}  // namespace

GaeResult computeGae(const at::Tensor& rewards, const at::Tensor& values, const at::Tensor& next_values,
                     const at::Tensor& terminated, const at::Tensor& truncated, double gamma, double lambda) {
  at::NoGradGuard no_grad;
  if (rewards.dim() < 1 || rewards.size(0) < 1)
    throw Error("GAE: rewards need a time axis of at least one step, got " + c10::str(rewards.sizes()));
  for (const auto& [name, t] : {std::pair{"values", &values}, std::pair{"next_values", &next_values}})
    if (!t->sizes().equals(rewards.sizes()))
      throw Error(std::string("GAE: '") + name + "' has shape " + c10::str(t->sizes()) + ", rewards have " +
                  c10::str(rewards.sizes()));
  const at::Tensor term = flagsLike("terminated", terminated, rewards);
  const at::Tensor done = term.logical_or(flagsLike("truncated", truncated, rewards)).to(rewards.scalar_type());

  const at::Tensor deltas = rewards + gamma * (1.0 - term) * next_values - values;
  const at::Tensor carry = gamma * lambda * (1.0 - done);
  at::Tensor advantages = at::empty_like(rewards);
  at::Tensor next_advantage = at::zeros_like(rewards[0]);
  for (int64_t t = rewards.size(0) - 1; t >= 0; --t) {
    next_advantage = deltas[t] + carry[t] * next_advantage;
    advantages[t].copy_(next_advantage);
  }
  return {advantages, advantages + values};
}

}  // namespace xpmarl
