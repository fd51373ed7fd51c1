#include "env/reward.h"

#include <algorithm>
#include <cmath>

namespace xpmarl {

double shaping(double x, double x0, double x1) {
  const double inv_e = std::exp(-1.0);
  const double xc = std::clamp(x, x0, x1);
  return (std::exp(-(xc - x0) / (x1 - x0)) - inv_e) / (1.0 - inv_e);
}

RewardTerms computeReward(const RewardInput& in, const RewardDef& def) {
  RewardTerms r;
  // d_k: unnormalised vectors from the previous position to the previous short-term points (~0.16/0.32/0.48 m).
  const Vec2 move = in.position_world - in.position_prev_world;
  double progress_sum = 0.0;
  double v_proj = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec2 d = in.short_term_prev_world[k] - in.position_prev_world;
    progress_sum += def.short_term_weights[k] * move.dot(d);
    v_proj += in.velocity_world.dot(d);
  }
  v_proj /= 3.0;
  const bool forward = v_proj > 0.0;

  r.progress = progress_sum / (def.v_max * def.dt) * def.progress;
  r.speed = (forward ? 1.0 : 2.0) * v_proj / def.v_max * def.speed;
  r.reach_goal = in.reached_exit ? def.reach_goal : 0.0;
  r.near_boundary = shaping(in.boundary_distance_min, def.near_boundary_x0, def.near_boundary_x1) * def.near_boundary;
  double near = 0.0;
  for (double d : in.distances_to_other_agents) near += shaping(d, def.near_agents_x0, def.near_agents_x1);
  r.near_agents = near * def.near_agents;
  r.deviation = in.center_distance / def.deviation_scale * def.deviation;
  const double steer_excess =
      std::max(0.0, std::abs(in.steering_latest - in.steering_second_latest) - def.steering_dead_zone);
  r.steering_change = steer_excess / def.steering_divisor * def.steering_change;
  r.collision_agent = in.collision_agent ? def.collision_agent : 0.0;
  r.collision_lane = in.collision_lane ? def.collision_lane : 0.0;
  r.time = (forward ? 1.0 : -1.0) * in.velocity_world.norm() / def.v_max * def.time;

  const double sum = r.progress + r.speed + r.reach_goal + r.near_boundary + r.near_agents + r.deviation +
                     r.steering_change + r.collision_agent + r.collision_lane + r.time;
  r.total = std::clamp(sum, -1.0, 1.0);
  return r;
}

}  // namespace xpmarl
