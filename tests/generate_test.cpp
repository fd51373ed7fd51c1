// xpmarl-generate end to end: a small grid with SUMO traffic, written twice with the same seed (the same
// files), loaded as a scenario, and driven by the rule-based baseline with the traffic in the world; bad
// arguments are one line and exit code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "env/xp_env.h"
#include "rule_based_controller.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

const std::string kGenerate = XPMARL_BINARY_DIR "/xpmarl-generate";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::string& args, const fs::path& log) {
  const int rc = std::system((kGenerate + " " + args + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class Generate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("xpmarl_generate_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(Generate, ASmallGridWithTrafficIsReproducibleAndDrivable) {
  const std::string args = " --type grid --size 3 --agents 6 --routes 12 --route-length 5 --vehicles-per-km 15"
                           " --steps 300 --seed 4 --name g";
  ASSERT_EQ(run("--out " + (dir_ / "a").string() + args, dir_ / "a.log"), 0) << read(dir_ / "a.log");
  ASSERT_EQ(run("--out " + (dir_ / "b").string() + args, dir_ / "b.log"), 0) << read(dir_ / "b.log");
  // SUMO's tools write the date and their command line (with the output path) into a header comment.
  auto body = [](const std::string& s) {
    const std::size_t end = s.find("-->");
    return end == std::string::npos ? s : s.substr(end);
  };
  for (const char* f : {"g.net.xml", "g.cav.rou.xml", "g.traffic.rou.xml", "g.vtypes.add.xml", "g.json"})
    EXPECT_EQ(body(read(dir_ / "a" / f)), body(read(dir_ / "b" / f))) << f << " differs for the same seed";
  const nlohmann::json record = nlohmann::json::parse(read(dir_ / "a" / "g.generate.json"));
  EXPECT_GT(record.at("lane_km").get<double>(), 0.05);
  EXPECT_NEAR(record.at("min_turn_radius_m").get<double>(), 0.2416, 1e-3);
  EXPECT_EQ(record.at("cav_routes").get<int>(), 12);
  EXPECT_GT(record.at("traffic").at("vehicles_per_hour").get<double>(), 0);

  EnvDef def;
  def.scenario = loadScenario((dir_ / "a" / "g.json").string(), "");
  EXPECT_EQ(def.scenario.agents, 6);
  XpEnv env(def);
  env.reset(1);
  RuleBasedController rule{RuleBasedControllerDef{}};
  int lane_steps = 0, traffic_seen = 0;
  for (int t = 0; t < 300; ++t) {
    const EnvStep& s = env.step(rule.act(env));
    lane_steps += s.collisions.anyAgentLane();
    traffic_seen = std::max<int>(traffic_seen, static_cast<int>(env.sim().background().size()));
  }
  EXPECT_GT(traffic_seen, 0) << "the generated traffic never showed up in the world";
  EXPECT_LE(lane_steps, 3) << "the rule-based baseline left its corridor in " << lane_steps << " of 300 steps";
}

TEST_F(Generate, BadArgumentsAreOneLineAndExitCode2) {
  for (const std::string args : {"--type hexagon --out x", "--type grid", "--type grid --out x --lanes 0",
                                 "--type grid --out x --vehicles-per-km 5 --vehicles-per-hour 5"}) {
    EXPECT_EQ(run(args, dir_ / "bad.log"), 2) << args;
    const std::string log = read(dir_ / "bad.log");
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << args << ": " << log;
    EXPECT_EQ(log.rfind("xpmarl-generate: error: ", 0), 0u) << log;
  }
}

}  // namespace
}  // namespace xpmarl
