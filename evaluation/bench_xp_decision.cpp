// xpmarl-bench-xp: per-step decision latency of XP-MARL (SPEC §7.4), CPU, one thread, with the networks
// xpmarl-sumo runs (the actors of rl/torch_policy.h, of the real size, 2 x 256 tanh, randomly initialised,
// deterministic mode actions). One step = the priority actor's pass on all agents + rank (argsort) + the
// decision passes with action propagation. Observations are random; neighbour graphs come from random
// positions in the 4.5 x 4.0 m CPM world (2 nearest centres), re-drawn every step.
// Cases: 15 and 200 agents; sequential (one pass per agent in rank order, the reference), level-batched
// (one pass per dependency level), for comparison opponent modelling (M3, two passes of all agents), and M2
// (plain MAPPO: one decision pass of all agents on 32 values, no priorities).
// It also reports the largest difference between level-batched and sequential actions on the same inputs
// (0 expected: a row's arithmetic does not depend on the rows that share its pass). Beside them it measures a
// bare SUMO step of 15 SUMO-driven vehicles on the CPM loops (bench_bare_sumo.h) and prints each 15-agent
// decision against it ("x bare SUMO step", the ratio issue 17 sets a target for).
// usage: xpmarl-bench-xp [--steps N] [--seed S] [--net-dir DIR] [--sumo-steps N] [--metrics-output FILE]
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

#include "bench_bare_sumo.h"
#include "cli.h"
#include "io/atomic_file.h"
#include "rl/torch_policy.h"
#include "xp/action_propagator.h"
#include "xp/opponent_modeling.h"
#include "xp/priority_ranker.h"

namespace {

constexpr int kObs = 36;

struct StepInput {
  xpmarl::ObservationBatch observations;
  std::vector<xpmarl::ObservedNeighbours> neighbours;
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
  return s;
}

enum class Mode { Sequential, LevelBatched, OpponentModeling, PlainMappo };
const char* modeName(Mode m) {
  switch (m) {
    case Mode::Sequential: return "sequential";
    case Mode::LevelBatched: return "level-batched";
    case Mode::OpponentModeling: return "opponent-modelling";
    case Mode::PlainMappo: return "m2";
  }
  return "";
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
  xpmarl::PolicySet set = xpmarl::PolicySet::random(kObs, true, seed);
  xpmarl::PolicySet plain = xpmarl::PolicySet::random(32, false, seed);
  xpmarl::ActorDecisionPolicy policy(mode == Mode::PlainMappo ? plain : set, false, seed);
  xpmarl::ActorPriorityPolicy priority(set, false, seed);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) all[static_cast<std::size_t>(a)] = a;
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
    policy.beginStep(n);
    if (mode == Mode::PlainMappo) {
      const xpmarl::ObservationBatch obs = in.observations.leftCols(32);
      const Eigen::MatrixX2d actions = policy.act(obs, all);
      const double dt = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      if (t >= 0 && actions.rows() == n) {
        us.push_back(dt);
        m.passes_mean += 1;
        m.passes_max = 1;
        m.max_batch_mean += n;
      }
      continue;
    }
    const std::vector<int> rank =
        xpmarl::rankByPriority(priority.scores(in.observations.leftCols(32)));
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
      policy.beginStep(n);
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

int benchmark(int argc, char** argv) {
  std::string metrics_output;
  int steps = 1000;
  std::uint64_t seed = 1;
  CLI::App app("XP-MARL decision latency per step (priority pass, rank, decision passes with action "
               "propagation) for 15 and 200 agents: sequential, level-batched, opponent modelling, and M2's one pass.",
               "xpmarl-bench-xp");
  xpmarl::configureApp(app);
  app.add_option("--steps", steps, "measured steps per case")->type_name("N")->transform(xpmarl::integerAtLeast(1));
  app.add_option("--seed", seed, "seed of the networks and the random inputs, 0 .. 2^64-1")
      ->type_name("N")
      ->transform(xpmarl::unsignedInteger());
  std::string dir = XPMARL_DEFAULT_NET_DIR;
  int sumo_steps = 6000;
  app.add_option("--net-dir", dir, "directory of cpm.net.xml, cpm_loops.rou.xml and cpm_vtypes.add.xml (the bare "
                                   "SUMO step)")
      ->type_name("DIR")
      ->check(xpmarl::existingDirectory());
  app.add_option("--sumo-steps", sumo_steps, "timed steps of the bare SUMO case")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--metrics-output", metrics_output, "the rows as JSON")
      ->type_name("FILE")
      ->check(xpmarl::outputFile());
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;
  xpmarl::useTorchThreads(1);
  std::vector<Measured> rows;
  for (int n : {15, 200})
    for (Mode mode : {Mode::Sequential, Mode::LevelBatched, Mode::OpponentModeling, Mode::PlainMappo})
      rows.push_back(run(n, mode, steps, seed));
  const xpmarl::BareSumoRun bare = xpmarl::runBareSumo(dir + "/cpm.net.xml", {dir + "/cpm_loops.rou.xml"},
                                                       {dir + "/cpm_vtypes.add.xml"}, 15, sumo_steps);
  const double bare_us = 1e6 * bare.seconds / bare.steps;
  nlohmann::json j = {{"bare_sumo_15_vehicles_us_per_step", bare_us}, {"bare_sumo_steps", bare.steps},
                      {"rows", nlohmann::json::array()}};
  std::printf("bare SUMO, 15 SUMO-driven vehicles on the CPM loops: %.1f us per step (%d steps)\n", bare_us,
              bare.steps);
  std::printf("%-7s %-19s %6s %11s %10s %10s %11s %10s %10s %13s %11s\n", "agents", "mode", "steps", "passes_mean",
              "passes_max", "batch_mean", "median_us", "p95_us", "mean_us", "max|a-a_seq|", "x bare SUMO");
  for (const Measured& m : rows) {
    // The decision's median against the bare SUMO step of as many vehicles: for the 15-agent rows.
    const bool comparable = m.agents == 15;
    const double ratio = m.median_us / bare_us;
    char times[16] = "-";
    if (comparable) std::snprintf(times, sizeof times, "%.2f", ratio);
    std::printf("%-7d %-19s %6d %11.2f %10d %10.1f %11.1f %10.1f %10.1f %13.3g %11s\n", m.agents, modeName(m.mode),
                m.steps, m.passes_mean, m.passes_max, m.max_batch_mean, m.median_us, m.p95_us, m.mean_us,
                m.max_abs_diff, times);
    nlohmann::json row = {{"agents", m.agents}, {"mode", modeName(m.mode)}, {"steps", m.steps},
                          {"passes_mean", m.passes_mean}, {"passes_max", m.passes_max},
                          {"max_batch_mean", m.max_batch_mean}, {"median_us", m.median_us}, {"p95_us", m.p95_us},
                          {"mean_us", m.mean_us}, {"max_abs_action_diff_vs_sequential", m.max_abs_diff}};
    if (comparable) row["times_bare_sumo_step"] = ratio;
    j["rows"].push_back(row);
  }
  if (!metrics_output.empty()) xpmarl::writeFileAtomically(metrics_output, j.dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-bench-xp", [&] { return benchmark(argc, argv); });
}
