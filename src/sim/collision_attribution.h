#pragma once
// Who hit whom in an agent-vehicle collision (a CAV and a SUMO-driven vehicle overlapping), from the two
// boxes and velocities at the step the contact began, cross-checked with SUMO's own collision record of the
// pair when it has one (SUMO names a collider and a victim for its rear-end and junction collisions):
//   CavRanIntoVehicle   the CAV's front is in contact and the vehicle is ahead of the CAV, in about its
//                       direction (|heading difference| < 45 deg), closing in the CAV's frame
//   VehicleRanIntoCav   the same with the roles swapped (a SUMO vehicle from behind)
//   Crossing            headings differ by 45..135 deg (a junction conflict, a cut across)
//   Lateral             side by side or head-on, headings within 45 deg of parallel or anti-parallel, neither
//                       rear-ending the other (a sideways squeeze, a swerve into the next lane, a head-on)
// World frame, m, rad, m/s.
#include <string>

#include "geometry/oriented_box.h"
#include "sim/sumo_bridge.h"

namespace xpmarl {

enum class ContactKind { CavRanIntoVehicle, VehicleRanIntoCav, Crossing, Lateral };
const char* contactKindName(ContactKind k);  // "cav_into_vehicle", "vehicle_into_cav", "crossing", "lateral"

struct ContactParty {
  OrientedBox box;
  Vec2 velocity_world{0, 0};
};

// sumo: SUMO's record of a collision between the two this step, or nullptr. A rear-end record of SUMO's
// decides the direction (its collider ran into its victim); otherwise the geometry decides.
ContactKind attributeContact(const ContactParty& cav, const std::string& cav_sumo_id, const ContactParty& vehicle,
                             const std::string& vehicle_sumo_id, const SumoCollision* sumo);

}  // namespace xpmarl
