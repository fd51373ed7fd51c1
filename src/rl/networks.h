#pragma once
// The MAPPO networks (SPEC 7.1, 4.6) and the LibTorch runtime settings they run under.
//
// Shapes: a leading batch shape [...] is free (e.g. [envs, steps]); the agent axis is explicit where it
// matters. All networks are float32 and shared across agents: one set of weights applied to every agent.
//
// Initialisation: LibTorch's default torch::nn::Linear init, which is PyTorch's (weights Kaiming-uniform
// with a = sqrt(5), i.e. U(-1/sqrt(fan_in), 1/sqrt(fan_in)); biases U(-1/sqrt(fan_in), 1/sqrt(fan_in))).
// torchrl's MLP inside MultiAgentMLP uses exactly this, so nothing is re-initialised. Weights are drawn from
// the global torch generator: seed it with seedTorch(run seed) before constructing the networks, and
// construct them in a fixed order (actor, then critic), to get the same weights on every run.
#include <cstdint>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/pimpl.h>

#include "rl/mappo_config.h"

namespace xpmarl {

// Set LibTorch's intra-op and inter-op thread counts. Call once at start-up, before any tensor work.
// Debian's LibTorch otherwise runs on 1 thread here. The inter-op count can only be set once per process,
// so later calls change only the intra-op count. Throws Error for n < 1.
void configureTorchThreads(int n);

// torch::manual_seed(seed): the global generator that network init and unseeded sampling draw from.
// Training is deterministic for a fixed seed and thread count on the same machine and LibTorch build
// (intra-op reductions may sum in a different order with another thread count).
void seedTorch(std::uint64_t seed);

// A Linear/Tanh stack: in -> depth x (Linear(hidden), Tanh) -> Linear(out). Parameter names are
// "layers.<i>.weight"/"layers.<i>.bias" with i = 0, 2, 4, ... (Tanh layers hold nothing).
torch::nn::Sequential makeMlp(int in, int out, const NetworkConfig& config);

// NormalParamExtractor with tensordict's "biased_softplus_<bias>" mapping:
// sigma = max(softplus(raw + b) + offset, scale_min), with b = log(exp(bias - offset) - 1) so that
// sigma = bias (1.0) at raw = 0.
at::Tensor biasedSoftplusScale(const at::Tensor& raw, const NetworkConfig& config);

struct NormalParams {
  at::Tensor loc;    // [..., action_dim], pre-tanh mean
  at::Tensor scale;  // [..., action_dim], pre-tanh standard deviation, >= scale_min
};

// Decentralised actor: own observation [..., obs_dim] -> (loc, scale). The MLP's 2*action_dim outputs are
// laid out (loc_0..loc_{d-1}, raw_0..raw_{d-1}), as torchrl's NormalParamExtractor splits them.
class ActorNetImpl : public torch::nn::Module {
 public:
  ActorNetImpl(int obs_dim, int action_dim, const NetworkConfig& config);
  NormalParams forward(const at::Tensor& obs);

  int obsDim() const { return obs_dim_; }
  const NetworkConfig& config() const { return config_; }

 private:
  int obs_dim_;
  NetworkConfig config_;
  torch::nn::Sequential layers_{nullptr};
};
TORCH_MODULE(ActorNet);

// Centralised critic (SPEC 4.6): all agents' observations [..., n_agents, obs_dim], concatenated in agent
// order, -> one value, copied to every agent: [..., n_agents]. Tied to n_agents.
class CentralCriticImpl : public torch::nn::Module {
 public:
  CentralCriticImpl(int n_agents, int obs_dim, const NetworkConfig& config);
  at::Tensor forward(const at::Tensor& obs);

  int obsDim() const { return obs_dim_; }

 private:
  int n_agents_, obs_dim_;
  torch::nn::Sequential layers_{nullptr};
};
TORCH_MODULE(CentralCritic);

}  // namespace xpmarl
