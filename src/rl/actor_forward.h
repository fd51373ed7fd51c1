#pragma once
// An actor's forward pass on the CPU without LibTorch: what acting runs (xpmarl-sumo, xpmarl-eval, the Python
// module and the training's rollout collector, through torch_policy.h); the training update keeps LibTorch's
// ActorNet, whose weights these are a copy of. One implementation, so evaluation and rollouts choose alike.
//
// The network (networks.h): depth x (Linear, Tanh), then Linear to 2 d outputs, split into loc (d) and the raw
// scale (d), scale = max(softplus(raw + b) + offset, scale_min) with b = log(exp(bias - offset) - 1).
// Arithmetic, in float32 as LibTorch: each output is bias + (sum over inputs in input order of fma(x_i, w_i, .)),
// tanh is Eigen's vectorised float tanh. The AVX-512 and AVX2+FMA kernels (the widest the CPU has is chosen at run
// time) and the portable one (std::fma) give the same bits, so results do not depend on the CPU. A row's numbers
// depend only on that row, never on which rows share a call (the contract of decision_policy.h). Against LibTorch's
// pass (another summation order, Sleef's tanh) outputs differ in the last bits: tests RuntimeActor.* bound it.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rl/mappo_config.h"

namespace xpmarl {

// Which kernel runs the Linear layers: the fastest the CPU has (AVX-512, else AVX2 + FMA, else portable), or one
// named (the same bits, at other speeds). Asking for one the CPU lacks throws Error.
enum class ActorKernel { Fastest, Avx512, Avx2, Portable };

class ActorForward {
 public:
  // layers: (weight [out x in], bias [out]) per Linear, first to last; the last has 2 * action_dim outputs.
  // Throws Error for shapes that do not chain.
  ActorForward(const std::vector<std::pair<Eigen::MatrixXf, Eigen::VectorXf>>& layers, const NetworkConfig& config,
               ActorKernel kernel = ActorKernel::Fastest);

  static bool available(ActorKernel kernel);  // whether this CPU can run it

  int obsDim() const { return obs_dim_; }
  int actionDim() const { return action_dim_; }

  // rows observations of obsDim() floats each (row-major) -> loc and scale, [rows x actionDim()] row-major.
  // Reuses its scratch buffers: one caller at a time.
  void forward(const float* obs, int rows, float* loc, float* scale);

 private:
  struct Layer {
    int in = 0, out = 0;
    std::vector<float> weight_t;  // [in][out]: one input's weights to every output contiguous
    std::vector<float> bias;
  };
  std::vector<Layer> layers_;
  ActorKernel kernel_ = ActorKernel::Portable;  // the one that runs, never Fastest
  int obs_dim_ = 0, action_dim_ = 0, widest_ = 0;
  std::vector<float> scratch_a_, scratch_b_;  // a pass's layer outputs, [rows x widest_]
  float scale_shift_ = 0, scale_offset_ = 0, scale_min_ = 0;
};

}  // namespace xpmarl
