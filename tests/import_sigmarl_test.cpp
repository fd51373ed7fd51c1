// training/import_sigmarl.py end to end: a TorchRL state dict it converts runs in PolicySet exactly as PyTorch
// runs the original (mode actions and priority scores), and bad checkpoints are refused with exit code 2 and
// one line. The checkpoints are random (tests/data/make_sigmarl_fixture.py); skipped without Python torch.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/torch_policy.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

const std::string kPython = "/usr/bin/python3";
const std::string kImporter = std::string(XPMARL_SOURCE_DIR) + "/training/import_sigmarl.py";
const std::string kFixture = std::string(XPMARL_SOURCE_DIR) + "/tests/data/make_sigmarl_fixture.py";

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

struct ScriptRun {
  int exit_code = -1;  // -1 if the script did not exit normally
  std::string out, err;
};

class ImportSigmarl : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system((kPython + " -c 'import torch' >/dev/null 2>&1").c_str()) != 0)
      GTEST_SKIP() << kPython << " cannot import torch (apt-get install python3-torch): importer not tested";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(XPMARL_BINARY_DIR) / "test-tmp" / (std::string(info->test_suite_name()) + "." + info->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const ScriptRun fixture = python({kFixture, dir_});
    ASSERT_EQ(fixture.exit_code, 0) << fixture.err;
  }

  ScriptRun python(const std::vector<std::string>& args) const {
    std::string cmd = kPython;
    for (const auto& a : args) cmd += " " + quoted(a);
    const std::string out = dir_ + "/stdout.txt", err = dir_ + "/stderr.txt";
    const int status = std::system((cmd + " >" + quoted(out) + " 2>" + quoted(err) + " </dev/null").c_str());
    ScriptRun r;
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = readFile(out);
    r.err = readFile(err);
    return r;
  }

  ScriptRun import(std::vector<std::string> args) const {
    args.insert(args.begin(), kImporter);
    return python(args);
  }

  // The importer must refuse: exit code 2, one error line with all of `needles`, no output file.
  void expectRefused(const std::vector<std::string>& args, const std::vector<std::string>& needles) const {
    const std::string out = dir_ + "/refused.pt";
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--out", out});
    const ScriptRun r = import(all);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::vector<std::string> lines = nonEmptyLines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("import_sigmarl: error: ", 0), 0u) << lines[0];
    for (const auto& n : needles) EXPECT_NE(lines[0].find(n), std::string::npos) << "'" << n << "' in: " << lines[0];
    EXPECT_FALSE(fs::exists(out));
  }

  std::string dir_;
};

ObservationBatch rowsOf(const nlohmann::json& j) {
  ObservationBatch m(static_cast<long>(j.size()), static_cast<long>(j.at(0).size()));
  for (long r = 0; r < m.rows(); ++r)
    for (long c = 0; c < m.cols(); ++c) m(r, c) = j.at(r).at(c).get<double>();
  return m;
}

TEST_F(ImportSigmarl, ConvertedActorsActAsPyTorchRunsTheStateDicts) {
  const std::string policy = dir_ + "/m1.pt";
  const ScriptRun r = import({"--folder", dir_ + "/xp", "--out", policy, "--model", "m1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = nonEmptyLines(r.out);
  ASSERT_EQ(lines.size(), 1u) << r.out;
  // The highest reward as a number (12.50), not as text (9.80).
  for (const char* said : {"reward12.50_policy.pth", "reward12.50_priority_policy.pth", "36 decision inputs",
                           "priority policy yes", "reward12.50_critic.pth (critics"})
    EXPECT_NE(lines[0].find(said), std::string::npos) << "'" << said << "' in: " << lines[0];

  const nlohmann::json expected = nlohmann::json::parse(readFile(dir_ + "/expected.json"));
  PolicySet set = PolicySet::load(policy);
  EXPECT_EQ(set.shape().decision_obs, 36);
  EXPECT_TRUE(set.shape().has_priority);

  const ObservationBatch decision_obs = rowsOf(expected["decision_obs"]);
  std::vector<int> agents;
  for (int i = 0; i < decision_obs.rows(); ++i) agents.push_back(i);
  ActorDecisionPolicy decision(set, false, 1);
  decision.beginStep(static_cast<int>(agents.size()));
  const Eigen::MatrixX2d actions = decision.act(decision_obs, agents);
  for (long i = 0; i < actions.rows(); ++i)
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(actions(i, k), expected["decision_actions"][i][k].get<double>(), 1e-5) << "agent " << i;

  ActorPriorityPolicy priority(set, false, 1);
  const std::vector<double> scores = priority.scores(rowsOf(expected["priority_obs"]));
  ASSERT_EQ(scores.size(), expected["priority_scores"].size());
  for (std::size_t i = 0; i < scores.size(); ++i)
    EXPECT_NEAR(scores[i], expected["priority_scores"][i].get<double>(), 1e-5) << "agent " << i;
}

TEST_F(ImportSigmarl, RefusesForeignOrMismatchedCheckpointsInOneLine) {
  expectRefused({"--folder", dir_ + "/wrong_key"},
                {"wrong_key/reward1.00_policy.pth", "unknown key 'module.0.module.0.agent_networks.0.4.weights'"});
  expectRefused({"--folder", dir_ + "/no_policy"}, {"no_policy", "no reward<R>_policy.pth"});
  expectRefused({"--folder", dir_ + "/xp", "--model", "m2"}, {"reward12.50_policy.pth", "reads 36", "m2 needs 32"});
}

}  // namespace
}  // namespace xpmarl
