// Bad input for the newer programs and scripts (issue 19): xpmarl-generate, xpmarl-seed-stats, xpmarl-imitate,
// training/import_sigmarl.py, training/export_reftrain_policy.py, training/plot_learning_curves.py, evaluation/plot_eval.py, plot_density.py,
// compare_events.py, queue_exposure.py and xpmarl-eval --scenario on a generated folder. Each case: exit code 2, one line on
// stderr that starts with the program's prefix, and no output left behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kPython = "/usr/bin/python3";
const std::string kSource = XPMARL_SOURCE_DIR;
const std::string kBinary = XPMARL_BINARY_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Case {
  std::string args;    // after the program
  std::string output;  // a path that must not exist afterwards ("" for none)
  std::string says;    // a piece of the one line
};

class ToolBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("xpmarl_bad_input_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("garbage.txt", "this is not what the program reads\n");
    write("truncated.json", "{\"models\": [");
    write("list.json", "[1, 2, 3]\n");
    write("nonnumeric.csv", "model,seed,steps,collision_rate_total,relative_average_speed,centerline_deviation,"
                            "centerline_deviation_reference\nm1,0,10,abc,1,1,1\n");
    write("badtrain.csv", "iteration,frames\n0,abc\n");
    write("nocolumn.csv", "model,seed\nm1,0\n");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  // Runs `program args` in dir_ for every case and checks the contract.
  void expectAll(const std::string& program, const std::string& prefix, const std::vector<Case>& cases) {
    ASSERT_GE(cases.size(), 5u) << "at least five kinds of bad input";
    for (const Case& c : cases) {
      const fs::path err = dir_ / "stderr.txt";
      const std::string cmd = "cd '" + dir_.string() + "' && " + program + " " + c.args + " > /dev/null 2> '" +
                              err.string() + "'";
      const int rc = std::system(cmd.c_str());
      const std::string text = read(err);
      EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << c.args << ": exit " << WEXITSTATUS(rc) << "\n" << text;
      EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << c.args << ":\n" << text;
      EXPECT_EQ(text.rfind(prefix, 0), 0u) << c.args << ":\n" << text;
      EXPECT_NE(text.find(c.says), std::string::npos) << c.args << ": expected '" << c.says << "' in\n" << text;
      if (!c.output.empty()) {
        EXPECT_FALSE(fs::exists(dir_ / c.output) || fs::exists(dir_ / (c.output + ".tmp")))
            << c.args << ": left '" << c.output << "' behind";
      }
    }
  }

  fs::path dir_;
};

TEST_F(ToolBadInput, PlotEval) {
  // A medians file as xpmarl-eval writes it (the metric table and the models' medians) and runs that fit it.
  write("table.json", R"J({"metrics": [{"key": "collision_rate_total", "title": "CR total (%)", "statistic": true,
                                       "plotted": true},
                                      {"key": "relative_average_speed", "title": "speed (%)", "statistic": true,
                                       "plotted": true}],
                          "models": [{"model": "m1", "collision_rate_total": {"median": 2.0},
                                      "relative_average_speed": {"median": 60.0}}]})J");
  write("other.json", R"J({"metrics": [{"key": "collision_rate_total", "title": "CR total (%)", "statistic": true,
                                       "plotted": true}], "models": []})J");
  write("ok.csv", "model,seed,collision_rate_total,relative_average_speed\nm1,0,1,50\nm1,1,2,60\nm1,2,3,70\n");
  const std::string t = " --medians table.json";
  expectAll(kPython + " " + kSource + "/evaluation/plot_eval.py", "plot_eval.py: error: ",
            {{"--runs missing.csv --out figs" + t, "figs", "No such file"},
             {"--runs garbage.txt --out figs" + t, "figs", "no runs"},
             {"--runs nocolumn.csv --out figs" + t, "figs", "no 'collision_rate_total' column"},
             {"--runs nonnumeric.csv --out figs" + t, "figs", "line 2: 'collision_rate_total' is not a number"},
             {"--runs ok.csv --out figs" + t + " --reference-medians list.json", "figs", "expected a JSON object"},
             {"--runs ok.csv --out figs" + t + " --reference-medians truncated.json", "figs", "truncated.json"},
             {"--runs ok.csv --out /proc/figs" + t, "", "--out '/proc/figs'"},
             {"--runs ok.csv --out figs" + t + " --bogus", "figs", "unrecognized arguments: --bogus"},
             {"--runs ok.csv --out figs", "figs", "--medians is required"},
             {"--runs ok.csv --out figs --medians list.json", "figs", "not an xpmarl-eval report"},
             {"--runs ok.csv --out figs --medians truncated.json", "figs", "--medians 'truncated.json'"},
             {"--runs ok.csv --out figs --medians other.json", "figs", "no median for model 'm1'"},
             {"--runs ours=ok.csv --out figs" + t, "figs", "no --medians file with prefix 'ours'"}});
}

TEST_F(ToolBadInput, PlotDensity) {
  const std::string stats = kSource + "/docs/results/stats/stats_ours_a30.json";
  expectAll(kPython + " " + kSource + "/evaluation/plot_density.py", "plot_density.py: error: ",
            {{"--out d.png ours:30=missing.json", "d.png", "No such file"},
             {"--out d.png ours:30=truncated.json", "d.png", "is not JSON"},
             {"--out d.png ours:30=list.json", "d.png", "not an xpmarl-seed-stats --json report"},
             {"--out d.png ours30=" + stats, "d.png", "expected FAMILY:AGENTS=STATS.json"},
             {"--out d.png ours:-3=" + stats, "d.png", "AGENTS a positive integer"},
             {"--out /proc/d.png ours:30=" + stats, "", "--out '/proc/d.png'"},
             {"--out d.png --models nobody ours:30=" + stats, "d.png", "no model to draw"}});
}

TEST_F(ToolBadInput, CompareEvents) {
  write("failed_events.csv",
        "step,episode_step,episode,event,agent,reason,aa,al,av,x,y,yaw,speed,path,spawn_point,spawn_reason,"
        "steps_since_spawn,closest_point,s_along_path,dist_left_min,dist_right_min,dist_ref_path,act_speed,"
        "act_steer,vehicle,contact\n-1,0,0,spawn,0,reset,,,,1,1,0,0.5,path_1,3,,,,,,,,,,,\n"
        "40,,,failed,,,,,,,,,,,,,,,,,,,,,,\n");
  expectAll(kPython + " " + kSource + "/evaluation/compare_events.py", "compare_events: ",
            {{"--ours missing.csv", "", "No such file"},
             {"--ours garbage.txt", "", "garbage.txt"},
             {"--ours list.json", "", "list.json"},
             {"--ours garbage.txt --steps abc", "", "argument --steps"},
             {"--json", "", "argument --json"},
             {"--frobnicate", "", "unrecognized arguments"},
             {"--ours failed_events.csv", "", "the run failed at step 40"}});
}

TEST_F(ToolBadInput, QueueExposure) {
  write("nocav.fcd.xml", "<fcd-export><timestep time=\"0.00\"><vehicle id=\"bg0\" x=\"1\" y=\"1\" angle=\"0\" "
                         "speed=\"0\"/></timestep></fcd-export>\n");
  write("nox.fcd.xml", "<fcd-export><timestep time=\"0.00\"><vehicle id=\"cav0.0\" y=\"1\" angle=\"0\" "
                       "speed=\"0\"/></timestep></fcd-export>\n");
  expectAll(kPython + " " + kSource + "/evaluation/queue_exposure.py", "queue_exposure: error: ",
            {{"missing.xml", "", "No such file"},
             {"garbage.txt", "", "syntax error"},
             {"nocav.fcd.xml", "", "no CAV"},
             {"nox.fcd.xml", "", "not SUMO FCD output"},
             {"nocav.fcd.xml --ahead -1", "", "--ahead must be positive"},
             {"nocav.fcd.xml --side abc", "", "argument --side"},
             {"nocav.fcd.xml --frobnicate", "", "unrecognized arguments"}});
}

TEST_F(ToolBadInput, ContactAnalysis) {
  write("ev.csv", "step,event,agent,vehicle,contact\n3,collision,0,bg0,cav_into_vehicle\n");
  write("nocols.csv", "step,agent\n3,0\n");
  write("obs.jsonl", "{\"step\": 3, \"agent\": 0, \"observation\": [0], \"action\": [0.5, 0]}\n");
  write("fcd.xml", "<fcd-export><timestep time=\"0.15\"><vehicle id=\"cav1.0\" x=\"1\" y=\"1\" angle=\"0\" "
                   "speed=\"0\"/></timestep></fcd-export>\n");
  std::string row = "{\"step\": 3, \"agent\": 0, \"observation\": [";
  for (int i = 0; i < 32; ++i) row += i ? ", 0" : "0";
  write("obs32.jsonl", row + "], \"action\": [0.5, 0]}\n");
  expectAll(kPython + " " + kSource + "/evaluation/contact_analysis.py", "contact_analysis: error: ",
            {{"obs32.jsonl --events missing.csv --fcd fcd.xml", "", "No such file"},
             {"obs32.jsonl --events nocols.csv --fcd fcd.xml", "", "not an xpmarl-sumo --events-output CSV"},
             {"obs.jsonl", "", "line 1: not an xpmarl-sumo --obs-output row"},
             {"missing.jsonl", "", "No such file"},
             {"obs32.jsonl --events ev.csv --fcd garbage.txt", "", "syntax error"},
             {"obs32.jsonl --events ev.csv --fcd fcd.xml", "", "lacks agent 0 or vehicle 'bg0'"},
             {"obs32.jsonl --events ev.csv", "", "--events and --fcd go together"},
             {"obs32.jsonl obs32.jsonl --events ev.csv --fcd fcd.xml", "", "give that run's one OBS.jsonl"},
             {"obs32.jsonl --before 0", "", "--before must be at least 1"},
             {"obs32.jsonl --tight 0.2", "", "--tight must be a right-turn steering angle in (-0.61, 0) rad"},
             {"obs32.jsonl --frobnicate", "", "unrecognized arguments"}});
}

TEST_F(ToolBadInput, StandingReward) {
  expectAll(kPython + " " + kSource + "/evaluation/standing_reward.py", "standing_reward: error: ",
            {{"missing.json --controller rule", "", "no such scenario file or name"},
             {"garbage.txt --controller rule", "", "garbage.txt"},
             {"cpm_full", "", "--controller"},
             {"cpm_full --controller m9", "", "argument --controller"},
             {"cpm_full --controller rule --agents 0", "", "--agents must be at least 1"},
             {"cpm_full --controller rule --policy x.pt", "", "--policy is for m1 .. m5"},
             {"cpm_full --controller m2 --policy missing.pt", "", "--policy 'missing.pt': no such file"},
             {"cpm_full --controller rule --frobnicate", "", "unrecognized arguments"}});
}

TEST_F(ToolBadInput, KeepRun) {
  fs::create_directories(dir_ / "empty");
  fs::create_directories(dir_ / "badjson");
  write("badjson/last_checkpoint.json", "{\"file\": ");
  fs::create_directories(dir_ / "nockpt");
  write("nockpt/last_checkpoint.json", "{\"file\": \"checkpoint_000010.pt\", \"iteration\": 10}\n");
  expectAll(kSource + "/training/keep_run.sh", "keep_run.sh: error: ",
            {{"", "", "usage: training/keep_run.sh RUN_DIR KEPT_DIR"},
             {"missing kept", "kept", "'missing' is not a directory"},
             {"empty kept", "kept", "last_checkpoint.json' is missing"},
             {"badjson kept", "kept", "is unreadable"},
             {"nockpt kept", "kept", "'nockpt/checkpoint_000010.pt' (named by last_checkpoint.json) is missing"},
             {"a b c", "", "got 3 arguments"}});
}

TEST_F(ToolBadInput, PlotLearningCurves) {
  const std::string train = kSource + "/models/seeds/m1_s0_train.csv";
  expectAll(kPython + " " + kSource + "/training/plot_learning_curves.py", "plot_learning_curves: error: ",
            {{"--out c.png M1=missing.csv", "c.png", "No such file"},
             {"--out c.png M1=badtrain.csv", "c.png", "not an xpmarl-train train.csv"},
             {"--out c.png M1=" + train + " --reference M1=truncated.json", "c.png", "not a SigmaRL reward*_data.json"},
             {"--out c.png M1=" + train + " --smooth abc", "c.png", "argument --smooth"},
             {"--out /proc/c.png M1=" + train, "", "--out '/proc/c.png'"},
             {"--out c.png --table /proc/t.md M1=" + train, "c.png", "--table '/proc/t.md'"}});
}

TEST_F(ToolBadInput, CompareTrainerStats) {
  const std::string ours = kSource + "/models/seeds/m1_s0_train.csv";
  const std::string port = kSource + "/docs/results/reference_seeds/m1_s1.csv";
  expectAll(kPython + " " + kSource + "/training/compare_trainer_stats.py", "compare_trainer_stats: error: ",
            {{"--out t.md --ours M1=missing.csv", "t.md", "No such file"},
             {"--out t.md --ours M1=badtrain.csv", "t.md", "not an xpmarl-train train.csv"},
             {"--out t.md --port M1=" + ours, "t.md", "not a train.csv of the reference's training port"},
             {"--out t.md --ours M1=nonnumeric.csv", "t.md", "not an xpmarl-train train.csv"},
             {"--out t.md --ours M1=" + ours + " --windows 5-2", "t.md", "--windows: '5-2'"},
             {"--out t.md --ours M1=" + ours + " --entropy-coef -1", "t.md", "--entropy-coef -1.0"},
             {"--out t.md", "t.md", "no runs given"},
             {"--out /proc/t.md --port M1=" + port, "", "--out '/proc/t.md'"}});
}

TEST_F(ToolBadInput, ImportSigmarl) {
  fs::create_directories(dir_ / "garbage_pth");
  write("garbage_pth/reward1.00_policy.pth", "not a torch file\n");
  fs::create_directories(dir_ / "empty");
  expectAll(kPython + " " + kSource + "/training/import_sigmarl.py", "import_sigmarl: error: ",
            {{"--folder missing --model m1 --out p.pt", "p.pt", "no such folder"},
             {"--folder empty --model m1 --out p.pt", "p.pt", "no reward<R>_policy.pth"},
             {"--folder garbage_pth --model m2 --out p.pt", "p.pt", "not a readable torch state dict"},
             {"--folder garbage_pth --model m9 --out p.pt", "p.pt", "invalid choice: 'm9'"},
             {"--folder garbage_pth --model m2 --checkpoint latest --out p.pt", "p.pt", "invalid choice: 'latest'"},
             {"--folder garbage_pth --model m2", "", "--out"}});
}

TEST_F(ToolBadInput, ExportReftrainPolicy) {
  write("notckpt.pkl", "(dp0\nVx\np1\nI1\ns.");  // pickle protocol 0 of {"x": 1}
  write("badactor.pkl", "(dp0\nVstate\np1\n(dp2\nVpolicy\np3\n(dp4\nVa\np5\nI1\nssViteration\np6\nI3\nss.");
  expectAll(kPython + " " + kSource + "/training/export_reftrain_policy.py", "export_reftrain_policy: error: ",
            {{"--checkpoint missing.pkl --out-folder f", "f", "No such file"},
             {"--checkpoint garbage.txt --out-folder f", "f", "not a pickle"},
             {"--checkpoint notckpt.pkl --out-folder f", "f", "not a run_train.py checkpoint"},
             {"--checkpoint badactor.pkl --out-folder f", "f", "state.policy is not the port's actor"},
             {"--checkpoint notckpt.pkl", "", "--out-folder"},
             {"--checkpoint notckpt.pkl --out-folder f --frobnicate", "f", "unrecognized arguments"}});
}

TEST_F(ToolBadInput, Soak) {
  expectAll(kPython + " " + kSource + "/evaluation/soak.py", "soak: error: ",
            {{"--out s.json", "s.json", "no job given"},
             {"--out s.json --interval 0 -- true", "s.json", "--interval 0.0: must lie in"},
             {"--out /proc/none/s.json -- true", "", "/proc/none"},
             {"--out s.json -- ./no-such-program", "s.json", "cannot start ./no-such-program"},
             {"--out s.json -- false", "s.json", "false exited 1"},
             {"--out s.json -- true", "s.json", "fewer than 3 progress lines"},
             {"--out s.json --frobnicate -- true", "s.json", "unrecognized arguments"}});
}

TEST_F(ToolBadInput, XpmarlGenerate) {
  expectAll(kBinary + "/xpmarl-generate", "xpmarl-generate: error: ",
            {{"--type hexagon --out g", "g", "invalid choice"},
             {"--type grid --out g --seed -5", "g", "--seed: '-5' must be in"},
             {"--type grid --out g --spacing abc", "g", "--spacing: 'abc' is not a float"},
             {"--type grid --out g --vehicles-per-km -1", "g", "must be >= 0"},
             {"--type grid --out g --lanes 0", "g", "--lanes"},
             {"--type grid --out /proc/g", "", "/proc/g"}});
}

TEST_F(ToolBadInput, XpmarlImitate) {
  const std::string cfg = kSource + "/training/configs/m2.json";
  expectAll(kBinary + "/xpmarl-imitate", "xpmarl-imitate: error: ",
            {{"--config missing.json --out o", "o", "missing.json"},
             {"--config truncated.json --out o", "o", "truncated.json"},
             {"--config list.json --out o", "o", "list.json"},
             {"--config " + cfg + " --out o --iterations 0", "o", "--iterations"},
             {"--config " + cfg + " --out o --lr -1", "o", "--lr"},
             {"--config " + cfg + " --out o --epochs abc", "o", "--epochs"},
             {"--config " + cfg + " --out o --bogus", "o", "bogus"},
             {"--config " + cfg, "", "--out"}});
}

TEST_F(ToolBadInput, XpmarlSeedStats) {
  expectAll(kBinary + "/xpmarl-seed-stats", "xpmarl-seed-stats: error: ",
            {{"missing.json", "", "missing.json"},
             {"truncated.json", "", "not JSON"},
             {"list.json", "", "not an xpmarl-eval report"},
             {"garbage.txt", "", "not JSON"},
             {kSource + "/docs/results/eval_mode.json --replicates 5", "", "--replicates"},
             {kSource + "/docs/results/eval_mode.json --baseline nobody", "", "--baseline nobody"}});
}

TEST_F(ToolBadInput, XpmarlEvalOnABrokenGeneratedFolder) {
  // A generated scenario folder whose files went missing or were edited by hand.
  const std::string net = kSource + "/sumo_net/cpm.net.xml", routes = kSource + "/sumo_net/cpm_loops.rou.xml";
  write("no_net.json", R"({"name": "g", "net": "grid.net.xml", "routes": [")" + routes + R"("], "agents": 4,
                           "episode_steps": 100})");
  write("wrong_type.json", R"({"name": "g", "net": 7, "routes": [")" + routes + R"("], "agents": 4,
                               "episode_steps": 100})");
  write("range.json", R"({"name": "g", "net": ")" + net + R"(", "routes": [")" + routes + R"("], "agents": -2,
                          "episode_steps": 100})");
  write("rules.json", R"({"name": "g", "net": ")" + net + R"(", "routes": [")" + routes + R"("], "agents": 4,
                          "episode_steps": 100, "rules": "anything goes"})");
  expectAll(kBinary + "/xpmarl-eval --controller rule --runs 3 --quiet --metrics-output r.json", "xpmarl-eval: error: ",
            {{"--scenario no_net.json", "r.json", "grid.net.xml"},
             {"--scenario wrong_type.json", "r.json", "wrong_type.json"},
             {"--scenario range.json", "r.json", "agents"},
             {"--scenario rules.json", "r.json", "rules"},
             {"--scenario truncated.json", "r.json", "not valid JSON"},
             {"--scenario missing_folder/grid.json", "r.json", "missing_folder/grid.json"}});
}

}  // namespace
