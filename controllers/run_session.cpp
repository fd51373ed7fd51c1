#include "run_session.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/error.h"
#include "core/seed.h"
#include "event_log.h"
#include "io/paths.h"
#include "io/progress.h"
#include "live_view.h"
#include "run_values.h"

namespace xpmarl {
namespace {

CoSimulationDef coSimulationDef(const RunConfig& c) {
  CoSimulationDef def;
  SumoConnectionDef& s = def.sumo;
  s.mode = c.gui ? SumoConnectionDef::Mode::Gui
                 : (c.sumo_port > 0 ? SumoConnectionDef::Mode::Remote : SumoConnectionDef::Mode::Embedded);
  s.host = c.sumo_host;
  s.port = c.sumo_port;
  s.client_order = c.sumo_order;
  s.seed = static_cast<int>(c.seed % 2147483647ULL);
  s.fcd_output = c.fcd_output;
  s.log_file = c.sumo_log;
  s.time_to_teleport = c.time_to_teleport;
  if (c.gui) s.extra_args = {"--gui-settings-file", XPMARL_GUI_SETTINGS};  // live_view.h: a plain map
  def.dynamics.vmas_drag = c.vmas_drag;
  def.background_vehicles = c.background;
  def.background_warmup_steps = c.background_warmup;
  def.seed = c.seed * 2 + 1;  // background traffic: its own stream, apart from spawning
  return def;
}

std::string scenarioDirectory() {
  // The shipped scenarios sit in sumo_net/scenarios of the source tree the program was built from.
  return XPMARL_SCENARIO_DIR;
}

// One JSON line per agent: the observation its decision policy saw at step t, its priority position
// (0 = acted first; null without priorities) and the command it chose.
void writeObservations(std::ostream& out, int t, const Controller& controller, const std::vector<CavCommand>& actions) {
  const ObservationMatrix& obs = controller.lastDecisionObservations();
  const std::vector<int>& rank = controller.lastRank();
  std::vector<int> position(obs.rows(), -1);
  for (std::size_t k = 0; k < rank.size(); ++k) position[rank[k]] = static_cast<int>(k);
  for (int i = 0; i < obs.rows(); ++i) {
    nlohmann::json line{{"step", t}, {"agent", i}, {"rank", nullptr}};
    if (position[i] >= 0) line["rank"] = position[i];
    line["observation"] = std::vector<double>(obs.row(i).data(), obs.row(i).data() + obs.cols());
    line["action"] = {actions[i].speed, actions[i].steering};
    out << line.dump() << "\n";
  }
  if (!out) throw Error("--obs-output: write failed");
}

}  // namespace

Scenario resolveScenario(RunConfig& config) {
  Scenario s;
  if (config.scenario.empty()) {
    // A generic run is one episode of --steps steps: the scenario's own limit never ends it.
    s = genericScenario(config.net, config.routes, config.additional, config.agents, config.steps + 1);
  } else {
    s = loadScenario(config.scenario, scenarioDirectory());
    if (!config.net.empty()) s.net = config.net;
    if (!config.routes.empty()) s.routes = config.routes;
    if (!config.additional.empty()) s.additional = config.additional;
    if (config.agents > 0) s.agents = config.agents;
    if (config.steps <= 0) config.steps = s.episode_steps - 1;  // SPEC §8: 1199 recorded steps of 1200
    config.net = s.net;
    config.routes = s.routes;
    config.additional = s.additional;
    config.agents = s.agents;
    std::vector<std::string> problems;
    for (const auto& f : std::vector<std::string>{s.net}) checkReadableFile("scenario net", f, problems);
    for (const auto& f : s.routes) checkReadableFile("scenario routes", f, problems);
    for (const auto& f : s.additional) checkReadableFile("scenario additional", f, problems);
    if (!problems.empty()) throw ConfigError(problems);
  }
  // An explicit type wins over the scenario's, also when it is the default's name.
  if (!config.cav_type.empty()) s.vehicle_type = config.cav_type;
  config.cav_type = s.vehicle_type;
  return s;
}

EnvDef envDefFor(RunConfig& config) {
  EnvDef def;
  def.scenario = resolveScenario(config);
  def.cosim = coSimulationDef(config);
  def.stale_respawn_observation = config.stale_respawn_observation;
  return def;
}

RunResult runSession(const RunConfig& config_in, Controller& controller, std::ostream* progress) {
  RunConfig config = config_in;
  const EnvDef def = envDefFor(config);
  XpEnv env(def);
  RunResult result;
  for (ContactKind k : {ContactKind::CavRanIntoVehicle, ContactKind::VehicleRanIntoCav, ContactKind::Crossing,
                        ContactKind::Lateral})
    result.agent_vehicle_contacts[contactKindName(k)] = 0;
  result.config = config;
  result.scenario = def.scenario.name;
  result.sumo_version = env.sim().sumo().version();
  result.controller = controller.name();
  result.learned_policy = controller.isLearned();

  std::uint64_t episode = 0;
  env.reset(config.seed);
  std::unique_ptr<EventLog> events;
  if (!config.events_output.empty()) {
    events = std::make_unique<EventLog>(config.events_output);
    events->reset(env, -1, 0);
  }
  RunMetrics metrics;
  ProgressDef progress_def;
  progress_def.total = config.steps;
  ProgressLine line(config.progress ? progress : nullptr, progress_def);
  std::ofstream obs_out;
  if (!config.obs_output.empty()) {
    obs_out.open(config.obs_output, std::ios::trunc);
    if (!obs_out) throw Error("--obs-output '" + config.obs_output + "': cannot write");
  }
  std::unique_ptr<LiveView> view;
  if (config.gui) {
    LiveViewDef view_def;
    view_def.realtime = config.realtime;
    view_def.screenshot_dir = config.screenshot_dir;
    view_def.screenshot_every = config.screenshot_every;
    if (!config.screenshot_dir.empty()) std::filesystem::create_directories(config.screenshot_dir);
    view = std::make_unique<LiveView>(view_def, env.sim().sumo());
    view->start(env);
  }
  int done = 0;  // complete steps: recorded, and the next episode's reset made where one ended
  try {
    for (int t = 0; t < config.steps; ++t) {
      const std::vector<CavCommand> actions = controller.act(env);
      if (obs_out.is_open()) writeObservations(obs_out, t, controller, actions);
      std::vector<std::array<int, 2>> decision_neighbours;
      if (view) decision_neighbours = env.last().neighbours;
      const EnvStep& st = env.step(actions);
      if (view) view->update(env, t + 1, controller.lastRank(), decision_neighbours);
      if (events) events->step(env, t, static_cast<int>(episode), actions);
      metrics.record(st.collisions, st.speeds, st.centerline_distances);
      result.sumo_collisions += static_cast<std::int64_t>(st.sumo_collisions.size());
      for (bool r : st.respawned) result.respawns += r;
      for (double r : st.rewards) result.reward_sum += r;
      for (const CollisionRecord& c : st.collision_records)
        if (c.agent_vehicle) ++result.agent_vehicle_contacts[contactKindName(c.contact)];
      result.world_vehicles_mean += static_cast<double>(env.sim().background().size());
      result.background_running_mean += env.sim().runningOwnBackground();
      result.background_running_max = std::max(result.background_running_max, env.sim().runningOwnBackground());
      if (st.done && t + 1 < config.steps) {
        ++result.episodes;
        env.reset(episodeSeed(config.seed, ++episode));
        if (events) events->reset(env, t, static_cast<int>(episode));
      }
      done = t + 1;
      line.update(done);
    }
  } catch (const std::exception& e) {
    // std::exception, not only Error: whatever stops the run (a LibTorch error too) leaves the outputs whole.
    result.failure = RunFailure{done, oneLine(e.what())};
  }
  line.finish(done);
  if (events) {
    try {
      if (result.failure) events->fail(done); else events->close(done);
    } catch (const Error& e) {
      if (!result.failure) throw;
      result.failure->message += std::string("; then ") + e.what();
    }
  }
  if (done > 0) {
    result.world_vehicles_mean /= done;
    result.background_running_mean /= done;
  }
  result.wall_seconds = line.elapsedSeconds();
  result.metrics = metrics.summary();
  env.sim().sumo().close();  // SUMO ends its FCD file: valid XML up to the last full step
  if (result.failure) throw RunFailed(std::move(result));
  return result;
}

RunFailed::RunFailed(RunResult partial_result)
    : Error("step " + std::to_string(partial_result.failure->step) + " of " +
            std::to_string(partial_result.config.steps) + " failed: " + partial_result.failure->message),
      partial(std::move(partial_result)) {}

std::string backgroundShortfall(const RunResult& r) {
  const int asked = r.config.background;
  if (asked <= 0 || r.background_running_mean >= 0.95 * asked) return "";
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "--background %d: %.1f of them drove on average (at most %d); SUMO found no room to insert the rest",
                asked, r.background_running_mean, r.background_running_max);
  return buf;
}

nlohmann::json toJson(const RunFailure& f) { return {{"step", f.step}, {"message", f.message}}; }

RunFailure runFailureFromJson(const nlohmann::json& j) {
  return {j.at("step").get<int>(), j.at("message").get<std::string>()};
}

nlohmann::json toJson(const RunResult& r) {
  nlohmann::json j{{"agents", r.config.agents},
                   {"controller", r.controller},
                   {"learned_policy", r.learned_policy},
                   {"agent_vehicle_contacts", r.agent_vehicle_contacts},
                   {"world_vehicles_mean", r.world_vehicles_mean},
                   {"background_running_mean", r.background_running_mean},
                   {"background_running_max", r.background_running_max},
                   {"scenario", r.scenario},
                   {"sumo_version", r.sumo_version},
                   {"seed", r.config.seed},
                   {"wall_seconds", r.wall_seconds},
                   {"complete", !r.failure},
                   {"failure", r.failure ? toJson(*r.failure) : nlohmann::json(nullptr)},
                   {"config", toJson(r.config)}};
  for (const RunValueDef& d : runValueDefs()) {
    const double v = d.of(r);
    j[d.key] = d.integer ? nlohmann::json(static_cast<std::int64_t>(v)) : nlohmann::json(v);
  }
  return j;
}

}  // namespace xpmarl
