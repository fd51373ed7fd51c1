// xpmarl-eval: the evaluation protocol end to end (small: 3 short runs).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

const std::string kProgram = XPMARL_BINARY_DIR "/xpmarl-eval";

int run(const std::string& args) {
  const int status = std::system((kProgram + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(XpmarlEval, ReportsTrimmedMediansPerModel) {
  const std::string out = XPMARL_BINARY_DIR "/eval-test.json";
  ASSERT_EQ(run("--model rule --model m2:random --runs 3 --scenario cpm_intersection --json " + out), 0);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["models"].size(), 2u);
  for (const auto& m : j["models"]) {
    ASSERT_EQ(m["runs"].size(), 3u);
    // With 3 runs, dropping the max and min leaves the middle one: the median is one of the runs.
    std::vector<double> totals;
    for (const auto& r : m["runs"]) totals.push_back(r["collision_rate_total"].get<double>());
    std::sort(totals.begin(), totals.end());
    EXPECT_DOUBLE_EQ(m["collision_rate_total"]["median"].get<double>(), totals[1]);
    for (const auto& r : m["runs"]) EXPECT_EQ(r["steps"], 127);  // 128-step episodes record 127 steps
  }
  EXPECT_EQ(j["models"][1]["learned_policy"], false);
}

TEST(XpmarlEval, BadArgumentsExitWithTwo) {
  EXPECT_EQ(run("--runs 3"), 2);                 // no model
  EXPECT_EQ(run("--model m1 --runs 3"), 2);      // a model without a policy
  EXPECT_EQ(run("--model rule --runs 2"), 2);    // too few runs to drop max and min
  EXPECT_EQ(run("--model rule --bogus"), 2);
  EXPECT_EQ(run("--model rule --runs x"), 2);   // not a number
  EXPECT_EQ(run("--model rule --background -1"), 2);
}

}  // namespace
