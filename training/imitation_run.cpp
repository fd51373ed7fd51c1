#include "imitation_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch_stats.h"
#include "core/error.h"
#include "core/seed.h"
#include "fragment_collector.h"
#include "io/atomic_file.h"
#include "io/progress.h"
#include "mappo_trainer.h"
#include "rl/torch_policy.h"
#include "rule_based_controller.h"
#include "scenario_pool.h"

namespace xpmarl {
namespace {

namespace fs = std::filesystem;

const char* kCsvHeader =
    "iteration,frames,driver,episodes,mean_episode_reward,collision_rate,agent_agent_endings,agent_lane_endings,"
    "agent_vehicle_endings,teacher_stop_share,nll,speed_error,stop_speed_error,steering_error,decision_scale,"
    "rollout_seconds,update_seconds";

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int runImitation(const TrainConfig& config, const ImitationOptions& options) {
  if (options.out_dir.empty()) throw Error("--out DIR is required");
  if (options.iterations < 1 || options.epochs < 1 || !(options.lr > 0) || options.student_drives_from < 0 ||
      !(options.stop_weight > 0))
    throw Error("imitation: need iterations >= 1, epochs >= 1, lr > 0, student_drives_from >= 0 and stop_weight > 0");
  const fs::path dir(options.out_dir);
  if (fs::exists(dir / "imitation.csv") || fs::exists(dir / "policy.pt"))
    throw Error("'" + options.out_dir + "' already holds an imitation (choose a new --out DIR)");
  fs::create_directories(dir);
  const int threads = options.threads > 0 ? options.threads : config.torch_threads;
  useTorchThreads(threads);
  TrainConfig resolved = config;
  expandPools(resolved, options.out_dir, options.progress);
  TrainConfig teacher_config = resolved;  // the fragments' seeds: apart from the run that the policy starts
  teacher_config.seed = deriveSeed(config.seed, {kImitationStream});
  // Members may differ in their agent counts: imitation fits the decision actor one agent-step at a time, and
  // the learner's critics, which read a fixed count (member 0's here), are neither used nor saved.
  FragmentCollector collector(teacher_config, AgentCounts::Mixed);
  MappoTrainer learner(resolved, collector.agentCounts().front(), threads);
  RuleBasedController teacher(resolved.teacher);

  writeFileAtomically((dir / "config.json").string(), toJson(resolved).dump(2) + "\n");
  const nlohmann::json meta = {{"teacher", teacher.name()},
                               {"iterations", options.iterations},
                               {"epochs", options.epochs},
                               {"student_drives_from", options.student_drives_from},
                               {"stop_weight", options.stop_weight},
                               {"lr", options.lr},
                               {"minibatch", resolved.ppo.minibatch},
                               {"seed", config.seed},
                               {"fragment_seed", teacher_config.seed},
                               {"seeds",
                                "actors initialised from 'seed' as a training run of config.json; fragment f of "
                                "iteration k as a training run with seed 'fragment_seed'"},
                               {"teacher_latent_clamp", kTeacherTanhLimit},
                               {"torch_threads", threads},
                               {"agents", collector.agentCounts()},  // per mixture member
                               {"fragments_per_iteration", resolved.fragmentsPerIteration()},
                               {"sumo_version", collector.sumoVersion()},
                               {"command_line", options.command_line},
                               {"started_utc", utcNow()}};
  writeFileAtomically((dir / "imitation.json").string(), meta.dump(2) + "\n");
  std::ofstream csv(dir / "imitation.csv", std::ios::trunc);
  csv << kCsvHeader << "\n" << std::setprecision(9);
  if (!csv) throw Error("cannot write '" + (dir / "imitation.csv").string() + "'");

  ProgressDef pd;
  pd.what = "imitation iter";
  pd.total = options.iterations;
  pd.rate_unit = "frames";
  pd.rate_per_item = resolved.frames_per_iteration;
  pd.redraw = false;
  ProgressLine progress(options.progress, pd);
  const int per_batch = std::max<int>(1, resolved.frames_per_iteration / resolved.ppo.minibatch);
  std::vector<Fragment> data;  // every batch so far (what the update draws from)
  for (int k = 0; k < options.iterations; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool teacher_drives = k < options.student_drives_from;
    std::vector<Fragment> batch;
    for (int f = 0; f < resolved.fragmentsPerIteration(); ++f)
      batch.push_back(
          collector.collect(learner.policies(), static_cast<std::uint64_t>(k), k, f, &teacher, teacher_drives));
    const double rollout_s = since(t0);
    const BatchStats st = summarise(batch, resolved.scenarios.size());
    const ImitationStats fit = learner.imitationFit(batch);
    for (Fragment& f : batch) {  // only the observations and labels are learned from
      f.decision_z = f.decision_logp = f.priority_obs = f.priority_z = f.rewards = f.bootstrap_decision_obs =
          f.bootstrap_priority_obs = {};
      data.push_back(std::move(f));
    }
    const double update_s = learner.imitate(data, options.epochs * per_batch, options.lr, options.stop_weight);
    csv << k << ',' << static_cast<std::int64_t>(k + 1) * resolved.frames_per_iteration << ','
        << (teacher_drives ? "teacher" : "policy") << ',' << st.episodes << ',' << st.mean_reward << ','
        << st.collision_rate << ',' << st.agent_agent << ',' << st.agent_lane << ',' << st.agent_vehicle << ','
        << st.teacher_stop_share << ',' << fit.nll << ',' << fit.speed_error << ',' << fit.stop_speed_error << ',' << fit.steering_error
        << ',' << fit.scale << ',' << rollout_s << ',' << update_s << "\n";
    csv.flush();
    if (!csv) throw Error("cannot write '" + (dir / "imitation.csv").string() + "'");
    std::ostringstream detail;
    detail << std::fixed << std::setprecision(3) << "| " << (teacher_drives ? "teacher" : "policy")
           << " drives: reward " << st.mean_reward << ", collisions " << std::setprecision(1)
           << 100 * st.collision_rate << " % of " << st.episodes << " episodes | fit: nll " << std::setprecision(3)
           << fit.nll << ", |speed error| " << fit.speed_error << " m/s, |steering error| " << fit.steering_error
           << " rad";
    progress.update(k + 1, detail.str());
  }
  learner.policies().save((dir / "policy.pt").string());
  progress.finish(options.iterations, "policy written to " + (dir / "policy.pt").string());
  return options.iterations;
}

}  // namespace xpmarl
