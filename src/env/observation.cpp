#include "env/observation.h"

#include "core/error.h"

#include <cmath>
#include <limits>
#include <string>

namespace xpmarl {
namespace {

// The reference's mask values for an agent it does not observe (is_apply_mask): positions/vertices 1,
// velocity 0, distance 1, all in normalised units.
constexpr double kMaskedVertex = 1.0;
constexpr double kMaskedVelocity = 0.0;
constexpr double kMaskedDistance = 1.0;

void checkIndex(int i, const std::vector<VehicleView>& all, const char* what) {
  if (i < 0 || i >= static_cast<int>(all.size()))
    throw Error(std::string(what) + " index " + std::to_string(i) + " outside the " + std::to_string(all.size()) +
                " vehicles");
}

}  // namespace

std::array<int, 2> nearestNeighbours(int ego, const std::vector<VehicleView>& all) {
  checkIndex(ego, all, "nearestNeighbours: ego");
  std::array<int, 2> best{kNoNeighbour, kNoNeighbour};
  std::array<double, 2> best_d{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const Vec2& p = all[static_cast<std::size_t>(ego)].box.center_world;
  for (int j = 0; j < static_cast<int>(all.size()); ++j) {
    if (j == ego) continue;
    const double d = (all[static_cast<std::size_t>(j)].box.center_world - p).norm();
    // Strict comparisons: in ascending j order an equal distance never displaces an earlier index.
    if (best[0] == kNoNeighbour || d < best_d[0]) {
      best[1] = best[0];
      best_d[1] = best_d[0];
      best[0] = j;
      best_d[0] = d;
    } else if (best[1] == kNoNeighbour || d < best_d[1]) {
      best[1] = j;
      best_d[1] = d;
    }
  }
  return best;
}

void buildObservation(int ego, const std::vector<VehicleView>& all, const EgoFeatures& features,
                      const std::array<int, 2>& neighbours, const ObservationDef& def, double* out32) {
  checkIndex(ego, all, "buildObservation: ego");
  if (def.neighbours != 2)
    throw Error("buildObservation: ObservationDef::neighbours must be 2 (the 32-value layout), got " +
                std::to_string(def.neighbours));
  const VehicleView& me = all[static_cast<std::size_t>(ego)];
  const Vec2& origin = me.box.center_world;
  const double yaw = me.box.yaw;

  double* o = out32;
  *o++ = me.velocity_world.norm() / def.speed_norm;
  for (const Vec2& q : features.short_term_world) {
    const Vec2 r = toEgo(q, origin, yaw);
    *o++ = r.x() / def.position_norm;
    *o++ = r.y() / def.position_norm;
  }
  *o++ = features.center_distance / def.distance_norm;
  *o++ = features.left_distance / def.distance_norm;
  *o++ = features.right_distance / def.distance_norm;

  for (int j : neighbours) {
    if (j == kNoNeighbour) {
      for (int k = 0; k < 8; ++k) *o++ = kMaskedVertex;
      *o++ = kMaskedVelocity;
      *o++ = kMaskedVelocity;
      *o++ = kMaskedDistance;
      continue;
    }
    checkIndex(j, all, "buildObservation: neighbour");
    if (j == ego) throw Error("buildObservation: the ego cannot be its own neighbour");
    const VehicleView& other = all[static_cast<std::size_t>(j)];
    for (const Vec2& v : other.box.vertices()) {
      const Vec2 r = toEgo(v, origin, yaw);
      *o++ = r.x() / def.position_norm;
      *o++ = r.y() / def.position_norm;
    }
    // Speed magnitude along the relative heading, not the true velocity direction (SPEC §4.4 idx 18-19).
    const double speed = other.velocity_world.norm();
    const double rel_yaw = other.box.yaw - yaw;
    *o++ = speed * std::cos(rel_yaw) / def.speed_norm;
    *o++ = speed * std::sin(rel_yaw) / def.speed_norm;
    *o++ = (other.box.center_world - origin).norm() / def.distance_norm;
  }
}

}  // namespace xpmarl
