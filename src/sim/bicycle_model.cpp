#include "sim/bicycle_model.h"

#include <cmath>

namespace xpmarl {
namespace {

struct Rates {
  double x, y, yaw;
};

Rates rates(double yaw, double speed, double beta, double yaw_rate) {
  return {speed * std::cos(yaw + beta), speed * std::sin(yaw + beta), yaw_rate};
}

}  // namespace

double slipAngle(double steering, const VehicleParams& vehicle) {
  return std::atan(std::tan(steering) * vehicle.lr / (vehicle.lf + vehicle.lr));
}

PoseIncrement rk4Increment(const Pose& pose, double speed, double steering, double dt, const VehicleParams& vehicle) {
  const double beta = slipAngle(steering, vehicle);
  // The yaw rate does not depend on the state, so only the yaw argument changes between stages.
  const double yaw_rate = speed / (vehicle.lf + vehicle.lr) * std::cos(beta) * std::tan(steering);
  const double psi = pose.yaw;
  const Rates k1 = rates(psi, speed, beta, yaw_rate);
  const Rates k2 = rates(psi + 0.5 * dt * k1.yaw, speed, beta, yaw_rate);
  const Rates k3 = rates(psi + 0.5 * dt * k2.yaw, speed, beta, yaw_rate);
  const Rates k4 = rates(psi + dt * k3.yaw, speed, beta, yaw_rate);
  PoseIncrement inc;
  inc.dp_world = dt / 6.0 * Vec2(k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x, k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
  inc.dyaw = dt / 6.0 * (k1.yaw + 2.0 * k2.yaw + 2.0 * k3.yaw + k4.yaw);
  return inc;
}

}  // namespace xpmarl
