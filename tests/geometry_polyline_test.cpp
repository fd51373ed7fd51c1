#include "core/error.h"
#include "geometry/polyline.h"
#include "geometry/vec2.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xpmarl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An L: 2 m along +x, then 1 m along +y.
Polyline lShape() { return Polyline({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1)}); }

TEST(PolylineVec2Test, WrapAngleRange) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5 * kPi - 4 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(wrapAngle(0.3), 0.3);
}

TEST(PolylineVec2Test, ToEgoRotatesByMinusYaw) {
  const Vec2 ego = toEgo(Vec2(1, 2), Vec2(1, 1), 0.5 * kPi);  // point straight ahead of an observer facing +y
  EXPECT_NEAR(ego.x(), 1.0, 1e-12);
  EXPECT_NEAR(ego.y(), 0.0, 1e-12);
  const Vec2 left = toEgo(Vec2(0, 1), Vec2(1, 1), 0.5 * kPi);
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 1.0, 1e-12);
  const Vec2 back = rotate(ego, 0.5 * kPi) + Vec2(1, 1);
  EXPECT_NEAR((back - Vec2(1, 2)).norm(), 0.0, 1e-12);
}

TEST(PolylineTest, LengthAndPointAt) {
  const Polyline p = lShape();
  EXPECT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p.length(), 3.0);
  EXPECT_TRUE((p.pointAt(0.5) - Vec2(0.5, 0)).norm() < 1e-12);
  EXPECT_TRUE((p.pointAt(2.5) - Vec2(2, 0.5)).norm() < 1e-12);
  EXPECT_TRUE((p.pointAt(-1.0) - Vec2(0, 0)).norm() < 1e-12);  // clamped
  EXPECT_TRUE((p.pointAt(10.0) - Vec2(2, 1)).norm() < 1e-12);
}

TEST(PolylineTest, HeadingAtUsesFollowingSegmentAtVertex) {
  const Polyline p = lShape();
  EXPECT_DOUBLE_EQ(p.headingAt(1.0), 0.0);
  EXPECT_DOUBLE_EQ(p.headingAt(2.0), 0.5 * kPi);
  EXPECT_DOUBLE_EQ(p.headingAt(3.0), 0.5 * kPi);
  EXPECT_DOUBLE_EQ(p.headingAt(99.0), 0.5 * kPi);
}

TEST(PolylineTest, HeadingSkipsDegenerateSegments) {
  const Polyline p({Vec2(0, 0), Vec2(0, 0), Vec2(0, 1), Vec2(0, 1)});
  EXPECT_DOUBLE_EQ(p.headingAt(0.0), 0.5 * kPi);
  EXPECT_DOUBLE_EQ(p.headingAt(1.0), 0.5 * kPi);
}

TEST(PolylineTest, ClosestPointClampsAndReportsSegment) {
  const Polyline p = lShape();
  const ClosestPoint c = p.closest(Vec2(1.0, -0.3));
  EXPECT_EQ(c.segment, 0u);
  EXPECT_NEAR(c.t, 0.5, 1e-12);
  EXPECT_NEAR(c.distance, 0.3, 1e-12);
  EXPECT_NEAR(p.arcLength(c), 1.0, 1e-12);

  const ClosestPoint d = p.closest(Vec2(2.4, 0.75));
  EXPECT_EQ(d.segment, 1u);
  EXPECT_NEAR(d.t, 0.75, 1e-12);
  EXPECT_NEAR(d.distance, 0.4, 1e-12);
  EXPECT_NEAR(p.arcLength(d), 2.75, 1e-12);

  const ClosestPoint before = p.closest(Vec2(-1.0, 0.0));  // clamped to the start
  EXPECT_EQ(before.segment, 0u);
  EXPECT_DOUBLE_EQ(before.t, 0.0);
  EXPECT_NEAR(before.distance, 1.0, 1e-12);
  EXPECT_NEAR(p.distance(Vec2(2, 3)), 2.0, 1e-12);
}

TEST(PolylineTest, ClosestTieGoesToLowestSegment) {
  const Polyline p = lShape();
  // Equidistant from the end of segment 0 and the start of segment 1 (both the corner).
  const ClosestPoint c = p.closest(Vec2(3, -1));
  EXPECT_EQ(c.segment, 0u);
  EXPECT_DOUBLE_EQ(c.t, 1.0);
  EXPECT_NEAR(p.arcLength(c), 2.0, 1e-12);
}

TEST(PolylineTest, EmptyAndSinglePoint) {
  const Polyline empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_DOUBLE_EQ(empty.length(), 0.0);
  EXPECT_THROW(empty.closest(Vec2(0, 0)), Error);
  EXPECT_THROW(empty.pointAt(0.0), Error);
  const Polyline one({Vec2(1, 1)});
  EXPECT_NEAR(one.distance(Vec2(4, 5)), 5.0, 1e-12);
  EXPECT_THROW(one.offset(0.1), Error);
}

TEST(PolylineTest, OffsetLeftIsPositiveWithMiter) {
  const Polyline left = lShape().offset(0.1);
  ASSERT_EQ(left.size(), 3u);
  EXPECT_NEAR((left.points()[0] - Vec2(0, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((left.points()[1] - Vec2(1.9, 0.1)).norm(), 0.0, 1e-12);  // miter: inside corner
  EXPECT_NEAR((left.points()[2] - Vec2(1.9, 1.0)).norm(), 0.0, 1e-12);
  const Polyline right = lShape().offset(-0.1);
  EXPECT_NEAR((right.points()[1] - Vec2(2.1, -0.1)).norm(), 0.0, 1e-12);  // outside corner
  // Away from the outside corner (where the miter tip sits farther out) the offset is exactly |lateral| away.
  EXPECT_NEAR(right.length(), 3.2, 1e-12);
  for (double s = 0.05; s < right.length(); s += 0.1)
    if (std::abs(s - right.arcLengthAtVertex(1)) > 0.15) {
      EXPECT_NEAR(lShape().distance(right.pointAt(s)), 0.1, 1e-12);
    }
}

TEST(PolylineTest, OffsetClosedLoopMitersTheJoin) {
  const Polyline square({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)});
  ASSERT_TRUE(square.isClosed());
  const Polyline inner = square.offset(0.1);  // counter-clockwise, so left is inside
  EXPECT_NEAR((inner.points()[0] - Vec2(0.1, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((inner.points()[4] - Vec2(0.1, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(inner.length(), 3.2, 1e-12);
}

TEST(PolylineTest, ConcatenateDropsDuplicateJoints) {
  const Polyline a({Vec2(0, 0), Vec2(1, 0)});
  const Polyline b({Vec2(1.00005, 0), Vec2(2, 0)});
  const Polyline c({Vec2(2.1, 0), Vec2(3, 0)});
  const Polyline joined = Polyline::concatenate({a, b, c});
  ASSERT_EQ(joined.size(), 5u);
  EXPECT_EQ(joined.points()[1], Vec2(1, 0));  // the earlier point is kept as given
  EXPECT_EQ(joined.points()[2], Vec2(2, 0));
  EXPECT_EQ(joined.points()[3], Vec2(2.1, 0));
  EXPECT_EQ(Polyline::concatenate({a, b}, 1e-6).size(), 4u);
  EXPECT_TRUE(Polyline::concatenate({}).empty());
}

}  // namespace
}  // namespace xpmarl
