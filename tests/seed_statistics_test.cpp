// Statistics over training seeds (evaluation/seed_statistics.h): the paper's per-seed statistic, the
// hierarchical bootstrap, relative changes and the exact one-sided permutation test.
#include "seed_statistics.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace xpmarl {
namespace {

TEST(SeedStatistics, TrimmedMedianDropsTheExtremesFirst) {
  EXPECT_EQ(trimmedMedian({9, 1, 5, 3}), 4.0);     // drop 1 and 9: median of {3, 5}
  EXPECT_EQ(trimmedMedian({100, 2, 3, 4, -50}), 3.0);
  EXPECT_EQ(trimmedMedian({2, 4}), 3.0);           // two values: nothing dropped
  EXPECT_THROW(trimmedMedian({}), Error);
}

TEST(SeedStatistics, SummaryIsTheMedianOverSeedsWithAnIntervalAroundIt) {
  const std::vector<std::vector<double>> seeds{{0.1, 0.2, 0.3, 0.2, 0.2}, {0.4, 0.5, 0.4, 0.6, 0.5},
                                               {0.3, 0.3, 0.2, 0.4, 0.3}};
  const SeedSummary s = summarizeSeeds(seeds, {2000, 7});
  EXPECT_EQ(s.seed_values, (std::vector<double>{0.2, 0.5, 0.3}));
  EXPECT_DOUBLE_EQ(s.value, 0.3);
  EXPECT_LE(s.ci95.low, s.value);
  EXPECT_GE(s.ci95.high, s.value);
  EXPECT_GE(s.ci95.low, 0.2);   // a median of resampled seed values lies within the seeds' range
  EXPECT_LE(s.ci95.high, 0.5);
  const SeedSummary again = summarizeSeeds(seeds, {2000, 7});
  EXPECT_EQ(again.ci95.low, s.ci95.low);  // deterministic
  EXPECT_EQ(again.ci95.high, s.ci95.high);
  // One seed whose runs are all equal: no spread at all.
  const SeedSummary flat = summarizeSeeds({{0.25, 0.25, 0.25}}, {500, 1});
  EXPECT_EQ(flat.ci95.low, 0.25);
  EXPECT_EQ(flat.ci95.high, 0.25);
}

TEST(SeedStatistics, RelativeChangeAgainstABaseline) {
  const std::vector<std::vector<double>> model{{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, {0.1, 0.1, 0.1}};
  const std::vector<std::vector<double>> base{{0.4, 0.4, 0.4}, {0.4, 0.4, 0.4}, {0.6, 0.6, 0.6}};
  const RelativeChange r = relativeChange(model, base, {2000, 3});
  EXPECT_DOUBLE_EQ(r.value, 0.1 / 0.4 - 1);
  EXPECT_LE(r.ci95.low, r.value);
  EXPECT_GE(r.ci95.high, r.value);
  EXPECT_LT(r.ci95.high, 0.0);  // every resample of the model lies below every resample of the baseline
  EXPECT_TRUE(r.defined);
  EXPECT_TRUE(r.ci_defined);
}

TEST(SeedStatistics, AChangeOverABaselineOfZeroIsUndefined) {
  const std::vector<std::vector<double>> model{{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}};
  // Median over seeds 0: no change is defined, nor its interval.
  const RelativeChange zero = relativeChange(model, {{0, 0, 0}, {0, 0, 0}, {0.5, 0.5, 0.5}}, {2000, 3});
  EXPECT_FALSE(zero.defined);
  EXPECT_FALSE(zero.ci_defined);
  // Median 0.5, but resamples drawing the zero seed twice have median 0: the value is defined, the interval not.
  const RelativeChange some = relativeChange(model, {{0, 0, 0}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}}, {2000, 3});
  EXPECT_TRUE(some.defined);
  EXPECT_DOUBLE_EQ(some.value, 0.15 / 0.5 - 1);
  EXPECT_FALSE(some.ci_defined);
}

TEST(SeedStatistics, ExactPermutationTest) {
  // Completely separated groups of 5: only the observed split (of 252) is as extreme.
  const PermutationTest sep = permutationTestLess({0.1, 0.12, 0.11, 0.09, 0.13}, {0.5, 0.6, 0.55, 0.7, 0.65});
  EXPECT_EQ(sep.permutations, 252);
  EXPECT_DOUBLE_EQ(sep.p_value, 1.0 / 252);
  EXPECT_LT(sep.observed, 0);
  // The reverse hypothesis on the same data: every split is at most as large as the maximum.
  EXPECT_DOUBLE_EQ(permutationTestLess({0.5, 0.6, 0.55, 0.7, 0.65}, {0.1, 0.12, 0.11, 0.09, 0.13}).p_value, 1.0);
  // Identical groups: p well above any threshold.
  EXPECT_GT(permutationTestLess({1, 2, 3}, {1, 2, 3}).p_value, 0.5);
  EXPECT_EQ(permutationTestLess({1, 2, 3}, {4, 5}).permutations, 10);
  EXPECT_THROW(permutationTestLess({}, {1.0}), Error);
}

}  // namespace
}  // namespace xpmarl
