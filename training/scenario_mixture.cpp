#include "scenario_mixture.h"

#include <string>

#include "core/error.h"
#include "core/seed.h"
#include "fragment_collector.h"

namespace xpmarl {
namespace {

constexpr std::uint64_t kScenarioStream = 0x7363656eULL, kBackgroundStream = 0x6267ULL;

double unitInterval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace

ScenarioDraw drawScenario(const TrainConfig& config, int iteration, int index) {
  const std::uint64_t seed = fragmentSeed(config.seed, iteration, index);
  double total = 0;
  for (const TrainScenario& s : config.scenarios) total += s.weight;
  const double u = unitInterval(deriveSeed(seed, {kScenarioStream})) * total;
  ScenarioDraw d;
  double upto = 0;
  d.member = static_cast<int>(config.scenarios.size()) - 1;  // u < total, up to rounding
  for (std::size_t m = 0; m < config.scenarios.size(); ++m) {
    upto += config.scenarios[m].weight;
    if (u < upto) {
      d.member = static_cast<int>(m);
      break;
    }
  }
  const TrainScenario& s = config.scenarios[static_cast<std::size_t>(d.member)];
  const std::uint64_t span = static_cast<std::uint64_t>(s.background_max - s.background_min) + 1;
  d.background = s.background_min + static_cast<int>(deriveSeed(seed, {kBackgroundStream}) % span);
  return d;
}

std::vector<EnvDef> trainingEnvDefs(const TrainConfig& config, AgentCounts counts) {
  std::vector<EnvDef> defs;
  std::vector<std::string> problems;
  for (std::size_t m = 0; m < config.scenarios.size(); ++m) {
    const TrainScenario& s = config.scenarios[m];
    EnvDef def;
    try {
      def.scenario = loadScenario(s.scenario, XPMARL_SCENARIO_DIR);
    } catch (const ConfigError& e) {
      problems.insert(problems.end(), e.problems.begin(), e.problems.end());
      continue;
    } catch (const Error& e) {
      problems.push_back(e.what());
      continue;
    }
    if (s.agents > 0) def.scenario.agents = s.agents;
    if (s.episode_steps > 0) def.scenario.episode_steps = s.episode_steps;
    def.cosim.background_warmup_steps = s.background_warmup;
    def.scenario.rules = EpisodeRules::Training;  // any collision ends a training episode (SPEC §3)
    def.stale_respawn_observation = config.stale_respawn_observation;
    def.steering_log_across_spawns = config.steering_log_across_spawns;
    defs.push_back(def);
  }
  if (problems.empty() && counts == AgentCounts::Same)
    for (std::size_t m = 1; m < defs.size(); ++m)
      if (defs[m].scenario.agents != defs[0].scenario.agents)
        problems.push_back("training scenarios: member " + std::to_string(m) + " ('" + config.scenarios[m].scenario +
                           "') has " + std::to_string(defs[m].scenario.agents) + " agents, member 0 ('" +
                           config.scenarios[0].scenario + "') " + std::to_string(defs[0].scenario.agents) +
                           ": every member of a PPO run needs the same count (give \"agents\"; xpmarl-imitate takes mixed counts)");
  if (!problems.empty()) throw ConfigError(problems);
  return defs;
}

}  // namespace xpmarl
