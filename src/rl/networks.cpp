#include "rl/networks.h"

#include <cmath>
#include <mutex>
#include <string>

#include <ATen/Parallel.h>
#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/linear.h>
#include <torch/utils.h>

#include "core/error.h"

namespace xpmarl {

void configureTorchThreads(int n) {
  if (n < 1) throw Error("torch threads: need at least 1, got " + std::to_string(n));
  static std::once_flag interop_once;
  std::call_once(interop_once, [n] {
    try {
      at::set_num_interop_threads(n);
    } catch (const c10::Error& e) {
      throw Error(std::string("torch threads: cannot set the inter-op thread count (call configureTorchThreads "
                              "before any tensor work): ") + e.what_without_backtrace());
    }
  });
  at::set_num_threads(n);
}

void seedTorch(std::uint64_t seed) { torch::manual_seed(seed); }

torch::nn::Sequential makeMlp(int in, int out, const NetworkConfig& config) {
  torch::nn::Sequential seq;
  int width = in;
  for (int i = 0; i < config.depth; ++i) {
    seq->push_back(torch::nn::Linear(width, config.hidden));
    seq->push_back(torch::nn::Tanh());
    width = config.hidden;
  }
  seq->push_back(torch::nn::Linear(width, out));
  return seq;
}

at::Tensor biasedSoftplusScale(const at::Tensor& raw, const NetworkConfig& config) {
  const double b = std::log(std::expm1(config.scale_bias_softplus - config.scale_offset));
  return (at::softplus(raw + b) + config.scale_offset).clamp_min(config.scale_min);
}

namespace {
void checkDims(const char* what, std::initializer_list<std::pair<const char*, int>> dims) {
  for (const auto& [name, v] : dims)
    if (v < 1) throw Error(std::string(what) + ": " + name + " must be >= 1, got " + std::to_string(v));
}

void checkInput(const char* what, const at::Tensor& obs, int min_dims, int last, int second_last = -1) {
  const bool ok = obs.dim() >= min_dims && obs.size(-1) == last && (second_last < 0 || obs.size(-2) == second_last);
  if (!ok)
    throw Error(std::string(what) + ": input of shape " + c10::str(obs.sizes()) + " does not end in [" +
                (second_last < 0 ? "" : std::to_string(second_last) + ", ") + std::to_string(last) + "]");
}
}  // namespace

ActorNetImpl::ActorNetImpl(int obs_dim, int action_dim, const NetworkConfig& config)
    : obs_dim_(obs_dim), config_(config) {
  checkDims("actor", {{"obs_dim", obs_dim}, {"action_dim", action_dim}});
  layers_ = register_module("layers", makeMlp(obs_dim, 2 * action_dim, config));
}

NormalParams ActorNetImpl::forward(const at::Tensor& obs) {
  checkInput("actor", obs, 1, obs_dim_);
  const auto parts = layers_->forward(obs).chunk(2, -1);
  return {parts[0], biasedSoftplusScale(parts[1], config_)};
}

CentralCriticImpl::CentralCriticImpl(int n_agents, int obs_dim, const NetworkConfig& config)
    : n_agents_(n_agents), obs_dim_(obs_dim) {
  checkDims("critic", {{"n_agents", n_agents}, {"obs_dim", obs_dim}});
  layers_ = register_module("layers", makeMlp(n_agents * obs_dim, 1, config));
}

at::Tensor CentralCriticImpl::forward(const at::Tensor& obs) {
  checkInput("critic", obs, 2, obs_dim_, n_agents_);
  std::vector<int64_t> flat(obs.sizes().begin(), obs.sizes().end() - 2);
  std::vector<int64_t> out_shape = flat;
  flat.push_back(static_cast<int64_t>(n_agents_) * obs_dim_);
  out_shape.push_back(n_agents_);
  // expand() shares one value across the agent axis, so its gradient sums over the agents, as in torchrl.
  return layers_->forward(obs.reshape(flat)).expand(out_shape);
}

}  // namespace xpmarl
