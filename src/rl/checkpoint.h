#pragma once
// Training checkpoints (resume) and the actor export (deployment, Python).
//
// A checkpoint holds named modules (their parameters and buffers), named PPO optimisers (Adam moments,
// step counts, lr-schedule iteration), named random generators plus, optionally, torch's global generator,
// and the training iteration. It is written atomically (temporary file + rename). File layout: one text line
// "xpmarl-checkpoint 1 <payload bytes> <FNV-1a 64 hex>\n", then the payload, a torch::pickle_save zip of
// {section name: {entry name: tensor}}. The header lets load tell a truncated or corrupted file from a
// wrong one before LibTorch parses anything.
//
// Loading restores into existing objects of the same architecture: every name and shape must match what
// the file holds (nothing missing, nothing extra). Any mismatch or damage throws Error naming the file and
// the first problem. A failed load may leave the targets partly restored; discard them.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <ATen/core/Generator.h>

namespace torch::nn {
class Module;
}

namespace xpmarl {

class PpoOptimizer;

struct CheckpointContents {
  std::vector<std::pair<std::string, torch::nn::Module*>> modules;   // e.g. {"actor", actor.get()}
  std::vector<std::pair<std::string, PpoOptimizer*>> optimizers;     // e.g. {"decision", &optimizer}
  std::vector<std::pair<std::string, at::Generator*>> generators;    // e.g. {"collector", &gen}
  bool global_generator = true;  // also torch's default CPU generator (network init, unseeded sampling)
  std::int64_t iteration = 0;    // written on save, set on load
};

void saveCheckpoint(const std::string& path, const CheckpointContents& contents);
void loadCheckpoint(const std::string& path, CheckpointContents& contents);

// The module's parameters and buffers as a torch::pickle_save dict {name: tensor} (names as
// named_parameters gives them, e.g. "layers.0.weight"), which Python reads with torch.load(path).
// Written atomically.
void exportWeights(const std::string& path, const torch::nn::Module& module);

}  // namespace xpmarl
