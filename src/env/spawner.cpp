#include "env/spawner.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace xpmarl {

std::pair<int, int> Spawner::pointRange(int n_points) const {
  if (rule_.range == SpawnRule::Range::FirstHalf) return {6, n_points / 2};
  return {3, n_points - 3};
}

Spawn Spawner::draw(const std::vector<ReferencePath>& paths, const std::vector<int>& candidates,
                    const std::vector<Vec2>& occupied) {
  if (candidates.empty()) throw Error("no paths to spawn agents on");
  std::uniform_int_distribution<std::size_t> pick_path(0, candidates.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < rule_.max_tries; ++attempt) {
    const int path = candidates[pick_path(rng_)];
    const std::vector<Vec2>& pts = paths.at(path).center_world.points();
    auto [lo, hi] = pointRange(static_cast<int>(pts.size()));
    if (lo >= hi || hi >= static_cast<int>(pts.size())) continue;
    const int k = std::uniform_int_distribution<int>(lo, hi - 1)(rng_);
    const Vec2 position = pts[k];
    const Vec2 d = pts[k + 1] - pts[k];
    const double yaw = std::atan2(d.y(), d.x());
    const double speed = unit(rng_) * rule_.max_speed;
    bool clear = true;
    for (const Vec2& o : occupied)
      if ((o - position).norm() < rule_.min_center_distance) clear = false;
    if (clear) return Spawn{path, k, spawnState(position, yaw, speed)};
  }
  throw PlacementError("cannot place another agent: no free spawn point after " + std::to_string(rule_.max_tries) +
              " tries (too many agents for this map, minimum spacing " +
              std::to_string(rule_.min_center_distance) + " m)");
}

}  // namespace xpmarl
