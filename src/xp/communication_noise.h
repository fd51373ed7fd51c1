#pragma once
// M5 communication noise (SPEC §7.5): Gaussian noise on the propagated actions an agent receives.
//
// The paper says the noise "variance" is 10 %; the reference code uses noise_level as the standard deviation:
// sigma_v = level * max_speed = 0.1 m/s, sigma_delta = level * max_steering = 0.0611 rad. We follow the code.
//
// Slots are [v_nb1, delta_nb1, v_nb2, delta_nb2] (raw units).
//  - Correct layout (default): std [sigma_v, sigma_delta, sigma_v, sigma_delta], added only to the slots of
//    neighbours that actually communicated (a higher-priority agent that has acted); placeholders stay zero.
//  - reference_layout_quirk = true reproduces the reference code exactly: std laid out
//    [sigma_v, sigma_v, sigma_delta, sigma_delta] and noise added to all 4 slots, zero placeholders included.
//
// Determinism: 4 standard normals are drawn per agent whether or not they are used, so the random stream does
// not depend on the rank. For propagation, beginStep(n) draws all agents' values up front in agent-index
// order; apply(agent, ...) then uses that agent's values, so sequential and level-batched propagation (which
// visit agents in different orders) see bit-identical noise. The propagators take a const SlotNoise*: the
// caller calls beginStep(n_agents) once per step before propagating. Each agent's values serve one apply;
// a second use (a forgotten beginStep) throws Error instead of silently repeating the noise.
// Normals come from our own Box-Muller on std::mt19937_64 bits (std::normal_distribution is
// implementation-defined), so a seed gives the same stream with every standard library.
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace xpmarl {

struct CommunicationNoiseDef {
  double level = 0.1;                             // std as a fraction of the action range's half width
  double max_speed = 1.0;                         // m/s
  double max_steering = 0.6108652381980153;       // rad (35 deg)
  bool reference_layout_quirk = false;
};

class SlotNoise {
 public:
  // Throws Error (listing every problem) if level < 0 or a maximum is not positive and finite.
  SlotNoise(CommunicationNoiseDef def, std::uint64_t seed);

  // Draws 4 fresh normals and adds them to slots (size 4). communicated[k]: neighbour k's slots hold an action.
  void apply(Eigen::Ref<Eigen::RowVectorXd> slots, const std::array<bool, 2>& communicated);

  // Draws the 4 normals of each of n_agents agents, agent 0 first, for the current step.
  void beginStep(int n_agents);
  // Adds the noise pre-drawn for `agent` by the last beginStep. Throws Error if agent is out of range or its
  // values were already used since that beginStep.
  void apply(int agent, Eigen::Ref<Eigen::RowVectorXd> slots, const std::array<bool, 2>& communicated) const;

  // The per-slot standard deviation of the chosen layout.
  std::array<double, 4> slotStddev() const { return stddev_; }
  const CommunicationNoiseDef& def() const { return def_; }

 private:
  void add(const double* standard_normals, Eigen::Ref<Eigen::RowVectorXd> slots,
           const std::array<bool, 2>& communicated) const;
  void drawFour(double* out);

  CommunicationNoiseDef def_;
  std::array<double, 4> stddev_{};
  std::mt19937_64 rng_;
  std::vector<double> step_normals_;  // 4 per agent, agent-index order
  mutable std::vector<char> step_used_;  // per agent: its values were applied (bookkeeping, not state)
};

}  // namespace xpmarl
