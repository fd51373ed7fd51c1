// xpmarl-seed-stats on hand-made xpmarl-eval reports: seeds grouped by model name, the per-seed values are the
// paper's statistic of each seed's runs, the baseline comparison and permutation test come out as the library
// computes them, and bad input is one line with exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "seed_statistics.h"

namespace {

namespace fs = std::filesystem;
const std::string kProgram = XPMARL_BINARY_DIR "/xpmarl-seed-stats";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("xpmarl_seed_stats_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& args, std::string* output) {
  const fs::path out = scratch("out.txt");
  const int rc = std::system((kProgram + " " + args + " > " + out.string() + " 2>&1").c_str());
  *output = slurp(out);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// A model entry whose runs have CR total = base + k * step (k = 0..4) and the other metrics fixed.
nlohmann::json entry(const std::string& label, double base, double step) {
  nlohmann::json runs = nlohmann::json::array();
  for (int k = 0; k < 5; ++k)
    runs.push_back({{"seed", k},
                    {"collision_rate_total", base + k * step},
                    {"collision_rate_agent_agent", base},
                    {"collision_rate_agent_lane", 0.0},
                    {"collision_rate_agent_vehicle", 0.0},
                    {"relative_average_speed", 88.0 + k},
                    {"centerline_deviation", 10.0},
                    {"centerline_deviation_reference", 22.0}});
  return {{"model", label}, {"runs", runs}};
}

TEST(SeedStatsProgram, GroupsSeedsByModelAndMatchesTheLibrary) {
  const fs::path report = scratch("report.json"), stats = scratch("stats.json");
  nlohmann::json r{{"models", {entry("m2:a.pt", 1.0, 0.1), entry("m1:b.pt", 0.2, 0.1), entry("m2:c.pt", 2.0, 0.1),
                               entry("m1:d.pt", 0.4, 0.1), entry("m2:e.pt", 1.5, 0.1)}}};
  std::ofstream(report) << r.dump();
  std::string out;
  ASSERT_EQ(run(report.string() + " --baseline m2 --replicates 500 --metrics-output " + stats.string(), &out), 0) << out;
  const nlohmann::json s = nlohmann::json::parse(slurp(stats));
  ASSERT_EQ(s.at("models").size(), 2u);
  const nlohmann::json& m2 = s.at("models").at(0);
  const nlohmann::json& m1 = s.at("models").at(1);
  EXPECT_EQ(m2.at("model"), "m2");
  EXPECT_EQ(m2.at("seeds"), (nlohmann::json{"m2:a.pt", "m2:c.pt", "m2:e.pt"}));
  // Each seed: 5 runs, drop max and min, median of the middle three = base + 2 * step.
  const std::vector<double> m2_seeds = m2.at("collision_rate_total").at("per_seed");
  EXPECT_NEAR(m2_seeds[0], 1.2, 1e-12);
  EXPECT_NEAR(m2_seeds[1], 2.2, 1e-12);
  EXPECT_NEAR(m2_seeds[2], 1.7, 1e-12);
  EXPECT_NEAR(m2.at("collision_rate_total").at("median").get<double>(), 1.7, 1e-12);
  EXPECT_FALSE(m2.at("collision_rate_total").contains("permutation_test_less")) << "the baseline is not tested";
  const nlohmann::json& t = m1.at("collision_rate_total").at("permutation_test_less");
  const xpmarl::PermutationTest expected = xpmarl::permutationTestLess({0.4, 0.6}, m2_seeds);
  EXPECT_EQ(t.at("permutations").get<long>(), expected.permutations);  // C(5, 2) = 10
  EXPECT_EQ(t.at("permutations").get<long>(), 10);
  EXPECT_DOUBLE_EQ(t.at("p_value").get<double>(), expected.p_value);
  EXPECT_DOUBLE_EQ(t.at("p_value").get<double>(), 0.1);  // the lowest split of 10
  EXPECT_NEAR(m1.at("collision_rate_total").at("relative_to_baseline").at("value").get<double>(), 0.5 / 1.7 - 1, 1e-12);
  EXPECT_NE(out.find("| m1 | 2 | collision_rate_total | 0.500"), std::string::npos) << out;
}

TEST(SeedStatsProgram, BadInputIsOneLineAndExitCode2) {
  std::string out;
  const fs::path bad = scratch("bad.json"), noreport = scratch("noreport.json"), ok = scratch("ok.json");
  std::ofstream(bad) << "{not json";
  std::ofstream(noreport) << R"({"models": [{"model": "m1"}]})";
  std::ofstream(ok) << nlohmann::json{{"models", {entry("m1:x.pt", 0.1, 0.1)}}}.dump();
  EXPECT_EQ(run(bad.string(), &out), 2);
  EXPECT_NE(out.find("bad.json: not JSON"), std::string::npos) << out;
  EXPECT_EQ(run(noreport.string(), &out), 2);
  EXPECT_NE(out.find("not an xpmarl-eval report"), std::string::npos) << out;
  EXPECT_EQ(run(ok.string() + " --baseline m2", &out), 2);
  EXPECT_NE(out.find("--baseline m2: no such model"), std::string::npos) << out;
  EXPECT_EQ(run("/nonexistent.json", &out), 2);
  EXPECT_EQ(run(ok.string() + " --replicates 5", &out), 2);
  EXPECT_EQ(run("--help", &out), 0);
  EXPECT_NE(out.find("--baseline"), std::string::npos) << out;
}

}  // namespace
