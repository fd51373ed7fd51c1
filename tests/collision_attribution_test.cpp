// Who hit whom in agent-vehicle contacts (sim/collision_attribution.h): geometry cases and SUMO's record.
#include "sim/collision_attribution.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xpmarl {
namespace {

ContactParty party(double x, double y, double yaw, double speed) {
  return {OrientedBox{Vec2(x, y), yaw, 0.16, 0.08}, speed * Vec2(std::cos(yaw), std::sin(yaw))};
}

ContactKind kind(const ContactParty& cav, const ContactParty& veh, const SumoCollision* s = nullptr) {
  return attributeContact(cav, "cav0.0", veh, "bg3", s);
}

TEST(CollisionAttribution, RearEndsBothWays) {
  // Same lane along +x, overlapping by 1 cm.
  EXPECT_EQ(kind(party(0, 0, 0, 0.8), party(0.15, 0.005, 0.02, 0.2)), ContactKind::CavRanIntoVehicle);
  EXPECT_EQ(kind(party(0.15, 0, 0, 0.2), party(0, 0.005, 0, 0.8)), ContactKind::VehicleRanIntoCav);
}

TEST(CollisionAttribution, CrossingAndLateral) {
  EXPECT_EQ(kind(party(0, 0, 0, 0.8), party(0.05, 0.08, -M_PI / 2, 0.8)), ContactKind::Crossing);
  EXPECT_EQ(kind(party(0, 0, 0, 0.8), party(0.05, 0.07, 0.1, 0.8)), ContactKind::Lateral);   // side by side
  EXPECT_EQ(kind(party(0, 0, 0, 0.8), party(0.14, 0.02, M_PI, 0.8)), ContactKind::Lateral);  // head-on
}

TEST(CollisionAttribution, SumosRearEndRecordDecidesTheDirection) {
  // Geometry alone cannot tell (side by side), SUMO's record names the collider.
  const SumoCollision by_vehicle{"bg3", "cav0.0", "collision", "L1_0"};
  const SumoCollision by_cav{"cav0.0", "bg3", "collision", "L1_0"};
  const ContactParty cav = party(0, 0, 0, 0.5), veh = party(0.02, 0.07, 0, 0.5);
  EXPECT_EQ(kind(cav, veh, &by_vehicle), ContactKind::VehicleRanIntoCav);
  EXPECT_EQ(kind(cav, veh, &by_cav), ContactKind::CavRanIntoVehicle);
  // A junction record of SUMO's names no rear-ender: the geometry decides.
  const SumoCollision junction{"bg3", "cav0.0", "junction", ":J_0_0"};
  EXPECT_EQ(kind(party(0, 0, 0, 0.8), party(0.05, 0.08, -M_PI / 2, 0.8), &junction), ContactKind::Crossing);
}

}  // namespace
}  // namespace xpmarl
