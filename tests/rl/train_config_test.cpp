// Training configs as data (training/train_config.h): defaults, what the training modes set, overrides, and
// every problem of a bad file reported at once, naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "train_config.h"

namespace xpmarl {
namespace {

TrainConfig parse(const std::string& text) { return trainConfigFromJson(nlohmann::json::parse(text), "test.json"); }

std::string problems(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TrainConfig, DefaultsAreThePapersSetupInTheCleanMode) {
  const TrainConfig c = parse("{}");
  EXPECT_EQ(c.model, "m1");
  EXPECT_EQ(c.training_mode, "clean");
  EXPECT_EQ(c.fragmentsPerIteration(), 32);
  EXPECT_EQ(c.ppo.epochs, 60);
  EXPECT_EQ(c.ppo.minibatch, 512);
  EXPECT_FALSE(c.reference_shared_advantage);
  EXPECT_FALSE(c.priority_lr_constant);
  EXPECT_FALSE(c.decision_next_value_zero_slots);
  EXPECT_TRUE(c.bootstrap_time_limit);
  EXPECT_FALSE(c.logprob_from_action);
  EXPECT_EQ(c.collision_penalty, 1.0);  // SPEC §5
}

TEST(TrainConfig, TheReferenceModeSetsItsSwitchesAndAKeyOverridesOne) {
  const TrainConfig r = parse(R"({"training_mode": "reference"})");
  EXPECT_TRUE(r.reference_shared_advantage);
  EXPECT_TRUE(r.priority_lr_constant);
  EXPECT_FALSE(r.decision_next_value_zero_slots);  // an ablation switch (docs/TRAINING-PARITY.md row 29)
  EXPECT_FALSE(r.bootstrap_time_limit);
  EXPECT_TRUE(r.logprob_from_action);
  EXPECT_TRUE(r.stale_respawn_observation);
  EXPECT_TRUE(r.steering_log_across_spawns);
  const TrainConfig o = parse(R"({"training_mode": "reference", "bootstrap_time_limit": true})");
  EXPECT_TRUE(o.bootstrap_time_limit);
  EXPECT_TRUE(o.reference_shared_advantage);
  // The shared advantage and the constant priority lr are separate switches.
  const TrainConfig a = parse(R"({"training_mode": "reference", "reference_shared_advantage": false})");
  EXPECT_FALSE(a.reference_shared_advantage);
  EXPECT_TRUE(a.priority_lr_constant);
}

TEST(TrainConfig, ResolvedConfigRoundTrips) {
  const TrainConfig c = parse(R"({"model": "m5", "seed": 9, "training_mode": "reference", "initial_policy": "p.pt",
                                  "collision_penalty": 5, "ppo": {"epochs": 0}})");
  const TrainConfig d = trainConfigFromJson(toJson(c), "resolved");
  EXPECT_EQ(toJson(d), toJson(c));
  EXPECT_EQ(d.variant(), ModelVariant::M5);
  EXPECT_EQ(d.ppo.epochs, 0);
  EXPECT_EQ(d.initial_policy, "p.pt");
  EXPECT_EQ(d.collision_penalty, 5.0);
}

TEST(TrainConfig, EveryShippedConfigLoads) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(XPMARL_SOURCE_DIR "/training/configs")) {
    if (entry.path().extension() != ".json") continue;
    ++n;
    try {
      const TrainConfig c = loadTrainConfig(entry.path().string());
      EXPECT_FALSE(c.scenarios.empty()) << entry.path();
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(n, 10) << "training/configs holds the shipped configs";
}

TEST(TrainConfig, ACollisionPenaltyBelowTheSpecsOrNotANumberIsRefused) {
  for (const char* v : {"0.5", "0", "-2", "\"high\"", "null"}) {
    const std::string p = problems(std::string(R"({"collision_penalty": )") + v + "}");
    EXPECT_NE(p.find("test.json: 'collision_penalty' must be a number >= 1"), std::string::npos) << v << ": " << p;
  }
  EXPECT_EQ(parse(R"({"collision_penalty": 1})").collision_penalty, 1.0);
  EXPECT_EQ(parse(R"({"collision_penalty": 2.5})").collision_penalty, 2.5);
}

TEST(TrainConfig, TeacherGuidanceIsOffByDefaultRoundTripsAndItsBadValuesAreNamed) {
  EXPECT_FALSE(parse("{}").teacher_guidance.enabled());
  EXPECT_FALSE(toJson(parse("{}")).contains("teacher_guidance"));
  const TrainConfig c = parse(R"({"teacher_guidance": {"coef_start": 2, "coef_end": 0.5, "stop_weight": 20},
                                  "ppo": {"iterations": 5}})");
  ASSERT_TRUE(c.teacher_guidance.enabled());
  EXPECT_EQ(c.teacher_guidance.stop_weight, 20.0);
  EXPECT_EQ(c.teacher_guidance.coefAt(0, 5), 2.0);
  EXPECT_EQ(c.teacher_guidance.coefAt(2, 5), 1.25);
  EXPECT_EQ(c.teacher_guidance.coefAt(4, 5), 0.5);
  EXPECT_EQ(c.teacher_guidance.coefAt(9, 5), 0.5) << "past the horizon it stays at the end value";
  const TrainConfig back = trainConfigFromJson(toJson(c), "again");
  EXPECT_EQ(back.teacher_guidance.coef_start, 2.0);
  EXPECT_EQ(back.teacher_guidance.coef_end, 0.5);
  EXPECT_EQ(back.teacher_guidance.stop_weight, 20.0);
  EXPECT_EQ(parse(R"({"teacher_guidance": {"coef_start": 1}})").teacher_guidance.stop_weight, 1.0);

  const std::string p = problems(R"({"teacher_guidance": {"coef_start": -1, "coef_end": "x", "stop_weight": 0,
                                                          "teacher": "rule"}})");
  EXPECT_NE(p.find("'teacher_guidance': 'coef_start' must be a number in [0, 1000]"), std::string::npos) << p;
  EXPECT_NE(p.find("'teacher_guidance': 'coef_end' must be a number in [0, 1000]"), std::string::npos) << p;
  EXPECT_NE(p.find("'teacher_guidance': 'stop_weight' must be a number > 0"), std::string::npos) << p;
  EXPECT_NE(p.find("'teacher_guidance': 'teacher' is not a known key"), std::string::npos) << p;
  EXPECT_NE(problems(R"({"teacher_guidance": {"coef_start": 0}})").find("needs 'coef_start' or 'coef_end' above 0"),
            std::string::npos);
  EXPECT_NE(problems(R"({"teacher_guidance": 1})").find("'teacher_guidance' must be an object"), std::string::npos);
}

TEST(TrainConfig, TheTeacherIsTheBaselineRuleUnlessItsLookAheadIsGivenAndOnlyThenIsWritten) {
  const TrainConfig plain = parse("{}");
  EXPECT_EQ(plain.teacher.lookahead, RuleBasedControllerDef{}.lookahead);
  EXPECT_FALSE(toJson(plain).contains("teacher")) << "a run folder of a config without the key stays as before";
  const TrainConfig c = parse(R"({"teacher": {"lookahead": 0.18}})");
  EXPECT_EQ(c.teacher.lookahead, 0.18);
  EXPECT_EQ(c.teacher.cruise_speed, RuleBasedControllerDef{}.cruise_speed) << "the other fields stay the baseline's";
  EXPECT_EQ(trainConfigFromJson(toJson(c), "again").teacher.lookahead, 0.18);

  const std::string p = problems(R"({"teacher": {"lookahead": 0, "gap_gain": 3}})");
  EXPECT_NE(p.find("'teacher': 'lookahead' must be a number > 0"), std::string::npos) << p;
  EXPECT_NE(p.find("'teacher': 'gap_gain' is not a known key"), std::string::npos) << p;
  EXPECT_NE(problems(R"({"teacher": {"lookahead": "far"}})").find("'teacher': 'lookahead' must be a number > 0"),
            std::string::npos);
  EXPECT_NE(problems(R"({"teacher": 0.18})").find("'teacher' must be an object"), std::string::npos);
}

TEST(TrainConfig, EveryProblemIsReportedAtOnceNamingTheKey) {
  const std::string p = problems(R"({"model": "m9", "seeds": 3, "training_mode": "fast", "fragment_steps": 100,
                                     "bootstrap_time_limit": "yes"})");
  EXPECT_NE(p.find("'model' must be one of m1, m2, m3, m4, m5"), std::string::npos) << p;
  EXPECT_NE(p.find("'seeds' is not a known key"), std::string::npos) << p;
  EXPECT_NE(p.find("'training_mode' must be 'reference' or 'clean'"), std::string::npos) << p;
  EXPECT_NE(p.find("must be a multiple of 'fragment_steps'"), std::string::npos) << p;
  EXPECT_NE(p.find("'bootstrap_time_limit' must be true or false"), std::string::npos) << p;
  EXPECT_EQ(std::count(p.begin(), p.end(), '\n'), 4) << "five problems, one line each:\n" << p;
  EXPECT_NE(problems("[1, 2]").find("expected a JSON object"), std::string::npos);
}

}  // namespace
}  // namespace xpmarl
