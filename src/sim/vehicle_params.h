// Size and command limits of a CAV (SPEC §2.1, 2024 values). Metres, m/s, radians.
// lf/lr: distances from the centre of gravity to the front/rear axle.
#pragma once

namespace xpmarl {

struct VehicleParams {
  double length = 0.16;
  double width = 0.08;
  double lf = 0.08;
  double lr = 0.08;
  double max_speed = 1.0;                       // command bound and velocity-norm clamp
  double max_steering = 0.6108652381980153;     // 35 degrees
};

}  // namespace xpmarl
