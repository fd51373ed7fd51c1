#include "xp/priority_ranker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/error.h"

namespace xpmarl {
namespace {

TEST(PriorityRanker, SortsDescending) {
  EXPECT_EQ(rankByPriority({0.1, 0.9, -0.5, 0.3}), (std::vector<int>{1, 3, 0, 2}));
}

TEST(PriorityRanker, TiesGoToTheLowerAgentIndex) {
  EXPECT_EQ(rankByPriority({0.5, 0.7, 0.5, 0.7, 0.5}), (std::vector<int>{1, 3, 0, 2, 4}));
  EXPECT_EQ(rankByPriority({0.0, -0.0, 0.0}), (std::vector<int>{0, 1, 2}));  // -0 == +0
}

TEST(PriorityRanker, EmptyAndSingle) {
  EXPECT_TRUE(rankByPriority({}).empty());
  EXPECT_EQ(rankByPriority({-3.0}), (std::vector<int>{0}));
}

TEST(PriorityRanker, InfinitiesAreOrdinaryScores) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rankByPriority({0.0, -inf, inf, 1.0}), (std::vector<int>{2, 3, 0, 1}));
}

TEST(PriorityRanker, NanThrows) {
  EXPECT_THROW(rankByPriority({0.1, std::nan(""), 0.3}), Error);
  EXPECT_THROW(rankByPriority({std::numeric_limits<double>::quiet_NaN()}), Error);
}

TEST(PriorityRanker, PositionIsTheInversePermutation) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 40; ++n) {
    std::vector<double> scores(n);
    for (double& s : scores) s = u(rng);
    const std::vector<int> rank = rankByPriority(scores);
    const std::vector<int> pos = priorityPosition(rank);
    ASSERT_EQ(static_cast<int>(pos.size()), n);
    for (int t = 0; t < n; ++t) EXPECT_EQ(pos[rank[t]], t);
    for (int t = 1; t < n; ++t) EXPECT_GE(scores[rank[t - 1]], scores[rank[t]]);
  }
}

TEST(PriorityRanker, PositionRejectsNonPermutations) {
  EXPECT_THROW(priorityPosition({0, 0}), Error);
  EXPECT_THROW(priorityPosition({0, 2}), Error);
  EXPECT_THROW(priorityPosition({-1}), Error);
  EXPECT_TRUE(priorityPosition({}).empty());
  EXPECT_EQ(priorityPosition({2, 0, 1}), (std::vector<int>{1, 2, 0}));
}

}  // namespace
}  // namespace xpmarl
