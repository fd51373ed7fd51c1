#include "sim/cav_dynamics.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace xpmarl {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

CavDynamics::CavDynamics(CavDynamicsDef def) : def_(def) {
  std::vector<std::string> problems;
  const VehicleParams& v = def_.vehicle;
  auto require = [&problems](bool ok, const char* what, double value) {
    if (ok) return;
    std::ostringstream os;
    os << what << " (got " << value << ")";
    problems.push_back(os.str());
  };
  require(positiveFinite(def_.dt), "dt must be > 0", def_.dt);
  require(std::isfinite(def_.drag) && def_.drag >= 0.0 && def_.drag < 1.0, "drag must be in [0, 1)", def_.drag);
  require(positiveFinite(v.length), "vehicle.length must be > 0", v.length);
  require(positiveFinite(v.width), "vehicle.width must be > 0", v.width);
  require(positiveFinite(v.lf), "vehicle.lf must be > 0", v.lf);
  require(positiveFinite(v.lr), "vehicle.lr must be > 0", v.lr);
  require(positiveFinite(v.max_speed), "vehicle.max_speed must be > 0", v.max_speed);
  // tan() of the steering must stay finite.
  require(positiveFinite(v.max_steering) && v.max_steering < kHalfPi, "vehicle.max_steering must be in (0, pi/2)",
          v.max_steering);
  if (!problems.empty()) {
    std::string msg = "invalid CavDynamicsDef:";
    for (const std::string& p : problems) msg += "\n  " + p;
    throw Error(msg);
  }
}

CavState CavDynamics::step(const CavState& s, double speed_cmd, double steering_cmd) const {
  if (!std::isfinite(speed_cmd) || !std::isfinite(steering_cmd)) {
    std::ostringstream os;
    os << "non-finite action (speed " << speed_cmd << ", steering " << steering_cmd << ")";
    throw Error(os.str());
  }
  const VehicleParams& v = def_.vehicle;
  const double speed = std::clamp(speed_cmd, -v.max_speed, v.max_speed);
  const double steering = std::clamp(steering_cmd, -v.max_steering, v.max_steering);
  const double dt = def_.dt;
  const PoseIncrement inc = rk4Increment(s.pose, speed, steering, dt, v);

  CavState next;
  next.steering = steering;
  if (!def_.vmas_drag) {
    next.pose.position_world = s.pose.position_world + inc.dp_world;
    next.pose.yaw = s.pose.yaw + inc.dyaw;
    next.velocity_world = inc.dp_world / dt;
    next.yaw_rate = inc.dyaw / dt;
    return next;
  }
  // SigmaRL asks VMAS for the force that would reproduce the increment in an undamped integrator; VMAS
  // scales the current velocity by (1 - drag) before adding it, which leaves exactly this update.
  Vec2 vel = inc.dp_world / dt - def_.drag * s.velocity_world;
  const double norm = vel.norm();
  if (norm > v.max_speed) vel *= v.max_speed / norm;
  const double yaw_rate = inc.dyaw / dt - def_.drag * s.yaw_rate;
  next.velocity_world = vel;
  next.yaw_rate = yaw_rate;
  next.pose.position_world = s.pose.position_world + vel * dt;
  next.pose.yaw = s.pose.yaw + yaw_rate * dt;
  return next;
}

CavState spawnState(Vec2 position_world, double yaw, double speed) {
  CavState s;
  s.pose.position_world = position_world;
  s.pose.yaw = yaw;
  s.velocity_world = speed * Vec2(std::cos(yaw), std::sin(yaw));
  return s;
}

}  // namespace xpmarl
