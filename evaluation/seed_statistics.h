#pragma once
// Statistics over training seeds (issue 9): each trained policy (a seed of a model) is evaluated with the
// paper's protocol, giving one value per run (32 runs); a seed's value is the paper's statistic of its runs
// (drop the largest and the smallest, median of the rest: trimmedMedian). Across seeds:
//  - the model's value: the median over its seeds' values;
//  - a 95 % bootstrap interval that resamples seeds and, within each resampled seed, its runs (hierarchical,
//    so both the seed-to-seed and the run-to-run spread are in it), percentile method;
//  - a change relative to a baseline model (value / baseline - 1), with an interval from independent
//    resampling of both models;
//  - a one-sided permutation test of "A < B" on the per-seed values: the difference of the means of A and B
//    (the mean, not the median: with 3-5 seeds the median takes too few distinct values to rank the splits),
//    over every split of the pooled seeds into groups of A's and B's sizes (exact; all C(n_a + n_b, n_a)
//    splits), p = share of splits whose difference is at most the observed one.
// Deterministic: the bootstrap draws from its own seeded engine.
#include <cstdint>
#include <vector>

namespace xpmarl {

// The paper's per-run statistic (SPEC §6.2): drop the single largest and smallest value (if more than two),
// the median of the rest (the mean of the two middle values for an even count). Throws Error if empty.
double trimmedMedian(std::vector<double> runs);
// The mean of the same trimmed sample (the report's second number per metric). Throws Error if empty.
double trimmedMean(std::vector<double> runs);
double median(std::vector<double> v);  // Throws Error if empty.

struct Interval {
  double low = 0, high = 0;
};

struct SeedSummary {
  std::vector<double> seed_values;  // trimmedMedian of each seed's runs, in seed order
  double value = 0;                 // median of seed_values
  Interval ci95;                    // hierarchical bootstrap
};

struct BootstrapDef {
  int replicates = 10000;
  std::uint64_t seed = 1;
};

// runs_per_seed: one vector of run values per seed (at least one seed, each with at least one run).
SeedSummary summarizeSeeds(const std::vector<std::vector<double>>& runs_per_seed, const BootstrapDef& def = {});

// A ratio over a baseline of 0 is unbounded: the change is undefined when the baseline's value is 0, and its
// interval when any resample of the baseline is 0 (dropping those resamples would bias it).
struct RelativeChange {
  bool defined = false;     // the baseline's value is not 0
  double value = 0;         // model / baseline - 1 (the medians over seeds), when defined
  bool ci_defined = false;  // no resample of the baseline was 0
  Interval ci95;            // when ci_defined
};
RelativeChange relativeChange(const std::vector<std::vector<double>>& model,
                              const std::vector<std::vector<double>>& baseline, const BootstrapDef& def = {});

struct PermutationTest {
  double observed = 0;   // mean(a) - mean(b)
  double p_value = 0;    // share of splits with difference <= observed ("a < b", one-sided)
  long permutations = 0; // splits evaluated (all of them)
};
// Throws Error if either group is empty or there are more than 2e6 splits.
PermutationTest permutationTestLess(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace xpmarl
