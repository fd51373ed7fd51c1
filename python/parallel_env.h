#pragma once
// xpmarl_sumo.ParallelEnv: the PettingZoo ParallelEnv API (pettingzoo.farama.org/api/parallel, followed,
// not depended on) over one XpEnv built as xpmarl-sumo builds its run (envDefFor), so one SUMO per process.
// Agents are "agent_<i>", i the XpEnv agent index; every agent acts every step (a re-spawned agent keeps
// its name). Observations are float32: 32 values (m2, rule) or 36 with the 4 action slots (m1, m3..m5), the
// slots zero, as an agent sees them when no higher-ranked neighbour has acted (fill them with propagate()).
// Actions are [speed m/s, steering rad] per agent. When the episode ends (training rules: any collision;
// testing rules: the scenario's last step; or the `steps` option) every agent is terminated or truncated
// and `agents` is empty until reset(). render_mode "human" runs sumo-gui with xpmarl-sumo's live view. Errors: KeyError for an unknown or missing agent, ValueError for a
// wrong shape, xpmarl_sumo.Error (C++ xpmarl::Error) for the rest, a NaN action or a SUMO failure included.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "env/run_metrics.h"
#include "env/xp_env.h"
#include "live_view.h"
#include "run_config.h"

namespace xpmarl {

// A box space as gymnasium's Box shows it: low, high, shape, dtype (float32), sample(), contains().
class BoxSpace {
 public:
  BoxSpace(std::vector<float> low, std::vector<float> high);
  pybind11::array_t<float> low() const;
  pybind11::array_t<float> high() const;
  pybind11::tuple shape() const;
  pybind11::array_t<float> sample();  // uniform in [low, high]; unbounded dimensions: standard normal
  bool contains(const pybind11::array_t<float, pybind11::array::forcecast>& x) const;
  void seed(std::uint64_t seed) { rng_.seed(seed); }

 private:
  std::vector<float> low_, high_;
  std::mt19937_64 rng_{0};
};

struct ParallelEnvDef {
  RunConfig run;              // scenario, agents, background, steps (0: the scenario's episode), seed, outputs
  std::string model = "m1";   // the observation layout: a controller name (controller_factory.h)
  std::string rules;          // "training" | "testing" | "": the scenario's episode rules
  std::string render_mode;    // "" (None) | "human": sumo-gui draws every step
};

class ParallelEnv {
 public:
  explicit ParallelEnv(ParallelEnvDef def);  // throws ConfigError listing every problem

  const std::vector<std::string>& possibleAgents() const { return names_; }
  pybind11::list agents() const;
  // seed None: the next episode's seed (episodeSeed of the run seed), as xpmarl-sumo resets.
  pybind11::tuple reset(std::optional<std::uint64_t> seed);
  pybind11::tuple step(const pybind11::dict& actions);
  BoxSpace& observationSpace(const std::string& agent);
  BoxSpace& actionSpace(const std::string& agent);
  void close();

  int agentIndex(const std::string& agent) const;  // KeyError for an unknown agent
  const std::string& renderMode() const { return def_.render_mode; }
  const ParallelEnvDef& def() const { return def_; }
  XpEnv& env();
  // The SPEC §6.2 metrics over every step since the environment was made (what xpmarl-sumo prints).
  pybind11::dict metrics() const;
  // Per agent: the names of its 2 observed neighbours that are agents (None: a SUMO vehicle or none).
  pybind11::dict neighbourAgents() const;
  // render_mode "human": the rank (rank[0] acts first) of the actions the next step() executes, for the live
  // view's colours and lines (propagate() and controllers acting on the env set it).
  void setDecisionRank(std::vector<int> rank) { decision_rank_ = std::move(rank); }

 private:
  pybind11::dict observationDict(const EnvStep& st) const;
  pybind11::dict infoDict(const EnvStep& st) const;

  ParallelEnvDef def_;
  std::unique_ptr<XpEnv> env_;
  std::vector<std::string> names_;
  int width_ = 0;
  bool running_ = false;
  std::uint64_t episode_ = 0;
  int steps_in_episode_ = 0;
  RunMetrics metrics_;
  std::unique_ptr<LiveView> view_;  // render_mode "human"
  std::vector<int> decision_rank_;
  std::vector<BoxSpace> observation_spaces_, action_spaces_;
  // Python strings made once: the dict keys of every step.
  std::vector<pybind11::str> keys_;
  pybind11::str key_neighbours_{"neighbours"}, key_respawned_{"respawned"}, key_agent_agent_{"agent_agent"},
      key_agent_lane_{"agent_lane"}, key_agent_vehicle_{"agent_vehicle"};
};

}  // namespace xpmarl
