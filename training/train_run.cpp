#include "train_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch_stats.h"
#include "core/error.h"
#include "env/xp_env.h"
#include "fragment_collector.h"
#include "io/atomic_file.h"
#include "io/progress.h"
#include "mappo_trainer.h"
#include "rl/blas_core.h"
#include "rl/torch_policy.h"
#include "rollout_server.h"
#include "scenario_pool.h"

namespace fs = std::filesystem;

namespace xpmarl {
namespace {

constexpr int kCheckpointsKept = 2;
const char* kCsvHeader =
    "iteration,frames,episodes,mean_episode_reward,collision_rate,mean_episode_length,mean_episode_reward_inside,"
    "agent_agent_endings,agent_lane_endings,agent_vehicle_endings,fragments_per_scenario,background_vehicles,"
    "decision_objective,decision_critic,decision_entropy,decision_grad_norm,"
    "priority_objective,priority_critic,priority_entropy,priority_grad_norm,"
    "decision_lr,priority_lr,decision_first_ratio_deviation,priority_first_ratio_deviation,rollout_seconds,update_seconds,seconds,frames_per_second,"
    "decision_scale,priority_scale,priority_score_spread,rank_changes,stop_share,teacher_coef,teacher_nll,teacher_stop_share";

struct Best {
  double reward = -std::numeric_limits<double>::infinity();
  int iteration = -1;
};

// "a;b;c": one CSV field.
std::string joined(const std::vector<int>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ";" : "") + std::to_string(v[i]);
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json readJson(const std::string& path) {
  try {
    return nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error("'" + path + "': not valid JSON (" + e.what() + ")");
  }
}

class Run {
 public:
  Run(const TrainConfig& config, const TrainOptions& options)
      : cfg_(config), opt_(options), collector_(config),
        trainer_(config, collector_.agentCounts().front(), threads()) {
    if (options.workers > 0 || !options.listen.empty()) {
      RolloutServerDef d;
      d.listen = options.listen.empty() ? "127.0.0.1:0" : options.listen;
      d.workers = options.workers;
      d.program = options.program;
      d.secret_file = options.secret_file;
      d.handshake_timeout_seconds = options.handshake_timeout;
      d.worker_wait_seconds = options.worker_wait;
      d.task_timeout_seconds = options.task_timeout;
      server_ = std::make_unique<RolloutServer>(config, d, options.progress);
    }
  }

  void writeStartFiles() {
    writeFileAtomically(path("config.json"), toJson(cfg_).dump(2) + "\n");
    nlohmann::json run = {{"sumo_version", collector_.sumoVersion()},
                          {"seed", cfg_.seed},
                          {"seeds",
                           "network init and update order from 'seed'; fragment f of iteration k draws its env "
                           "resets and sampling noise from splitmix64(seed, k, f, stream)"},
                          {"torch_threads", threads()},
                          {"blas_core", blasCoreName()},
                          {"agents", collector_.agentCounts().front()},
                          {"fragments_per_iteration", cfg_.fragmentsPerIteration()},
                          {"rollout_workers", opt_.workers},
                          {"listen", opt_.listen},
                          {"command_line", opt_.command_line},
                          {"started_utc", utcNow()}};
    writeFileAtomically(path("run.json"), run.dump(2) + "\n");
    std::ofstream csv(path("train.csv"), std::ios::trunc);
    csv << kCsvHeader << "\n";
    if (!csv) throw Error("cannot write '" + path("train.csv") + "'");
  }

  // The newest checkpoint that loads: the one last_checkpoint.json names, else (torn or missing) the older kept
  // one, with a one-line warning. Damage is detected before anything is restored (rl/checkpoint.h).
  void resumeFromCheckpoint() {
    std::vector<std::pair<std::string, std::string>> candidates;  // (checkpoint, its JSON), newest first
    for (const auto& e : fs::directory_iterator(opt_.out_dir)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".pt" && fs::exists(sidecar(n)))
        candidates.push_back({n, sidecar(n)});
    }
    std::sort(candidates.rbegin(), candidates.rend());
    if (fs::exists(path("last_checkpoint.json"))) {
      try {
        const std::string named = readJson(path("last_checkpoint.json")).at("file").get<std::string>();
        candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                        [&](const auto& c) { return c.first == named; }),
                         candidates.end());
        candidates.insert(candidates.begin(), {named, path("last_checkpoint.json")});
      } catch (const std::exception& e) {
        warn("'" + path("last_checkpoint.json") + "' is unreadable (" + e.what() + ")");
      }
    }
    std::string used, failed;
    for (const auto& [file, json] : candidates) {
      try {
        const nlohmann::json meta = readJson(json);
        trainer_.loadCheckpoint(path(file));
        if (trainer_.iteration() != meta.at("iteration").get<std::int64_t>())
          throw Error("'" + json + "' and '" + file + "' disagree on the iteration");
        best_.reward = meta.at("best_reward").get<double>();
        best_.iteration = meta.at("best_iteration").get<int>();
        used = file;
        break;
      } catch (const std::exception& e) {
        if (!failed.empty()) throw Error("cannot resume '" + opt_.out_dir + "': " + failed + "; " + e.what());
        failed = e.what();
      }
    }
    if (used.empty())
      throw Error("cannot resume '" + opt_.out_dir + "': " + (failed.empty() ? "no checkpoint" : failed));
    if (!failed.empty()) warn(failed + "; resuming from the previous checkpoint '" + used + "'");
    // Rows after the checkpoint belong to iterations that will now run again.
    std::ifstream in(path("train.csv"));
    std::string line, kept;
    std::getline(in, line);
    kept = std::string(kCsvHeader) + "\n";
    // Rows of a version with fewer columns (new ones are appended at the end) get empty fields for them.
    const long columns = std::count(kCsvHeader, kCsvHeader + std::strlen(kCsvHeader), ',');
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      if (std::stoll(line.substr(0, line.find(','))) >= trainer_.iteration()) continue;
      const long have = std::count(line.begin(), line.end(), ',');
      if (have > columns) throw Error("cannot resume '" + opt_.out_dir + "': train.csv has more columns than this version writes");
      kept += line + std::string(static_cast<std::size_t>(columns - have), ',') + "\n";
    }
    writeFileAtomically(path("train.csv"), kept);
    // Record the resume (a different thread count or BLAS core can change the arithmetic from here on).
    nlohmann::json run = fs::exists(path("run.json")) ? readJson(path("run.json")) : nlohmann::json::object();
    run["resumes"].push_back({{"iteration", trainer_.iteration()},
                              {"torch_threads", threads()},
                              {"blas_core", blasCoreName()},
                              {"rollout_workers", opt_.workers},
                              {"command_line", opt_.command_line},
                              {"resumed_utc", utcNow()}});
    writeFileAtomically(path("run.json"), run.dump(2) + "\n");
    if (opt_.progress)
      *opt_.progress << "resuming '" << opt_.out_dir << "' at iteration " << trainer_.iteration() << " (best "
                     << best_.reward << " at iteration " << best_.iteration << ")\n";
  }

  int loop() {
    const int total = cfg_.ppo.iterations;
    const int fragments = cfg_.fragmentsPerIteration();
    std::ofstream csv(path("train.csv"), std::ios::app);
    csv << std::setprecision(9);
    ProgressDef progress_def;
    progress_def.what = "iter";
    progress_def.total = total;
    progress_def.first = trainer_.iteration();
    progress_def.eta_to = opt_.stop_after >= 0 ? std::min(total, opt_.stop_after) : total;
    progress_def.rate_unit = "frames";
    progress_def.rate_per_item = cfg_.frames_per_iteration;
    progress_def.redraw = false;  // a log: a line per iteration
    ProgressLine progress(opt_.progress, progress_def);
    while (trainer_.iteration() < total) {
      const int k = static_cast<int>(trainer_.iteration());
      if (opt_.stop_after >= 0 && k >= opt_.stop_after) break;
      const auto t0 = std::chrono::steady_clock::now();
      status(k, "rollout");
      std::vector<Fragment> batch;
      if (server_) {
        batch = server_->collect(trainer_.policies(), static_cast<std::uint64_t>(k), k);
      } else {
        batch.reserve(fragments);
        for (int f = 0; f < fragments; ++f)
          batch.push_back(collector_.collect(trainer_.policies(), static_cast<std::uint64_t>(k), k, f));
      }
      const double rollout_s = seconds(t0);
      const BatchStats st = summarise(batch, cfg_.scenarios.size());
      const bool new_best = st.episodes > 0 && st.mean_reward > best_.reward;
      if (new_best) {
        best_ = {st.mean_reward, k};
        trainer_.policies().save(path("best_policy.pt"));
        const nlohmann::json b = {{"iteration", k},
                                  {"mean_episode_reward", st.mean_reward},
                                  {"collision_rate", st.collision_rate},
                                  {"episodes", st.episodes},
                                  {"frames", static_cast<std::int64_t>(k + 1) * cfg_.frames_per_iteration},
                                  {"note", "the weights that collected this iteration's episodes"}};
        writeFileAtomically(path("best.json"), b.dump(2) + "\n");
      }
      const double lr_d = trainer_.decisionLearningRate(), lr_p = trainer_.priorityLearningRate();
      status(k, "update");
      const UpdateStats u = trainer_.update(batch);
      trainer_.endIteration();
      const double iter_s = seconds(t0);
      const double fps = cfg_.frames_per_iteration / iter_s;
      csv << k << "," << static_cast<std::int64_t>(k + 1) * cfg_.frames_per_iteration << "," << st.episodes << ","
          << st.mean_reward << "," << st.collision_rate << "," << st.mean_length << "," << st.mean_reward_inside << ","
          << st.agent_agent << "," << st.agent_lane << "," << st.agent_vehicle << ","
          << joined(st.fragments_per_scenario) << "," << st.background << ","
          << u.decision.objective
          << "," << u.decision.critic << "," << u.decision.entropy << "," << u.decision.grad_norm << ","
          << u.priority.objective << "," << u.priority.critic << "," << u.priority.entropy << ","
          << u.priority.grad_norm << "," << lr_d << "," << lr_p << ","
          << u.decision.first_ratio_deviation << "," << u.priority.first_ratio_deviation << "," << rollout_s << "," << u.seconds << ","
          << iter_s << "," << fps << "," << u.decision.scale << "," << u.priority.scale << "," << st.score_spread
          << "," << st.rank_changes << "," << st.stop_share << "," << u.teacher_coef << "," << u.decision.teacher_nll
          << "," << st.teacher_stop_share << "\n";
      csv.flush();
      if (!csv) throw Error("cannot write '" + path("train.csv") + "'");
      std::ostringstream detail;
      detail << std::fixed << "| rollout " << std::setprecision(0) << cfg_.frames_per_iteration / rollout_s
             << " frames/s, update " << std::setprecision(1) << u.seconds << " s | reward " << std::setprecision(3)
             << st.mean_reward << " (best " << best_.reward << " @" << best_.iteration << ") | collisions "
             << std::setprecision(1) << 100.0 * st.collision_rate << " % of " << st.episodes << " episodes";
      progress.update(k + 1, detail.str());
      const int done = k + 1;
      const bool stop = opt_.stop_requested && *opt_.stop_requested;
      if (done % cfg_.checkpoint_every == 0 || new_best || done == total || done == opt_.stop_after || stop)
        checkpoint();
      if (stop && done < total) {
        if (opt_.progress)
          *opt_.progress << "xpmarl-train: stopped on request after iteration " << k << " (checkpoint "
                         << done << " written; --resume " << opt_.out_dir << " continues)" << std::endl;
        break;
      }
    }
    if (trainer_.iteration() >= total) trainer_.policies().save(path("final_policy.pt"));
    status(trainer_.iteration(), trainer_.iteration() >= total ? "done" : "stopped");
    return static_cast<int>(trainer_.iteration());
  }

 private:
  std::string path(const std::string& name) const { return (fs::path(opt_.out_dir) / name).string(); }
  static double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  int threads() const { return opt_.threads > 0 ? opt_.threads : cfg_.torch_threads; }

  void checkpoint() {
    const std::int64_t k = trainer_.iteration();
    std::ostringstream name;
    name << "checkpoint_" << std::setw(6) << std::setfill('0') << k << ".pt";
    status(k, "checkpoint");
    trainer_.saveCheckpoint(path(name.str()));
    const nlohmann::json last = {{"file", name.str()},
                                 {"iteration", k},
                                 {"best_reward", best_.reward},
                                 {"best_iteration", best_.iteration}};
    writeFileAtomically(sidecar(name.str()), last.dump(2) + "\n");
    writeFileAtomically(path("last_checkpoint.json"), last.dump(2) + "\n");
    // Keep the newest few: the one just written is named in last_checkpoint.json.
    std::vector<std::string> all;
    for (const auto& e : fs::directory_iterator(opt_.out_dir)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".pt") all.push_back(n);
    }
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i + kCheckpointsKept < all.size(); ++i) {
      fs::remove(path(all[i]));
      fs::remove(sidecar(all[i]));
    }
  }

  // checkpoint_K.pt -> checkpoint_K.json: the iteration and the best so far when it was written.
  std::string sidecar(const std::string& checkpoint) const {
    return path(fs::path(checkpoint).replace_extension(".json").string());
  }

  // status.json: where the learner is (for monitoring, and the kill tests): the iteration and its phase.
  void status(std::int64_t iteration, const char* phase) {
    writeFileAtomically(path("status.json"),
                        nlohmann::json{{"iteration", iteration}, {"phase", phase}, {"pid", ::getpid()}}.dump() + "\n");
  }

  void warn(const std::string& what) const {
    (opt_.progress ? *opt_.progress : std::cerr) << "xpmarl-train: warning: " << what << "\n";
  }

  TrainConfig cfg_;
  TrainOptions opt_;
  FragmentCollector collector_;
  MappoTrainer trainer_;
  std::unique_ptr<RolloutServer> server_;
  Best best_;
};

}  // namespace

int startTraining(const TrainConfig& config, const TrainOptions& options) {
  if (options.out_dir.empty()) throw Error("--out DIR is required");
  if (fs::exists(fs::path(options.out_dir) / "last_checkpoint.json") ||
      fs::exists(fs::path(options.out_dir) / "train.csv"))
    throw Error("'" + options.out_dir + "' already holds a training run (use --resume " + options.out_dir + ")");
  fs::create_directories(options.out_dir);
  useTorchThreads(options.threads > 0 ? options.threads : config.torch_threads);
  TrainConfig resolved = config;
  expandPools(resolved, options.out_dir, options.progress);
  Run run(resolved, options);
  run.writeStartFiles();
  return run.loop();
}

int resumeTraining(const TrainOptions& options) {
  const fs::path dir(options.out_dir);
  const std::string cfg_path = (dir / "config.json").string();
  if (!fs::exists(cfg_path))
    throw Error("'" + options.out_dir + "' holds no training run to resume (no config.json)");
  const TrainConfig config = loadTrainConfig(cfg_path);
  useTorchThreads(options.threads > 0 ? options.threads : config.torch_threads);
  bool any_checkpoint = fs::exists(dir / "last_checkpoint.json");
  for (const auto& e : fs::directory_iterator(dir))
    any_checkpoint |= e.path().filename().string().rfind("checkpoint_", 0) == 0;
  Run run(config, options);
  if (any_checkpoint) {
    run.resumeFromCheckpoint();
  } else {  // killed before its first checkpoint: the run starts again from its saved config
    if (options.progress)
      *options.progress << "resuming '" << options.out_dir << "': no checkpoint yet, starting the run again\n";
    for (const char* stale : {"best_policy.pt", "best.json", "final_policy.pt"}) fs::remove(dir / stale);
    run.writeStartFiles();
  }
  return run.loop();
}

}  // namespace xpmarl
