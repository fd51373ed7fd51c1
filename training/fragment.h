#pragma once
// A trajectory fragment: fragment_steps consecutive env-steps of one environment, collected with one
// version of the policy. Plain float arrays (torch-free), laid out step-major, agent-minor:
//   decision_obs [steps, agents, decision_width]  the observation the decision actor actually saw
//                                                  (action slots filled by propagation, noise included)
//   decision_z   [steps, agents, 2]               the pre-tanh latent of the sampled action
//   priority_obs [steps, agents, 32]              M1/M5 only: the priority actor's input
//   priority_z   [steps, agents]                  M1/M5 only: the pre-tanh latent of the sampled score
//   decision_logp, priority_logp [steps, agents]  the log-probabilities of those latents as the rollout's
//                                                  policy computed them (diagnostic: the PPO ratio's start)
//   rewards      [steps, agents]                  per-agent env rewards (SPEC §5; not shared)
//   teacher_z    [steps, agents, 2]               with a teacher only (fragment_collector.h): the latents of the
//                                                  teacher's commands for the states of the fragment; empty otherwise
// Per step: terminated (no future: a collision ends the episode, or any end when time limits are
// treated as terminal) and truncated (bootstrap on V of the observation after the step: a time limit, or the
// fragment's end). Bootstrap observations are stored for every truncated step, in step order.
#include <cstdint>
#include <vector>

namespace xpmarl {

struct EpisodeStat {
  double mean_agent_return = 0;  // per-agent reward summed over the episode, averaged over the agents
  bool collided = false;         // ended by a collision (A-A, A-L or with a background vehicle)
  int length = 0;                // env-steps
  bool played_on = false;        // ran past the fragment's end (those steps are not in the fragment)
  // Which kinds of collision ended it (several may coincide): agent-agent, agent-lane, agent-vehicle.
  bool agent_agent = false, agent_lane = false, agent_vehicle = false;
};

struct Fragment {
  std::uint64_t policy_version = 0;
  int iteration = 0, index = 0;
  int scenario = 0, background = 0;  // the mixture member it ran and its SUMO-driven vehicles (scenario_mixture.h)
  int steps = 0, agents = 0, decision_width = 0;
  bool has_priority = false;
  std::vector<float> decision_obs, decision_z, priority_obs, priority_z, rewards;
  std::vector<float> decision_logp, priority_logp;
  std::vector<float> teacher_z;
  std::vector<std::uint8_t> terminated, truncated;
  std::vector<int> bootstrap_steps;                       // steps with truncated = 1
  std::vector<float> bootstrap_decision_obs, bootstrap_priority_obs;  // [bootstraps, agents, width]
  std::vector<EpisodeStat> episodes;                      // every episode that started in this fragment
};

}  // namespace xpmarl
