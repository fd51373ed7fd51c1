#pragma once
// What one iteration's fragments say about the policy that collected them: the episode statistics of
// train.csv (and imitation.csv), the priority spread and rank changes (M1/M5), and how often the speed command
// is a stop. Torch-free header.
#include <cmath>
#include <cstddef>
#include <vector>

#include "fragment.h"

namespace xpmarl {

struct BatchStats {
  int episodes = 0;
  double mean_reward = 0, collision_rate = 0, mean_length = 0;
  double agent_agent = 0, agent_lane = 0, agent_vehicle = 0;  // episodes ended by each kind, per episode
  std::vector<int> fragments_per_scenario;                     // by mixture member
  double background = 0;                                       // SUMO-driven vehicles per fragment (mean)
  double mean_reward_inside = 0;  // episodes that ended inside their fragment only (biased short: not selected on)
  // M1/M5 (NaN otherwise): the standard deviation of the sampled priority scores across a step's agents, mean
  // over steps; and the share of steps whose rank order differs from the step before (within an episode).
  double score_spread = std::nan(""), rank_changes = std::nan("");
  // The share of agent-steps whose sampled speed command is below kStopSpeed: does the policy ever stop?
  double stop_share = std::nan("");
  // The same for the teacher's commands where the fragments carry them (teacher_z); NaN otherwise.
  double teacher_stop_share = std::nan("");
};

constexpr double kStopSpeed = 0.05;  // m/s, as evaluation/contact_analysis.py's --standing

// members: the mixture's size (fragments_per_scenario has one entry per member). Throws Error for a fragment
// of another scenario or with latents that do not fit its steps and agents.
BatchStats summarise(const std::vector<Fragment>& batch, std::size_t members);

}  // namespace xpmarl
