#include "xp/action_propagator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "core/error.h"
#include "xp/random_priority.h"

namespace xpmarl {
namespace {

constexpr int kObs = 36;
constexpr double kMaxSteering = 0.6108652381980153;

// Deterministic and batch-invariant by construction: a fixed random linear map + tanh, evaluated row by row
// with scalar loops, plus a small agent-index offset (the contract allows actions to depend on the index).
class LinearTanhPolicy : public DecisionPolicy {
 public:
  explicit LinearTanhPolicy(unsigned seed) : w_(2, kObs) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < kObs; ++i) w_(c, i) = u(rng);
  }
  int observationSize() const override { return kObs; }
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override {
    Eigen::MatrixX2d out(rows.rows(), 2);
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
      for (int c = 0; c < 2; ++c) {
        double z = 0.01 * agents[r] * (c + 1);
        for (int i = 0; i < kObs; ++i) z += w_(c, i) * rows(r, i);
        out(r, c) = std::tanh(z) * (c == 0 ? 1.0 : kMaxSteering);
      }
    return out;
  }

 private:
  Eigen::MatrixXd w_;
};

// Hand-checkable: speed = obs[0] + (v_nb1 + v_nb2) / 2, steering = 0.1 (agent + 1) + delta_nb1 + delta_nb2.
class SumPolicy : public DecisionPolicy {
 public:
  int observationSize() const override { return kObs; }
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override {
    calls.emplace_back(rows, agents);
    Eigen::MatrixX2d out(rows.rows(), 2);
    for (Eigen::Index r = 0; r < rows.rows(); ++r) {
      out(r, 0) = rows(r, 0) + 0.5 * (rows(r, 32) + rows(r, 34));
      out(r, 1) = 0.1 * (agents[r] + 1) + rows(r, 33) + rows(r, 35);
    }
    return out;
  }
  std::vector<std::pair<ObservationBatch, std::vector<int>>> calls;
};

ObservationBatch randomObservations(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ObservationBatch o(n, kObs);
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < kObs; ++i) o(a, i) = u(rng);  // slots too: they must be ignored
  return o;
}

// Each slot: -1 (background / nothing) with probability 0.25, else another agent; never the agent itself.
std::vector<ObservedNeighbours> randomGraph(int n, std::mt19937_64& rng) {
  std::vector<ObservedNeighbours> g(n);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < 2; ++k) {
      if (n == 1 || u(rng) < 0.25) continue;
      std::uniform_int_distribution<int> pick(0, n - 2);
      int j = pick(rng);
      if (j >= a) ++j;
      if (k == 1 && j == g[a].agent[0]) continue;
      g[a].agent[k] = j;
    }
  return g;
}

bool bitIdentical(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) {
  return a.rows() == b.rows() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}
bool bitIdentical(const ObservationBatch& a, const ObservationBatch& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(PropagationSequential, HandCheckedThreeAgentChain) {
  ObservationBatch base = ObservationBatch::Constant(3, kObs, 9.0);  // slots full of garbage
  base.col(0) << 1.0, 2.0, 3.0;
  std::vector<ObservedNeighbours> g(3);
  g[0].agent = {1, 2};
  g[1].agent = {2, -1};
  g[2].agent = {0, 1};
  const std::vector<int> rank{2, 1, 0};
  for (bool batched : {false, true}) {
    SumPolicy p;
    const PropagationResult r =
        batched ? propagateLevelBatched(base, g, rank, p) : propagateSequential(base, g, rank, p);
    // Agent 2 acts first: both its neighbours still hold zeros.
    EXPECT_DOUBLE_EQ(r.actions(2, 0), 3.0);
    EXPECT_DOUBLE_EQ(r.actions(2, 1), 0.3);
    EXPECT_EQ(r.observations.row(2).tail(4), Eigen::RowVector4d::Zero());
    // Agent 1 sees agent 2's action in slot 1; slot 2 is background.
    EXPECT_DOUBLE_EQ(r.actions(1, 0), 2.0 + 0.5 * 3.0);
    EXPECT_DOUBLE_EQ(r.actions(1, 1), 0.2 + 0.3);
    EXPECT_EQ(r.observations.row(1).tail(4), Eigen::RowVector4d(3.0, 0.1 * 3, 0.0, 0.0));
    // Agent 0 sees both.
    EXPECT_DOUBLE_EQ(r.actions(0, 0), 1.0 + 0.5 * (3.5 + 3.0));
    EXPECT_DOUBLE_EQ(r.actions(0, 1), 0.1 + 0.5 + 0.3);
    EXPECT_EQ(r.observations.row(0).tail(4), Eigen::RowVector4d(r.actions(1, 0), r.actions(1, 1), 3.0, 0.1 * 3));
    // Everything but the slots is the base observation.
    EXPECT_EQ(r.observations.leftCols(32), base.leftCols(32));
    EXPECT_EQ(r.policy_passes, 3);
    EXPECT_EQ(r.max_batch, 1);
  }
  EXPECT_EQ(dependencyLevels(g, rank), (std::vector<int>{2, 1, 0}));
}

TEST(PropagationSequential, LowerPriorityAndBackgroundNeighboursGiveZeros) {
  std::mt19937_64 rng(3);
  const ObservationBatch base = randomObservations(4, rng);
  std::vector<ObservedNeighbours> g(4);
  g[0].agent = {-1, 3};  // background nearest, then agent 3 (lower priority)
  g[1].agent = {0, -1};
  g[2].agent = {-1, -1};
  g[3].agent = {2, 1};
  SumPolicy p;
  const PropagationResult r = propagateSequential(base, g, {0, 1, 2, 3}, p);
  ASSERT_EQ(p.calls.size(), 4u);
  EXPECT_EQ(r.observations.row(0).tail(4), Eigen::RowVector4d::Zero());
  EXPECT_EQ(r.observations.row(1).tail(4), Eigen::RowVector4d(r.actions(0, 0), r.actions(0, 1), 0.0, 0.0));
  EXPECT_EQ(r.observations.row(2).tail(4), Eigen::RowVector4d::Zero());
  EXPECT_EQ(r.observations.row(3).tail(4),
            Eigen::RowVector4d(r.actions(2, 0), r.actions(2, 1), r.actions(1, 0), r.actions(1, 1)));
  // The policy saw exactly the rows reported, one agent per pass, in rank order.
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(p.calls[t].second, std::vector<int>{t});
    EXPECT_EQ(p.calls[t].first.row(0), r.observations.row(t));
  }
}

TEST(PropagationLevelBatched, PassesEqualTheLongestChain) {
  constexpr int kN = 12;
  std::vector<ObservedNeighbours> chain(kN);  // agent i observes i-1
  for (int i = 1; i < kN; ++i) chain[i].agent = {i - 1, -1};
  std::vector<int> forward(kN), backward(kN);
  for (int i = 0; i < kN; ++i) forward[i] = i, backward[i] = kN - 1 - i;
  std::mt19937_64 rng(4);
  const ObservationBatch base = randomObservations(kN, rng);
  LinearTanhPolicy p(1);
  const PropagationResult f = propagateLevelBatched(base, chain, forward, p);
  EXPECT_EQ(f.policy_passes, kN);
  EXPECT_EQ(f.max_batch, 1);
  const PropagationResult b = propagateLevelBatched(base, chain, backward, p);
  EXPECT_EQ(b.policy_passes, 1);
  EXPECT_EQ(b.max_batch, kN);
  // Two interleaved chains of 6: 6 passes of 2.
  std::vector<ObservedNeighbours> two(kN);
  for (int i = 2; i < kN; ++i) two[i].agent = {-1, i - 2};
  const PropagationResult t = propagateLevelBatched(base, two, forward, p);
  EXPECT_EQ(t.policy_passes, kN / 2);
  EXPECT_EQ(t.max_batch, 2);
}

TEST(PropagationLevelBatched, BitIdenticalToSequentialOnRandomGraphs) {
  std::mt19937_64 rng(2025);
  RandomPriority priority(11);
  LinearTanhPolicy p(7);
  std::uniform_int_distribution<int> size(1, 60);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = size(rng);
    const ObservationBatch base = randomObservations(n, rng);
    const std::vector<ObservedNeighbours> g = randomGraph(n, rng);
    const std::vector<int> rank = priority.rank(n);
    const PropagationResult s = propagateSequential(base, g, rank, p);
    const PropagationResult b = propagateLevelBatched(base, g, rank, p);
    ASSERT_TRUE(bitIdentical(s.actions, b.actions)) << "trial " << trial << " n " << n;
    ASSERT_TRUE(bitIdentical(s.observations, b.observations)) << "trial " << trial << " n " << n;
    const std::vector<int> level = dependencyLevels(g, rank);
    ASSERT_EQ(b.policy_passes, *std::max_element(level.begin(), level.end()) + 1);
    ASSERT_EQ(s.policy_passes, n);
    ASSERT_EQ(s.max_batch, 1);
    // Each level's agents depend only on lower levels.
    for (int a = 0; a < n; ++a)
      for (int j : g[a].agent) {
        if (j >= 0 && std::find(rank.begin(), rank.end(), j) < std::find(rank.begin(), rank.end(), a)) {
          ASSERT_LT(level[j], level[a]);
        }
      }
  }
}

TEST(PropagationLevelBatched, BitIdenticalToSequentialWithNoise) {
  std::mt19937_64 rng(77);
  RandomPriority priority(12);
  LinearTanhPolicy p(8);
  std::uniform_int_distribution<int> size(1, 60);
  for (bool quirk : {false, true}) {
    CommunicationNoiseDef def;
    def.reference_layout_quirk = quirk;
    SlotNoise ns(def, 5), nb(def, 5);
    for (int trial = 0; trial < 500; ++trial) {
      const int n = size(rng);
      const ObservationBatch base = randomObservations(n, rng);
      const std::vector<ObservedNeighbours> g = randomGraph(n, rng);
      const std::vector<int> rank = priority.rank(n);
      ns.beginStep(n);
      nb.beginStep(n);
      const PropagationResult s = propagateSequential(base, g, rank, p, &ns);
      const PropagationResult b = propagateLevelBatched(base, g, rank, p, &nb);
      ASSERT_TRUE(bitIdentical(s.actions, b.actions)) << "trial " << trial << " quirk " << quirk;
      ASSERT_TRUE(bitIdentical(s.observations, b.observations)) << "trial " << trial << " quirk " << quirk;
    }
  }
}

TEST(PropagationWithNoise, OnlyCommunicatedSlotsAreNoisyUnlessQuirk) {
  std::mt19937_64 rng(6);
  const ObservationBatch base = randomObservations(3, rng);
  std::vector<ObservedNeighbours> g(3);
  g[0].agent = {1, -1};
  g[1].agent = {0, 2};
  g[2].agent = {0, 1};
  const std::vector<int> rank{0, 1, 2};
  LinearTanhPolicy p(2);
  SlotNoise noise(CommunicationNoiseDef{}, 1);
  noise.beginStep(3);
  const PropagationResult r = propagateSequential(base, g, rank, p, &noise);
  EXPECT_EQ(r.observations.row(0).tail(4), Eigen::RowVector4d::Zero());  // agent 1 has not acted
  EXPECT_NE(r.observations(1, 32), r.actions(0, 0));                      // noisy copy of agent 0's action
  EXPECT_NEAR(r.observations(1, 32), r.actions(0, 0), 0.6);
  EXPECT_EQ(r.observations(1, 34), 0.0);                                  // agent 2: placeholder, no noise
  EXPECT_EQ(r.observations(1, 35), 0.0);
  EXPECT_THROW(propagateSequential(base, g, rank, p, &noise), Error);  // noise not re-drawn for the step
  CommunicationNoiseDef quirk;
  quirk.reference_layout_quirk = true;
  SlotNoise q(quirk, 1);
  q.beginStep(3);
  const PropagationResult rq = propagateSequential(base, g, rank, p, &q);
  for (int k = 32; k < 36; ++k) EXPECT_NE(rq.observations(0, k), 0.0);  // placeholders noisy too
}

TEST(PropagationLevels, CyclesSelfEntriesAndEmptyGraphs) {
  // A 3-cycle in the observation graph: the rank cuts it.
  std::vector<ObservedNeighbours> cycle(3);
  cycle[0].agent = {1, -1};
  cycle[1].agent = {2, -1};
  cycle[2].agent = {0, -1};
  EXPECT_EQ(dependencyLevels(cycle, {0, 1, 2}), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(dependencyLevels(cycle, {0, 2, 1}), (std::vector<int>{0, 2, 1}));
  // Self entries never rank above the agent itself.
  std::vector<ObservedNeighbours> self(2);
  self[0].agent = {0, 1};
  self[1].agent = {1, -1};
  EXPECT_EQ(dependencyLevels(self, {1, 0}), (std::vector<int>{1, 0}));
  EXPECT_TRUE(dependencyLevels({}, {}).empty());
  LinearTanhPolicy p(1);
  const PropagationResult r = propagateLevelBatched(ObservationBatch(0, kObs), {}, {}, p);
  EXPECT_EQ(r.policy_passes, 0);
  EXPECT_EQ(r.actions.rows(), 0);
}

class WrongSizePolicy : public LinearTanhPolicy {
 public:
  WrongSizePolicy() : LinearTanhPolicy(1) {}
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>&) override {
    return Eigen::MatrixX2d::Zero(rows.rows() + 1, 2);
  }
};

TEST(PropagationErrors, InconsistentInputsThrow) {
  std::mt19937_64 rng(1);
  const ObservationBatch base = randomObservations(3, rng);
  std::vector<ObservedNeighbours> g(3);
  LinearTanhPolicy p(1);
  for (auto* f : {&propagateSequential, &propagateLevelBatched}) {
    EXPECT_THROW(f(base, g, {0, 1}, p, nullptr), Error);                  // rank too short
    EXPECT_THROW(f(base, g, {0, 1, 1}, p, nullptr), Error);               // not a permutation
    EXPECT_THROW(f(base, std::vector<ObservedNeighbours>(2), {0, 1}, p, nullptr), Error);  // rows vs agents
    EXPECT_THROW(f(base.leftCols(35), g, {0, 1, 2}, p, nullptr), Error);  // width vs policy
    std::vector<ObservedNeighbours> bad = g;
    bad[1].agent = {3, -1};
    EXPECT_THROW(f(base, bad, {0, 1, 2}, p, nullptr), Error);
    bad[1].agent = {-2, -1};
    EXPECT_THROW(f(base, bad, {0, 1, 2}, p, nullptr), Error);
    WrongSizePolicy w;
    EXPECT_THROW(f(base, g, {0, 1, 2}, w, nullptr), Error);
  }
}

}  // namespace
}  // namespace xpmarl
