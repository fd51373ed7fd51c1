// The xpmarl-sumo program's exit codes and error lines for bad input (no SUMO network needed).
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
  EXPECT_EQ(r.out.rfind("usage: xpmarl-sumo", 0), 0u);
  for (const char* opt : {"--net", "--agents", "--fcd-output", "--metrics-output", "--gui", "--sumo-port", "--config"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(XpmarlSumoCliTest, NoArgumentsNeedsANet) {
  const ProgramRun r = run(testDir(), {});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err_lines, (std::vector<std::string>{kPrefix + "--net is required (a SUMO .net.xml file)",
                                                   kPrefix + "--routes is required for this network (SUMO route files)"}));
}

TEST(XpmarlSumoCliTest, UnknownOptionPrintsExactlyTheProblem) {
  const std::string dir = testDir();
  const std::string net = writeFile(dir + "/a.net.xml", "<net/>\n");
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  const ProgramRun r = run(dir, {"--net", net, "--routes", routes, "--bogus", "--frobnicate=2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, kPrefix + "unknown option '--bogus' (see --help)\n" + kPrefix +
                       "unknown option '--frobnicate' (see --help)\n");
  EXPECT_EQ(r.out, "");
}

TEST(XpmarlSumoCliTest, SeveralBadValuesAllReported) {
  const std::string dir = testDir();
  const std::string routes = writeFile(dir + "/a.rou.xml", "<routes/>\n");
  const ProgramRun r = run(dir, {"--agents", "abc", "--steps", "-1", "--net", "/nonexistent", "--routes", routes});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err_lines, (std::vector<std::string>{kPrefix + "--agents 'abc': expected an integer > 0",
                                                   kPrefix + "--steps '-1': expected an integer > 0",
                                                   kPrefix + "--net '/nonexistent': No such file or directory"}));
  // Without --routes the missing route file is a fourth problem.
  const ProgramRun r4 = run(dir, {"--agents", "abc", "--steps", "-1", "--net", "/nonexistent"});
  EXPECT_EQ(r4.exit_code, 2);
  ASSERT_EQ(r4.err_lines.size(), 4u) << r4.err;
  EXPECT_EQ(r4.err_lines[3], kPrefix + "--routes is required for this network (SUMO route files)");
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

}  // namespace
