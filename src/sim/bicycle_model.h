// Kinematic bicycle, centre-of-gravity reference (SPEC §2.3, Polack et al. 2017), integrated by one RK4 step
// with speed (m/s, signed) and steering (rad) held constant. Pose in the world frame; yaw is not wrapped.
#pragma once

#include "geometry/vec2.h"
#include "sim/vehicle_params.h"

namespace xpmarl {

struct Pose {
  Vec2 position_world{0.0, 0.0};
  double yaw = 0.0;
};

struct PoseIncrement {
  Vec2 dp_world{0.0, 0.0};
  double dyaw = 0.0;
};

// Slip angle at the CG: atan(tan(steering) * lr / (lf + lr)).
double slipAngle(double steering, const VehicleParams& vehicle);

// Change of pose over dt. No clamping here: the caller passes admissible commands.
PoseIncrement rk4Increment(const Pose& pose, double speed, double steering, double dt, const VehicleParams& vehicle);

}  // namespace xpmarl
