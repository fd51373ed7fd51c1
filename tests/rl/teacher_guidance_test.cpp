// Teacher guidance (train_config.h): PPO updates with the rule-based controller's weighted likelihood in the
// decision loss. The term pulls the actor towards the teacher (with a small weight too; the gradient clip bounds
// how much a large one adds) while the PPO ratio still starts at 1; an update without labels is refused; and a guided run is the same whether its
// fragments come from a worker process or from the learner itself, with the weight and the fit in train.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "fragment_collector.h"
#include "mappo_trainer.h"
#include "train_program.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

TrainConfig guidedConfig(const std::string& model, double coef) {
  TrainConfig c;
  c.model = model;
  c.seed = 17;
  c.fragment_steps = 64;
  c.frames_per_iteration = 512;
  c.ppo.minibatch = 128;
  c.ppo.epochs = 4;
  if (coef > 0) {
    c.teacher_guidance.coef_start = c.teacher_guidance.coef_end = coef;
    c.teacher_guidance.stop_weight = 5;
  }
  return c;
}

// The fragments of iteration k, labelled by the teacher (the guided config's collector labels them).
std::vector<Fragment> labelledBatch(const TrainConfig& guided, MappoTrainer& trainer, FragmentCollector& collector,
                                    int k) {
  std::vector<Fragment> batch;
  for (int f = 0; f < guided.fragmentsPerIteration(); ++f) batch.push_back(collector.collect(trainer.policies(), k, k, f));
  return batch;
}

TEST(TeacherGuidance, PullsTheDecisionActorTowardsTheTeacherAndKeepsTheFirstRatioAtOne) {
  for (const char* model : {"m1", "m2"}) {
    SCOPED_TRACE(model);
    const TrainConfig strong = guidedConfig(model, 5.0), weak = guidedConfig(model, 0.5), none = guidedConfig(model, 0);
    MappoTrainer a(strong, 4, 1), b(weak, 4, 1), c(none, 4, 1);  // the same seed: the same start
    FragmentCollector collector(strong);
    const std::vector<Fragment> batch = labelledBatch(strong, a, collector, 0);
    const double start = a.imitationFit(batch).nll;
    ASSERT_EQ(start, c.imitationFit(batch).nll);
    const UpdateStats us = a.update(batch), un = c.update(batch);
    b.update(batch);
    EXPECT_EQ(us.teacher_coef, 5.0);
    EXPECT_EQ(un.teacher_coef, 0.0);
    EXPECT_TRUE(std::isnan(un.decision.teacher_nll));
    EXPECT_TRUE(std::isfinite(us.decision.teacher_nll));
    EXPECT_LT(us.decision.first_ratio_deviation, 1e-5);  // the term changes the loss, not what PPO compares
    if (usesPriorityPolicy(strong.variant())) {
      EXPECT_LT(us.priority.first_ratio_deviation, 1e-5);
    }
    const double nll_strong = a.imitationFit(batch).nll, nll_weak = b.imitationFit(batch).nll,
                 nll_none = c.imitationFit(batch).nll;
    EXPECT_LT(nll_strong, nll_none - 0.5) << "strong " << nll_strong << " none " << nll_none;
    EXPECT_LT(nll_weak, nll_none - 0.5) << "weak " << nll_weak << " none " << nll_none;
    EXPECT_LT(nll_strong, start - 0.5) << "start " << start << " strong " << nll_strong;
  }
}

TEST(TeacherGuidance, TheConfigsTeacherLabelsTheStatesWhileThePolicyStillDrives) {
  TrainConfig base = guidedConfig("m2", 1.0), shorter = base;
  shorter.teacher.lookahead = 0.12;
  MappoTrainer trainer(base, 4, 1);
  auto first = [&](const TrainConfig& c) { return FragmentCollector(c).collect(trainer.policies(), 0, 0, 0); };
  const Fragment fa = first(base), fb = first(shorter);  // one SUMO per process: one collector at a time
  EXPECT_EQ(fa.decision_z, fb.decision_z) << "the policy drives either way";
  ASSERT_EQ(fa.teacher_z.size(), fb.teacher_z.size());
  ASSERT_FALSE(fa.teacher_z.empty());
  EXPECT_NE(fa.teacher_z, fb.teacher_z) << "the labels are the configured teacher's";
  EXPECT_EQ(fa.teacher_z, first(base).teacher_z);
}

TEST(TeacherGuidance, AnUpdateWithoutTheTeachersLabelsIsRefused) {
  const TrainConfig guided = guidedConfig("m2", 1.0), plain = guidedConfig("m2", 0);
  MappoTrainer trainer(guided, 4, 1);
  FragmentCollector collector(plain);  // labels nothing
  std::vector<Fragment> batch;
  for (int f = 0; f < plain.fragmentsPerIteration(); ++f) batch.push_back(collector.collect(trainer.policies(), 0, 0, f));
  try {
    trainer.update(batch);
    FAIL() << "an unlabelled batch was trained on";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("teacher guidance needs fragments labelled by the teacher"), std::string::npos)
        << e.what();
  }
}

TEST(TeacherGuidance, AGuidedRunIsTheSameFromAWorkerAndLogsTheWeightAndTheFit) {
  const fs::path base = fs::temp_directory_path() / ("xpmarl_guidance_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  nlohmann::json cfg = toJson(guidedConfig("m1", 0));
  cfg["teacher_guidance"] = {{"coef_start", 2.0}, {"coef_end", 0.5}, {"stop_weight", 10}};
  cfg["ppo"]["iterations"] = 3;
  cfg["ppo"]["epochs"] = 2;
  cfg["torch_threads"] = 1;
  std::ofstream(base / "cfg.json") << cfg.dump(2);
  for (const char* workers : {"0", "1"}) {
    const fs::path out = base / (std::string("w") + workers);
    ASSERT_EQ(test::runTrain("--config '" + (base / "cfg.json").string() + "' --out '" + out.string() +
                                 "' --workers " + workers,
                             base / (std::string("w") + workers + ".log")),
              0)
        << test::readFile(base / (std::string("w") + workers + ".log"));
  }
  const std::string in_process = test::readFile(base / "w0" / "final_policy.pt");
  ASSERT_FALSE(in_process.empty());
  EXPECT_TRUE(in_process == test::readFile(base / "w1" / "final_policy.pt")) << "a worker's fragments trained otherwise";
  EXPECT_EQ(test::learningCells(base / "w0" / "train.csv"), test::learningCells(base / "w1" / "train.csv"));

  const auto rows = test::learningCells(base / "w0" / "train.csv");
  ASSERT_EQ(rows.size(), 4u);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < rows[0].size(); ++i)
      if (rows[0][i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t coef = column("teacher_coef"), nll = column("teacher_nll"), stops = column("teacher_stop_share");
  EXPECT_EQ(std::stod(rows[1][coef]), 2.0);
  EXPECT_EQ(std::stod(rows[2][coef]), 1.25);
  EXPECT_EQ(std::stod(rows[3][coef]), 0.5);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_TRUE(std::isfinite(std::stod(rows[r][nll]))) << rows[r][nll];
    const double share = std::stod(rows[r][stops]);
    EXPECT_TRUE(share >= 0 && share <= 1) << share;
  }
  if (!HasFailure()) fs::remove_all(base);
}

}  // namespace
}  // namespace xpmarl
