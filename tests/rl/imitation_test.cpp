// Behaviour cloning (training/imitation_run.h): fragments collected with a teacher execute exactly the
// teacher's commands and store their latents; MappoTrainer::imitate fits the decision actor to them and
// leaves the priority actor alone; xpmarl-imitate writes a policy that a training run starts from, the same
// bytes for the same config.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <ATen/ATen.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/seed.h"
#include "env/xp_env.h"
#include "fragment_collector.h"
#include "mappo_trainer.h"
#include "rl/policy_weights.h"
#include "rl/tanh_normal.h"
#include "rl/torch_policy.h"
#include "rule_based_controller.h"
#include "scenario_mixture.h"
#include "train_program.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

TrainConfig smallConfig(const std::string& model) {
  TrainConfig c;
  c.model = model;
  c.seed = 31;
  c.fragment_steps = 64;
  c.frames_per_iteration = 256;
  c.ppo.minibatch = 64;
  return c;
}

// The collector with a teacher replays what an environment stepped by the teacher itself does.
TEST(Imitation, TeacherFragmentsExecuteTheTeachersCommandsAndStoreTheirLatents) {
  const TrainConfig cfg = smallConfig("m2");
  MappoTrainer trainer(cfg, 4, 1);
  RuleBasedController teacher;
  const Fragment f = FragmentCollector(cfg).collect(trainer.policies(), 0, 0, 0, &teacher);

  EnvDef def = trainingEnvDefs(cfg).front();
  def.cosim.seed = 0;  // the collector's first environment (fragment_collector.cpp)
  XpEnv env(def);
  const std::uint64_t seed = fragmentSeed(cfg.seed, 0, 0);
  env.reset(episodeSeed(seed, 0));
  const ActionBox box = ActionBox::cpmDecision();
  const TanhNormal unit(at::zeros({2}), at::ones({2}), box);
  const at::Tensor z = at::from_blob(const_cast<float*>(f.decision_z.data()), {f.steps * f.agents, 2}, at::kFloat);
  const at::Tensor a = unit.toAction(z);
  ASSERT_LE(z.abs().max().item<double>(), std::atanh(kTeacherTanhLimit) + 1e-4);
  EXPECT_EQ(f.teacher_z, f.decision_z) << "what the teacher drove is what it labels";
  std::uint64_t episode = 0;
  int stops = 0;
  for (int t = 0; t < f.steps; ++t) {
    const std::vector<CavCommand> cmds = teacher.act(env);
    for (int i = 0; i < f.agents; ++i) {
      for (int d = 0; d < 2; ++d) {
        const double mid = 0.5 * (box.high[d] + box.low[d]), half = 0.5 * (box.high[d] - box.low[d]);
        const double want = std::clamp(d == 0 ? cmds[i].speed : cmds[i].steering, mid - kTeacherTanhLimit * half,
                                       mid + kTeacherTanhLimit * half);
        ASSERT_NEAR(a[t * f.agents + i][d].item<double>(), want, 1e-5) << "step " << t << " agent " << i;
      }
      stops += cmds[i].speed < 0.05;
    }
    const EnvStep& s = env.step(cmds);
    if (s.done && t + 1 < f.steps) env.reset(episodeSeed(seed, ++episode));
  }
  EXPECT_TRUE(std::all_of(f.decision_logp.begin(), f.decision_logp.end(), [](float v) { return v == 0.f; }));
  EXPECT_GT(stops, 0) << "the teacher never stopped in the fragment: the test would not see the clamp side of speed";
}

// DAgger and teacher guidance: with the policy driving, the fragment is the one collected without a teacher
// (the same observations, latents, log-probabilities, rewards and ends), and its labels are the teacher's
// commands in the states the policy reached. A config with teacher_guidance labels so without being given one.
TEST(Imitation, WhenThePolicyDrivesTheTeacherOnlyLabelsItsStates) {
  const TrainConfig cfg = smallConfig("m1");
  MappoTrainer trainer(cfg, 4, 1);
  RuleBasedController teacher;
  const Fragment plain = FragmentCollector(cfg).collect(trainer.policies(), 0, 0, 0);
  const Fragment labelled = FragmentCollector(cfg).collect(trainer.policies(), 0, 0, 0, &teacher, false);
  TrainConfig guided_cfg = cfg;
  guided_cfg.teacher_guidance.coef_start = 0.5;
  const Fragment guided = FragmentCollector(guided_cfg).collect(trainer.policies(), 0, 0, 0);
  for (const Fragment* f : {&labelled, &guided}) {
    EXPECT_EQ(plain.decision_obs, f->decision_obs);
    EXPECT_EQ(plain.decision_z, f->decision_z);
    EXPECT_EQ(plain.decision_logp, f->decision_logp);
    EXPECT_EQ(plain.priority_z, f->priority_z);
    EXPECT_EQ(plain.rewards, f->rewards);
    EXPECT_EQ(plain.terminated, f->terminated);
  }
  EXPECT_TRUE(plain.teacher_z.empty());
  ASSERT_EQ(labelled.teacher_z.size(), plain.decision_z.size());
  EXPECT_EQ(labelled.teacher_z, guided.teacher_z);
  EXPECT_NE(plain.decision_z, labelled.teacher_z);

  // Replay the policy's actions and ask the teacher in every state.
  EnvDef def = trainingEnvDefs(cfg).front();
  def.cosim.seed = 0;
  XpEnv env(def);
  const std::uint64_t seed = fragmentSeed(cfg.seed, 0, 0);
  env.reset(episodeSeed(seed, 0));
  const TanhNormal unit(at::zeros({2}), at::ones({2}), ActionBox::cpmDecision());
  const int rows = plain.steps * plain.agents;
  const at::Tensor executed =
      unit.toAction(at::from_blob(const_cast<float*>(plain.decision_z.data()), {rows, 2}, at::kFloat));
  const at::Tensor labels =
      unit.toAction(at::from_blob(const_cast<float*>(labelled.teacher_z.data()), {rows, 2}, at::kFloat));
  std::uint64_t episode = 0;
  for (int t = 0; t < plain.steps; ++t) {
    const std::vector<CavCommand> want = teacher.act(env);
    std::vector<CavCommand> cmds(plain.agents);
    for (int i = 0; i < plain.agents; ++i) {
      const int r = t * plain.agents + i;
      EXPECT_NEAR(labels[r][0].item<double>(), std::min(want[i].speed, kTeacherTanhLimit), 1e-5) << t << "/" << i;
      const double steer = kTeacherTanhLimit * ActionBox::cpmDecision().high[1];
      EXPECT_NEAR(labels[r][1].item<double>(), std::clamp(want[i].steering, -steer, steer), 1e-5) << t << "/" << i;
      cmds[i] = {executed[r][0].item<double>(), executed[r][1].item<double>()};
    }
    const EnvStep& s = env.step(cmds);
    if (s.done && t + 1 < plain.steps) env.reset(episodeSeed(seed, ++episode));
  }
}

TEST(Imitation, FitsTheDecisionActorToTheTeacherAndLeavesThePriorityActorAlone) {
  const TrainConfig cfg = smallConfig("m1");
  MappoTrainer trainer(cfg, 4, 1);
  RuleBasedController teacher;
  FragmentCollector collector(cfg);
  auto batchOf = [&](int k) {
    std::vector<Fragment> b;
    for (int f = 0; f < cfg.fragmentsPerIteration(); ++f) b.push_back(collector.collect(trainer.policies(), k, k, f, &teacher));
    return b;
  };
  auto priorityWeights = [&] {
    std::vector<at::Tensor> out;
    for (const at::Tensor& p : trainer.policies().weights().priority->parameters()) out.push_back(p.clone());
    return out;
  };
  const std::vector<at::Tensor> before = priorityWeights();
  std::vector<Fragment> data = batchOf(0);
  const ImitationStats first = trainer.imitationFit(data);
  for (int k = 1; k < 4; ++k) {
    trainer.imitate(data, 20, 1e-3);
    for (Fragment& f : batchOf(k)) data.push_back(std::move(f));
  }
  const ImitationStats held_out = trainer.imitationFit(batchOf(4));  // fragments it has not trained on
  EXPECT_LT(held_out.nll, first.nll - 1.0) << "first " << first.nll << " held out " << held_out.nll;
  EXPECT_LT(held_out.speed_error, 0.5 * first.speed_error);
  EXPECT_LT(held_out.steering_error, first.steering_error);
  const std::vector<at::Tensor> after = priorityWeights();
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(before[i].equal(after[i])) << "priority parameter " << i;
  EXPECT_EQ(trainer.iteration(), 0) << "imitation must not move the PPO schedule";
}

// stop_weight: the agent-steps where the teacher stops count more, so the clone's speed there comes closer to
// the teacher's than with the plain likelihood, from the same start and the same minibatches.
TEST(Imitation, AStopWeightFitsTheTeachersStopsCloser) {
  TrainConfig cfg = smallConfig("m2");
  cfg.frames_per_iteration = 1024;
  RuleBasedController teacher;
  std::vector<Fragment> data;
  {
    MappoTrainer collecting(cfg, 4, 1);
    FragmentCollector collector(cfg);
    for (int f = 0; f < cfg.fragmentsPerIteration(); ++f)
      data.push_back(collector.collect(collecting.policies(), 0, 0, f, &teacher));
  }
  MappoTrainer plain(cfg, 4, 1), weighted(cfg, 4, 1);
  plain.imitate(data, 60, 1e-3, 1.0);
  weighted.imitate(data, 60, 1e-3, 20.0);
  const ImitationStats p = plain.imitationFit(data), w = weighted.imitationFit(data);
  ASSERT_FALSE(std::isnan(p.stop_speed_error)) << "the teacher never stopped: the test would prove nothing";
  EXPECT_LT(w.stop_speed_error, p.stop_speed_error) << "plain " << p.stop_speed_error << " weighted " << w.stop_speed_error;
  EXPECT_THROW(plain.imitate(data, 1, 1e-3, 0.0), Error);
}

// Members of different agent counts (AgentCounts::Mixed): every agent-step of every fragment is a row of the
// fit, whatever its fragment's count. The fit over [A, B] is the agent-step-weighted mean of the fits over A
// and B, and an update step on all of [A, B] is the step on the mean -log p over all their agent-steps.
TEST(Imitation, FragmentsOfDifferentAgentCountsAreFitTogetherAgentStepByAgentStep) {
  TrainConfig cfg = trainConfigFromJson(nlohmann::json::parse(R"({"model": "m2", "seed": 5, "fragment_steps": 32,
      "frames_per_iteration": 64, "ppo": {"minibatch": 64},
      "scenarios": [{"scenario": "cpm_intersection", "weight": 0.5},
                    {"scenario": "cpm_full", "weight": 0.5, "agents": 6, "episode_steps": 128}]})"),
                                        "test");
  EXPECT_THROW(FragmentCollector{cfg}, ConfigError) << "a PPO run's collector takes one agent count";
  FragmentCollector collector(cfg, AgentCounts::Mixed);
  EXPECT_EQ(collector.agentCounts(), (std::vector<int>{4, 6}));
  MappoTrainer trainer(cfg, 4, 1);
  RuleBasedController teacher;
  Fragment a, b;  // the first fragments of 4 and of 6 agents that the draws give
  for (int k = 0; (a.agents == 0 || b.agents == 0) && k < 40; ++k) {
    Fragment f = collector.collect(trainer.policies(), 0, k, 0, &teacher);
    (f.agents == 4 ? a : b) = std::move(f);
  }
  ASSERT_EQ(a.agents, 4);
  ASSERT_EQ(b.agents, 6) << "40 draws of weight 0.5 gave no 6-agent fragment";
  const double rows_a = a.steps * a.agents, rows_b = b.steps * b.agents;
  const ImitationStats fa = trainer.imitationFit({a}), fb = trainer.imitationFit({b}), both = trainer.imitationFit({a, b});
  EXPECT_NEAR(both.nll, (rows_a * fa.nll + rows_b * fb.nll) / (rows_a + rows_b), 1e-4 * std::abs(both.nll));
  EXPECT_NEAR(both.speed_error, (rows_a * fa.speed_error + rows_b * fb.speed_error) / (rows_a + rows_b), 1e-5);

  // One Adam step on a minibatch of every step of [A, B] (mb = 64 = all steps): its first step moves each
  // weight by lr * g / (|g| + 1e-8), g the clipped gradient of the mean -log p over all 4 x 32 + 6 x 32 rows.
  MappoTrainer stepped(cfg, 4, 1), manual(cfg, 4, 1);
  const double lr = 1e-3;
  stepped.imitate({a, b}, 1, lr);
  ActorNet& actor = manual.policies().weights().decision;
  auto rows = [](const std::vector<float>& v, int64_t width) {
    return at::tensor(v, at::TensorOptions().dtype(at::kFloat)).view({-1, width});
  };
  const at::Tensor obs = at::cat({rows(a.decision_obs, a.decision_width), rows(b.decision_obs, b.decision_width)});
  const at::Tensor z = at::cat({rows(a.teacher_z, 2), rows(b.teacher_z, 2)});
  ASSERT_EQ(obs.size(0), rows_a + rows_b);
  const NormalParams p = actor->forward(obs);
  (-TanhNormal(p.loc, p.scale, manual.policies().weights().decision_box).logProbOfLatent(z).mean()).backward();
  const auto start = actor->parameters(), after = stepped.policies().weights().decision->parameters();
  double norm2 = 0;
  for (const at::Tensor& w : start) norm2 += w.grad().pow(2).sum().item<double>();
  const double clip = std::min(1.0, cfg.ppo.max_grad_norm / (std::sqrt(norm2) + 1e-6));
  ASSERT_EQ(start.size(), after.size());
  for (std::size_t i = 0; i < start.size(); ++i) {
    const at::Tensor g = start[i].grad() * clip;
    const at::Tensor want = start[i] - lr * g / (g.abs() + 1e-8);
    EXPECT_LT((after[i] - want).abs().max().item<double>(), 2e-5) << "decision parameter " << i;
  }
  EXPECT_LT(stepped.imitationFit({a, b}).nll, both.nll);
}

TEST(Imitation, TheProgramWritesTheSamePolicyForTheSameConfigAndATrainingRunStartsFromIt) {
  const fs::path dir = fs::temp_directory_path() / ("xpmarl_imitation_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json cfg = toJson(smallConfig("m2"));
  cfg["ppo"]["iterations"] = 2;
  cfg["ppo"]["epochs"] = 2;
  std::ofstream(dir / "config.json") << cfg.dump(2);
  const std::string imitate = XPMARL_BINARY_DIR "/xpmarl-imitate";
  for (const char* out : {"a", "b"}) {
    const std::string cmd = imitate + " --config '" + (dir / "config.json").string() + "' --out '" +
                            (dir / out).string() + "' --iterations 2 --epochs 3 --threads 1 > '" +
                            (dir / (std::string(out) + ".log")).string() + "' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << test::readFile(dir / (std::string(out) + ".log"));
  }
  const std::string a = test::readFile(dir / "a" / "policy.pt");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, test::readFile(dir / "b" / "policy.pt"));
  std::ifstream csv(dir / "a" / "imitation.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 3) << "a header and one row per iteration";
  // Starting the same directory again is refused: it holds an imitation.
  const std::string again = imitate + " --config '" + (dir / "config.json").string() + "' --out '" +
                            (dir / "a").string() + "' > /dev/null 2>&1";
  EXPECT_NE(std::system(again.c_str()), 0);

  cfg["initial_policy"] = (dir / "a" / "policy.pt").string();
  std::ofstream(dir / "train.json") << cfg.dump(2);
  ASSERT_EQ(test::runTrain("--config '" + (dir / "train.json").string() + "' --out '" + (dir / "run").string() +
                               "' --threads 1 --workers 0 --stop-after 1",
                           dir / "train.log"),
            0)
      << test::readFile(dir / "train.log");
  // The run's first iteration was collected with the imitated actors: its best policy (iteration 0) is them.
  EXPECT_EQ(test::readFile(dir / "run" / "best_policy.pt"), a);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace xpmarl
