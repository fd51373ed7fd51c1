#pragma once
// Initial states of agents (SPEC §3.1): a path drawn uniformly from the candidates, a centre-line point
// index drawn uniformly from the scenario's range, the heading of that point's segment, and a speed
// U[0, 1) * max_speed along it. A draw is rejected while its centre is closer than min_center_distance to
// any occupied position; after max_tries rejections the map is declared full (PlacementError), never an endless
// loop.
#include <cstdint>
#include <random>
#include <vector>

#include "core/error.h"
#include "map/reference_path.h"
#include "sim/cav_dynamics.h"

namespace xpmarl {

struct SpawnRule {
  enum class Range { AwayFromEnds, FirstHalf };
  Range range = Range::AwayFromEnds;  // AwayFromEnds: [3, n-3) (CPM_entire); FirstHalf: [6, n/2) (CPM_mixed)
  double min_center_distance = 0.2147;  // 1.2 * diagonal of the 0.16 x 0.08 m box
  double max_speed = 1.0;
  int max_tries = 20000;
};

// No free spawn point within max_tries draws (the map is full): the one failure a caller may retry.
struct PlacementError : Error {
  using Error::Error;
};

struct Spawn {
  int path = -1;
  int point = -1;  // centre-line point index
  CavState state;
};

class Spawner {
 public:
  Spawner(SpawnRule rule, std::uint64_t seed) : rule_(rule), rng_(seed) {}

  // Valid index range [lo, hi) of spawn points on a path with n centre points; empty if lo >= hi.
  std::pair<int, int> pointRange(int n_points) const;

  // candidates: indices into paths. occupied: centres that must be kept clear.
  Spawn draw(const std::vector<ReferencePath>& paths, const std::vector<int>& candidates,
             const std::vector<Vec2>& occupied);

 private:
  SpawnRule rule_;
  std::mt19937_64 rng_;
};

}  // namespace xpmarl
