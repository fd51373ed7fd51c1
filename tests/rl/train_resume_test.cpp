// xpmarl-train end to end on a tiny config (4 iterations of 256 env-steps, 2 epochs): an uninterrupted run
// and a run stopped after 2 iterations and resumed (in its folder, and from what training/keep_run.sh kept of
// it) end with bit-identical weights and the same log; bad
// configs are rejected naming the file and key. Runs the built binary (one SUMO per process).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rl/blas_core.h"
#include "train_program.h"

namespace {

using xpmarl::test::kTrain;
using xpmarl::test::learningColumns;
using xpmarl::test::readFile;
using xpmarl::test::runTrain;

namespace fs = std::filesystem;


fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("xpmarl_train_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

fs::path writeConfig(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const fs::path p = dir / "config_in.json";
  std::ofstream(p) << text;
  return p;
}

TEST(TrainResume, FourIterationsEqualTwoPlusResumePlusTwo) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = freshDir("resume");
  const fs::path cfg = writeConfig(base, R"({"model": "m1", "seed": 7, "frames_per_iteration": 256,
    "fragment_steps": 128, "torch_threads": 1, "checkpoint_every": 1,
    "ppo": {"iterations": 4, "epochs": 2, "minibatch": 128}})");
  const fs::path a = base / "a", b = base / "b";
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + a.string(), base / "a.log"), 0) << readFile(base / "a.log");
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + b.string() + " --stop-after 2", base / "b1.log"), 0)
      << readFile(base / "b1.log");
  EXPECT_FALSE(fs::exists(b / "final_policy.pt"));
  ASSERT_TRUE(fs::exists(b / "last_checkpoint.json"));
  // What training/keep_run.sh keeps of a stopped run (one checkpoint, no older ones) resumes like the run.
  const fs::path k = base / "kept";
  const std::string keep = std::string(XPMARL_SOURCE_DIR) + "/training/keep_run.sh " + b.string() + " " + k.string();
  ASSERT_EQ(std::system((keep + " > " + (base / "keep.log").string() + " 2>&1").c_str()), 0) << readFile(base / "keep.log");
  int kept_checkpoints = 0;
  for (const auto& e : fs::directory_iterator(k))
    kept_checkpoints += e.path().filename().string().rfind("checkpoint_", 0) == 0 && e.path().extension() == ".pt";
  EXPECT_EQ(kept_checkpoints, 1) << "keep_run.sh keeps the last checkpoint only";
  ASSERT_EQ(runTrain("--workers 0 --resume " + b.string(), base / "b2.log"), 0) << readFile(base / "b2.log");
  ASSERT_EQ(runTrain("--workers 0 --resume " + k.string(), base / "k2.log"), 0) << readFile(base / "k2.log");
  EXPECT_EQ(readFile(a / "final_policy.pt"), readFile(k / "final_policy.pt")) << "the kept run resumed differently";
  EXPECT_EQ(learningColumns(a / "train.csv"), learningColumns(k / "train.csv"));

  const std::string wa = readFile(a / "final_policy.pt"), wb = readFile(b / "final_policy.pt");
  ASSERT_FALSE(wa.empty());
  EXPECT_TRUE(wa == wb) << "the resumed run's final weights differ";
  EXPECT_EQ(readFile(a / "best_policy.pt"), readFile(b / "best_policy.pt"));
  EXPECT_EQ(readFile(a / "best.json"), readFile(b / "best.json"));
  const auto ra = learningColumns(a / "train.csv"), rb = learningColumns(b / "train.csv");
  EXPECT_EQ(ra.size(), 5u);  // header + 4 iterations
  EXPECT_EQ(ra, rb);
  // The BLAS kernels are part of the arithmetic: recorded at the start and at the resume.
  const std::string run_json = readFile(b / "run.json");
  const std::string blas = "\"blas_core\": \"" + xpmarl::blasCoreName() + "\"";
  std::size_t first = run_json.find(blas);
  EXPECT_NE(first, std::string::npos) << run_json;
  if (first != std::string::npos) {
    EXPECT_NE(run_json.find(blas, first + 1), std::string::npos) << run_json;
  }
  // Starting over in a run directory is refused (it would mix two runs).
  EXPECT_NE(runTrain("--config " + cfg.string() + " --out " + a.string(), base / "again.log"), 0);
  EXPECT_NE(readFile(base / "again.log").find("--resume"), std::string::npos);
  if (!HasFailure()) fs::remove_all(base);
}

// The reference mode carries state from one episode to the next (the steering log across spawns, SPEC §5):
// a fragment must still be a function of (weights, seed, iteration, index) alone, so that a resume and the
// worker processes repeat the uninterrupted in-process run.
TEST(TrainResume, ReferenceModeResumesExactlyAndWorkersMatchInProcessCollection) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = freshDir("reference");
  const fs::path cfg = writeConfig(base, R"({"model": "m1", "seed": 11, "frames_per_iteration": 512,
    "fragment_steps": 128, "torch_threads": 1, "checkpoint_every": 1, "training_mode": "reference",
    "ppo": {"iterations": 4, "epochs": 2, "minibatch": 256}})");
  const fs::path a = base / "a", b = base / "b", w = base / "w";
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + a.string(), base / "a.log"), 0) << readFile(base / "a.log");
  ASSERT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + b.string() + " --stop-after 2", base / "b1.log"), 0)
      << readFile(base / "b1.log");
  ASSERT_EQ(runTrain("--workers 0 --resume " + b.string(), base / "b2.log"), 0) << readFile(base / "b2.log");
  ASSERT_EQ(runTrain("--workers 2 --config " + cfg.string() + " --out " + w.string(), base / "w.log"), 0) << readFile(base / "w.log");
  const std::string wa = readFile(a / "final_policy.pt");
  ASSERT_FALSE(wa.empty());
  EXPECT_TRUE(wa == readFile(b / "final_policy.pt")) << "the resumed run's final weights differ";
  EXPECT_TRUE(wa == readFile(w / "final_policy.pt")) << "the run with workers has other weights";
  EXPECT_EQ(learningColumns(a / "train.csv"), learningColumns(b / "train.csv"));
  EXPECT_EQ(learningColumns(a / "train.csv"), learningColumns(w / "train.csv"));
  if (!HasFailure()) fs::remove_all(base);
}

// M1 has two PPO stages; with 2 threads they update side by side (one LibTorch thread each), which must
// give the weights of the 1-thread run bit for bit.
TEST(TrainThreads, TwoStagesSideBySideEqualTheSequentialUpdate) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = freshDir("threads");
  const fs::path cfg = writeConfig(base, R"({"model": "m1", "seed": 5, "frames_per_iteration": 256,
    "fragment_steps": 128, "checkpoint_every": 100, "ppo": {"iterations": 2, "epochs": 3, "minibatch": 128}})");
  const fs::path one = base / "one", two = base / "two";
  ASSERT_EQ(runTrain("--workers 0 --threads 1 --config " + cfg.string() + " --out " + one.string(), base / "one.log"), 0)
      << readFile(base / "one.log");
  ASSERT_EQ(runTrain("--workers 0 --threads 2 --config " + cfg.string() + " --out " + two.string(), base / "two.log"), 0)
      << readFile(base / "two.log");
  const std::string w1 = readFile(one / "final_policy.pt"), w2 = readFile(two / "final_policy.pt");
  ASSERT_FALSE(w1.empty());
  EXPECT_TRUE(w1 == w2) << "the side-by-side update changed the weights";
  EXPECT_EQ(learningColumns(one / "train.csv"), learningColumns(two / "train.csv"));
  if (!HasFailure()) fs::remove_all(base);
}

TEST(TrainConfig, ProblemsNameTheFileAndEveryKey) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = freshDir("badconfig");
  const fs::path cfg = writeConfig(base, R"({"model": "m9", "fragment_step": 3, "seed": -1,
    "ppo": {"epochs": "many"}, "frames_per_iteration": 1000})");
  ASSERT_EQ(runTrain("--config " + cfg.string() + " --out " + (base / "out").string(), base / "log"), 2);
  const std::string log = readFile(base / "log");
  for (const char* needle : {"config_in.json", "'model'", "'fragment_step' is not a known key", "'seed'",
                             "ppo: 'epochs'", "'frames_per_iteration'"})
    EXPECT_NE(log.find(needle), std::string::npos) << "missing '" << needle << "' in:\n" << log;
  EXPECT_FALSE(fs::exists(base / "out" / "train.csv"));
  if (!HasFailure()) fs::remove_all(base);
}

}  // namespace

// decision_next_value_zero_slots changes the decision advantage only: M3 (its own decision critic, action
// slots filled by opponent modelling) learns differently with it; M1 with the shared advantage discards the
// decision critic's GAE, so its weights stay bit-identical.
TEST(TrainSwitches, ZeroSlotNextValuesMatterOnlyWhereTheDecisionAdvantageIsUsed) {
  ASSERT_TRUE(fs::exists(kTrain)) << kTrain << " is not built";
  const fs::path base = freshDir("zero_slots");
  auto weights = [&](const std::string& model, bool zero_slots) {
    const std::string name = model + (zero_slots ? "_zero" : "_filled");
    const fs::path cfg = writeConfig(base / (name + "_cfg"),
                                     R"({"model": ")" + model + R"(", "seed": 3, "training_mode": "reference",
      "decision_next_value_zero_slots": )" + (zero_slots ? "true" : "false") +
                                         R"(, "frames_per_iteration": 256, "fragment_steps": 128, "torch_threads": 1,
      "checkpoint_every": 100, "ppo": {"iterations": 2, "epochs": 2, "minibatch": 128}})");
    const fs::path out = base / name;
    EXPECT_EQ(runTrain("--workers 0 --config " + cfg.string() + " --out " + out.string(), base / (name + ".log")), 0)
        << readFile(base / (name + ".log"));
    return readFile(out / "final_policy.pt");
  };
  const std::string m3_zero = weights("m3", true), m3_filled = weights("m3", false);
  ASSERT_FALSE(m3_zero.empty());
  EXPECT_FALSE(m3_zero == m3_filled) << "M3's decision advantage ignored the switch";
  const std::string m1_zero = weights("m1", true), m1_filled = weights("m1", false);
  ASSERT_FALSE(m1_zero.empty());
  EXPECT_TRUE(m1_zero == m1_filled) << "M1's shared advantage depended on the decision critic";
  if (!HasFailure()) fs::remove_all(base);
}
