#include "xp/action_propagator.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "xp/priority_ranker.h"
#include "xp/propagation_inputs.h"

namespace xpmarl {
namespace detail {

void checkPropagationInputs(const char* who, const ObservationBatch& base,
                            const std::vector<ObservedNeighbours>& neighbours, const DecisionPolicy& policy) {
  std::string problems;
  const long n = static_cast<long>(neighbours.size());
  if (base.rows() != n)
    problems += " " + std::to_string(base.rows()) + " observation rows but " + std::to_string(n) +
                " neighbour entries;";
  if (base.cols() != policy.observationSize())
    problems += " observation width " + std::to_string(base.cols()) + " but the policy expects " +
                std::to_string(policy.observationSize()) + ";";
  if (base.cols() < kActionSlots)
    problems += " observation width " + std::to_string(base.cols()) + " leaves no room for the 4 action slots;";
  for (long a = 0; a < n; ++a)
    for (int k = 0; k < 2; ++k) {
      const int j = neighbours[a].agent[k];
      if (j < -1 || j >= n)
        problems += " agent " + std::to_string(a) + " neighbour " + std::to_string(k + 1) + " = " +
                    std::to_string(j) + " is outside [-1, " + std::to_string(n) + ");";
    }
  if (!problems.empty()) throw Error(std::string(who) + ":" + problems);
}

void checkPolicyAnswer(const char* who, const Eigen::MatrixX2d& actions, std::size_t n_requested) {
  if (static_cast<std::size_t>(actions.rows()) != n_requested)
    throw Error(std::string(who) + ": the policy returned " + std::to_string(actions.rows()) +
                " action rows for " + std::to_string(n_requested) + " agents");
}

}  // namespace detail

namespace {

struct Setup {
  std::vector<int> position;  // turn of each agent
  PropagationResult result;
};

Setup start(const char* who, const ObservationBatch& base, const std::vector<ObservedNeighbours>& neighbours,
            const std::vector<int>& rank, const DecisionPolicy& policy) {
  detail::checkPropagationInputs(who, base, neighbours, policy);
  if (rank.size() != neighbours.size())
    throw Error(std::string(who) + ": rank has " + std::to_string(rank.size()) + " entries for " +
                std::to_string(neighbours.size()) + " agents");
  Setup s;
  s.position = priorityPosition(rank);
  s.result.actions = Eigen::MatrixX2d::Zero(base.rows(), 2);
  s.result.observations = base;
  return s;
}

// Writes agent a's 4 slots into row (a row of width base.cols()): the actions of its higher-ranked observed
// neighbours (already final in `actions`), zeros otherwise, then its communication noise.
void fillSlots(Eigen::Ref<Eigen::RowVectorXd> row, int a, const std::vector<ObservedNeighbours>& neighbours,
               const std::vector<int>& position, const Eigen::MatrixX2d& actions, const SlotNoise* noise) {
  auto slots = row.tail(detail::kActionSlots);
  std::array<bool, 2> communicated{false, false};
  for (int k = 0; k < 2; ++k) {
    const int j = neighbours[a].agent[k];
    communicated[k] = j >= 0 && position[j] < position[a];
    slots[2 * k] = communicated[k] ? actions(j, 0) : 0.0;
    slots[2 * k + 1] = communicated[k] ? actions(j, 1) : 0.0;
  }
  if (noise) noise->apply(a, slots, communicated);
}

}  // namespace

PropagationResult propagateSequential(const ObservationBatch& base, const std::vector<ObservedNeighbours>& neighbours,
                                      const std::vector<int>& rank, DecisionPolicy& policy, const SlotNoise* noise) {
  static constexpr const char* kWho = "propagateSequential";
  Setup s = start(kWho, base, neighbours, rank, policy);
  PropagationResult& r = s.result;
  ObservationBatch row(1, base.cols());
  std::vector<int> agent(1);
  for (int a : rank) {
    row = base.row(a);
    fillSlots(row.row(0), a, neighbours, s.position, r.actions, noise);
    agent[0] = a;
    const Eigen::MatrixX2d act = policy.act(row, agent);
    detail::checkPolicyAnswer(kWho, act, 1);
    r.actions.row(a) = act.row(0);
    r.observations.row(a) = row.row(0);
    ++r.policy_passes;
    r.max_batch = 1;
  }
  return r;
}

std::vector<int> dependencyLevels(const std::vector<ObservedNeighbours>& neighbours, const std::vector<int>& rank) {
  if (rank.size() != neighbours.size())
    throw Error("dependencyLevels: rank has " + std::to_string(rank.size()) + " entries for " +
                std::to_string(neighbours.size()) + " agents");
  const std::vector<int> position = priorityPosition(rank);
  const int n = static_cast<int>(rank.size());
  std::vector<int> level(rank.size(), 0);
  // In rank order every higher-ranked neighbour's level is final before it is read.
  for (int a : rank)
    for (int j : neighbours[a].agent) {
      if (j < -1 || j >= n)
        throw Error("dependencyLevels: neighbour index " + std::to_string(j) + " outside [-1, " +
                    std::to_string(n) + ")");
      if (j >= 0 && position[j] < position[a]) level[a] = std::max(level[a], level[j] + 1);
    }
  return level;
}

PropagationResult propagateLevelBatched(const ObservationBatch& base,
                                        const std::vector<ObservedNeighbours>& neighbours,
                                        const std::vector<int>& rank, DecisionPolicy& policy, const SlotNoise* noise) {
  static constexpr const char* kWho = "propagateLevelBatched";
  Setup s = start(kWho, base, neighbours, rank, policy);
  PropagationResult& r = s.result;
  const std::vector<int> level = dependencyLevels(neighbours, rank);
  const int n_levels = level.empty() ? 0 : *std::max_element(level.begin(), level.end()) + 1;
  // Agents of each level, in rank order (any order would do: the policy contract makes rows independent).
  std::vector<std::vector<int>> by_level(n_levels);
  for (int a : rank) by_level[level[a]].push_back(a);
  ObservationBatch rows;
  for (const std::vector<int>& agents : by_level) {
    rows.resize(static_cast<Eigen::Index>(agents.size()), base.cols());
    for (std::size_t k = 0; k < agents.size(); ++k) {
      rows.row(k) = base.row(agents[k]);
      fillSlots(rows.row(k), agents[k], neighbours, s.position, r.actions, noise);
    }
    const Eigen::MatrixX2d act = policy.act(rows, agents);
    detail::checkPolicyAnswer(kWho, act, agents.size());
    for (std::size_t k = 0; k < agents.size(); ++k) {
      r.actions.row(agents[k]) = act.row(k);
      r.observations.row(agents[k]) = rows.row(k);
    }
    ++r.policy_passes;
    r.max_batch = std::max(r.max_batch, static_cast<int>(agents.size()));
  }
  return r;
}

}  // namespace xpmarl
