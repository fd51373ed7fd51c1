#include "xp/opponent_modeling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "core/error.h"

namespace xpmarl {
namespace {

constexpr int kObs = 36;

// Deterministic, batch-invariant (row by row), records every call.
class RecordingPolicy : public DecisionPolicy {
 public:
  RecordingPolicy() : w_(2, kObs) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < kObs; ++i) w_(c, i) = u(rng);
  }
  int observationSize() const override { return kObs; }
  Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) override {
    calls.emplace_back(rows, agents);
    Eigen::MatrixX2d out(rows.rows(), 2);
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
      for (int c = 0; c < 2; ++c) {
        double z = 0.02 * agents[r];
        for (int i = 0; i < kObs; ++i) z += w_(c, i) * rows(r, i);
        out(r, c) = std::tanh(z);
      }
    return out;
  }
  std::vector<std::pair<ObservationBatch, std::vector<int>>> calls;

 private:
  Eigen::MatrixXd w_;
};

TEST(OpponentModeling, TwoPassesWithTentativeNeighbourActions) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ObservationBatch base(4, kObs);
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < kObs; ++i) base(a, i) = u(rng);  // garbage in the slots must be ignored
  std::vector<ObservedNeighbours> g(4);
  g[0].agent = {1, 2};
  g[1].agent = {0, -1};
  g[2].agent = {-1, 3};
  g[3].agent = {-1, -1};
  RecordingPolicy p;
  const PropagationResult r = actWithOpponentModeling(base, g, p);
  EXPECT_EQ(r.policy_passes, 2);
  EXPECT_EQ(r.max_batch, 4);
  ASSERT_EQ(p.calls.size(), 2u);
  for (const auto& call : p.calls) EXPECT_EQ(call.second, (std::vector<int>{0, 1, 2, 3}));

  // Pass 1: base with zero slots.
  const ObservationBatch& first = p.calls[0].first;
  EXPECT_EQ(first.leftCols(32), base.leftCols(32));
  EXPECT_TRUE(first.rightCols(4).isZero(0.0));
  // The tentative actions, recomputed from pass 1's input.
  RecordingPolicy q;
  const Eigen::MatrixX2d tentative = q.act(first, {0, 1, 2, 3});

  const ObservationBatch& second = p.calls[1].first;
  EXPECT_EQ(second.row(0).tail(4),
            Eigen::RowVector4d(tentative(1, 0), tentative(1, 1), tentative(2, 0), tentative(2, 1)));
  EXPECT_EQ(second.row(1).tail(4), Eigen::RowVector4d(tentative(0, 0), tentative(0, 1), 0.0, 0.0));
  EXPECT_EQ(second.row(2).tail(4), Eigen::RowVector4d(0.0, 0.0, tentative(3, 0), tentative(3, 1)));
  EXPECT_EQ(second.row(3).tail(4), Eigen::RowVector4d::Zero());
  EXPECT_EQ(second.leftCols(32), base.leftCols(32));

  // Executed = pass 2, and the reported observations are what pass 2 saw.
  EXPECT_EQ(r.observations, second);
  EXPECT_EQ(r.actions, q.act(second, {0, 1, 2, 3}));
  EXPECT_NE(r.actions, tentative);
}

TEST(OpponentModeling, EmptyAndInvalidInputs) {
  RecordingPolicy p;
  const PropagationResult r = actWithOpponentModeling(ObservationBatch(0, kObs), {}, p);
  EXPECT_EQ(r.policy_passes, 0);
  EXPECT_TRUE(p.calls.empty());
  ObservationBatch base = ObservationBatch::Zero(2, kObs);
  std::vector<ObservedNeighbours> g(2);
  g[0].agent = {2, -1};
  EXPECT_THROW(actWithOpponentModeling(base, g, p), Error);
  EXPECT_THROW(actWithOpponentModeling(base, std::vector<ObservedNeighbours>(3), p), Error);
  EXPECT_THROW(actWithOpponentModeling(ObservationBatch::Zero(2, 32), std::vector<ObservedNeighbours>(2), p), Error);
}

}  // namespace
}  // namespace xpmarl
