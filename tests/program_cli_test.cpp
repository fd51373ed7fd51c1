// Every program's command line answers alike (cli/cli.h): --help exits 0 with the help on stdout, even next to
// bad options; a value that is not a number, or out of range, is one line "<program>: error: ..." and exit 2
// before any work. Runs the built binaries.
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

struct ProgramRun {
  int exit_code = -1;
  std::string out, err;
  std::vector<std::string> err_lines;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// program: a binary of the build directory; args: passed through the shell as they are. The output files are
// the running test's own (CTest runs the tests of this file side by side).
ProgramRun run(const std::string& program, const std::string& args) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(XPMARL_BINARY_DIR) / "test-tmp" / "program_cli" / test->name();
  fs::create_directories(dir);
  const fs::path out = dir / (program + ".out"), err = dir / (program + ".err");
  const std::string cmd = std::string(XPMARL_BINARY_DIR) + "/" + program + " " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  ProgramRun r;
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = readFile(out);
  r.err = readFile(err);
  std::stringstream in(r.err);
  for (std::string line; std::getline(in, line);) r.err_lines.push_back(line);
  return r;
}

struct Program {
  std::string binary, usage;         // usage: the start of its usage line
  std::string not_a_number, out_of_range;  // arguments with such a value
};

const std::vector<Program>& programs() {
  static const std::vector<Program> all{
      {"xpmarl-sumo", "Usage: xpmarl-sumo", "--steps abc", "--agents 0"},
      {"xpmarl-eval", "Usage: xpmarl-eval", "--controller rule --runs x", "--controller rule --runs 2"},
      {"xpmarl-train", "Usage: xpmarl-train", "--threads x", "--workers -1"},
      {"xpmarl-bench-env", "Usage: xpmarl-bench-env", "--seconds abc", "--processes 0"},
      {"xpmarl-bench-cosim", "Usage: xpmarl-bench-cosim", "--steps 1.5", "--steps 0"},
      {"xpmarl-bench-xp", "Usage: xpmarl-bench-xp", "--seed x", "--steps -3"},
  };
  return all;
}

TEST(ProgramCli, HelpExitsZeroForEveryProgram) {
  for (const Program& p : programs()) {
    for (const std::string& args : std::vector<std::string>{"--help", "-h", p.not_a_number + " --help"}) {
      const ProgramRun r = run(p.binary, args);
      EXPECT_EQ(r.exit_code, 0) << p.binary << " " << args << ": " << r.err;
      EXPECT_EQ(r.err, "") << p.binary << " " << args;
      EXPECT_NE(r.out.find(p.usage), std::string::npos) << p.binary << " " << args << ":\n" << r.out;
    }
  }
}

TEST(ProgramCli, TrainWorkerIsASubcommandWithItsOwnHelp) {
  const ProgramRun help = run("xpmarl-train", "worker --help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(help.out.find("Usage: xpmarl-train worker"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--learner"), std::string::npos) << help.out;
  // The help of the program (not of the worker) when --help comes first, with bad values beside it.
  const ProgramRun top = run("xpmarl-train", "--threads x --help");
  EXPECT_EQ(top.exit_code, 0) << top.err;
  EXPECT_NE(top.out.find("--stop-after"), std::string::npos) << top.out;
  for (const std::string bad : {"worker", "worker --learner nowhere", "worker --learner host:99999"}) {
    const ProgramRun r = run("xpmarl-train", bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    ASSERT_EQ(r.err_lines.size(), 1u) << bad << ": " << r.err;
    EXPECT_EQ(r.err_lines[0].rfind("xpmarl-train: error: ", 0), 0u) << r.err;
  }
}

TEST(ProgramCli, TrainRefusesATeacherThatNothingInTheRunUses) {
  const fs::path dir = fs::path(XPMARL_BINARY_DIR) / "test-tmp" / "program_cli" / "teacher_unused";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path config = dir / "teacher_only.json";
  std::ofstream(config) << R"({"model": "m2", "teacher": {"lookahead": 0.18}})";
  const ProgramRun r = run("xpmarl-train", "--config " + config.string() + " --out " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_EQ(r.err_lines.size(), 1u) << r.err;
  EXPECT_EQ(r.err_lines[0], "xpmarl-train: error: " + config.string() +
                                ": 'teacher' is set, but without 'teacher_guidance' no training run uses it (it is "
                                "xpmarl-imitate's teacher): add 'teacher_guidance' or leave it out");
  EXPECT_FALSE(fs::exists(dir / "run")) << "refused before the run folder is made";
}

TEST(ProgramCli, NotANumberIsOneLineAndExitTwo) {
  for (const Program& p : programs()) {
    const ProgramRun r = run(p.binary, p.not_a_number);
    EXPECT_EQ(r.exit_code, 2) << p.binary << " " << p.not_a_number << ": " << r.err;
    ASSERT_EQ(r.err_lines.size(), 1u) << p.binary << " " << p.not_a_number << ":\n" << r.err;
    EXPECT_EQ(r.err_lines[0].rfind(p.binary + ": error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err_lines[0].find("expected"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << p.binary;
  }
}

TEST(ProgramCli, OutOfRangeIsOneLineAndExitTwo) {
  for (const Program& p : programs()) {
    const ProgramRun r = run(p.binary, p.out_of_range);
    EXPECT_EQ(r.exit_code, 2) << p.binary << " " << p.out_of_range << ": " << r.err;
    ASSERT_EQ(r.err_lines.size(), 1u) << p.binary << " " << p.out_of_range << ":\n" << r.err;
    EXPECT_EQ(r.err_lines[0].rfind(p.binary + ": error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "") << p.binary;
  }
}

TEST(ProgramCli, UnknownOptionIsOneLineAndExitTwo) {
  for (const Program& p : programs()) {
    const ProgramRun r = run(p.binary, "--no-such-option");
    EXPECT_EQ(r.exit_code, 2) << p.binary;
    ASSERT_EQ(r.err_lines.size(), 1u) << p.binary << ":\n" << r.err;
    EXPECT_NE(r.err_lines[0].find("--no-such-option"), std::string::npos) << r.err;
  }
}

// The JSON results option is called --metrics-output everywhere.
TEST(ProgramCli, JsonResultsAreMetricsOutputEverywhere) {
  for (const std::string program : {"xpmarl-sumo", "xpmarl-eval", "xpmarl-bench-env", "xpmarl-bench-cosim",
                                    "xpmarl-bench-xp"}) {
    const ProgramRun r = run(program, "--help");
    EXPECT_NE(r.out.find("--metrics-output"), std::string::npos) << program;
    EXPECT_EQ(r.out.find("--json"), std::string::npos) << program;
  }
}

}  // namespace
