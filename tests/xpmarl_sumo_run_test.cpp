// End-to-end runs of the xpmarl-sumo program on the real CPM network: outputs, determinism, config files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

const std::string kProgram = XPMARL_BINARY_DIR "/xpmarl-sumo";
const std::string kNet = XPMARL_SOURCE_DIR "/sumo_net/cpm.net.xml";

std::string scratch(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(XPMARL_BINARY_DIR) / "test-tmp" / "run" /
                              ::testing::UnitTest::GetInstance()->current_test_info()->name();  // side by side
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

int run(const std::string& args) {
  int status = std::system((kProgram + " " + args + " --quiet > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// FCD without SUMO's header comment (it carries the date and the command line).
std::string fcdBody(const std::string& path) {
  std::string text = slurp(path);
  std::size_t start = text.find("<fcd-export");
  return start == std::string::npos ? "" : text.substr(start);
}

TEST(XpmarlSumoRun, ShortRunWritesMetricsAndFcd) {
  const std::string metrics = scratch("short.json"), fcd = scratch("short.fcd.xml");
  ASSERT_EQ(run("--net " + kNet + " --steps 300 --metrics-output " + metrics + " --fcd-output " + fcd), 0);
  nlohmann::json j = nlohmann::json::parse(slurp(metrics));
  for (const char* key : {"steps", "agents", "collision_rate_agent_agent", "collision_rate_agent_lane",
                          "collision_rate_total", "relative_average_speed", "centerline_deviation",
                          "sumo_collisions", "sumo_version", "seed", "config"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"], 300);
  EXPECT_EQ(j["agents"], 15);
  // The default controller is the trained M1 shipped in models/.
  EXPECT_EQ(j["learned_policy"], true);
  EXPECT_NE(j["controller"].get<std::string>().find("XP-MARL"), std::string::npos) << j["controller"];
  EXPECT_NE(j["controller"].get<std::string>().find("models/m1.pt"), std::string::npos) << j["controller"];
  EXPECT_EQ(j["sumo_version"], "SUMO 1.15.0");
  EXPECT_DOUBLE_EQ(j["collision_rate_total"].get<double>(),
                   j["collision_rate_agent_agent"].get<double>() + j["collision_rate_agent_lane"].get<double>());
  // M1 drives: well above standstill, below the 0.82 m/s reference.
  EXPECT_GT(j["relative_average_speed"].get<double>(), 50.0);
  EXPECT_LT(j["relative_average_speed"].get<double>(), 100.0);
  // FCD with at least 4 decimals, 15 CAVs in every time step.
  const std::string body = fcdBody(fcd);
  ASSERT_FALSE(body.empty());
  std::size_t first_step = body.find("<timestep"), second_step = body.find("<timestep", first_step + 1);
  const std::string step = body.substr(first_step, second_step - first_step);
  std::size_t vehicles = 0;
  for (std::size_t p = step.find("<vehicle "); p != std::string::npos; p = step.find("<vehicle ", p + 1)) ++vehicles;
  EXPECT_EQ(vehicles, 15u);
  std::size_t x = step.find(" x=\"");
  ASSERT_NE(x, std::string::npos);
  const std::string value = step.substr(x + 4, step.find('"', x + 4) - x - 4);
  EXPECT_GE(value.size() - value.find('.') - 1, 4u) << value;
}

TEST(XpmarlSumoRun, SameSeedGivesByteIdenticalFcdAndOtherSeedDiffers) {
  const std::string a = scratch("seed7a.xml"), b = scratch("seed7b.xml"), c = scratch("seed8.xml");
  const std::string common = "--net " + kNet + " --steps 250 --background 4 --fcd-output ";
  ASSERT_EQ(run(common + a + " --seed 7"), 0);
  ASSERT_EQ(run(common + b + " --seed 7"), 0);
  ASSERT_EQ(run(common + c + " --seed 8"), 0);
  EXPECT_FALSE(fcdBody(a).empty());
  EXPECT_EQ(fcdBody(a), fcdBody(b));
  EXPECT_NE(fcdBody(a), fcdBody(c));
}

TEST(XpmarlSumoRun, ConfigFileRunEqualsCommandLineRun) {
  const std::string cfg = scratch("run.json"), fcd1 = scratch("cfg.xml"), fcd2 = scratch("cli.xml");
  std::ofstream(cfg) << nlohmann::json{{"net", kNet}, {"agents", 6}, {"steps", 120}, {"seed", 3},
                                       {"fcd_output", fcd1}}.dump();
  ASSERT_EQ(run("--config " + cfg), 0);
  ASSERT_EQ(run("--net " + kNet + " --agents 6 --steps 120 --seed 3 --fcd-output " + fcd2), 0);
  EXPECT_EQ(fcdBody(fcd1), fcdBody(fcd2));
}

TEST(XpmarlSumoRun, ResolvedConfigInTheMetricsReplaysTheRun) {
  const std::string metrics = scratch("replay-metrics.json"), cfg = scratch("replay.json");
  ASSERT_EQ(run("--net " + kNet + " --agents 5 --steps 100 --seed 11 --metrics-output " + metrics), 0);
  nlohmann::json first = nlohmann::json::parse(slurp(metrics));
  std::ofstream(cfg) << first["config"].dump();
  ASSERT_EQ(run("--config " + cfg), 0);
  nlohmann::json second = nlohmann::json::parse(slurp(metrics));
  EXPECT_EQ(first["collision_rate_total"], second["collision_rate_total"]);
  EXPECT_EQ(first["relative_average_speed"], second["relative_average_speed"]);
}

// The numbers in docs/RESULTS.md come from xpmarl-eval; the committed policies must reproduce them run for
// run through xpmarl-sumo (same scenario, seed and controller). Fails when a model file changes without
// re-evaluating, or when the simulation changes what the reported runs were.
TEST(XpmarlSumoRun, ShippedPoliciesReproduceTheReportedResults) {
  const std::filesystem::path results = XPMARL_SOURCE_DIR "/docs/results";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(results)) {
    if (entry.path().extension() != ".json") continue;
    const nlohmann::json report = nlohmann::json::parse(slurp(entry.path().string()));
    for (const auto& model : report.at("models")) {
      const std::string spec = model.at("model");
      const std::size_t colon = spec.find(':');
      std::string args = "--scenario " + report.at("scenario").get<std::string>() + " --controller " + spec.substr(0, colon);
      if (colon != std::string::npos) args += " --policy " XPMARL_SOURCE_DIR "/" + spec.substr(colon + 1);
      if (report.value("sample_actions", false) && colon != std::string::npos) args += " --sample-actions";
      if (report.value("stale_respawn_observation", false)) args += " --stale-respawn-observation";
      if (report.value("agents", 0) > 0) args += " --agents " + std::to_string(report.at("agents").get<int>());
      if (report.value("background", 0) > 0) args += " --background " + std::to_string(report.at("background").get<int>());
      for (std::size_t k = 0; k < 2; ++k) {
        const nlohmann::json& reported = model.at("runs").at(k);
        const std::string metrics = scratch("reproduce.json");
        ASSERT_EQ(run(args + " --seed " + std::to_string(reported.at("seed").get<int>()) + " --metrics-output " + metrics), 0)
            << args;
        const nlohmann::json j = nlohmann::json::parse(slurp(metrics));
        EXPECT_EQ(j.at("steps"), reported.at("steps")) << spec;
        EXPECT_NEAR(j.at("collision_rate_total").get<double>(), reported.at("collision_rate_total").get<double>(), 1e-9)
            << spec << " seed " << reported.at("seed") << " (" << entry.path().filename() << ")";
        EXPECT_NEAR(j.at("relative_average_speed").get<double>(), reported.at("relative_average_speed").get<double>(),
                    1e-9)
            << spec << " seed " << reported.at("seed") << " (" << entry.path().filename() << ")";
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 6);  // rule, M2 and M1, two runs each
}

TEST(XpmarlSumoRun, SampledActionsAreSeededAndDifferFromTheMode) {
  const std::string a = scratch("sample_a.xml"), b = scratch("sample_b.xml"), c = scratch("sample_c.xml"),
                    mode = scratch("sample_mode.xml");
  const std::string common = "--scenario cpm_intersection --steps 100 --controller m2 --policy " XPMARL_SOURCE_DIR
                             "/models/m2.pt --fcd-output ";
  ASSERT_EQ(run(common + a + " --sample-actions --seed 1"), 0);
  ASSERT_EQ(run(common + b + " --sample-actions --seed 1"), 0);
  ASSERT_EQ(run(common + c + " --sample-actions --seed 2"), 0);
  ASSERT_EQ(run(common + mode + " --seed 1"), 0);
  ASSERT_FALSE(fcdBody(a).empty());
  EXPECT_EQ(fcdBody(a), fcdBody(b));
  EXPECT_NE(fcdBody(a), fcdBody(c));
  EXPECT_NE(fcdBody(a), fcdBody(mode));
  EXPECT_EQ(run("--net " + kNet + " --controller rule --sample-actions"), 2);
}

TEST(XpmarlSumoRun, RuleBasedBaselineOnRequest) {
  const std::string metrics = scratch("rule.json");
  ASSERT_EQ(run("--net " + kNet + " --steps 200 --controller rule --metrics-output " + metrics), 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(metrics));
  EXPECT_EQ(j["learned_policy"], false);
  EXPECT_NE(j["controller"].get<std::string>().find("rule-based"), std::string::npos);
  EXPECT_GT(j["relative_average_speed"].get<double>(), 50.0);
}

TEST(XpmarlSumoRun, TooManyAgentsForTheMapIsAnErrorNotAHang) {
  EXPECT_EQ(run("--net " + kNet + " --agents 400 --steps 10"), 2);
}

}  // namespace

namespace {

// The TraCI path: a SUMO server started by hand, xpmarl-sumo connected to it with --sumo-port.
TEST(XpmarlSumoRun, RunsAgainstARunningSumoServerOverTraci) {
  const int port = 20000 + static_cast<int>(getpid() % 20000);
  const std::string dir = XPMARL_SOURCE_DIR "/sumo_net/";
  const std::string log = scratch("server.log");
  // timeout: the server never outlives the test, even if no client ever connects.
  const std::string server = "timeout 120 sumo --net-file " + dir + "cpm.net.xml --route-files " + dir +
                             "cpm_loops.rou.xml --additional-files " + dir +
                             "cpm_vtypes.add.xml --step-length 0.05 --no-step-log true --remote-port " +
                             std::to_string(port) + " > " + log + " 2>&1 &";
  ASSERT_EQ(std::system(server.c_str()), 0);
  const std::string metrics = scratch("remote.json");
  EXPECT_EQ(run("--sumo-port " + std::to_string(port) + " --net " + kNet + " --agents 4 --steps 100 --metrics-output " +
                metrics),
            0)
      << slurp(log);
  nlohmann::json j = nlohmann::json::parse(slurp(metrics));
  EXPECT_EQ(j["steps"], 100);
  EXPECT_EQ(j["agents"], 4);
}

}  // namespace
