// The decision/priority policy observation of one agent (SPEC §4.4), a pure function of the world's vehicle
// states. Positions are taken into the ego frame (rotation by -yaw_ego about the ego CG, SPEC §4.3) and scaled by
// the SPEC §4.2 normalisers. No history, no noise, no masking (all off in the XP-MARL config).
#pragma once

#include "geometry/oriented_box.h"
#include "geometry/vec2.h"

#include <array>
#include <vector>

namespace xpmarl {

inline constexpr int kObservationSize = 32;    // base vector, also the priority-policy input (SPEC §4.5)
inline constexpr int kXpObservationSize = 36;  // + [v_nb1, delta_nb1, v_nb2, delta_nb2], raw units, zeros here
inline constexpr int kNoNeighbour = -1;

// Every vehicle of the world, agents and SUMO-driven background vehicles alike, in one indexable list.
struct VehicleView {
  OrientedBox box;                 // world frame; box.yaw is the heading used for relative rotations
  Vec2 velocity_world{0.0, 0.0};   // m/s (for CAVs the VMAS "vel")
};

// The ego agent's path features, computed by its PathTracker after the step (metres, world frame).
struct EgoFeatures {
  std::array<Vec2, 3> short_term_world;  // the 3 short-term reference points
  double center_distance = 0.0;          // CG to the long-term centre line, unsigned
  double left_distance = 0.0;            // BoundaryDistances::left
  double right_distance = 0.0;           // BoundaryDistances::right
};

struct ObservationDef {
  double position_norm = 1.6;    // 10 * L, per axis, for ego-frame points and vertices
  double speed_norm = 1.0;       // max speed
  double distance_norm = 0.45;   // 3 * lane width, for centre-line, boundary and agent distances
  int neighbours = 2;            // only 2 is supported (the 32-value layout)
};

// The 2 vehicles with the smallest centre-to-centre distance to `ego`, ascending, never the ego itself.
// Equal distances go to the lower index (torch.topk leaves the order unspecified). kNoNeighbour fills the slots
// that fewer than 3 vehicles leave empty. Throws Error if ego is not an index into all.
std::array<int, 2> nearestNeighbours(int ego, const std::vector<VehicleView>& all);

// Writes exactly kObservationSize values to out32 in SPEC §4.4 order:
//   0 |v_ego| / speed_norm (>= 0 even when reversing); 1-6 short-term points, ego frame / position_norm;
//   7 centre distance, 8 left, 9 right / distance_norm;
//   10-17 neighbour 1's vertices (SPEC §2.1 order), ego frame / position_norm;
//   18-19 |v_j| (cos, sin)(yaw_j - yaw_ego) / speed_norm; 20 centre-to-centre distance / distance_norm;
//   21-31 the same for neighbour 2.
// A missing neighbour (kNoNeighbour) is written as the reference's mask for an unobserved agent: vertices 1,
// velocity 0, distance 1 (normalised units), i.e. "far away and still". Throws Error for a bad index or
// def.neighbours != 2.
void buildObservation(int ego, const std::vector<VehicleView>& all, const EgoFeatures& features,
                      const std::array<int, 2>& neighbours, const ObservationDef& def, double* out32);

}  // namespace xpmarl
