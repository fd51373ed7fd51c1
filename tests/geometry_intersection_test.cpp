#include "geometry/intersection.h"
#include "geometry/oriented_box.h"
#include "geometry/polyline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xpmarl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kL = 0.16;
constexpr double kW = 0.08;

OrientedBox cav(double x, double y, double yaw) { return OrientedBox{Vec2(x, y), yaw, kL, kW}; }

TEST(IntersectionTest, BoxVerticesFollowSpecOrder) {
  const OrientedBox b = cav(1.0, 2.0, 0.5 * kPi);
  const auto v = b.vertices();
  // Body (+L/2,+W/2) rotated by 90 deg is (-W/2, +L/2).
  EXPECT_NEAR((v[0] - Vec2(1.0 - 0.04, 2.0 + 0.08)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v[1] - Vec2(1.0 + 0.04, 2.0 + 0.08)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v[2] - Vec2(1.0 + 0.04, 2.0 - 0.08)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((v[3] - Vec2(1.0 - 0.04, 2.0 - 0.08)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b.frontBumper() - Vec2(1.0, 2.08)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.boundingRadius(), 0.5 * std::hypot(kL, kW), 1e-15);
}

TEST(IntersectionTest, SegmentsCrossTouchAndOverlap) {
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(1, 1), Vec2(0, 1), Vec2(1, 0)));        // X
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1)));       // parallel
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0), Vec2(0.5, 1)));    // T touch
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(2, 5)));        // shared endpoint
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(3, 0)));        // collinear overlap
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(1.5, 0), Vec2(3, 0)));     // collinear gap
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0.01), Vec2(0.5, 1)));  // near miss
  EXPECT_TRUE(segmentsIntersect(Vec2(0.5, 0), Vec2(0.5, 0), Vec2(0, 0), Vec2(1, 0)));    // point on segment
}

TEST(IntersectionTest, SeparatedBoxes) {
  EXPECT_FALSE(boxesOverlap(cav(0, 0, 0), cav(0.2, 0, 0)));
  EXPECT_FALSE(boxesOverlap(cav(0, 0, 0), cav(0, 0.09, 0)));
  // Within bounding circles but separated by a diagonal axis: only SAT on the rotated box's axes sees it.
  EXPECT_FALSE(boxesOverlap(cav(0, 0, 0), cav(0.145, 0.095, kPi / 4)));
  EXPECT_TRUE(boxesOverlap(cav(0, 0, 0), cav(0.14, 0.09, kPi / 4)));
}

TEST(IntersectionTest, TouchingBoxesCountAsOverlap) {
  EXPECT_TRUE(boxesOverlap(cav(0, 0, 0), cav(0.16, 0, 0)));   // end to end
  EXPECT_TRUE(boxesOverlap(cav(0, 0, 0), cav(0.05, 0.08, 0)));  // side by side
}

TEST(IntersectionTest, OverlapAtAngles) {
  for (int k = 0; k < 12; ++k) {
    const double yaw = k * kPi / 6;
    EXPECT_TRUE(boxesOverlap(cav(0, 0, 0.3), cav(0.1 * std::cos(yaw), 0.1 * std::sin(yaw), yaw))) << k;
  }
  EXPECT_TRUE(boxesOverlap(cav(0, 0, 0), cav(0.0, 0.1, kPi / 2)));  // T-bone: nose into the side
  EXPECT_TRUE(boxesOverlap(cav(0.0, 0.1, kPi / 2), cav(0, 0, 0)));  // symmetric
}

TEST(IntersectionTest, ContainmentIsOverlap) {
  const OrientedBox big{Vec2(1, 1), 0.7, 1.0, 0.5};
  const OrientedBox small = cav(1.02, 0.98, -0.4);
  EXPECT_TRUE(boxesOverlap(big, small));
  EXPECT_TRUE(boxesOverlap(small, big));
  // No edges cross, which is why the SPEC's edge-crossing test misses this case.
  const auto v = big.vertices();
  EXPECT_FALSE(boxCrossesPolyline(small, Polyline({v[0], v[1], v[2], v[3], v[0]})));
}

TEST(IntersectionTest, SidewaysOverlapInAdjacentLanes) {
  // Two cars in adjacent 0.15 m lanes, one drifting 0.04 m sideways: lane-based checks would not see this.
  const OrientedBox a = cav(1.0, 0.075, 0.0);
  const OrientedBox b = cav(1.05, 0.075 + 0.15 - 0.08, 0.05);
  EXPECT_TRUE(boxesOverlap(a, b));
  EXPECT_FALSE(boxesOverlap(a, cav(1.05, 0.225, 0.0)));  // both centred in their lanes
}

TEST(IntersectionTest, BoxCrossingBoundary) {
  const Polyline boundary({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0.5)});
  EXPECT_TRUE(boxCrossesPolyline(cav(0.5, 0.03, 0.2), boundary));      // partly off the road
  EXPECT_TRUE(boxCrossesPolyline(cav(1.5, 0.25, 0.0), boundary));      // over the kink's second segment
  EXPECT_FALSE(boxCrossesPolyline(cav(0.5, 0.1, 0.0), boundary));      // inside, clear of the line
  EXPECT_TRUE(boxCrossesPolyline(cav(0.5, 0.04, 0.0), boundary));      // edge touching the line
  EXPECT_FALSE(boxCrossesPolyline(cav(0.5, 0.1, 0.0), Polyline()));
}

TEST(IntersectionTest, BoxWhollyBeyondBoundaryIsNotACrossing) {
  // SPEC §6.1 counts crossings only: a box entirely on the far side (centre beyond the bound) is not flagged.
  const Polyline boundary({Vec2(0, 0), Vec2(1, 0)});
  EXPECT_FALSE(boxCrossesPolyline(cav(0.5, -0.3, 0.0), boundary));
  EXPECT_FALSE(boxCrossesPolyline(cav(1.3, 0.0, 0.0), boundary));  // past the end of an open bound
}

TEST(IntersectionTest, BoxDistanceToPolyline) {
  const Polyline boundary({Vec2(0, 0), Vec2(2, 0)});
  // Aligned box at height 0.1: vertices at 0.06, centre term 0.1 - 0.04 = 0.06.
  EXPECT_NEAR(boxDistanceToPolyline(cav(1.0, 0.1, 0.0), boundary), 0.06, 1e-12);
  // Rotated 90 deg: lowest vertices at 0.1 - 0.08 = 0.02, centre term still 0.06.
  EXPECT_NEAR(boxDistanceToPolyline(cav(1.0, 0.1, kPi / 2), boundary), 0.02, 1e-12);
  // Centre on the line: centre term goes negative (-W/2).
  EXPECT_NEAR(boxDistanceToPolyline(cav(1.0, 0.0, 0.0), boundary), -0.04, 1e-12);
}

}  // namespace
}  // namespace xpmarl
