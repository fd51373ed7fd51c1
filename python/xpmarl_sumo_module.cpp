// The Python module xpmarl_sumo (pybind11): a door onto the C++ environment, the XP-MARL stages and the
// controllers of controller_factory.h, with no logic of its own. C++ errors arrive as Python exceptions with
// the C++ message: xpmarl_sumo.Error (xpmarl::Error, a RuntimeError), xpmarl_sumo.ConfigError (every
// configuration problem, one per line), KeyError / ValueError / TypeError for wrong agents, shapes and types.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "controller_factory.h"
#include "core/error.h"
#include "env/observation.h"
#include "io/paths.h"
#include "learned_controllers.h"
#include "parallel_env.h"
#include "rl/torch_policy.h"
#include "xp/neighbour_graph.h"
#include "xp/priority_ranker.h"
#include "xp_stages.h"

namespace py = pybind11;

namespace xpmarl {
namespace {

// parallel_env()'s keyword options: the RunConfig settings a Python user may set, by xpmarl-sumo's option
// names ('_' for '-').
using OptionSetter = std::function<void(ParallelEnvDef&, const py::handle&)>;
const std::map<std::string, OptionSetter>& envOptions() {
  static const std::map<std::string, OptionSetter> options{
      {"agents", [](ParallelEnvDef& d, const py::handle& v) { d.run.agents = v.cast<int>(); }},
      {"steps", [](ParallelEnvDef& d, const py::handle& v) { d.run.steps = v.cast<int>(); }},
      {"background", [](ParallelEnvDef& d, const py::handle& v) { d.run.background = v.cast<int>(); }},
      {"background_warmup",
       [](ParallelEnvDef& d, const py::handle& v) { d.run.background_warmup = v.cast<int>(); }},
      {"net", [](ParallelEnvDef& d, const py::handle& v) { d.run.net = v.cast<std::string>(); }},
      {"routes", [](ParallelEnvDef& d, const py::handle& v) { d.run.routes = v.cast<std::vector<std::string>>(); }},
      {"additional",
       [](ParallelEnvDef& d, const py::handle& v) { d.run.additional = v.cast<std::vector<std::string>>(); }},
      {"fcd_output", [](ParallelEnvDef& d, const py::handle& v) { d.run.fcd_output = v.cast<std::string>(); }},
      {"sumo_log", [](ParallelEnvDef& d, const py::handle& v) { d.run.sumo_log = v.cast<std::string>(); }},
      {"rules", [](ParallelEnvDef& d, const py::handle& v) { d.rules = v.cast<std::string>(); }},
      {"stale_respawn_observation",
       [](ParallelEnvDef& d, const py::handle& v) { d.run.stale_respawn_observation = v.cast<bool>(); }},
      {"vmas_drag", [](ParallelEnvDef& d, const py::handle& v) { d.run.vmas_drag = v.cast<bool>(); }},
      {"cav_type", [](ParallelEnvDef& d, const py::handle& v) { d.run.cav_type = v.cast<std::string>(); }},
      {"time_to_teleport",
       [](ParallelEnvDef& d, const py::handle& v) { d.run.time_to_teleport = v.cast<double>(); }},
      {"sumo_port", [](ParallelEnvDef& d, const py::handle& v) { d.run.sumo_port = v.cast<int>(); }},
      {"sumo_host", [](ParallelEnvDef& d, const py::handle& v) { d.run.sumo_host = v.cast<std::string>(); }},
      {"sumo_order", [](ParallelEnvDef& d, const py::handle& v) { d.run.sumo_order = v.cast<int>(); }},
      {"render_mode",
       [](ParallelEnvDef& d, const py::handle& v) { d.render_mode = v.is_none() ? "" : v.cast<std::string>(); }},
  };
  return options;
}

std::unique_ptr<ParallelEnv> makeParallelEnv(const std::string& scenario, const std::string& model,
                                             std::uint64_t seed, const py::kwargs& options) {
  ParallelEnvDef def;
  def.run.scenario = scenario;
  def.run.seed = seed;
  def.run.agents = scenario.empty() ? 15 : 0;  // 0: the scenario's
  def.run.steps = scenario.empty() ? 1200 : 0;
  def.run.progress = false;
  def.model = model;
  std::vector<std::string> problems;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    const auto it = envOptions().find(name);
    if (it == envOptions().end()) {
      std::string known;
      for (const auto& [k, _] : envOptions()) known += (known.empty() ? "" : ", ") + k;
      problems.push_back("unknown option '" + name + "' (known: " + known + ")");
      continue;
    }
    try {
      it->second(def, value);
    } catch (const py::cast_error&) {
      problems.push_back("option '" + name + "': wrong type " + std::string(py::str(py::type::of(value))));
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
  return std::make_unique<ParallelEnv>(std::move(def));
}

ObservationBatch observationMatrix(const py::array_t<double, py::array::forcecast>& a, const char* what) {
  if (a.ndim() != 2) throw py::value_error(std::string(what) + ": expected a 2-d array (agents x values)");
  ObservationBatch m(a.shape(0), a.shape(1));
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t k = 0; k < a.shape(1); ++k) m(i, k) = a.at(i, k);
  return m;
}

std::vector<ObservedNeighbours> neighbourList(const py::array_t<int, py::array::forcecast>& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw py::value_error("neighbours: expected shape (agents, 2)");
  std::vector<ObservedNeighbours> out(a.shape(0));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i].agent = {a.at(i, 0), a.at(i, 1)};
  return out;
}

// The agents' observations and neighbours from the dicts reset() and step() return: agent_0 .. agent_{n-1}.
struct AgentInputs {
  ObservationMatrix observations;  // n x 32
  std::vector<std::array<int, 2>> neighbours;
};

AgentInputs agentInputs(const py::dict& observations, const py::dict& infos) {
  const int n = static_cast<int>(observations.size());
  AgentInputs in{ObservationMatrix(n, kObservationSize), std::vector<std::array<int, 2>>(n)};
  for (int i = 0; i < n; ++i) {
    const std::string name = "agent_" + std::to_string(i);
    if (!observations.contains(name)) throw py::key_error("observations: no entry for " + name);
    const auto row = py::array_t<double, py::array::forcecast>::ensure(observations[name.c_str()]);
    if (!row || row.ndim() != 1 || (row.shape(0) != kObservationSize && row.shape(0) != kXpObservationSize))
      throw py::value_error("observation of " + name + ": expected 32 or 36 values");
    for (int k = 0; k < kObservationSize; ++k) in.observations(i, k) = row.at(k);
    if (!infos.contains(name)) throw py::key_error("infos: no entry for " + name + " (its neighbours)");
    const py::tuple nb = infos[name.c_str()].cast<py::dict>()["neighbours"].cast<py::tuple>();
    in.neighbours[i] = {nb[0].cast<int>(), nb[1].cast<int>()};
  }
  return in;
}

py::dict actionDict(const std::vector<CavCommand>& commands) {
  py::dict out;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    py::array_t<double> a(2);
    a.mutable_at(0) = commands[i].speed;
    a.mutable_at(1) = commands[i].steering;
    out[py::str("agent_" + std::to_string(i))] = a;
  }
  return out;
}

std::unique_ptr<Controller> loadController(const std::string& name, const std::string& policy, std::uint64_t seed,
                                           bool sample_actions, bool sequential, bool zero_slots,
                                           bool noise_reference_layout, const std::string& models_dir) {
  if (const std::string p = controllerNameProblem(name); !p.empty()) throw ConfigError({p});
  ControllerSpec spec;
  spec.name = name;
  spec.policy = policy;
  if (name != "rule" && policy.empty()) {
    spec.policy = shippedPolicy(models_dir.empty() ? defaultModelsDir() : models_dir, name);
    if (!isRegularFile(spec.policy))
      throw ConfigError({"controller " + name + ": no trained policy '" + spec.policy +
                         "'; give policy=FILE (or policy='random' for untrained networks)"});
  }
  spec.seed = seed;
  spec.sample_actions = sample_actions;
  spec.level_batched = !sequential;
  spec.zero_slots = zero_slots;
  spec.noise_reference_layout = noise_reference_layout;
  return makeController(spec);
}

}  // namespace
}  // namespace xpmarl

PYBIND11_MODULE(xpmarl_sumo, m) {
  using namespace xpmarl;
  m.doc() = "xpmarl-sumo from Python: the SUMO multi-agent environment, XP-MARL's stages and the trained controllers";
  static py::exception<Error> error_type(m, "Error", PyExc_RuntimeError);
  static py::exception<ConfigError> config_error_type(m, "ConfigError", error_type.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      config_error_type(e.what());
    } catch (const Error& e) {
      error_type(e.what());
    }
  });
  useTorchThreads(1);  // a step's passes are tiny: threads only add overhead (as xpmarl-sumo)

  py::class_<BoxSpace>(m, "Box", "A box space: low, high, shape, dtype (float32), sample(), contains(x)")
      .def_property_readonly("low", &BoxSpace::low)
      .def_property_readonly("high", &BoxSpace::high)
      .def_property_readonly("shape", &BoxSpace::shape)
      .def_property_readonly("dtype", [](const BoxSpace&) { return py::dtype::of<float>(); })
      .def("sample", &BoxSpace::sample)
      .def("contains", &BoxSpace::contains)
      .def("seed", &BoxSpace::seed)
      .def("__repr__", [](const BoxSpace& b) { return "Box(shape=" + std::string(py::str(b.shape())) + ", float32)"; });

  py::class_<ParallelEnv>(m, "ParallelEnv")
      .def_property_readonly("possible_agents", &ParallelEnv::possibleAgents)
      .def_property_readonly("agents", &ParallelEnv::agents)
      .def_property_readonly("num_agents", [](const ParallelEnv& e) { return py::len(e.agents()); })
      .def_property_readonly("max_num_agents", [](const ParallelEnv& e) { return e.possibleAgents().size(); })
      .def_property_readonly("render_mode",
                             [](const ParallelEnv& e) -> py::object {
                               if (e.renderMode().empty()) return py::none();
                               return py::str(e.renderMode());
                             })
      .def_property_readonly_static("metadata",
                                    [](py::object) {
                                      py::dict d;
                                      d["name"] = "xpmarl_sumo_v0";
                                      d["render_modes"] = py::make_tuple("human");
                                      return d;
                                    })
      .def(
          "reset",
          [](ParallelEnv& e, std::optional<std::uint64_t> seed, std::optional<py::dict> options) {
            if (options && !options->empty()) throw ConfigError({"reset(options=...): no options are supported"});
            return e.reset(seed);
          },
          py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &ParallelEnv::step, py::arg("actions"))
      .def("observation_space", &ParallelEnv::observationSpace, py::return_value_policy::reference_internal)
      .def("action_space", &ParallelEnv::actionSpace, py::return_value_policy::reference_internal)
      .def("render", [](const ParallelEnv&) { return py::none(); },
           "render_mode='human': sumo-gui draws every step itself (xpmarl-sumo's live view); returns None")
      .def("close", &ParallelEnv::close)
      .def("__enter__", [](ParallelEnv& e) -> ParallelEnv& { return e; }, py::return_value_policy::reference)
      .def("__exit__", [](ParallelEnv& e, py::args) { e.close(); })
      .def("metrics", &ParallelEnv::metrics, "SPEC 6.2 metrics over every step since the environment was made")
      .def("neighbour_agents", &ParallelEnv::neighbourAgents,
           "per agent: the names of its 2 observed neighbours that are agents (None: a SUMO vehicle or none)")
      .def(
          "propagate",
          [](ParallelEnv& e, const py::dict& scores, py::object policy, bool sequential) {
            XpEnv& env = e.env();
            const int n = env.agentCount();
            std::vector<double> s(n, 0.0);
            std::vector<bool> given(n, false);
            for (const auto& [key, value] : scores) {
              const int i = e.agentIndex(py::cast<std::string>(key));
              s[i] = value.cast<double>();
              given[i] = true;
            }
            for (int i = 0; i < n; ++i)
              if (!given[i]) throw py::key_error("scores: no priority score for " + e.possibleAgents()[i]);
            const std::vector<int> rank = rankByPriority(s);
            e.setDecisionRank(rank);
            PythonDecisionPolicy python_policy(std::move(policy), kXpObservationSize, e.possibleAgents());
            const PropagationOutcome out = propagateWithPython(
                env.last().observations, agentNeighbours(env.last().neighbours, n), rank, python_policy, sequential);
            py::dict result, actions, observations;
            py::list order;
            for (int a : rank) order.append(e.possibleAgents()[a]);
            for (int i = 0; i < n; ++i) {
              py::str name(e.possibleAgents()[i]);
              py::array_t<double> action(2);
              action.mutable_at(0) = out.actions(i, 0);
              action.mutable_at(1) = out.actions(i, 1);
              actions[name] = action;
              py::array_t<float> row(kXpObservationSize);
              for (int k = 0; k < kXpObservationSize; ++k) row.mutable_at(k) = static_cast<float>(out.observations(i, k));
              observations[name] = row;
            }
            result["rank"] = order;
            result["actions"] = actions;
            result["observations"] = observations;
            return result;
          },
          py::arg("scores"), py::arg("policy"), py::arg("sequential") = false,
          "XP-MARL's stages on this step: scores {agent: float} -> rank (highest first) -> policy(rows, agents) "
          "called in rank order with the action slots of higher-ranked neighbours filled. Returns {'rank', "
          "'actions', 'observations'}");

  m.def("parallel_env", &makeParallelEnv, py::arg("scenario") = "cpm_full", py::arg("model") = "m1",
        py::arg("seed") = 0,
        "The environment: scenario a shipped name (sumo_net/scenarios) or a scenario JSON file ('' for a generic "
        "run on net/routes, as xpmarl-sumo without --scenario); model the observation layout (m1..m5, rule). "
        "Options as xpmarl-sumo's: agents, steps, background, net, routes, additional, fcd_output, sumo_log, "
        "rules ('training'|'testing'), stale_respawn_observation, vmas_drag, cav_type, time_to_teleport, "
        "sumo_port, sumo_host, sumo_order, render_mode (None|'human')");

  m.def("rank_by_priority", &rankByPriority, py::arg("scores"),
        "Priority scores -> rank: agent indices, highest score first; ties to the lower index");
  m.def(
      "propagate",
      [](const py::array_t<double, py::array::forcecast>& observations,
         const py::array_t<int, py::array::forcecast>& neighbours, const std::vector<int>& rank, py::object policy,
         bool sequential) {
        PythonDecisionPolicy python_policy(std::move(policy), kXpObservationSize);
        const PropagationOutcome out = propagateWithPython(observationMatrix(observations, "observations"),
                                                           neighbourList(neighbours), rank, python_policy, sequential);
        const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> seen = out.observations.cast<float>();
        return py::make_tuple(out.actions, seen);
      },
      py::arg("observations"), py::arg("neighbours"), py::arg("rank"), py::arg("policy"), py::arg("sequential") = false,
      "Action propagation: observations (n, 32|36), neighbours (n, 2) agent indices (-1: none or a SUMO vehicle), "
      "rank, policy(rows float32 (k, 36), agents list[int]) -> (k, 2). Returns (actions (n, 2), observations "
      "(n, 36) as each agent saw them)");

  py::class_<Controller>(m, "Controller")
      .def_property_readonly("name", &Controller::name)
      .def_property_readonly("is_learned", &Controller::isLearned)
      .def_property_readonly("last_rank", &Controller::lastRank)
      .def(
          "act",
          [](Controller& c, ParallelEnv& env) {
            py::dict actions = actionDict(c.act(env.env()));
            env.setDecisionRank(c.lastRank());
            return actions;
          },
          py::arg("env"),
          "Actions for the environment's last step, exactly as xpmarl-sumo's controller chooses them")
      .def(
          "act",
          [](Controller& c, const py::dict& observations, const py::dict& infos) {
            auto* learned = dynamic_cast<LearnedController*>(&c);
            if (!learned) throw Error("the rule-based controller drives on the map: call act(env)");
            const AgentInputs in = agentInputs(observations, infos);
            return actionDict(learned->act(in.observations, in.neighbours));
          },
          py::arg("observations"), py::arg("infos"),
          "Actions from the observation and info dicts of reset()/step() (infos carry the neighbours)");

  m.def("load_controller", &loadController, py::arg("name"), py::arg("policy") = "", py::arg("seed") = 0,
        py::arg("sample_actions") = false, py::arg("sequential") = false, py::arg("zero_slots") = false,
        py::arg("noise_reference_layout") = false, py::arg("models_dir") = "",
        "A controller by name (rule, m1..m5) as xpmarl-sumo builds it; policy: a policy file or 'random' "
        "(default: the shipped models/<name>.pt)");
  m.attr("known_controllers") = knownControllers();
}
