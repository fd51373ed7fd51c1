// Training and evaluation choose alike (DESIGN "One decision pipeline"): for the same weights and seed, the
// rollout collector's fragment and an `xpmarl-sumo --sample-actions` run with the fragment's seed under
// training rules see the same decision observations and take the same actions, step by step, for M1..M5.
// The collector runs in this process, xpmarl-sumo as the built binary (one SUMO per process).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "fragment_collector.h"
#include "rl/torch_policy.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

class DecisionIdentity : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(DecisionIdentity, CollectorAndXpmarlSumoChooseTheSameActionsStepByStep) {
  const ModelVariant v = GetParam();
  const std::string key = modelVariantKey(v);
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_identity_" + std::to_string(::getpid()) + "_" + key);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string policy = (dir / "policy.pt").string();
  PolicySet set = PolicySet::random(decisionObservationSize(v), usesPriorityPolicy(v), 17);
  set.save(policy);

  TrainConfig cfg;
  cfg.model = key;
  cfg.seed = 23;
  cfg.fragment_steps = 128;
  const int iteration = 3, index = 5;
  Fragment f;
  {
    FragmentCollector collector(cfg);
    f = collector.collect(set, 0, iteration, index);
  }
  ASSERT_GE(f.episodes.size(), 1u) << "the fragment should hold at least one episode end";

  const std::string obs = (dir / "obs.jsonl").string();
  const std::string cmd = std::string(XPMARL_BINARY_DIR "/xpmarl-sumo --scenario cpm_intersection --quiet") +
                          " --controller " + key + " --policy " + policy + " --sample-actions --steps 128" +
                          " --seed " + std::to_string(fragmentSeed(cfg.seed, iteration, index)) +
                          " --obs-output " + obs + " > " + (dir / "run.log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;

  std::ifstream in(obs);
  const int n = f.agents, w = f.decision_width;
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    const nlohmann::json j = nlohmann::json::parse(line);
    const int t = j.at("step"), a = j.at("agent");
    ASSERT_EQ(t * n + a, rows);
    const auto& o = j.at("observation");
    ASSERT_EQ(static_cast<int>(o.size()), w);
    for (int c = 0; c < w; ++c)
      ASSERT_EQ(static_cast<float>(o[c].get<double>()), f.decision_obs[(t * n + a) * w + c])
          << key << " step " << t << " agent " << a << " value " << c;
    // The executed action is the TanhNormal transform of the stored latent.
    const float zv = f.decision_z[(t * n + a) * 2], zd = f.decision_z[(t * n + a) * 2 + 1];
    EXPECT_NEAR(j.at("action")[0].get<double>(), std::tanh(zv) * 1.0, 1e-6) << key << " step " << t;
    EXPECT_NEAR(j.at("action")[1].get<double>(), std::tanh(zd) * 0.6108652381980153, 1e-6) << key << " step " << t;
  }
  EXPECT_EQ(rows, f.steps * n);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(AllModels, DecisionIdentity,
                         ::testing::Values(ModelVariant::M1, ModelVariant::M2, ModelVariant::M3, ModelVariant::M4,
                                           ModelVariant::M5),
                         [](const auto& info) { return std::string(modelVariantKey(info.param)); });

}  // namespace
}  // namespace xpmarl
