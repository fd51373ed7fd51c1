// xpmarl-eval: the evaluation protocol end to end (small: 3 short runs per model), its outputs (JSON, CSV,
// Markdown, figures), parallel runs, and the checks before the first run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const std::string kProgram = XPMARL_BINARY_DIR "/xpmarl-eval";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(XPMARL_BINARY_DIR) / "test-tmp" / "eval" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();  // tests run side by side
  fs::create_directories(dir);
  return dir / name;
}

int run(const std::string& args, const fs::path& err = "/dev/null") {
  const int status = std::system((kProgram + " " + args + " --quiet > /dev/null 2>'" + err.string() + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kSmall = "--controller rule --controller m2:random --runs 3 --scenario cpm_intersection";

TEST(XpmarlEval, ReportsTrimmedMediansPerModel) {
  const fs::path out = scratch("report.json");
  ASSERT_EQ(run(kSmall + " --jobs 1 --metrics-output " + out.string()), 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  ASSERT_EQ(j["models"].size(), 2u);
  for (const auto& m : j["models"]) {
    ASSERT_EQ(m["runs"].size(), 3u);
    // With 3 runs, dropping the max and min leaves the middle one: the median is one of the runs.
    std::vector<double> totals;
    for (const auto& r : m["runs"]) totals.push_back(r["collision_rate_total"].get<double>());
    std::sort(totals.begin(), totals.end());
    EXPECT_DOUBLE_EQ(m["collision_rate_total"]["median"].get<double>(), totals[1]);
    for (const auto& r : m["runs"]) {
      EXPECT_EQ(r["steps"], 127);  // 128-step episodes record 127 steps
      // Both centre-line deviations: ours (d / 0.08 m) and the reference evaluation's (d / 0.45 / 0.08).
      EXPECT_NEAR(r["centerline_deviation_reference"].get<double>(), r["centerline_deviation"].get<double>() / 0.45,
                  1e-9);
      for (const char* key : {"collision_rate_agent_agent", "collision_rate_agent_lane", "collision_rate_agent_vehicle",
                              "relative_average_speed", "mean_speed", "mean_centerline_distance", "respawns",
                              "episodes", "sumo_collisions", "mean_reward_per_agent_step"})
        EXPECT_TRUE(r.contains(key)) << key;
    }
    EXPECT_TRUE(m.contains("centerline_deviation_reference"));
  }
  EXPECT_EQ(j["models"][0]["model"], "rule");
  EXPECT_EQ(j["models"][1]["model"], "m2:random");
  EXPECT_EQ(j["models"][1]["learned_policy"], false);
}

// Parallel worker processes give the results of one process, byte for byte, in every output; the figures are
// drawn from the same runs.
TEST(XpmarlEval, ParallelJobsGiveTheResultsOfOneProcess) {
  auto outputs = [](const std::string& tag) {
    return " --metrics-output " + scratch(tag + ".json").string() + " --runs-output " +
           scratch(tag + ".csv").string() + " --markdown " + scratch(tag + ".md").string();
  };
  const fs::path figures = scratch("figures");
  fs::remove_all(figures);
  const fs::path reference = scratch("reference.json");
  std::ofstream(reference) << R"({"source": "a test", "m2": {"collision_rate_total": 1.09}})";
  ASSERT_EQ(run(kSmall + " --jobs 1" + outputs("one")), 0);
  const fs::path err = scratch("parallel.err");
  ASSERT_EQ(run(kSmall + " --jobs 2" + outputs("two") + " --figures " + figures.string() + " --reference-medians " +
                reference.string(), err),
            0)
      << slurp(err);
  for (const char* ext : {".json", ".csv", ".md"}) {
    const std::string one = slurp(scratch(std::string("one") + ext)), two = slurp(scratch(std::string("two") + ext));
    EXPECT_FALSE(one.empty()) << ext;
    EXPECT_EQ(one, two) << ext;
  }
  // The CSV: a header of model, seed and every per-run value, then one row per run.
  std::istringstream csv(slurp(scratch("one.csv")));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("model,seed,steps,collision_rate_agent_agent,", 0), 0u) << header;
  EXPECT_NE(header.find(",centerline_deviation,centerline_deviation_reference,"), std::string::npos) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 6);
  for (const char* png : {"collision_rate_total.png", "relative_average_speed.png", "centerline_deviation.png",
                          "centerline_deviation_reference.png"})
    EXPECT_GT(fs::file_size(figures / png), 1000u) << png;
  EXPECT_FALSE(fs::exists(figures / ".runs.csv"));  // the script's scratch inputs are gone
  EXPECT_FALSE(fs::exists(figures / ".report.json"));
  // One table names the values: the report's metric list is the CSV's header after model and seed.
  std::string columns = "model,seed";
  const nlohmann::json report = nlohmann::json::parse(slurp(scratch("one.json")));
  for (const auto& m : report.at("metrics"))
    columns += "," + m.at("key").get<std::string>();
  EXPECT_EQ(header, columns);
}

// Every model and policy is checked before the first run: a bad second and third model are both reported, and
// nothing is written.
TEST(XpmarlEval, EveryModelIsCheckedBeforeTheFirstRun) {
  const fs::path out = scratch("never.json"), err = scratch("bad-models.err");
  fs::remove(out);
  EXPECT_EQ(run("--controller rule --controller m1:/nonexistent.pt --controller m2:" XPMARL_SOURCE_DIR
                "/models/m1.pt --runs 3 --metrics-output " + out.string(),
                err),
            2);
  const std::string text = slurp(err);
  EXPECT_NE(text.find("xpmarl-eval: error: --controller m1:/nonexistent.pt: policy '/nonexistent.pt': No such file"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("xpmarl-eval: error: --controller m2:" XPMARL_SOURCE_DIR "/models/m1.pt: policy file"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("M2 MAPPO needs 32"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
}

TEST(XpmarlEval, ControllerNamesAreXpmarlSumos) {
  // Without POLICY a model is its shipped policy, as in xpmarl-sumo.
  const fs::path out = scratch("default-policy.json");
  ASSERT_EQ(run("--controller m2 --runs 3 --scenario cpm_intersection --metrics-output " + out.string()), 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  EXPECT_NE(j["models"][0]["controller"].get<std::string>().find("models/m2.pt"), std::string::npos)
      << j["models"][0]["controller"];
  EXPECT_EQ(j["models"][0]["learned_policy"], true);
}

// --zero-slots ablates the models with action slots (m1 here) and leaves the others as they are, saying so.
TEST(XpmarlEval, ZeroSlotsAblatesTheModelsWithSlotsAndMarksThem) {
  const fs::path out = scratch("zero.json"), md = scratch("zero.md");
  ASSERT_EQ(run("--controller m1 --controller rule --zero-slots --runs 3 --scenario cpm_intersection --jobs 1"
                " --metrics-output " + out.string() + " --markdown " + md.string()),
            0);
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["zero_slots"], true);
  EXPECT_EQ(j["models"][0]["slots_zeroed"], true);
  EXPECT_NE(j["models"][0]["controller"].get<std::string>().find("action slots held at zero"), std::string::npos)
      << j["models"][0]["controller"];
  EXPECT_EQ(j["models"][1]["slots_zeroed"], false);
  EXPECT_NE(slurp(md).find("| m1 (action slots held at 0) |"), std::string::npos) << slurp(md);
}

// --rule-lookahead changes the rule-based models only, and the report says which rule drove.
TEST(XpmarlEval, RuleLookAheadDrivesTheRuleBasedModelsAndIsReported) {
  const fs::path base = scratch("rule_base.json"), shorter = scratch("rule_short.json");
  const std::string common = " --runs 3 --scenario cpm_intersection --jobs 1 --metrics-output ";
  ASSERT_EQ(run("--controller rule" + common + base.string()), 0);
  ASSERT_EQ(run("--controller rule --rule-lookahead 0.12" + common + shorter.string()), 0);
  const nlohmann::json b = nlohmann::json::parse(slurp(base)), s = nlohmann::json::parse(slurp(shorter));
  EXPECT_FALSE(b.contains("rule_lookahead"));
  EXPECT_EQ(s["rule_lookahead"], 0.12);
  EXPECT_NE(s["models"][0]["controller"].get<std::string>().find("look-ahead 0.12 m"), std::string::npos)
      << s["models"][0]["controller"];
  EXPECT_NE(s["models"][0]["runs"], b["models"][0]["runs"]) << "another look-ahead drives another way";
  EXPECT_EQ(run("--controller m2 --rule-lookahead 0.12 --runs 3"), 2);  // no rule-based model to apply it to
}

TEST(XpmarlEval, BadArgumentsExitWithTwo) {
  EXPECT_EQ(run("--runs 3"), 2);                        // no model
  EXPECT_EQ(run("--controller m4 --runs 3"), 2);        // no shipped policy for M4 yet
  EXPECT_EQ(run("--controller xp --runs 3"), 2);        // not a controller name
  EXPECT_EQ(run("--controller rule:models/m1.pt"), 2);  // the rule-based baseline has no policy
  EXPECT_EQ(run("--controller rule --runs 2"), 2);      // too few runs to drop max and min
  EXPECT_EQ(run("--controller rule --bogus"), 2);
  EXPECT_EQ(run("--controller rule --runs x"), 2);      // not a number
  EXPECT_EQ(run("--controller rule --background -1"), 2);
  EXPECT_EQ(run("--controller rule --jobs 0"), 2);
  EXPECT_EQ(run("--controller rule --scenario no_such_scenario"), 2);
  EXPECT_EQ(run("--controller rule --metrics-output /nonexistent/x.json"), 2);
  EXPECT_EQ(run("--controller rule --reference-medians " XPMARL_SOURCE_DIR "/README.md"), 2);  // needs --figures
}

}  // namespace
