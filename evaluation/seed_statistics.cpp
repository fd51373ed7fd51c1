#include "seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/error.h"

namespace xpmarl {
namespace {

// Uniform integer in [0, n) from the engine's bits (std::uniform_int_distribution is implementation-defined).
std::size_t draw(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return static_cast<std::size_t>(x % n);
}

double resampledValue(const std::vector<std::vector<double>>& runs_per_seed, std::mt19937_64& rng) {
  std::vector<double> seeds(runs_per_seed.size());
  for (double& v : seeds) {
    const std::vector<double>& runs = runs_per_seed[draw(rng, runs_per_seed.size())];
    std::vector<double> sample(runs.size());
    for (double& r : sample) r = runs[draw(rng, runs.size())];
    v = trimmedMedian(std::move(sample));
  }
  return median(std::move(seeds));
}

Interval percentile95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)]; };
  return {at(0.025), at(0.975)};
}

double seedValue(const std::vector<std::vector<double>>& runs_per_seed) {
  std::vector<double> v;
  for (const auto& runs : runs_per_seed) v.push_back(trimmedMedian(runs));
  return median(std::move(v));
}

void check(const std::vector<std::vector<double>>& runs_per_seed, const char* who) {
  if (runs_per_seed.empty()) throw Error(std::string(who) + ": no seeds");
  for (const auto& r : runs_per_seed)
    if (r.empty()) throw Error(std::string(who) + ": a seed without runs");
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) throw Error("median of nothing");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {
// SPEC §6.2: without the single largest and smallest value (if there are more than two).
std::vector<double> trimmedSample(std::vector<double> runs, const char* what) {
  if (runs.empty()) throw Error(std::string(what) + " of nothing");
  std::sort(runs.begin(), runs.end());
  if (runs.size() > 2) runs = std::vector<double>(runs.begin() + 1, runs.end() - 1);
  return runs;
}
}  // namespace

double trimmedMedian(std::vector<double> runs) { return median(trimmedSample(std::move(runs), "trimmed median")); }

double trimmedMean(std::vector<double> runs) {
  const std::vector<double> kept = trimmedSample(std::move(runs), "trimmed mean");
  double mean = 0;
  for (double x : kept) mean += x / static_cast<double>(kept.size());
  return mean;
}

SeedSummary summarizeSeeds(const std::vector<std::vector<double>>& runs_per_seed, const BootstrapDef& def) {
  check(runs_per_seed, "summarizeSeeds");
  SeedSummary s;
  for (const auto& runs : runs_per_seed) s.seed_values.push_back(trimmedMedian(runs));
  s.value = seedValue(runs_per_seed);
  std::mt19937_64 rng(def.seed);
  std::vector<double> boot(static_cast<std::size_t>(def.replicates));
  for (double& b : boot) b = resampledValue(runs_per_seed, rng);
  s.ci95 = percentile95(std::move(boot));
  return s;
}

RelativeChange relativeChange(const std::vector<std::vector<double>>& model,
                              const std::vector<std::vector<double>>& baseline, const BootstrapDef& def) {
  check(model, "relativeChange");
  check(baseline, "relativeChange");
  RelativeChange r;
  const double m = seedValue(model), b = seedValue(baseline);
  r.defined = b != 0;
  if (r.defined) r.value = m / b - 1;
  std::mt19937_64 rng(def.seed ^ 0x72656c61ULL);
  std::vector<double> boot;
  boot.reserve(static_cast<std::size_t>(def.replicates));
  for (int k = 0; k < def.replicates; ++k) {
    const double mk = resampledValue(model, rng), bk = resampledValue(baseline, rng);
    if (bk == 0) return r;  // the interval is unbounded
    boot.push_back(mk / bk - 1);
  }
  r.ci_defined = true;
  r.ci95 = percentile95(std::move(boot));
  return r;
}

PermutationTest permutationTestLess(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw Error("permutation test: an empty group");
  std::vector<double> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::size_t n = pooled.size(), k = a.size();
  PermutationTest t;
  auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  t.observed = mean(a) - mean(b);
  // Every choice of k of the n pooled values as group A, in lexicographic order of index sets.
  std::vector<int> pick(n, 0);
  std::fill(pick.begin(), pick.begin() + static_cast<long>(k), 1);
  long at_most = 0;
  const double eps = 1e-12 * (1.0 + std::abs(t.observed));
  do {
    std::vector<double> ga, gb;
    for (std::size_t i = 0; i < n; ++i) (pick[i] ? ga : gb).push_back(pooled[i]);
    at_most += mean(ga) - mean(gb) <= t.observed + eps;
    if (++t.permutations > 2000000) throw Error("permutation test: too many splits for an exact test");
  } while (std::prev_permutation(pick.begin(), pick.end()));
  t.p_value = static_cast<double>(at_most) / static_cast<double>(t.permutations);
  return t;
}

}  // namespace xpmarl
