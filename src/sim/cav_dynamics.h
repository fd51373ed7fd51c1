// One 50 ms control step of a CAV: kinematic bicycle (RK4), optionally pushed through the VMAS 1.4.1
// velocity filter that SigmaRL's numbers depend on (SPEC §2.4). World frame, SI units, yaw not wrapped.
#pragma once

#include "geometry/vec2.h"
#include "sim/bicycle_model.h"
#include "sim/vehicle_params.h"

namespace xpmarl {

struct CavState {
  Pose pose;
  Vec2 velocity_world{0.0, 0.0};  // the VMAS "vel": what observations, rewards and metrics read
  double yaw_rate = 0.0;          // rad/s
  double steering = 0.0;          // clamped steering command applied in the last step, rad
  double speed() const { return velocity_world.norm(); }
};

struct CavDynamicsDef {
  VehicleParams vehicle;
  double dt = 0.05;
  // true: v_new = dp/dt - drag * v_cur (|v_new| clamped to max_speed), w_new = dyaw/dt - drag * w_cur, and the
  // pose advances by v_new*dt, w_new*dt. A constant command settles at command / (1 + drag) = 0.8 * command.
  bool vmas_drag = true;
  double drag = 0.25;
};

class CavDynamics {
 public:
  // Validates the definition and throws one Error listing every problem.
  explicit CavDynamics(CavDynamicsDef def);

  // Commands are clamped to [-max_speed, max_speed] (m/s) and [-max_steering, max_steering] (rad);
  // a non-finite command throws Error.
  CavState step(const CavState& s, double speed_cmd, double steering_cmd) const;

  const CavDynamicsDef& def() const { return def_; }

 private:
  CavDynamicsDef def_;
};

// A state at rest in yaw rate and steering, moving at `speed` (m/s, signed) along the heading.
CavState spawnState(Vec2 position_world, double yaw, double speed);

}  // namespace xpmarl
