#pragma once
// A training scenario is a seeded draw (DESIGN): which member of the config's mixture fragment (iteration,
// index) runs, and how many SUMO-driven vehicles it has, are functions of (run seed, iteration, index) only, so
// every worker, a resumed run and a rerun agree without talking. SigmaRL's CPM_mixed (intersection / merge-in /
// merge-out by probability) is the precedent.
#include <cstdint>
#include <vector>

#include "env/xp_env.h"
#include "train_config.h"

namespace xpmarl {

struct ScenarioDraw {
  int member = 0;      // index into config.scenarios
  int background = 0;  // SUMO-driven vehicles of this fragment
};

// P(member m) = weight_m / sum of weights; background uniform in [min, max] of the member.
ScenarioDraw drawScenario(const TrainConfig& config, int iteration, int index);

// Whether the members of a mixture may differ in their agent counts: PPO's centralised critic reads a fixed
// number of agents (Same); imitation learns the decision actor alone, one agent-step at a time (Mixed).
enum class AgentCounts { Same, Mixed };

// The environment of every member: its scenario loaded (names from sumo_net/scenarios), the member's agent
// count and episode length applied, training rules whatever the scenario file says (any collision, with a
// SUMO-driven vehicle too, ends the episode with the SPEC §5 penalty), the run's training switches; background
// vehicles are set per fragment. Throws ConfigError naming every member that cannot be loaded and, with
// AgentCounts::Same, the members whose agent counts differ from member 0's.
std::vector<EnvDef> trainingEnvDefs(const TrainConfig& config, AgentCounts counts = AgentCounts::Same);

}  // namespace xpmarl
