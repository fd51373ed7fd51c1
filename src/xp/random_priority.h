#pragma once
// M4 random priorities (SPEC §7.5, §9.1.8): a fresh uniform random permutation at every step, no network.
// Fisher-Yates on std::mt19937_64 with our own unbiased bounded draw (std::shuffle and
// std::uniform_int_distribution are implementation-defined), so a seed gives the same ranks everywhere.
#include <cstdint>
#include <random>
#include <vector>

namespace xpmarl {

class RandomPriority {
 public:
  explicit RandomPriority(std::uint64_t seed) : rng_(seed) {}

  // A uniform random permutation of 0..n_agents-1 (rank[0] acts first). Throws Error if n_agents < 0.
  std::vector<int> rank(int n_agents);

 private:
  std::uint64_t below(std::uint64_t bound);  // uniform in [0, bound), bound > 0

  std::mt19937_64 rng_;
};

}  // namespace xpmarl
