#include "xp/priority_ranker.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/error.h"

namespace xpmarl {

std::vector<int> rankByPriority(const std::vector<double>& scores) {
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (std::isnan(scores[i])) throw Error("rankByPriority: score of agent " + std::to_string(i) + " is NaN");
  std::vector<int> rank(scores.size());
  std::iota(rank.begin(), rank.end(), 0);
  // Stable on an ascending index list: ties keep the lower index first (torch's argsort gives no such promise).
  std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) { return scores[a] > scores[b]; });
  return rank;
}

std::vector<int> priorityPosition(const std::vector<int>& rank) {
  const int n = static_cast<int>(rank.size());
  std::vector<int> position(rank.size(), -1);
  for (int t = 0; t < n; ++t) {
    const int a = rank[t];
    if (a < 0 || a >= n || position[a] != -1)
      throw Error("priorityPosition: rank is not a permutation of 0.." + std::to_string(n - 1) + " (entry " +
                  std::to_string(t) + " = " + std::to_string(a) + ")");
    position[a] = t;
  }
  return position;
}

}  // namespace xpmarl
