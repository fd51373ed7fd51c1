#pragma once
// The evaluation metrics of one run (SPEC §6.2), accumulated step by step:
// collision rates in % of recorded steps in which at least one agent had that kind of collision (total =
// agent-agent + agent-lane, so a step with both counts twice); agent-vehicle (SUMO-driven) separately;
// relative average speed = mean over steps and agents of |v| / reference_speed (0.82 m/s), in %;
// centre-line deviation = mean distance d of the CG to its path's centre line / vehicle width (0.08 m), in %.
// The reference evaluation (SigmaRL) reports another number under the same name: it divides its observation
// value of d, already normalised by 0.45 m, by the width again, i.e. d / (0.45 * 0.08) in its units, 1/0.45 =
// 2.2x ours. It is kept apart as centerline_deviation_reference, for comparisons with the reference's tables.
#include <cstdint>

#include "sim/collision_checker.h"

namespace xpmarl {

struct RunMetricsDef {
  double reference_speed = 0.82;  // SigmaRL's max_speed_achievable
  double vehicle_width = 0.08;
  double reference_distance_scale = 0.45;  // SigmaRL's normaliser of d in its observation
};

struct RunMetricsSummary {
  std::int64_t steps = 0;
  double collision_rate_agent_agent = 0;    // %
  double collision_rate_agent_lane = 0;     // %
  double collision_rate_agent_vehicle = 0;  // %
  double collision_rate_total = 0;          // %, agent-agent + agent-lane
  double relative_average_speed = 0;        // %
  double centerline_deviation = 0;          // %, mean d / vehicle_width
  double centerline_deviation_reference = 0;  // %, mean d / (reference_distance_scale * vehicle_width)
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
