#pragma once
// A scenario is data: which network and routes, how many agents, how they spawn, how long an episode
// lasts and which episode rules apply (SPEC §3). Shipped ones live in sumo_net/scenarios/*.json:
//   {"name": "cpm_intersection", "net": "../cpm.net.xml", "routes": ["../cpm_intersection.rou.xml"],
//    "additional": ["../cpm_vtypes.add.xml"], "agents": 4, "episode_steps": 128,
//    "spawn": "first_half", "rules": "training", "vehicle_type": "cpm_lab"}
// File names inside are relative to the scenario file. rules: "training" (any collision ends the episode;
// entry/exit contact re-spawns the agent) or "testing" (colliding or entry/exit agents are re-spawned, the
// others keep running; the episode ends only at episode_steps - 1). spawn: "first_half" = points [6, n/2),
// "away_from_ends" = [3, n-3).
#include <string>
#include <vector>

#include "env/spawner.h"

namespace xpmarl {

enum class EpisodeRules { Training, Testing };

struct Scenario {
  std::string name;
  std::string net;
  std::vector<std::string> routes;
  std::vector<std::string> additional;
  int agents = 15;
  int episode_steps = 1200;
  SpawnRule::Range spawn = SpawnRule::Range::AwayFromEnds;
  EpisodeRules rules = EpisodeRules::Testing;
  std::string vehicle_type = "cpm_lab";
};

// `name_or_file`: a path to a scenario JSON file, or the name of one in scenario_dir (name + ".json").
// Throws ConfigError naming the file and every bad field.
Scenario loadScenario(const std::string& name_or_file, const std::string& scenario_dir);

// Any SUMO net + route files, testing rules, spawn points away from the path ends.
Scenario genericScenario(const std::string& net, const std::vector<std::string>& routes,
                         const std::vector<std::string>& additional, int agents, int episode_steps);

}  // namespace xpmarl
