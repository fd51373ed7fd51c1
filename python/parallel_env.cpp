#include "parallel_env.h"

#include <cmath>
#include <limits>

#include "controller_factory.h"
#include "core/error.h"
#include "core/seed.h"
#include "env/observation.h"
#include "run_session.h"
#include "run_values.h"

namespace py = pybind11;

namespace xpmarl {
namespace {

py::array_t<float> floatArray(const std::vector<float>& v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

BoxSpace::BoxSpace(std::vector<float> low, std::vector<float> high) : low_(std::move(low)), high_(std::move(high)) {}
py::array_t<float> BoxSpace::low() const { return floatArray(low_); }
py::array_t<float> BoxSpace::high() const { return floatArray(high_); }
py::tuple BoxSpace::shape() const { return py::make_tuple(low_.size()); }

py::array_t<float> BoxSpace::sample() {
  std::vector<float> x(low_.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(low_[i]) && std::isfinite(high_[i]))
      x[i] = std::uniform_real_distribution<float>(low_[i], high_[i])(rng_);
    else
      x[i] = std::normal_distribution<float>(0.0f, 1.0f)(rng_);
  }
  return floatArray(x);
}

bool BoxSpace::contains(const py::array_t<float, py::array::forcecast>& x) const {
  if (x.ndim() != 1 || static_cast<std::size_t>(x.shape(0)) != low_.size()) return false;
  for (std::size_t i = 0; i < low_.size(); ++i)
    if (!(x.at(i) >= low_[i] && x.at(i) <= high_[i])) return false;
  return true;
}

ParallelEnv::ParallelEnv(ParallelEnvDef def) : def_(std::move(def)) {
  std::vector<std::string> problems;
  if (const std::string p = controllerNameProblem(def_.model); !p.empty()) problems.push_back("model: " + p);
  if (!def_.rules.empty() && def_.rules != "training" && def_.rules != "testing")
    problems.push_back("rules: expected 'training' or 'testing', got '" + def_.rules + "'");
  if (!def_.render_mode.empty() && def_.render_mode != "human")
    problems.push_back("render_mode: expected None or 'human', got '" + def_.render_mode + "'");
  RunConfig& run = def_.run;
  run.gui = def_.render_mode == "human";
  run.controller = "rule";  // the environment alone: no policy to look up
  run.policy.clear();
  try {
    validateRunConfig(run);
  } catch (const ConfigError& e) {
    problems.insert(problems.end(), e.problems.begin(), e.problems.end());
  }
  if (!problems.empty()) throw ConfigError(problems);
  run.controller = def_.model;

  EnvDef env_def = envDefFor(run);
  if (!def_.rules.empty())
    env_def.scenario.rules = def_.rules == "training" ? EpisodeRules::Training : EpisodeRules::Testing;
  env_ = std::make_unique<XpEnv>(env_def);
  if (run.gui) view_ = std::make_unique<LiveView>(LiveViewDef{}, env_->sim().sumo());

  width_ = controllerHasActionSlots(def_.model) ? kXpObservationSize : kObservationSize;
  const int n = env_->agentCount();
  const VehicleParams& vehicle = env_def.cosim.dynamics.vehicle;
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < n; ++i) {
    names_.push_back("agent_" + std::to_string(i));
    keys_.emplace_back(names_.back());
    observation_spaces_.emplace_back(std::vector<float>(width_, -inf), std::vector<float>(width_, inf));
    action_spaces_.emplace_back(
        std::vector<float>{static_cast<float>(-vehicle.max_speed), static_cast<float>(-vehicle.max_steering)},
        std::vector<float>{static_cast<float>(vehicle.max_speed), static_cast<float>(vehicle.max_steering)});
  }
}

XpEnv& ParallelEnv::env() {
  if (!env_) throw Error("the environment is closed");
  return *env_;
}

int ParallelEnv::agentIndex(const std::string& agent) const {
  // "agent_<i>", i in decimal without leading zeros.
  constexpr std::size_t prefix = 6;
  if (agent.size() > prefix && agent.compare(0, prefix, "agent_") == 0) {
    int i = 0;
    bool digits = agent.size() - prefix <= 6 && (agent[prefix] != '0' || agent.size() == prefix + 1);
    for (std::size_t k = prefix; digits && k < agent.size(); ++k) {
      digits = agent[k] >= '0' && agent[k] <= '9';
      i = 10 * i + (agent[k] - '0');
    }
    if (digits && i < static_cast<int>(names_.size())) return i;
  }
  throw py::key_error("unknown agent '" + agent + "' (agents: agent_0 .. agent_" +
                      std::to_string(names_.size() - 1) + ")");
}

py::list ParallelEnv::agents() const {
  py::list out;
  if (running_)
    for (const auto& a : names_) out.append(a);
  return out;
}

BoxSpace& ParallelEnv::observationSpace(const std::string& agent) {
  return observation_spaces_[agentIndex(agent)];
}
BoxSpace& ParallelEnv::actionSpace(const std::string& agent) { return action_spaces_[agentIndex(agent)]; }

py::dict ParallelEnv::observationDict(const EnvStep& st) const {
  const py::ssize_t n = static_cast<py::ssize_t>(names_.size());
  py::array_t<float> all({n, static_cast<py::ssize_t>(width_)});
  float* data = all.mutable_data();
  std::fill(data, data + n * width_, 0.0f);
  for (py::ssize_t i = 0; i < n; ++i)
    for (int k = 0; k < kObservationSize; ++k) data[i * width_ + k] = static_cast<float>(st.observations(i, k));
  py::dict out;
  for (py::ssize_t i = 0; i < n; ++i)
    out[keys_[i]] = py::array_t<float>({static_cast<py::ssize_t>(width_)},
                                                 {static_cast<py::ssize_t>(sizeof(float))}, data + i * width_, all);
  return out;
}

py::dict ParallelEnv::infoDict(const EnvStep& st) const {
  py::dict out;
  const int n = static_cast<int>(names_.size());
  const bool have_collisions = st.collisions.agent_agent.size() == names_.size();
  for (int i = 0; i < n; ++i) {
    py::dict info;
    info[key_neighbours_] = py::make_tuple(st.neighbours[i][0], st.neighbours[i][1]);
    info[key_respawned_] = py::bool_(!st.respawned.empty() && st.respawned[i]);
    info[key_agent_agent_] = py::bool_(have_collisions && st.collisions.agent_agent[i]);
    info[key_agent_lane_] = py::bool_(have_collisions && st.collisions.agent_lane[i]);
    info[key_agent_vehicle_] = py::bool_(have_collisions && st.collisions.agent_vehicle[i]);
    out[keys_[i]] = std::move(info);
  }
  return out;
}

py::tuple ParallelEnv::reset(std::optional<std::uint64_t> seed) {
  XpEnv& e = env();
  std::uint64_t s = def_.run.seed;
  if (seed) {
    s = *seed;
  } else if (running_ || steps_in_episode_ > 0) {
    s = episodeSeed(def_.run.seed, ++episode_);
  }
  const EnvStep& st = e.reset(s);
  if (view_) view_->start(e);
  decision_rank_.clear();
  running_ = true;
  steps_in_episode_ = 0;
  return py::make_tuple(observationDict(st), infoDict(st));
}

py::tuple ParallelEnv::step(const py::dict& actions) {
  XpEnv& e = env();
  if (!running_) throw Error("step() without a running episode: call reset() first");
  const int n = e.agentCount();
  std::vector<CavCommand> commands(n);
  std::vector<bool> given(n, false);
  for (const auto& [key, value] : actions) {
    const int i = agentIndex(py::cast<std::string>(key));
    const auto a = py::array_t<double, py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 1 || a.shape(0) != 2)
      throw py::value_error("action of " + names_[i] + ": expected shape (2,) [speed m/s, steering rad], got " +
                            (a ? shapeText(a) : std::string("a non-numeric value")));
    commands[i] = {a.at(0), a.at(1)};
    given[i] = true;
  }
  for (int i = 0; i < n; ++i)
    if (!given[i]) throw py::key_error("no action for " + names_[i] + " (every agent acts every step)");

  std::vector<std::array<int, 2>> decision_neighbours;
  if (view_) decision_neighbours = e.last().neighbours;
  const EnvStep& st = e.step(commands);
  ++steps_in_episode_;
  if (view_) view_->update(e, steps_in_episode_, decision_rank_, decision_neighbours);
  decision_rank_.clear();
  metrics_.record(st.collisions, st.speeds, st.centerline_distances);
  const bool truncated = st.truncated || steps_in_episode_ >= def_.run.steps;
  const bool terminated = st.done && !truncated;
  py::dict rewards, terminations, truncations;
  const py::bool_ terminated_flag(terminated), truncated_flag(truncated);
  for (int i = 0; i < n; ++i) {
    rewards[keys_[i]] = py::float_(st.rewards[i]);
    terminations[keys_[i]] = terminated_flag;
    truncations[keys_[i]] = truncated_flag;
  }
  if (terminated || truncated) running_ = false;
  return py::make_tuple(observationDict(st), rewards, terminations, truncations, infoDict(st));
}

void ParallelEnv::close() {
  if (!env_) return;
  view_.reset();
  env_->sim().sumo().close();
  env_.reset();
  running_ = false;
}

py::dict ParallelEnv::metrics() const {
  RunResult result;  // the step metrics only: the values of the table that need nothing else
  result.metrics = metrics_.summary();
  py::dict d;
  for (const RunValueDef& def : runValueDefs()) {
    if (!def.of_metrics) continue;
    const double v = def.of(result);
    if (def.integer)
      d[def.key] = static_cast<std::int64_t>(v);
    else
      d[def.key] = v;
  }
  return d;
}

py::dict ParallelEnv::neighbourAgents() const {
  if (!env_) throw Error("the environment is closed");
  py::dict out;
  const auto& neighbours = env_->last().neighbours;
  const int n = static_cast<int>(names_.size());
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    py::list pair;
    for (int j : neighbours[i]) pair.append(j >= 0 && j < n ? py::object(py::str(names_[j])) : py::object(py::none()));
    out[py::str(names_[i])] = py::tuple(pair);
  }
  return out;
}

}  // namespace xpmarl
