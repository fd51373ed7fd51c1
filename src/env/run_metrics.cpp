#include "env/run_metrics.h"

#include "core/error.h"

namespace xpmarl {

void RunMetrics::record(const CollisionReport& collisions, const std::vector<double>& speeds,
                        const std::vector<double>& centerline_distances) {
  if (speeds.size() != centerline_distances.size()) throw Error("RunMetrics: one speed and distance per agent");
  ++steps_;
  aa_ += collisions.anyAgentAgent();
  al_ += collisions.anyAgentLane();
  av_ += collisions.anyAgentVehicle();
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    speed_sum_ += speeds[i];
    distance_sum_ += centerline_distances[i];
  }
  samples_ += static_cast<std::int64_t>(speeds.size());
}

RunMetricsSummary RunMetrics::summary() const {
  RunMetricsSummary s;
  s.steps = steps_;
  if (steps_ == 0) return s;
  const double t = static_cast<double>(steps_);
  s.collision_rate_agent_agent = 100.0 * static_cast<double>(aa_) / t;
  s.collision_rate_agent_lane = 100.0 * static_cast<double>(al_) / t;
  s.collision_rate_agent_vehicle = 100.0 * static_cast<double>(av_) / t;
  s.collision_rate_total = s.collision_rate_agent_agent + s.collision_rate_agent_lane;
  if (samples_ > 0) {
    s.mean_speed = speed_sum_ / static_cast<double>(samples_);
    s.mean_centerline_distance = distance_sum_ / static_cast<double>(samples_);
    s.relative_average_speed = 100.0 * s.mean_speed / def_.reference_speed;
    s.centerline_deviation = 100.0 * s.mean_centerline_distance / def_.vehicle_width;
    s.centerline_deviation_reference =
        100.0 * s.mean_centerline_distance / (def_.reference_distance_scale * def_.vehicle_width);
  }
  return s;
}

}  // namespace xpmarl
