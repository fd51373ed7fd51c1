#pragma once
// The decision policy as the xp layer sees it: an abstract batched callable, so this layer stays torch-free.
//
// Contract (what makes level-batched propagation equal to sequential): the action of an agent depends only on
// its own observation row and its agent index, never on which other rows share the batch or on their order.
// A stochastic policy therefore pre-draws its noise per agent per step (keyed by agent index), and a batched
// implementation must not let the batch size change the arithmetic (a GEMM over k rows can differ from k
// GEMVs in the last ulp; see the Propagat* tests and evaluation/bench_xp_decision.cpp).
#include <vector>

#include <Eigen/Core>

namespace xpmarl {

// One row per agent; row-major so that a row is contiguous and its last 4 entries are the action slots.
using ObservationBatch = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class DecisionPolicy {
 public:
  virtual ~DecisionPolicy() = default;

  // Width of an observation row (36 for the XP-MARL decision policy, SPEC §4.4).
  virtual int observationSize() const = 0;

  // Called before the passes of a step (and again before M3's second pass), with the step's agent count: a
  // stochastic policy draws its per-agent noise here.
  virtual void beginStep(int /*n_agents*/) {}

  // rows: the observations of the agents listed in `agents` (agent indices), row k belongs to agents[k].
  // Returns one [speed (m/s), steering (rad)] row per listed agent, in raw action units.
  virtual Eigen::MatrixX2d act(const ObservationBatch& rows, const std::vector<int>& agents) = 0;
};

}  // namespace xpmarl
