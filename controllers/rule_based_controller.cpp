#include "rule_based_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace xpmarl {
namespace {

struct Obstacle {
  Vec2 center_world;
  int agent = -1;  // -1: a SUMO-driven vehicle
};

}  // namespace

std::string ruleDefProblem(const RuleBasedControllerDef& def) {
  for (const auto& [name, value] : {std::pair<const char*, double>{"lookahead", def.lookahead},
                                    {"cruise_speed", def.cruise_speed},
                                    {"watch_length", def.watch_length},
                                    {"watch_half_width", def.watch_half_width},
                                    {"gap_gain", def.gap_gain}})
    if (!(value > 0) || !std::isfinite(value)) return std::string(name) + " must be a number > 0";
  if (!(def.standstill_gap >= 0) || !std::isfinite(def.standstill_gap)) return "standstill_gap must be a number >= 0";
  return "";
}

bool hasBaselineLookahead(const RuleBasedControllerDef& def) {
  return def.lookahead == RuleBasedControllerDef{}.lookahead;
}

RuleBasedController::RuleBasedController(RuleBasedControllerDef def) : def_(def) {
  if (const std::string problem = ruleDefProblem(def_); !problem.empty()) throw Error("rule-based controller: " + problem);
}

std::string RuleBasedController::name() const {
  std::string lookahead;
  if (!hasBaselineLookahead(def_)) {
    std::ostringstream os;
    os << "; look-ahead " << def_.lookahead << " m";
    lookahead = os.str();
  }
  return "rule-based (path following + gap keeping" + lookahead + "; not a learned policy)";
}

std::vector<CavCommand> RuleBasedController::act(const XpEnv& env) {
  last_observations_ = env.last().observations;  // not used by the rules; logged for --obs-output
  return act(env.sim());
}

std::vector<CavCommand> RuleBasedController::act(const CoSimulation& world) {
  const int n = world.agentCount();
  const VehicleParams& vehicle = world.dynamics().def().vehicle;
  std::vector<Obstacle> obstacles;
  for (int i = 0; i < n; ++i) obstacles.push_back({world.agentState(i).pose.position_world, i});
  for (const BackgroundVehicle& b : world.background()) obstacles.push_back({b.box.center_world, -1});

  // Free distance ahead of agent i to obstacle o, or a negative value if o is not in i's watch box.
  auto gapAhead = [&](int i, const Obstacle& o) {
    const Pose& pose = world.agentState(i).pose;
    const Vec2 r = toEgo(o.center_world, pose.position_world, pose.yaw);
    const double front = 0.5 * vehicle.length;
    if (r.x() <= 0 || r.x() > front + def_.watch_length || std::abs(r.y()) > def_.watch_half_width) return -1.0;
    return std::max(0.0, r.x() - vehicle.length);
  };

  std::vector<CavCommand> commands(n);
  for (int i = 0; i < n; ++i) {
    const CavState& s = world.agentState(i);
    const ReferencePath& path = world.paths()[world.agentPath(i)];
    const Polyline& line = path.center_world;
    double target_s = line.arcLength(line.closest(s.pose.position_world)) + def_.lookahead;
    if (path.is_loop && target_s > line.length()) target_s -= line.length();
    // Pure pursuit from the rear axle (the bicycle's centre of rotation), so curves are not cut.
    const Vec2 heading(std::cos(s.pose.yaw), std::sin(s.pose.yaw));
    const Vec2 rear = s.pose.position_world - vehicle.lr * heading;
    const Vec2 target = toEgo(line.pointAt(target_s), rear, s.pose.yaw);
    const double alpha = std::atan2(target.y(), target.x());
    const double wheelbase = vehicle.lf + vehicle.lr;
    const double steering = std::atan(2.0 * wheelbase * std::sin(alpha) / std::max(target.norm(), 1e-3));

    double speed = def_.cruise_speed * (1.0 - 0.4 * std::min(1.0, std::abs(steering) / vehicle.max_steering));
    for (const Obstacle& o : obstacles) {
      if (o.agent == i) continue;
      const double gap = gapAhead(i, o);
      if (gap < 0) continue;
      // Mutual blocking between two agents: the lower index keeps going.
      if (o.agent > i && gapAhead(o.agent, obstacles[i]) >= 0) continue;
      speed = std::min(speed, std::max(0.0, def_.gap_gain * (gap - def_.standstill_gap)));
    }
    commands[i] = {speed, std::clamp(steering, -vehicle.max_steering, vehicle.max_steering)};
  }
  return commands;
}

}  // namespace xpmarl
