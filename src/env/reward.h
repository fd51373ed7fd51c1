// SigmaRL's per-agent reward (SPEC §5): ten terms, weights already divided by r_norm = 100, total clamped to
// [-1, 1]. A pure function of one agent's quantities around one step. Metres, m/s, seconds, radians.
#pragma once

#include "geometry/vec2.h"

#include <array>
#include <vector>

namespace xpmarl {

struct RewardDef {
  double progress = 0.10;          // x sum_k w_k (p - p_prev).d_k / (v_max dt)
  double speed = 0.05;             // x f v_proj / v_max, f = 1 if v_proj > 0 else 2
  double reach_goal = 0.0;         // x exit-segment contact
  double near_boundary = -0.20;    // x g(d_b; near_boundary_x0, near_boundary_x1)
  double near_boundary_x0 = 0.0;
  double near_boundary_x1 = 0.0315;  // 0.9 (lane_w - W) / 2
  double near_agents = -0.20;      // x sum_j g(d_ij; near_agents_x0, near_agents_x1)
  double near_agents_x0 = 0.12;    // (L + W) / 2
  double near_agents_x1 = 0.24;    // L + W
  double deviation = -0.02;        // x d_ref / deviation_scale, unclamped
  double deviation_scale = 0.035;  // (lane_w - W) / 2
  double steering_change = -0.02;  // x max(0, |delta - delta_prev| - dead zone) / divisor
  double steering_dead_zone = 0.17453292519943295;  // 10 degrees
  double steering_divisor = 0.8726646259971648;     // 2 * 35 deg - 2 * 10 deg = 50 degrees
  double collision_agent = -1.0;
  double collision_lane = -1.0;
  double time = 0.05;              // x sign(v_proj) |v| / v_max, sign = +1 if v_proj > 0 else -1
  double v_max = 1.0;
  double dt = 0.05;
  std::array<double, 3> short_term_weights{5.0 / 9.0, 3.0 / 9.0, 1.0 / 9.0};  // linspace(1, 0.2, 3) / its sum
};

struct RewardInput {
  Vec2 position_prev_world{0.0, 0.0};  // p_prev: position before the step (the state buffer's latest)
  Vec2 position_world{0.0, 0.0};       // p: after the step
  Vec2 velocity_world{0.0, 0.0};       // v: after the step
  std::array<Vec2, 3> short_term_prev_world{Vec2(0, 0), Vec2(0, 0), Vec2(0, 0)};  // S_k from before the step
  double boundary_distance_min = 0.0;  // BoundaryDistances::min after the step
  // Centre-to-centre, m, to every other vehicle of the world snapshot: the other agents and the SUMO-driven
  // background vehicles (DESIGN: every vehicle SUMO drives is observed, checked, counted); never the ego.
  std::vector<double> distances_to_other_agents;
  double center_distance = 0.0;        // d_ref after the step
  // One-step lag: the two previously logged steering actions (rad), not the one just applied.
  double steering_latest = 0.0;
  double steering_second_latest = 0.0;
  bool collision_agent = false;  // in any collision with another agent or a background vehicle this step
  bool collision_lane = false;   // box crosses its shared left or right bound
  bool reached_exit = false;     // exit-segment contact (only weighted by reach_goal, 0 by default)
};

struct RewardTerms {
  double progress = 0, speed = 0, reach_goal = 0, near_boundary = 0, near_agents = 0, deviation = 0,
         steering_change = 0, collision_agent = 0, collision_lane = 0, time = 0;
  double total = 0;  // clamp(sum of the ten terms, -1, 1)
};

// g of SPEC §5: (exp(-(x' - x0) / (x1 - x0)) - 1/e) / (1 - 1/e), x' = clamp(x, x0, x1); 1 at x0, 0 at x1.
double shaping(double x, double x0, double x1);

RewardTerms computeReward(const RewardInput& in, const RewardDef& def = {});

}  // namespace xpmarl
