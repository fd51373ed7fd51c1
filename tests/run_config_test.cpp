// xpmarl-sumo's command line (controllers/run_command_line.h) and the RunConfig checks behind it.
#include "run_config.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "run_command_line.h"
#include "run_session.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

// A fresh directory for the running test: XPMARL_BINARY_DIR/test-tmp/<suite>.<test>.
std::string testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(XPMARL_BINARY_DIR) / "test-tmp" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// parseRunCommandLine's problems, or an empty list if it accepted the arguments.
std::vector<std::string> problemsOf(const std::vector<std::string>& args) {
  try {
    parseRunCommandLine(args);
  } catch (const ConfigError& e) {
    return e.problems;
  }
  return {};
}

using Lines = std::vector<std::string>;

// A directory holding a dummy net and, beside it, the default route file.
struct NetDir {
  std::string dir, net, routes;
};
NetDir netWithDefaultRoutes() {
  NetDir d;
  d.dir = testDir();
  d.net = writeFile(d.dir + "/map.net.xml", "<net/>\n");
  d.routes = writeFile(d.dir + "/cpm_loops.rou.xml", "<routes/>\n");
  return d;
}

TEST(RunConfigTest, DefaultsWithAValidNet) {
  const NetDir d = netWithDefaultRoutes();
  const RunCommandLine p = parseRunCommandLine({"--net", d.net});
  EXPECT_FALSE(p.help);
  const RunConfig& c = p.config;
  EXPECT_EQ(c.net, d.net);
  EXPECT_EQ(c.routes, Lines{d.routes});
  EXPECT_TRUE(c.additional.empty());
  EXPECT_EQ(c.agents, 15);
  EXPECT_EQ(c.steps, 1200);
  EXPECT_EQ(c.seed, 0u);
  // The trained M1 drives by default, from the project's models/ directory.
  EXPECT_EQ(c.controller, "m1");
  EXPECT_EQ(c.policy, defaultModelsDir() + "/m1.pt");
  EXPECT_EQ(c.background, 0);
  EXPECT_EQ(c.fcd_output, "");
  EXPECT_EQ(c.metrics_output, "");
  EXPECT_EQ(c.sumo_log, "");
  EXPECT_FALSE(c.gui);
  EXPECT_EQ(c.sumo_port, 0);
  EXPECT_EQ(c.sumo_host, "127.0.0.1");
  EXPECT_TRUE(c.vmas_drag);
  EXPECT_EQ(c.cav_type, "");  // the scenario's (cpm_lab for a generic run), filled in when the run starts
  EXPECT_TRUE(c.progress);
}

TEST(RunConfigTest, NoArgumentsDriveTheShippedCpmNetwork) {
  const RunConfig c = parseRunCommandLine({}).config;
  EXPECT_EQ(c.net, defaultNet());
  EXPECT_EQ(defaultNet(), XPMARL_SOURCE_DIR "/sumo_net/cpm.net.xml");
  EXPECT_EQ(c.routes, Lines{XPMARL_SOURCE_DIR "/sumo_net/cpm_loops.rou.xml"});
  EXPECT_EQ(c.additional, Lines{XPMARL_SOURCE_DIR "/sumo_net/cpm_vtypes.add.xml"});
  EXPECT_EQ(c.agents, 15);
  EXPECT_EQ(c.steps, 1200);
  EXPECT_EQ(c.controller, "m1");
}

TEST(RunConfigTest, DefaultAdditionalFileBesideTheNet) {
  const NetDir d = netWithDefaultRoutes();
  const std::string vtypes = writeFile(d.dir + "/cpm_vtypes.add.xml", "<additional/>\n");
  const RunConfig c = parseRunCommandLine({"--net=" + d.net}).config;
  EXPECT_EQ(c.routes, Lines{d.routes});
  EXPECT_EQ(c.additional, Lines{vtypes});
}

TEST(RunConfigTest, RoutesRequiredWithoutTheDefaultFile) {
  const std::string dir = testDir();
  const std::string net = writeFile(dir + "/map.net.xml", "<net/>\n");
  EXPECT_EQ(problemsOf({"--net", net}), Lines{"--routes is required for this network (SUMO route files)"});
  // An explicit route file replaces the default.
  const std::string routes = writeFile(dir + "/mine.rou.xml", "<routes/>\n");
  EXPECT_EQ(parseRunCommandLine({"--net", net, "--routes", routes}).config.routes, Lines{routes});
}

TEST(RunConfigTest, EveryOptionWithSeparateValues) {
  const NetDir d = netWithDefaultRoutes();
  const std::string r2 = writeFile(d.dir + "/b.rou.xml", "<routes/>\n");
  const std::string add = writeFile(d.dir + "/t.add.xml", "<additional/>\n");
  const RunConfig c = parseRunCommandLine({"--net", d.net, "--routes", d.routes + "," + r2, "--additional", add,
                                        "--agents", "3", "--steps", "10", "--seed", "42", "--controller", "rule",
                                        "--background", "4", "--fcd-output", d.dir + "/fcd.xml",
                                        "--metrics-output", d.dir + "/m.json", "--sumo-log", d.dir + "/sumo.log",
                                        "--gui", "--sumo-port", "9000", "--sumo-host", "example.org",
                                        "--vmas-drag", "off", "--cav-type", "passenger", "--quiet"})
                          .config;
  EXPECT_EQ(c.net, d.net);
  EXPECT_EQ(c.routes, (Lines{d.routes, r2}));
  EXPECT_EQ(c.additional, Lines{add});
  EXPECT_EQ(c.agents, 3);
  EXPECT_EQ(c.steps, 10);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.controller, "rule");
  EXPECT_EQ(c.background, 4);
  EXPECT_EQ(c.fcd_output, d.dir + "/fcd.xml");
  EXPECT_EQ(c.metrics_output, d.dir + "/m.json");
  EXPECT_EQ(c.sumo_log, d.dir + "/sumo.log");
  EXPECT_TRUE(c.gui);
  EXPECT_EQ(c.sumo_port, 9000);
  EXPECT_EQ(c.sumo_host, "example.org");
  EXPECT_FALSE(c.vmas_drag);
  EXPECT_EQ(c.cav_type, "passenger");
  EXPECT_FALSE(c.progress);
}

TEST(RunConfigTest, EveryOptionWithEqualsValues) {
  const NetDir d = netWithDefaultRoutes();
  const std::string r2 = writeFile(d.dir + "/b.rou.xml", "<routes/>\n");
  const std::string add = writeFile(d.dir + "/t.add.xml", "<additional/>\n");
  const RunConfig c = parseRunCommandLine({"--net=" + d.net, "--routes=" + r2 + ",," + d.routes, "--additional=" + add,
                                        "--agents=7", "--steps=1", "--seed=2147483647", "--controller=rule",
                                        "--background=0", "--fcd-output=" + d.dir + "/f.xml",
                                        "--metrics-output=" + d.dir + "/m.json", "--sumo-log=" + d.dir + "/l.txt",
                                        "--gui", "--sumo-port=65535", "--sumo-host=10.0.0.2", "--vmas-drag=on",
                                        "--cav-type=x"})
                          .config;
  EXPECT_EQ(c.net, d.net);
  EXPECT_EQ(c.routes, (Lines{r2, d.routes}));  // empty list items are dropped
  EXPECT_EQ(c.additional, Lines{add});
  EXPECT_EQ(c.agents, 7);
  EXPECT_EQ(c.steps, 1);
  EXPECT_EQ(c.seed, 2147483647u);
  EXPECT_EQ(c.background, 0);
  EXPECT_EQ(c.fcd_output, d.dir + "/f.xml");
  EXPECT_EQ(c.metrics_output, d.dir + "/m.json");
  EXPECT_EQ(c.sumo_log, d.dir + "/l.txt");
  EXPECT_TRUE(c.gui);
  EXPECT_EQ(c.sumo_port, 65535);
  EXPECT_EQ(c.sumo_host, "10.0.0.2");
  EXPECT_TRUE(c.vmas_drag);
  EXPECT_EQ(c.cav_type, "x");
  EXPECT_TRUE(c.progress);
}

TEST(RunConfigTest, VmasDragValues) {
  const NetDir d = netWithDefaultRoutes();
  for (const char* on : {"on", "true", "1"})
    EXPECT_TRUE(parseRunCommandLine({"--net", d.net, "--vmas-drag", on}).config.vmas_drag) << on;
  for (const char* off : {"off", "false", "0"})
    EXPECT_FALSE(parseRunCommandLine({"--net", d.net, "--vmas-drag", off}).config.vmas_drag) << off;
  EXPECT_EQ(problemsOf({"--net", d.net, "--vmas-drag", "maybe"}),
            Lines{"--vmas-drag: expected on or off, got 'maybe'"});
}

TEST(RunConfigTest, UnknownOptionAndStrayArgument) {
  const NetDir d = netWithDefaultRoutes();
  for (const std::string bad : {"--bogus", "--bogus=3", "extra"}) {
    const Lines p = problemsOf({"--net", d.net, bad});
    ASSERT_EQ(p.size(), 1u) << bad;
    EXPECT_NE(p[0].find("not expected: " + bad), std::string::npos) << p[0];
    EXPECT_NE(p[0].find("(see --help)"), std::string::npos) << p[0];
  }
}

TEST(RunConfigTest, MissingValueAndFlagValues) {
  const NetDir d = netWithDefaultRoutes();
  for (const std::string opt : {"--agents", "--config"}) {
    const Lines p = problemsOf({"--net", d.net, opt});
    ASSERT_EQ(p.size(), 1u) << opt;
    EXPECT_EQ(p[0].rfind(opt + ": ", 0), 0u) << p[0];
  }
  // A flag takes true/false (as in a config file) and nothing else.
  EXPECT_FALSE(parseRunCommandLine({"--net", d.net, "--gui=false"}).config.gui);
  EXPECT_FALSE(parseRunCommandLine({"--net", d.net, "--quiet=true"}).config.progress);
  EXPECT_EQ(problemsOf({"--net", d.net, "--gui=maybe"}).size(), 1u);
}

TEST(RunConfigTest, LiveViewOptionsNeedTheGui) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(problemsOf({"--net", d.net, "--realtime", "--screenshot-dir", d.dir + "/frames"}),
            (Lines{"--realtime: only with --gui", "--screenshot-dir: only with --gui"}));
  const RunConfig c = parseRunCommandLine({"--net", d.net, "--gui", "--realtime", "--screenshot-dir",
                                           d.dir + "/frames", "--screenshot-every", "5"})
                          .config;
  EXPECT_TRUE(c.realtime);
  EXPECT_EQ(c.screenshot_dir, d.dir + "/frames");
  EXPECT_EQ(c.screenshot_every, 5);
  EXPECT_EQ(problemsOf({"--net", d.net, "--gui", "--screenshot-dir", "/nonexistent/frames"}).size(), 1u);
  EXPECT_EQ(problemsOf({"--net", d.net, "--gui", "--screenshot-every", "0"}).size(), 1u);
}

TEST(RunConfigTest, AgentsAndStepsMustBePositiveIntegers) {
  const NetDir d = netWithDefaultRoutes();
  for (const std::string opt : {"agents", "steps"}) {
    for (const std::string bad : {"abc", "-1", "0", "3x", "1.5", "99999999999", "0x10", " 5"})
      EXPECT_EQ(problemsOf({"--net", d.net, "--" + opt + "=" + bad}),
                Lines{"--" + opt + ": expected an integer >= 1, got '" + bad + "'"})
          << opt << " " << bad;
    // An empty value is CLI11's own one line: the value is missing.
    EXPECT_EQ(problemsOf({"--net", d.net, "--" + opt + "="}), Lines{"--" + opt + ": 1 required N missing"}) << opt;
  }
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--agents", "1", "--steps", "2147483647"}).config.steps, 2147483647);
  // Decimal, whatever CLI11 itself would make of a leading zero (octal).
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--agents", "010"}).config.agents, 10);
}

TEST(RunConfigTest, BackgroundZeroAllowedNegativeRejected) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--background", "0"}).config.background, 0);
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--background", "12"}).config.background, 12);
  EXPECT_EQ(problemsOf({"--net", d.net, "--background", "-1"}),
            Lines{"--background: expected an integer >= 0, got '-1'"});
}

TEST(RunConfigTest, SeedTakesEvery64BitValue) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--seed", "18446744073709551615"}).config.seed, 18446744073709551615u);
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--seed", "0"}).config.seed, 0u);
  for (const std::string bad : {"-5", "18446744073709551616", "x", "1e3"})
    EXPECT_EQ(problemsOf({"--net", d.net, "--seed", bad}),
              Lines{"--seed: expected an integer in [0, 2^64), got '" + bad + "'"})
        << bad;
}

TEST(RunConfigTest, SumoPortRange) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(problemsOf({"--net", d.net, "--sumo-port", "70000"}),
            Lines{"--sumo-port: expected an integer in [0, 65535], got '70000'"});
  EXPECT_EQ(problemsOf({"--net", d.net, "--sumo-port", "65536"}),
            Lines{"--sumo-port: expected an integer in [0, 65535], got '65536'"});
  EXPECT_EQ(problemsOf({"--net", d.net, "--sumo-port", "-1"}),
            Lines{"--sumo-port: expected an integer in [0, 65535], got '-1'"});
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--sumo-port", "1"}).config.sumo_port, 1);
  // 0 is the embedded SUMO, what a resolved config of an embedded run says.
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--sumo-port", "0"}).config.sumo_port, 0);
}

TEST(RunConfigTest, RemoteSumoNeedsNoNet) {
  const RunConfig c = parseRunCommandLine({"--sumo-port", "8813"}).config;
  EXPECT_EQ(c.sumo_port, 8813);
  EXPECT_EQ(c.net, "");
  EXPECT_TRUE(c.routes.empty());
  // With --gui the port is sumo-gui's, so a net is needed again: the shipped one by default.
  EXPECT_EQ(parseRunCommandLine({"--sumo-port", "8813", "--gui"}).config.net, defaultNet());
}

TEST(RunConfigTest, UnknownController) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(problemsOf({"--net", d.net, "--controller", "xp-marl"}),
            Lines{"--controller: unknown controller 'xp-marl' (known: rule, m1, m2, m3, m4, m5)"});
}

TEST(RunConfigTest, ModelControllersNeedAPolicyAndTheRulesNone) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(problemsOf({"--net", d.net, "--controller", "m1", "--models-dir", d.dir}),
            Lines{"--controller m1: no trained policy '" + d.dir +
                  "/m1.pt'; give --policy FILE (or --policy random for untrained networks)"});
  EXPECT_EQ(problemsOf({"--net", d.net, "--models-dir", "/nonexistent"}),
            Lines{"--controller m1: no trained policy '/nonexistent/m1.pt'; give --policy FILE (or --policy random for "
                  "untrained networks)"});
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--controller", "m2"}).config.policy, defaultModelsDir() + "/m2.pt");
  EXPECT_EQ(problemsOf({"--net", d.net, "--controller", "rule", "--policy", "random"}),
            Lines{"--policy: the rule-based controller uses no policy"});
  EXPECT_EQ(problemsOf({"--net", d.net, "--controller", "m2", "--policy", "/nonexistent.pt"}),
            Lines{"--policy '/nonexistent.pt': No such file or directory"});
  EXPECT_TRUE(problemsOf({"--net", d.net, "--controller", "m4", "--policy", "random"}).empty());
}

TEST(RunConfigTest, TimeToTeleportIsPositiveOrNever) {
  const NetDir d = netWithDefaultRoutes();
  for (const std::string bad : {"0", "abc", "-2", "nan", "inf"})
    EXPECT_EQ(problemsOf({"--net", d.net, "--time-to-teleport", bad}),
              Lines{"--time-to-teleport: expected seconds > 0, or -1 for never, got '" + bad + "'"});
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--time-to-teleport", "-1"}).config.time_to_teleport, -1);
  EXPECT_TRUE(problemsOf({"--net", d.net, "--time-to-teleport", "30"}).empty());
}

TEST(RunConfigTest, RemoteServerRefusesOutputsItCannotMake) {
  EXPECT_EQ(problemsOf({"--sumo-port", "9999", "--fcd-output", "/tmp/x.xml"}),
            Lines{"--fcd-output: not available with --sumo-port (start the server with --fcd-output)"});
}

// The execution order among several TraCI clients: only for a server we connect to, an integer >= 0.
TEST(RunConfigTest, SumoOrderOnlyWithAServer) {
  const NetDir d = netWithDefaultRoutes();
  EXPECT_EQ(parseRunCommandLine({"--sumo-port", "9999", "--sumo-order", "2"}).config.sumo_order, 2);
  EXPECT_EQ(parseRunCommandLine({"--net", d.net}).config.sumo_order, 0);
  EXPECT_EQ(problemsOf({"--net", d.net, "--sumo-order", "1"}),
            Lines{"--sumo-order: only with --sumo-port (a server that other TraCI clients share)"});
  for (const std::string bad : {"-1", "x", "1.5"})
    EXPECT_EQ(problemsOf({"--sumo-port", "9999", "--sumo-order", bad}).size(), 1u) << bad;
}

TEST(RunConfigTest, EmptyCavTypeRejected) {
  const NetDir d = netWithDefaultRoutes();
  // CLI11 refuses the empty value itself, in one line.
  EXPECT_EQ(problemsOf({"--net", d.net, "--cav-type="}), Lines{"--cav-type: 1 required TYPE missing"});
}

// A scenario's vehicle type applies unless --cav-type is given, also when the given one is cpm_lab.
TEST(RunConfigTest, ExplicitCavTypeOverridesTheScenarios) {
  const std::string dir = testDir();
  const std::string net = XPMARL_SOURCE_DIR "/sumo_net/";
  const std::string scenario = writeFile(dir + "/typed.json", R"({"name": "typed", "net": ")" + net +
                                                                   R"(cpm.net.xml", "routes": [")" + net +
                                                                   R"(cpm_intersection.rou.xml"], "agents": 2,
    "episode_steps": 50, "spawn": "first_half", "rules": "training", "vehicle_type": "other"})");
  RunConfig given = parseRunCommandLine({"--scenario", scenario, "--cav-type", "cpm_lab"}).config;
  EXPECT_EQ(resolveScenario(given).vehicle_type, "cpm_lab");
  EXPECT_EQ(given.cav_type, "cpm_lab");
  RunConfig not_given = parseRunCommandLine({"--scenario", scenario}).config;
  EXPECT_EQ(resolveScenario(not_given).vehicle_type, "other");
  EXPECT_EQ(not_given.cav_type, "other");  // the resolved config says what ran
  RunConfig generic = parseRunCommandLine({}).config;
  EXPECT_EQ(resolveScenario(generic).vehicle_type, "cpm_lab");
}

TEST(RunConfigTest, NetFileProblems) {
  const std::string dir = testDir();
  const std::string routes = writeFile(dir + "/r.rou.xml", "<routes/>\n");
  const std::string missing = dir + "/missing.net.xml";
  EXPECT_EQ(problemsOf({"--net", missing, "--routes", routes}),
            Lines{"--net '" + missing + "': No such file or directory"});
  const std::string empty = writeFile(dir + "/empty.net.xml", "");
  EXPECT_EQ(problemsOf({"--net", empty, "--routes", routes}), Lines{"--net '" + empty + "': the file is empty"});
  const std::string sub = dir + "/sub";
  fs::create_directories(sub);
  EXPECT_EQ(problemsOf({"--net", sub, "--routes", routes}), Lines{"--net '" + sub + "': not a regular file"});
  // Route and additional files get the same checks.
  EXPECT_EQ(problemsOf({"--net", writeFile(dir + "/ok.net.xml", "x"), "--routes", empty, "--additional", sub}),
            (Lines{"--routes '" + empty + "': the file is empty", "--additional '" + sub + "': not a regular file"}));
}

TEST(RunConfigTest, UnreadableNetFile) {
  if (geteuid() == 0) GTEST_SKIP() << "root can read files without read permission";
  const std::string dir = testDir();
  const std::string routes = writeFile(dir + "/r.rou.xml", "<routes/>\n");
  const std::string net = writeFile(dir + "/locked.net.xml", "<net/>\n");
  ASSERT_EQ(chmod(net.c_str(), 0), 0);
  EXPECT_EQ(problemsOf({"--net", net, "--routes", routes}), Lines{"--net '" + net + "': not readable"});
  chmod(net.c_str(), 0644);
}

TEST(RunConfigTest, OutputPathProblems) {
  const NetDir d = netWithDefaultRoutes();
  const std::string nowhere = d.dir + "/no-such-dir/fcd.xml";
  EXPECT_EQ(problemsOf({"--net", d.net, "--fcd-output", nowhere}),
            Lines{"--fcd-output '" + nowhere + "': directory '" + d.dir + "/no-such-dir' does not exist"});
  EXPECT_EQ(problemsOf({"--net", d.net, "--metrics-output", d.dir}),
            Lines{"--metrics-output '" + d.dir + "': is a directory"});
  const std::string log = d.dir + "/nope/sumo.log";
  EXPECT_EQ(problemsOf({"--net", d.net, "--sumo-log", log}),
            Lines{"--sumo-log '" + log + "': directory '" + d.dir + "/nope' does not exist"});
  // An existing file in a writable directory is fine (it will be replaced).
  const std::string existing = writeFile(d.dir + "/old.json", "{}");
  EXPECT_EQ(parseRunCommandLine({"--net", d.net, "--metrics-output", existing}).config.metrics_output, existing);
}

TEST(RunConfigTest, SeveralProblemsReportedTogether) {
  const std::string dir = testDir();
  const std::string missing = dir + "/missing.net.xml";
  // The command line itself stops at its first problem ...
  EXPECT_EQ(problemsOf({"--agents", "0", "--bogus", "--steps", "x", "--sumo-port", "-3"}),
            Lines{"--agents: expected an integer >= 1, got '0'"});
  // ... the files and combinations are all reported.
  const Lines problems = problemsOf({"--net", missing, "--fcd-output", dir + "/a/b.xml", "--controller", "rule",
                                     "--policy", "random", "--sumo-log", dir + "/c/d.log"});
  EXPECT_EQ(problems, (Lines{"--policy: the rule-based controller uses no policy",
                             "--net '" + missing + "': No such file or directory",
                             "--routes is required for this network (SUMO route files)",
                             "--fcd-output '" + dir + "/a/b.xml': directory '" + dir + "/a' does not exist",
                             "--sumo-log '" + dir + "/c/d.log': directory '" + dir + "/c' does not exist"}));
  // The exception's message holds every problem, one per line.
  try {
    parseRunCommandLine({"--net", missing, "--fcd-output", dir + "/a/b.xml"});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems.size(), 3u);
    std::string joined = e.problems[0];
    for (std::size_t i = 1; i < e.problems.size(); ++i) joined += "\n" + e.problems[i];
    EXPECT_EQ(std::string(e.what()), joined);
  }
  // A ConfigError is an xpmarl::Error, from the command line as from the checks.
  EXPECT_THROW(parseRunCommandLine({"--agents", "0"}), Error);
  EXPECT_THROW(parseRunCommandLine({"--net", missing}), Error);
}

TEST(RunConfigTest, ConfigFileSetsValues) {
  const NetDir d = netWithDefaultRoutes();
  const std::string r2 = writeFile(d.dir + "/b.rou.xml", "<routes/>\n");
  nlohmann::json j{{"net", d.net},
                   {"routes", {d.routes, r2}},
                   {"agents", 7},
                   {"steps", 30},
                   {"seed", 5},
                   {"background", 2},
                   {"fcd_output", d.dir + "/fcd.xml"},
                   {"metrics-output", d.dir + "/m.json"},
                   {"gui", true},
                   {"sumo_port", 1234},
                   {"vmas_drag", false},
                   {"cav_type", "t"},
                   {"quiet", true}};
  const std::string file = writeFile(d.dir + "/run.json", j.dump());
  const RunConfig c = parseRunCommandLine({"--config", file}).config;
  EXPECT_EQ(c.net, d.net);
  EXPECT_EQ(c.routes, (Lines{d.routes, r2}));
  EXPECT_EQ(c.agents, 7);
  EXPECT_EQ(c.steps, 30);
  EXPECT_EQ(c.seed, 5u);
  EXPECT_EQ(c.background, 2);
  EXPECT_EQ(c.fcd_output, d.dir + "/fcd.xml");
  EXPECT_EQ(c.metrics_output, d.dir + "/m.json");
  EXPECT_TRUE(c.gui);
  EXPECT_EQ(c.sumo_port, 1234);
  EXPECT_FALSE(c.vmas_drag);
  EXPECT_EQ(c.cav_type, "t");
  EXPECT_FALSE(c.progress);
  // "vmas_drag" as a string and false flags are accepted too.
  const std::string file2 =
      writeFile(d.dir + "/run2.json", R"({"net": ")" + d.net + R"(", "vmas_drag": "off", "gui": false, "quiet": false})");
  const RunConfig c2 = parseRunCommandLine({"--config=" + file2}).config;
  EXPECT_FALSE(c2.vmas_drag);
  EXPECT_FALSE(c2.gui);
  EXPECT_TRUE(c2.progress);
}

TEST(RunConfigTest, CommandLineOverridesConfigFile) {
  const NetDir d = netWithDefaultRoutes();
  const std::string file =
      writeFile(d.dir + "/run.json", R"({"net": ")" + d.net + R"(", "agents": 7, "steps": 30, "seed": 5})");
  // The command line wins whether it comes before or after --config.
  const RunConfig a = parseRunCommandLine({"--config", file, "--agents", "9"}).config;
  EXPECT_EQ(a.agents, 9);
  EXPECT_EQ(a.steps, 30);
  EXPECT_EQ(a.seed, 5u);
  const RunConfig b = parseRunCommandLine({"--steps=2", "--config", file}).config;
  EXPECT_EQ(b.agents, 7);
  EXPECT_EQ(b.steps, 2);
}

TEST(RunConfigTest, ConfigFileProblems) {
  const NetDir d = netWithDefaultRoutes();
  const std::string malformed = writeFile(d.dir + "/bad.json", "{ \"agents\": ");
  const Lines p1 = problemsOf({"--net", d.net, "--config", malformed});
  ASSERT_EQ(p1.size(), 1u);
  EXPECT_EQ(p1[0].rfind("--config '" + malformed + "': not valid JSON (", 0), 0u) << p1[0];

  const std::string array = writeFile(d.dir + "/array.json", "[1, 2]");
  EXPECT_EQ(problemsOf({"--net", d.net, "--config", array}),
            Lines{"--config '" + array + "': expected a JSON object of settings"});

  const std::string unknown = writeFile(d.dir + "/unknown.json", R"({"agentz": 3, "config": "x.json"})");
  EXPECT_EQ(problemsOf({"--net", d.net, "--config", unknown}),
            (Lines{"--config '" + unknown + "': unknown setting 'agentz'",
                   "--config '" + unknown + "': unknown setting 'config'"}));

  const std::string types =
      writeFile(d.dir + "/types.json", R"({"agents": 1.5, "gui": "yes", "routes": [1], "steps": {"n": 1}})");
  EXPECT_EQ(problemsOf({"--net", d.net, "--config", types}),
            (Lines{"--config '" + types + "': --agents: expected an integer >= 1, got '1.5'",
                   "--config '" + types + "': setting 'gui' has the wrong type",
                   "--config '" + types + "': setting 'routes' has the wrong type",
                   "--config '" + types + "': setting 'steps' has the wrong type"}));

  const std::string values = writeFile(d.dir + "/values.json", R"({"agents": "many", "background": -2})");
  EXPECT_EQ(problemsOf({"--net", d.net, "--config", values}),
            (Lines{"--config '" + values + "': --agents: expected an integer >= 1, got 'many'",
                   "--config '" + values + "': --background: expected an integer >= 0, got '-2'"}));

  const std::string missing = d.dir + "/missing.json";
  EXPECT_EQ(problemsOf({"--net", d.net, "--config", missing}),
            Lines{"--config: '" + missing + "': No such file or directory"});
}

TEST(RunConfigTest, HelpSkipsValidation) {
  for (const char* h : {"--help", "-h"}) {
    const RunCommandLine p = parseRunCommandLine({"--agents", "abc", h, "--bogus"});
    EXPECT_TRUE(p.help) << h;
  }
  const std::string text = parseRunCommandLine({"--help"}).help_text;
  for (const char* opt : {"--net FILE", "--routes FILES", "--additional FILES", "--agents N", "--steps N", "--seed N",
                          "--controller NAME", "--policy FILE|random", "--models-dir DIR", "--sequential",
                          "--sample-actions", "--stale-respawn-observation", "--noise-reference-layout",
                          "--obs-output FILE", "--events-output FILE", "--background N", "--fcd-output FILE",
                          "--metrics-output FILE", "--sumo-log FILE", "--gui", "--realtime", "--screenshot-dir DIR",
                          "--screenshot-every N", "--sumo-port PORT", "--sumo-host HOST", "--sumo-order K",
                          "--vmas-drag on|off", "--cav-type TYPE", "--time-to-teleport S", "--quiet", "--config FILE",
                          "--help"})
    EXPECT_NE(text.find(opt), std::string::npos) << opt;
  EXPECT_NE(text.find("Usage: xpmarl-sumo [OPTIONS]"), std::string::npos) << text;
}

TEST(RunConfigTest, ToJsonHoldsTheMainFields) {
  const NetDir d = netWithDefaultRoutes();
  const RunConfig c = parseRunCommandLine({"--net", d.net, "--agents", "4", "--steps", "99", "--seed", "17",
                                        "--background", "3", "--fcd-output", d.dir + "/f.xml", "--gui", "--sumo-port", "4321",
                                        "--vmas-drag", "off"})
                          .config;
  const nlohmann::json j = toJson(c);
  EXPECT_EQ(j.at("net"), d.net);
  EXPECT_EQ(j.at("routes"), nlohmann::json::array({d.routes}));
  EXPECT_EQ(j.at("additional"), nlohmann::json::array());
  EXPECT_EQ(j.at("agents"), 4);
  EXPECT_EQ(j.at("steps"), 99);
  EXPECT_EQ(j.at("seed"), 17);
  EXPECT_EQ(j.at("controller"), "m1");
  EXPECT_EQ(j.at("policy"), defaultModelsDir() + "/m1.pt");
  EXPECT_EQ(j.at("background"), 3);
  EXPECT_EQ(j.at("fcd_output"), d.dir + "/f.xml");
  EXPECT_EQ(j.at("metrics_output"), "");
  EXPECT_EQ(j.at("sumo_log"), "");
  EXPECT_EQ(j.at("gui"), true);
  EXPECT_EQ(j.at("sumo_port"), 4321);
  EXPECT_EQ(j.at("sumo_host"), "127.0.0.1");
  EXPECT_EQ(j.at("vmas_drag"), false);
  EXPECT_EQ(j.at("cav_type"), "");
}

TEST(RunConfigTest, ToJsonReadsBackAsConfigFile) {
  const NetDir d = netWithDefaultRoutes();
  const RunConfig c = parseRunCommandLine({"--net", d.net, "--agents", "4", "--steps", "99", "--seed", "17",
                                        "--background", "3", "--fcd-output", d.dir + "/f.xml", "--gui", "--sumo-port", "4321",
                                        "--sumo-host", "h", "--vmas-drag", "off", "--gui", "--cav-type", "k"})
                          .config;
  const std::string file = writeFile(d.dir + "/resolved.json", toJson(c).dump(2));
  const RunConfig back = parseRunCommandLine({"--config", file}).config;
  EXPECT_EQ(toJson(back), toJson(c));
  EXPECT_EQ(back.net, c.net);
  EXPECT_EQ(back.routes, c.routes);
  EXPECT_EQ(back.agents, 4);
  EXPECT_EQ(back.steps, 99);
  EXPECT_EQ(back.seed, 17u);
  EXPECT_EQ(back.background, 3);
  EXPECT_EQ(back.sumo_port, 4321);
  EXPECT_TRUE(back.gui);
  EXPECT_FALSE(back.vmas_drag);
  EXPECT_FALSE(toJson(c).contains("rule_lookahead")) << "the baseline's look-ahead is not written";
  const RunConfig rule =
      parseRunCommandLine({"--net", d.net, "--controller", "rule", "--rule-lookahead", "0.18", "--cav-type", "k"}).config;
  const std::string rule_file = writeFile(d.dir + "/rule.json", toJson(rule).dump(2));
  EXPECT_EQ(parseRunCommandLine({"--config", rule_file}).config.rule_lookahead, 0.18);
}

}  // namespace
}  // namespace xpmarl
