// The xpmarl-sumo program's exit codes, error lines for bad input and warnings for requests it cannot meet.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kProgram = std::string(XPMARL_BINARY_DIR) + "/xpmarl-sumo";
const std::string kPrefix = "xpmarl-sumo: error: ";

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

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct ProgramRun {
  int exit_code = -1;  // -1 if the program did not exit normally (e.g. a signal)
  std::string out, err;
  std::vector<std::string> err_lines;
};

ProgramRun run(const std::string& dir, const std::vector<std::string>& args) {
  std::string cmd = quoted(kProgram);
  for (const auto& a : args) cmd += " " + quoted(a);
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  cmd += " >" + quoted(out) + " 2>" + quoted(err) + " </dev/null";
  const int status = std::system(cmd.c_str());
  ProgramRun r;
  // The shell reports a child killed by a signal as 128 + signal: that is not our 2.
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = readFile(out);
  r.err = readFile(err);
  r.err_lines = linesOf(r.err);
  return r;
}

std::vector<std::string> nonEmpty(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const auto& l : lines)
    if (!l.empty()) out.push_back(l);
  return out;
}

TEST(XpmarlSumoCliTest, ProgramIsBuilt) { ASSERT_TRUE(fs::is_regular_file(kProgram)) << kProgram; }

TEST(XpmarlSumoCliTest, HelpListsTheOptions) {
  const ProgramRun r = run(testDir(), {"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("Usage: xpmarl-sumo [OPTIONS]"), std::string::npos) << r.out;
  for (const char* opt : {"--net", "--agents", "--fcd-output", "--metrics-output", "--events-output",
                          "--time-to-teleport", "--gui", "--sumo-port", "--config"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(XpmarlSumoCliTest, HelpWinsOverBadOptions) {
  const ProgramRun r = run(testDir(), {"--agents", "abc", "--bogus", "--help", "--net"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("Usage: xpmarl-sumo"), std::string::npos);
}

TEST(XpmarlSumoCliTest, UnknownOptionPrintsExactlyTheProblem) {
  const std::string dir = testDir();
  const std::string net = writeFile(dir + "/a.net.xml", "<net/>\n");
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  const ProgramRun r = run(dir, {"--net", net, "--routes", routes, "--bogus", "--frobnicate=2"});
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_EQ(r.err_lines[0].rfind(kPrefix + "The following arguments were not expected: ", 0), 0u) << r.err;
  EXPECT_NE(r.err_lines[0].find("--bogus"), std::string::npos) << r.err;
  EXPECT_NE(r.err_lines[0].find("--frobnicate=2"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(XpmarlSumoCliTest, ZeroSlotsNeedsAModelWithSlots) {
  const std::string dir = testDir();
  for (const char* controller : {"rule", "m2"}) {
    const ProgramRun r = run(dir, {"--scenario", "cpm_intersection", "--controller", controller, "--zero-slots"});
    EXPECT_EQ(r.exit_code, 2) << controller;
    ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
    EXPECT_EQ(r.err_lines[0], kPrefix + "--zero-slots: " + controller + " has no action slots (m1, m3, m4, m5 have)")
        << r.err;
  }
}

TEST(XpmarlSumoCliTest, RuleLookAheadIsTheRulesAndPositive) {
  const std::string dir = testDir();
  ProgramRun r = run(dir, {"--scenario", "cpm_intersection", "--controller", "m2", "--rule-lookahead", "0.2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, std::vector<std::string>{kPrefix + "--rule-lookahead: only the rule-based controller has a "
                                                            "look-ahead (--controller rule)"})
      << r.err;
  r = run(dir, {"--scenario", "cpm_intersection", "--controller", "rule", "--rule-lookahead", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, std::vector<std::string>{kPrefix + "--rule-lookahead: expected a number > 0, got '0'"}) << r.err;
}

TEST(XpmarlSumoCliTest, ABadValueIsOneLineAndTheFileChecksAllReported) {
  const std::string dir = testDir();
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  // A value the option refuses stops the command line at once, as one line.
  const ProgramRun r = run(dir, {"--agents", "abc", "--steps", "-1", "--net", "/nonexistent", "--routes", routes});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, std::vector<std::string>{kPrefix + "--agents: expected an integer >= 1, got 'abc'"});
  const ProgramRun range = run(dir, {"--sumo-port", "70000"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_EQ(range.err_lines,
            std::vector<std::string>{kPrefix + "--sumo-port: expected an integer in [0, 65535], got '70000'"});
  // The files and combinations are checked together: every problem, one line each.
  const ProgramRun r3 = run(dir, {"--net", "/nonexistent", "--metrics-output", dir + "/no/m.json"});
  EXPECT_EQ(r3.exit_code, 2);
  EXPECT_EQ(r3.err_lines,
            (std::vector<std::string>{kPrefix + "--net '/nonexistent': No such file or directory",
                                      kPrefix + "--routes is required for this network (SUMO route files)",
                                      kPrefix + "--metrics-output '" + dir + "/no/m.json': directory '" + dir +
                                          "/no' does not exist"}));
}

TEST(XpmarlSumoCliTest, EmptyNetFileNamed) {
  const std::string dir = testDir();
  const std::string net = writeFile(dir + "/empty.net.xml", "");
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  const ProgramRun r = run(dir, {"--net", net, "--routes", routes});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, std::vector<std::string>{kPrefix + "--net '" + net + "': the file is empty"});
}

TEST(XpmarlSumoCliTest, MalformedNetFileIsOneClearLine) {
  const std::string dir = testDir();
  const std::string net = writeFile(dir + "/garbage.net.xml", "garbage\n");
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  const ProgramRun r = run(dir, {"--net", net, "--routes", routes, "--steps", "5", "--agents", "1", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;  // exited normally with 2: no crash, no abort
  const std::vector<std::string> lines = nonEmpty(r.err_lines);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind(kPrefix, 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(net), std::string::npos) << lines[0];
  EXPECT_FALSE(fs::exists(dir + "/core"));
}

TEST(XpmarlSumoCliTest, UnwritableMetricsOutput) {
  const std::string dir = testDir();
  const std::string net = writeFile(dir + "/a.net.xml", "<net/>\n");
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  const std::string metrics = dir + "/missing-dir/metrics.json";
  const ProgramRun r = run(dir, {"--net", net, "--routes", routes, "--metrics-output", metrics});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, std::vector<std::string>{kPrefix + "--metrics-output '" + metrics + "': directory '" + dir +
                                                  "/missing-dir' does not exist"});
  EXPECT_FALSE(fs::exists(metrics));
}

TEST(XpmarlSumoCliTest, BadConfigFileReported) {
  const std::string dir = testDir();
  const std::string config = writeFile(dir + "/run.json", "[]");
  const ProgramRun r = run(dir, {"--config", config, "--sumo-port", "8813"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, std::vector<std::string>{kPrefix + "--config '" + config + "': expected a JSON object of settings"});
}

TEST(XpmarlSumoCliTest, ConfigFileProblemsAllReported) {
  const std::string dir = testDir();
  const std::string config = writeFile(dir + "/run.json", R"({"agents": 0, "seed": -1, "colour": "red"})");
  const ProgramRun r = run(dir, {"--config", config});
  EXPECT_EQ(r.exit_code, 2);
  const std::string where = kPrefix + "--config '" + config + "': ";
  EXPECT_EQ(r.err_lines, (std::vector<std::string>{where + "--agents: expected an integer >= 1, got '0'",
                                                   where + "unknown setting 'colour'",
                                                   where + "--seed: expected an integer in [0, 2^64), got '-1'"}));
}

}  // namespace

namespace {

// A --background request SUMO cannot meet is said, with the numbers asked and reached (issue 10 item 6); the
// run itself goes on and succeeds. The CPM map holds about a hundred vehicles.
TEST(XpmarlSumoCliTest, ABackgroundRequestBeyondWhatSumoInsertsIsAWarningWithTheNumbers) {
  const std::string dir = testDir(), metrics = dir + "/m.json";
  const ProgramRun r = run(dir, {"--net", XPMARL_SOURCE_DIR "/sumo_net/cpm.net.xml", "--controller", "rule", "--steps",
                                 "40", "--background", "100000", "--metrics-output", metrics, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("xpmarl-sumo: warning: --background 100000: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SUMO found no room to insert the rest"), std::string::npos) << r.err;
  const std::string m = readFile(metrics);
  EXPECT_NE(m.find("\"background_running_mean\""), std::string::npos) << m;
  const ProgramRun fine = run(dir, {"--net", XPMARL_SOURCE_DIR "/sumo_net/cpm.net.xml", "--controller", "rule",
                                    "--steps", "40", "--background", "3", "--quiet"});
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_EQ(fine.err.find("warning"), std::string::npos) << fine.err;
}

// --background-warmup N: the traffic runs N steps alone, so the FCD shows it from t = 0 and the first CAV at
// N x 50 ms; a negative count is one line.
TEST(XpmarlSumoCliTest, BackgroundWarmupRunsTheTrafficAloneFirst) {
  const std::string dir = testDir(), fcd = dir + "/warm.fcd.xml";
  const ProgramRun r = run(dir, {"--controller", "rule", "--steps", "20", "--agents", "3", "--background", "6",
                                 "--background-warmup", "100", "--fcd-output", fcd, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string x = readFile(fcd);
  const std::size_t first_cav = x.find("<vehicle id=\"cav");
  ASSERT_NE(first_cav, std::string::npos);
  const std::size_t step = x.rfind("<timestep time=\"", first_cav);
  ASSERT_NE(step, std::string::npos);
  EXPECT_NEAR(std::stod(x.substr(step + 16, 12)), 5.0, 1e-6) << x.substr(step, 40);
  EXPECT_NE(x.find("<timestep time=\"0.05"), std::string::npos);  // the traffic's own steps are in the FCD
  const ProgramRun bad = run(dir, {"--background-warmup", "-3"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err_lines, std::vector<std::string>{kPrefix + "--background-warmup: expected an integer >= 0, got '-3'"});
}

}  // namespace
