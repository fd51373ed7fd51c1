// A mixed training run end to end (issue 16): the CPM intersection, cpm_full with SUMO-driven vehicles and a
// generated grid (a pool made at the start of the run) with SUMO-driven vehicles, drawn per fragment. One
// iteration collects fragments of several members; agent-vehicle endings reach train.csv; two worker processes
// give the run of in-process collection; a resumed run reuses its pool and ends with the same weights.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "train_program.h"

namespace {

using xpmarl::test::kTrain;
using xpmarl::test::readFile;
using xpmarl::test::runTrain;

namespace fs = std::filesystem;

// Rows of train.csv without the 4 timing columns; the header goes to *header.
std::vector<std::vector<std::string>> rows(const fs::path& csv, std::vector<std::string>* header) {
  std::vector<std::vector<std::string>> out = xpmarl::test::learningCells(csv);
  *header = out.front();
  out.erase(out.begin());
  return out;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "train.csv has no column " << name;
  return 0;
}

TEST(TrainMixture, FragmentsOfSeveralScenariosWithSumoTrafficInOneIteration) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = fs::temp_directory_path() / ("xpmarl_mixture_test_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const fs::path cfg = base / "mix.json";
  std::ofstream(cfg) << R"({"model": "m1", "seed": 3, "frames_per_iteration": 512, "fragment_steps": 64,
    "torch_threads": 1, "checkpoint_every": 1,
    "scenarios": [{"scenario": "cpm_intersection", "weight": 1},
                  {"scenario": "cpm_full", "weight": 1, "agents": 4, "episode_steps": 128, "background": [5, 10]}],
    "pools": [{"type": "grid", "count": 1, "seed": 900001, "weight": 1, "agents": 4, "background": [2, 4]}],
    "ppo": {"iterations": 3, "epochs": 1, "minibatch": 256}})";
  const fs::path local = base / "local", workers = base / "workers", resumed = base / "resumed";
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + local.string(), base / "local.log"), 0)
      << readFile(base / "local.log");
  ASSERT_EQ(runTrain("--workers 2 --config " + cfg.string() + " --out " + workers.string(), base / "workers.log"), 0)
      << readFile(base / "workers.log");
  ASSERT_EQ(runTrain("--workers 0 --stop-after 1 --config " + cfg.string() + " --out " + resumed.string(),
                base / "resumed1.log"),
            0)
      << readFile(base / "resumed1.log");
  ASSERT_EQ(runTrain("--workers 0 --resume " + resumed.string(), base / "resumed2.log"), 0) << readFile(base / "resumed2.log");

  // The pool was made once per run, in the run folder, and the folder's config lists it as a member.
  const nlohmann::json resolved = nlohmann::json::parse(readFile(local / "config.json"));
  ASSERT_EQ(resolved.at("scenarios").size(), 3u);
  EXPECT_FALSE(resolved.contains("pools"));
  EXPECT_TRUE(fs::exists(local / "pools" / "grid_s900001" / "grid.json"));
  EXPECT_TRUE(fs::exists(local / "pools" / "pools.json"));
  EXPECT_EQ(readFile(base / "resumed2.log").find("generating training network"), std::string::npos)
      << "a resumed run must reuse its pool";

  std::vector<std::string> header;
  const auto lr = rows(local / "train.csv", &header);
  ASSERT_EQ(lr.size(), 3u);
  const int per_scenario = column(header, "fragments_per_scenario");
  const int av = column(header, "agent_vehicle_endings");
  const int background = column(header, "background_vehicles");
  bool mixed_iteration = false;
  double av_endings = 0;
  for (const auto& r : lr) {
    int members = 0, cpm = 0, grid = 0;
    std::stringstream ss(r[per_scenario]);
    int k = 0;
    for (std::string c; std::getline(ss, c, ';'); ++k) {
      const int n = std::stoi(c);
      members += n > 0;
      if (k == 0) cpm = n;
      if (k == 2) grid = n;
    }
    mixed_iteration |= members >= 2 && cpm > 0 && grid > 0;
    av_endings += std::stod(r[av]);
    EXPECT_GT(std::stod(r[background]), 0.0);
  }
  // The rollout diagnostics of an M1 run: both actors' scales, the priority scores' spread, rank changes.
  for (const auto& r : lr) {
    EXPECT_GT(std::stod(r[column(header, "decision_scale")]), 0.0);
    EXPECT_GT(std::stod(r[column(header, "priority_scale")]), 0.0);
    const double spread = std::stod(r[column(header, "priority_score_spread")]);
    EXPECT_TRUE(spread > 0.0 && spread < 1.0) << spread;
    const double changes = std::stod(r[column(header, "rank_changes")]);
    EXPECT_TRUE(changes >= 0.0 && changes <= 1.0) << changes;
    // Fresh networks sample speeds around 0 (tanh of N(0, 1)): about 48 % of them below 0.05 m/s.
    const double stops = std::stod(r[column(header, "stop_share")]);
    EXPECT_TRUE(stops > 0.3 && stops < 0.65) << stops;
  }
  EXPECT_TRUE(mixed_iteration) << "no iteration with fragments of the CPM intersection and the generated grid";
  EXPECT_GT(av_endings, 0.0) << "no episode ended by a SUMO-driven vehicle: the traffic is not in the fragments";

  // Where fragments are collected does not matter, nor does a resume.
  std::vector<std::string> hw, hr;
  EXPECT_EQ(rows(workers / "train.csv", &hw), lr);
  EXPECT_EQ(rows(resumed / "train.csv", &hr), lr);
  const std::string w = readFile(local / "final_policy.pt");
  ASSERT_FALSE(w.empty());
  EXPECT_TRUE(readFile(workers / "final_policy.pt") == w) << "workers changed the weights";
  EXPECT_TRUE(readFile(resumed / "final_policy.pt") == w) << "the resumed run's weights differ";
  if (!HasFailure()) fs::remove_all(base);
}

}  // namespace
