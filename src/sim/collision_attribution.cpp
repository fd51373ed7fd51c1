#include "sim/collision_attribution.h"

#include <cmath>

namespace xpmarl {
namespace {

constexpr double kQuarterTurn = M_PI / 4;  // 45 deg

double wrapped(double a) { return std::remainder(a, 2 * M_PI); }

// `other` lies ahead of `self` (its centre in front of self's centre along self's heading, within the
// lateral reach of the two boxes) and the gap closes.
bool rearEnds(const ContactParty& self, const ContactParty& other) {
  const Vec2 heading(std::cos(self.box.yaw), std::sin(self.box.yaw));
  const Vec2 left(-heading.y(), heading.x());
  const Vec2 d = other.box.center_world - self.box.center_world;
  const double ahead = d.dot(heading), side = std::abs(d.dot(left));
  const double closing = (self.velocity_world - other.velocity_world).dot(heading);
  return ahead > 0.25 * (self.box.length + other.box.length) && side < 0.5 * (self.box.width + other.box.width) &&
         closing >= 0;
}

}  // namespace

const char* contactKindName(ContactKind k) {
  switch (k) {
    case ContactKind::CavRanIntoVehicle: return "cav_into_vehicle";
    case ContactKind::VehicleRanIntoCav: return "vehicle_into_cav";
    case ContactKind::Crossing: return "crossing";
    case ContactKind::Lateral: return "lateral";
  }
  return "?";
}

ContactKind attributeContact(const ContactParty& cav, const std::string& cav_sumo_id, const ContactParty& vehicle,
                             const std::string& vehicle_sumo_id, const SumoCollision* sumo) {
  if (sumo && sumo->type == "collision") {  // SUMO's rear-end type: collider ran into victim
    if (sumo->collider == cav_sumo_id && sumo->victim == vehicle_sumo_id) return ContactKind::CavRanIntoVehicle;
    if (sumo->collider == vehicle_sumo_id && sumo->victim == cav_sumo_id) return ContactKind::VehicleRanIntoCav;
  }
  const double turn = std::abs(wrapped(vehicle.box.yaw - cav.box.yaw));
  if (turn > kQuarterTurn && turn < 3 * kQuarterTurn) return ContactKind::Crossing;
  if (turn <= kQuarterTurn) {
    if (rearEnds(cav, vehicle)) return ContactKind::CavRanIntoVehicle;
    if (rearEnds(vehicle, cav)) return ContactKind::VehicleRanIntoCav;
  }
  return ContactKind::Lateral;
}

}  // namespace xpmarl
