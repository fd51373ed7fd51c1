#include "xp/random_priority.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

#include "core/error.h"

namespace xpmarl {
namespace {

bool isPermutation(std::vector<int> r) {
  std::sort(r.begin(), r.end());
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] != static_cast<int>(i)) return false;
  return true;
}

TEST(RandomPriority, GivesPermutations) {
  RandomPriority p(1);
  for (int n = 0; n <= 60; ++n)
    for (int k = 0; k < 20; ++k) {
      const std::vector<int> r = p.rank(n);
      ASSERT_EQ(static_cast<int>(r.size()), n);
      ASSERT_TRUE(isPermutation(r));
    }
  EXPECT_THROW(p.rank(-1), Error);
}

TEST(RandomPriority, UniformOverTheSixPermutationsOfThree) {
  RandomPriority p(2024);
  constexpr int kDraws = 120000;
  std::map<std::vector<int>, int> count;
  for (int k = 0; k < kDraws; ++k) ++count[p.rank(3)];
  ASSERT_EQ(count.size(), 6u);
  const double expected = kDraws / 6.0;
  double chi2 = 0.0;
  for (const auto& [perm, c] : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 20.52);  // chi-square, 5 degrees of freedom, p = 0.001
}

TEST(RandomPriority, EveryAgentEquallyLikelyFirstAmongFifteen) {
  RandomPriority p(99);
  constexpr int kDraws = 150000, kN = 15;
  std::vector<int> first(kN, 0);
  for (int k = 0; k < kDraws; ++k) ++first[p.rank(kN)[0]];
  const double expected = static_cast<double>(kDraws) / kN;
  double chi2 = 0.0;
  for (int c : first) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 36.12);  // 14 degrees of freedom, p = 0.001
}

TEST(RandomPriority, FreshPermutationEveryCall) {
  RandomPriority p(5);
  const std::vector<int> a = p.rank(15), b = p.rank(15);
  EXPECT_NE(a, b);  // 1 in 15! of being equal
}

TEST(RandomPriority, FixedSeedIsDeterministicAndPinned) {
  RandomPriority a(42), b(42), c(43);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(a.rank(15), b.rank(15));
  RandomPriority d(42);
  EXPECT_NE(d.rank(15), c.rank(15));
  // Pinned: mt19937_64 and our own bounded draw are fully specified, so this holds on every platform.
  RandomPriority e(42);
  EXPECT_EQ(e.rank(10), (std::vector<int>{1, 7, 9, 0, 3, 8, 4, 2, 5, 6}));
}

}  // namespace
}  // namespace xpmarl
