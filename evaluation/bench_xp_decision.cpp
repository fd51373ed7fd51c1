// xpmarl-bench-xp: per-step decision latency of XP-MARL action propagation (SPEC §7.4), CPU, one thread.
// One step = rank the agents (argsort of random priority scores; the priority network's own forward pass is
// not included) + propagation with the decision policy, here an Eigen MLP of the real size (36 -> 256 -> 256
// -> 4, tanh, random weights, deterministic mode action). Neighbour graphs come from random positions in the
// 4.5 x 4.0 m CPM world (2 nearest centres), re-drawn every step like the ranks.
// Cases: 15 and 200 agents; sequential (one pass per agent, the reference), level-batched (one pass per
// dependency level) and, for comparison, opponent modelling (M3, two passes of all agents).
// It also reports how far level-batched actions are from sequential ones with this batched (GEMM) MLP: the
// bit-identity guarantee needs a batch-invariant policy, which a GEMM over k rows vs. k GEMVs need not be.
// usage: xpmarl-bench-xp [--steps N] [--seed S] [--json FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "xp/action_propagator.h"
#include "xp/opponent_modeling.h"
#include "xp/priority_ranker.h"

namespace {

constexpr int kObs = 36, kHidden = 256;
constexpr double kMaxSteering = 0.6108652381980153;

// The decision actor's shape (SPEC §7.1); output (loc_v, loc_delta, raw_scale_v, raw_scale_delta), the action
// is the TanhNormal mode tanh(loc) * [max_speed, max_steering].
class MlpPolicy : public xpmarl::DecisionPolicy {
 public:
  explicit MlpPolicy(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto init = [&](Eigen::MatrixXd& w, Eigen::RowVectorXd& b, int in, int out) {
      std::uniform_real_distribution<double> u(-1.0 / std::sqrt(in), 1.0 / std::sqrt(in));  // torch's default
      w.resize(in, out);
      b.resize(out);
      for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = u(rng);
      for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = u(rng);
    };
    init(w1_, b1_, kObs, kHidden);
    init(w2_, b2_, kHidden, kHidden);
    init(w3_, b3_, kHidden, 4);
  }
  int observationSize() const override { return kObs; }
  Eigen::MatrixX2d act(const xpmarl::ObservationBatch& rows, const std::vector<int>&) override {
    h1_.noalias() = rows * w1_;
    h1_ = (h1_.rowwise() + b1_).array().tanh().matrix();
    h2_.noalias() = h1_ * w2_;
    h2_ = (h2_.rowwise() + b2_).array().tanh().matrix();
    out_.noalias() = h2_ * w3_;
    out_.rowwise() += b3_;
    Eigen::MatrixX2d a(rows.rows(), 2);
    a.col(0) = out_.col(0).array().tanh().matrix();
    a.col(1) = (out_.col(1).array().tanh() * kMaxSteering).matrix();
    return a;
  }

 private:
  Eigen::MatrixXd w1_, w2_, w3_, h1_, h2_, out_;
  Eigen::RowVectorXd b1_, b2_, b3_;
};

struct StepInput {
  xpmarl::ObservationBatch observations;
  std::vector<xpmarl::ObservedNeighbours> neighbours;
  std::vector<double> scores;
};

StepInput randomStep(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(0.0, 4.5), y(0.0, 4.0), u(-1.0, 1.0);
  StepInput s;
  std::vector<Eigen::Vector2d> p(n);
  for (auto& q : p) q = {x(rng), y(rng)};
  s.neighbours.resize(n);
  std::vector<std::pair<double, int>> d;
  for (int a = 0; a < n; ++a) {
    d.clear();
    for (int j = 0; j < n; ++j)
      if (j != a) d.emplace_back((p[j] - p[a]).norm(), j);
    const int k = std::min<int>(2, static_cast<int>(d.size()));
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    for (int i = 0; i < k; ++i) s.neighbours[a].agent[i] = d[i].second;
  }
  s.observations = xpmarl::ObservationBatch::Zero(n, kObs);
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 32; ++i) s.observations(a, i) = u(rng);
  s.scores.resize(n);
  for (double& v : s.scores) v = u(rng);
  return s;
}

enum class Mode { Sequential, LevelBatched, OpponentModeling };
const char* modeName(Mode m) {
  return m == Mode::Sequential ? "sequential" : m == Mode::LevelBatched ? "level-batched" : "opponent-modelling";
}

struct Measured {
  int agents = 0;
  Mode mode = Mode::Sequential;
  int steps = 0;
  double passes_mean = 0, max_batch_mean = 0;
  int passes_max = 0;
  double median_us = 0, p95_us = 0, mean_us = 0;
  double max_abs_diff = 0;  // level-batched vs sequential actions on the same inputs
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

Measured run(int n, Mode mode, int steps, std::uint64_t seed) {
  MlpPolicy policy(seed);
  std::mt19937_64 rng(seed + static_cast<std::uint64_t>(n));
  Measured m;
  m.agents = n;
  m.mode = mode;
  m.steps = steps;
  std::vector<double> us;
  const int warmup = 10;
  for (int t = -warmup; t < steps; ++t) {
    const StepInput in = randomStep(n, rng);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> rank = xpmarl::rankByPriority(in.scores);
    xpmarl::PropagationResult r;
    if (mode == Mode::Sequential) r = xpmarl::propagateSequential(in.observations, in.neighbours, rank, policy);
    else if (mode == Mode::LevelBatched)
      r = xpmarl::propagateLevelBatched(in.observations, in.neighbours, rank, policy);
    else r = xpmarl::actWithOpponentModeling(in.observations, in.neighbours, policy);
    const double dt = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (t < 0) continue;
    us.push_back(dt);
    m.passes_mean += r.policy_passes;
    m.passes_max = std::max(m.passes_max, r.policy_passes);
    m.max_batch_mean += r.max_batch;
    if (mode == Mode::LevelBatched) {
      const xpmarl::PropagationResult s = xpmarl::propagateSequential(in.observations, in.neighbours, rank, policy);
      m.max_abs_diff = std::max(m.max_abs_diff, (s.actions - r.actions).cwiseAbs().maxCoeff());
    }
  }
  m.passes_mean /= steps;
  m.max_batch_mean /= steps;
  m.median_us = quantile(us, 0.5);
  m.p95_us = quantile(us, 0.95);
  for (double v : us) m.mean_us += v / steps;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_out;
  int steps = 1000;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc) steps = std::stoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::stoull(argv[++i]);
    else if (a == "--json" && i + 1 < argc) json_out = argv[++i];
    else {
      std::cerr << "usage: xpmarl-bench-xp [--steps N] [--seed S] [--json FILE]\n";
      return 2;
    }
  }
  if (steps < 1) {
    std::cerr << "xpmarl-bench-xp: error: --steps must be >= 1\n";
    return 2;
  }
  try {
    std::vector<Measured> rows;
    for (int n : {15, 200})
      for (Mode mode : {Mode::Sequential, Mode::LevelBatched, Mode::OpponentModeling})
        rows.push_back(run(n, mode, steps, seed));
    nlohmann::json j = nlohmann::json::array();
    std::printf("%-7s %-19s %6s %11s %10s %10s %11s %10s %10s %13s\n", "agents", "mode", "steps", "passes_mean",
                "passes_max", "batch_mean", "median_us", "p95_us", "mean_us", "max|a-a_seq|");
    for (const Measured& m : rows) {
      std::printf("%-7d %-19s %6d %11.2f %10d %10.1f %11.1f %10.1f %10.1f %13.3g\n", m.agents, modeName(m.mode),
                  m.steps, m.passes_mean, m.passes_max, m.max_batch_mean, m.median_us, m.p95_us, m.mean_us,
                  m.max_abs_diff);
      j.push_back({{"agents", m.agents}, {"mode", modeName(m.mode)}, {"steps", m.steps},
                   {"passes_mean", m.passes_mean}, {"passes_max", m.passes_max},
                   {"max_batch_mean", m.max_batch_mean}, {"median_us", m.median_us}, {"p95_us", m.p95_us},
                   {"mean_us", m.mean_us}, {"max_abs_action_diff_vs_sequential", m.max_abs_diff}});
    }
    if (!json_out.empty()) xpmarl::writeFileAtomically(json_out, j.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "xpmarl-bench-xp: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
