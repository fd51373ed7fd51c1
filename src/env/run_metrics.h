#pragma once
// The evaluation metrics of one run (SPEC §6.2), accumulated step by step:
// collision rates in % of recorded steps in which at least one agent had that kind of collision (total =
// agent-agent + agent-lane, so a step with both counts twice); agent-vehicle (SUMO-driven) separately;
// relative average speed = mean over steps and agents of |v| / reference_speed (0.82 m/s), in %;
// centre-line deviation = mean distance of the CG to its path's centre line / vehicle width (0.08 m), in %.
#include <cstdint>

#include "sim/collision_checker.h"

namespace xpmarl {

struct RunMetricsDef {
  double reference_speed = 0.82;  // SigmaRL's max_speed_achievable
  double vehicle_width = 0.08;
};

struct RunMetricsSummary {
  std::int64_t steps = 0;
  double collision_rate_agent_agent = 0;    // %
  double collision_rate_agent_lane = 0;     // %
  double collision_rate_agent_vehicle = 0;  // %
  double collision_rate_total = 0;          // %, agent-agent + agent-lane
  double relative_average_speed = 0;        // %
  double centerline_deviation = 0;          // %
  double mean_speed = 0;                    // m/s
  double mean_centerline_distance = 0;      // m
};

class RunMetrics {
 public:
  explicit RunMetrics(RunMetricsDef def = {}) : def_(def) {}
  // speeds and centre-line distances: one per agent, this step.
  void record(const CollisionReport& collisions, const std::vector<double>& speeds,
              const std::vector<double>& centerline_distances);
  RunMetricsSummary summary() const;

 private:
  RunMetricsDef def_;
  std::int64_t steps_ = 0, aa_ = 0, al_ = 0, av_ = 0, samples_ = 0;
  double speed_sum_ = 0, distance_sum_ = 0;
};

}  // namespace xpmarl
