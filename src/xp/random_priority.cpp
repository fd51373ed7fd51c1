#include "xp/random_priority.h"

#include <numeric>
#include <string>

#include "core/error.h"

namespace xpmarl {

std::uint64_t RandomPriority::below(std::uint64_t bound) {
  // Rejection of the 2^64 mod bound lowest values makes the remainder exactly uniform.
  const std::uint64_t threshold = (0 - bound) % bound;
  for (;;) {
    const std::uint64_t r = rng_();
    if (r >= threshold) return r % bound;
  }
}

std::vector<int> RandomPriority::rank(int n_agents) {
  if (n_agents < 0) throw Error("RandomPriority::rank: negative agent count " + std::to_string(n_agents));
  std::vector<int> rank(static_cast<std::size_t>(n_agents));
  std::iota(rank.begin(), rank.end(), 0);
  for (int i = n_agents - 1; i > 0; --i) {
    const int j = static_cast<int>(below(static_cast<std::uint64_t>(i) + 1));
    std::swap(rank[i], rank[j]);
  }
  return rank;
}

}  // namespace xpmarl
