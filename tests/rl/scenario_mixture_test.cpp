// Training scenario mixtures (scenario_mixture.h, train_config.h): the draw of a fragment is a pure function of
// (run seed, iteration, index), follows the weights and background ranges, and a config names every problem.
#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scenario_mixture.h"
#include "train_config.h"

namespace xpmarl {
namespace {

TrainConfig mixture() {
  return trainConfigFromJson(nlohmann::json::parse(R"({
    "seed": 42,
    "scenarios": [
      {"scenario": "cpm_intersection", "weight": 1},
      {"scenario": "cpm_merge_in", "weight": 2, "background": [3, 6]},
      {"scenario": "cpm_full", "weight": 5, "agents": 4, "episode_steps": 128, "background": 2,
       "background_warmup": 300}
    ]})"),
                             "test");
}

TEST(ScenarioMixture, TheDrawIsAFunctionOfSeedIterationAndIndexOnly) {
  const TrainConfig a = mixture();
  TrainConfig b = mixture();
  b.ppo.epochs = 3;  // nothing but the seed and the members matter
  b.torch_threads = 1;
  for (int k = 0; k < 20; ++k)
    for (int f = 0; f < 32; ++f) {
      const ScenarioDraw x = drawScenario(a, k, f), y = drawScenario(b, k, f);
      EXPECT_EQ(x.member, y.member);
      EXPECT_EQ(x.background, y.background);
    }
  TrainConfig c = mixture();
  c.seed = 43;
  int differ = 0;
  for (int f = 0; f < 64; ++f) differ += drawScenario(a, 0, f).member != drawScenario(c, 0, f).member;
  EXPECT_GT(differ, 10) << "another run seed should draw another sequence";
}

TEST(ScenarioMixture, DrawsFollowTheWeightsAndBackgroundRanges) {
  const TrainConfig cfg = mixture();
  std::map<int, int> members, background_of_1;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const ScenarioDraw d = drawScenario(cfg, i / 100, i % 100);
    ++members[d.member];
    if (d.member == 0) {
      EXPECT_EQ(d.background, 0);
    } else if (d.member == 1) {
      ++background_of_1[d.background];
    } else {
      EXPECT_EQ(d.background, 2);
    }
  }
  // Expected shares 1/8, 2/8, 5/8; 4 standard deviations of a binomial share at n = 40000 are < 0.01.
  EXPECT_NEAR(members[0] / double(n), 0.125, 0.01);
  EXPECT_NEAR(members[1] / double(n), 0.25, 0.01);
  EXPECT_NEAR(members[2] / double(n), 0.625, 0.01);
  ASSERT_EQ(background_of_1.size(), 4u);  // 3, 4, 5, 6
  for (const auto& [count, times] : background_of_1) {
    EXPECT_GE(count, 3);
    EXPECT_LE(count, 6);
    EXPECT_NEAR(times / double(members[1]), 0.25, 0.03) << count;
  }
}

TEST(ScenarioMixture, MembersGetTheirAgentsEpisodeLengthAndTrainingRules) {
  const std::vector<EnvDef> defs = trainingEnvDefs(mixture());
  ASSERT_EQ(defs.size(), 3u);
  for (const EnvDef& d : defs) {
    EXPECT_EQ(d.scenario.agents, 4);
    EXPECT_EQ(d.scenario.rules, EpisodeRules::Training);
  }
  EXPECT_EQ(defs[2].scenario.name, "cpm_full");
  EXPECT_EQ(defs[2].scenario.episode_steps, 128);
  EXPECT_EQ(defs[2].cosim.background_warmup_steps, 300);
  EXPECT_EQ(defs[1].cosim.background_warmup_steps, 0);
}

TEST(ScenarioMixture, MembersWithDifferentAgentCountsAreRefusedForPpoAndTakenForImitation) {
  const TrainConfig cfg = trainConfigFromJson(
      nlohmann::json::parse(R"({"scenarios": [{"scenario": "cpm_intersection"}, {"scenario": "cpm_full"}]})"), "test");
  try {
    trainingEnvDefs(cfg);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems.size(), 1u);
    EXPECT_NE(e.problems[0].find("member 1 ('cpm_full') has 15 agents, member 0 ('cpm_intersection') 4"),
              std::string::npos)
        << e.problems[0];
  }
  const std::vector<EnvDef> mixed = trainingEnvDefs(cfg, AgentCounts::Mixed);
  ASSERT_EQ(mixed.size(), 2u);
  EXPECT_EQ(mixed[0].scenario.agents, 4);
  EXPECT_EQ(mixed[1].scenario.agents, 15);
}

TEST(ScenarioMixture, ConfigProblemsAreNamedOneLineEach) {
  const nlohmann::json bad = nlohmann::json::parse(R"({
    "scenario": "cpm_intersection",
    "scenarios": [{"scenario": "cpm_full", "weight": 0, "background": [5, 2], "colour": 1}, {"weight": 1,
                   "background_warmup": -5}],
    "pools": [{"type": "hexagon", "count": 0, "background_warmup": 1.5}]})");
  try {
    trainConfigFromJson(bad, "cfg");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    std::string all;
    for (const std::string& p : e.problems) all += p + "\n";
    for (const char* expected :
         {"cfg: 'scenario' and 'scenarios' exclude each other", "cfg: 'scenarios'[0]: 'weight' must be a number > 0",
          "cfg: 'scenarios'[0]: 'background' must be a vehicle count", "cfg: 'scenarios'[0]: 'colour' is not a known key",
          "cfg: 'scenarios'[1]: 'scenario' is required", "cfg: 'pools'[0]: 'type' must be grid, spider or random",
          "cfg: 'pools'[0]: 'count' must be >= 1", "cfg: 'pools'[0]: 'seed' (the first network's seed) is required",
          "cfg: 'scenarios'[1]: 'background_warmup' must be >= 0", "cfg: 'pools'[0]: 'background_warmup' must be an integer"})
      EXPECT_NE(all.find(expected), std::string::npos) << expected << "\nin:\n" << all;
  }
}

TEST(ScenarioMixture, AConfigRoundTripsThroughItsJson) {
  const TrainConfig a = mixture();
  const TrainConfig b = trainConfigFromJson(toJson(a), "round trip");
  ASSERT_EQ(b.scenarios.size(), 3u);
  for (std::size_t m = 0; m < 3; ++m) {
    EXPECT_EQ(a.scenarios[m].scenario, b.scenarios[m].scenario);
    EXPECT_EQ(a.scenarios[m].weight, b.scenarios[m].weight);
    EXPECT_EQ(a.scenarios[m].agents, b.scenarios[m].agents);
    EXPECT_EQ(a.scenarios[m].background_min, b.scenarios[m].background_min);
    EXPECT_EQ(a.scenarios[m].background_max, b.scenarios[m].background_max);
    EXPECT_EQ(a.scenarios[m].episode_steps, b.scenarios[m].episode_steps);
    EXPECT_EQ(a.scenarios[m].background_warmup, b.scenarios[m].background_warmup);
  }
  EXPECT_EQ(b.scenarios[2].background_warmup, 300);
  // A single plain scenario stays the single key.
  const nlohmann::json one = toJson(trainConfigFromJson(nlohmann::json::parse(R"({"scenario": "cpm_full"})"), "t"));
  EXPECT_EQ(one.at("scenario"), "cpm_full");
  EXPECT_FALSE(one.contains("scenarios"));
}

}  // namespace
}  // namespace xpmarl
