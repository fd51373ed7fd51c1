#pragma once
// Priority scores -> rank (SPEC §7.1): rank[0] is the highest-priority agent, which acts first.
#include <vector>

namespace xpmarl {

// Argsort of scores, descending; equal scores keep the lower agent index first. A NaN score throws Error.
std::vector<int> rankByPriority(const std::vector<double>& scores);

// Inverse permutation: position[agent] = turn at which the agent acts (0 = first). Throws Error unless rank is
// a permutation of 0..n-1.
std::vector<int> priorityPosition(const std::vector<int>& rank);

}  // namespace xpmarl
