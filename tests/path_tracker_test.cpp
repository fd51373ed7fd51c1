#include "env/path_tracker.h"

#include "core/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace xpmarl {
namespace {

// Open straight path: 9 centre points x = 0, 0.1, ..., 0.8 on y = 0; shared bounds at y = +-0.15.
ReferencePath straightPath() {
  ReferencePath p;
  p.name = "straight";
  std::vector<Vec2> c, l, r;
  for (int i = 0; i <= 8; ++i) {
    c.emplace_back(0.1 * i, 0.0);
    l.emplace_back(0.1 * i, 0.15);
    r.emplace_back(0.1 * i, -0.15);
  }
  p.center_world = Polyline(c);
  p.corridor.left_world = Polyline(l);
  p.corridor.right_world = Polyline(r);
  return p;
}

// Closed loop around a 0.4 m square, counter-clockwise, 0.2 m spacing: 8 points plus the repeated first = 9.
ReferencePath squareLoop() {
  ReferencePath p;
  p.name = "square";
  p.is_loop = true;
  const std::vector<Vec2> c{Vec2(0, 0),     Vec2(0.2, 0),   Vec2(0.4, 0), Vec2(0.4, 0.2), Vec2(0.4, 0.4),
                            Vec2(0.2, 0.4), Vec2(0, 0.4),   Vec2(0, 0.2), Vec2(0, 0)};
  p.center_world = Polyline(c);
  // Inner (left) and outer (right) bounds 0.15 m away.
  p.corridor.left_world = Polyline({Vec2(0.15, 0.15), Vec2(0.25, 0.15), Vec2(0.25, 0.25), Vec2(0.15, 0.25),
                                    Vec2(0.15, 0.15)});
  p.corridor.right_world = Polyline({Vec2(-0.15, -0.15), Vec2(0.55, -0.15), Vec2(0.55, 0.55), Vec2(-0.15, 0.55),
                                     Vec2(-0.15, -0.15)});
  return p;
}

OrientedBox cav(double x, double y, double yaw = 0.0) { return OrientedBox{Vec2(x, y), yaw, 0.16, 0.08}; }

void expectNear(const Vec2& a, const Vec2& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
}

TEST(PathTrackerTest, CenterBufferExtensionAndPadding) {
  const PathTracker t(straightPath());
  EXPECT_EQ(t.numPoints(), 9);
  EXPECT_FALSE(t.isLoop());
  ASSERT_EQ(t.capacity(), 9 + 8);
  const std::vector<Vec2>& b = t.centerBuffer();
  for (int i = 0; i < 9; ++i) expectNear(b[i], Vec2(0.1 * i, 0));
  // Point k = last + k * (last - second_to_last) = 0.8 + 0.1 k.
  for (int k = 1; k <= 6; ++k) expectNear(b[8 + k], Vec2(0.8 + 0.1 * k, 0));
  expectNear(b[15], Vec2(1.4, 0));
  expectNear(b[16], Vec2(1.4, 0));
}

TEST(PathTrackerTest, CapacityIsRaisedToPointsPlusEightAndPaddedWithTheLastExtrapolatedPoint) {
  EXPECT_EQ(PathTracker(straightPath(), 3).capacity(), 17);
  const PathTracker t(straightPath(), 40);
  ASSERT_EQ(t.capacity(), 40);
  for (int i = 15; i < 40; ++i) expectNear(t.centerBuffer()[i], Vec2(1.4, 0));
  // Bounds padded to the capacity by their last point.
  ASSERT_EQ(t.leftBoundary().size(), 40u);
  ASSERT_EQ(t.rightBoundary().size(), 40u);
  for (std::size_t i = 8; i < 40; ++i) {
    expectNear(t.leftBoundary().points()[i], Vec2(0.8, 0.15));
    expectNear(t.rightBoundary().points()[i], Vec2(0.8, -0.15));
  }
}

TEST(PathTrackerTest, LoopsAreExtendedToo) {
  const PathTracker t(squareLoop());
  EXPECT_TRUE(t.isLoop());
  ASSERT_EQ(t.capacity(), 17);
  // last (0,0), second to last (0,0.2): the extension continues straight down past the seam.
  for (int k = 1; k <= 6; ++k) expectNear(t.centerBuffer()[8 + k], Vec2(0, -0.2 * k));
}

TEST(PathTrackerTest, ClosestReturnsSegmentPlusOne) {
  const PathTracker t(straightPath());
  PathClosest c = t.closest(Vec2(0.23, 0.02));  // on segment 2 (0.2 -> 0.3)
  EXPECT_NEAR(c.distance, 0.02, 1e-12);
  EXPECT_EQ(c.index, 3);
  c = t.closest(Vec2(-0.1, 0.05));  // before the start: clamped onto segment 0
  EXPECT_NEAR(c.distance, std::hypot(0.1, 0.05), 1e-12);
  EXPECT_EQ(c.index, 1);
  c = t.closest(Vec2(0.2, 0.05));  // equidistant to segments 1 and 2: the lower wins
  EXPECT_NEAR(c.distance, 0.05, 1e-12);
  EXPECT_EQ(c.index, 2);
  EXPECT_NEAR(t.distanceToCenterLine(Vec2(0.55, -0.03)), 0.03, 1e-12);
}

TEST(PathTrackerTest, ClosestNeverPicksTheExtensionOrPadding) {
  const PathTracker t(straightPath());
  // (1.2, 0) lies exactly on the extension, but those segments carry the distance of segment n-2 = 7.
  const PathClosest c = t.closest(Vec2(1.2, 0.0));
  EXPECT_NEAR(c.distance, 0.4, 1e-12);
  EXPECT_EQ(c.index, 8);
  // Same on the loop: (0, -0.4) is on the extension; the nearest real segment is 0 at distance 0.4.
  const PathTracker loop(squareLoop());
  const PathClosest cl = loop.closest(Vec2(0.0, -0.4));
  EXPECT_NEAR(cl.distance, 0.4, 1e-12);
  EXPECT_EQ(cl.index, 1);
}

TEST(PathTrackerTest, ShortTermIndicesOnOpenPathsReadTheExtension) {
  const PathTracker t(straightPath());
  EXPECT_EQ(t.shortTermIndices(1), (std::array<int, 3>{2, 4, 6}));
  EXPECT_EQ(t.shortTermIndices(3), (std::array<int, 3>{4, 6, 8}));
  EXPECT_EQ(t.shortTermIndices(8), (std::array<int, 3>{9, 11, 13}));
  const std::array<Vec2, 3> pts = t.shortTermPoints(8);
  expectNear(pts[0], Vec2(0.9, 0));
  expectNear(pts[1], Vec2(1.1, 0));
  expectNear(pts[2], Vec2(1.3, 0));
  EXPECT_THROW(t.shortTermIndices(9), Error);
  EXPECT_THROW(t.shortTermIndices(-1), Error);
}

TEST(PathTrackerTest, ShortTermIndicesWrapAtTheLoopSeam) {
  const PathTracker t(squareLoop());  // n = 9, index 8 is the duplicate of 0
  EXPECT_EQ(t.shortTermIndices(3), (std::array<int, 3>{4, 6, 0}));  // 8 >= n-1 -> (8+1) mod 9 = 0
  EXPECT_EQ(t.shortTermIndices(5), (std::array<int, 3>{6, 0, 2}));  // 10 -> 11 mod 9 = 2
  EXPECT_EQ(t.shortTermIndices(7), (std::array<int, 3>{0, 2, 4}));
  EXPECT_EQ(t.shortTermIndices(8), (std::array<int, 3>{1, 3, 5}));  // 9 -> 1, 11 -> 3, 13 -> 5
  const std::array<Vec2, 3> pts = t.shortTermPoints(7);
  expectNear(pts[0], Vec2(0, 0));
  expectNear(pts[1], Vec2(0.4, 0));
  expectNear(pts[2], Vec2(0.4, 0.4));
  // The closest index of a point just before the seam feeds the wrap.
  const PathClosest c = t.closest(Vec2(-0.01, 0.05));  // on segment 7 ((0,0.2) -> (0,0))
  EXPECT_EQ(c.index, 8);
  EXPECT_NEAR(c.distance, 0.01, 1e-12);
}

TEST(PathTrackerTest, BoundaryDistancesAreMinOverCgMinusHalfWidthAndVertices) {
  const PathTracker t(straightPath());
  // Axis-aligned, 0.05 m left of centre: CG term 0.10 - 0.04 = 0.06 equals the vertex term.
  BoundaryDistances d = t.boundaryDistances(cav(0.4, 0.05));
  EXPECT_NEAR(d.left, 0.06, 1e-12);
  EXPECT_NEAR(d.right, 0.16, 1e-12);
  EXPECT_NEAR(d.min, 0.06, 1e-12);
  // Rotated by 0.3 rad: the front-left vertex is the closest point to the left bound.
  const double yaw = 0.3;
  const double top = 0.05 + 0.08 * std::sin(yaw) + 0.04 * std::cos(yaw);
  const double bottom = 0.05 - 0.08 * std::sin(yaw) - 0.04 * std::cos(yaw);
  d = t.boundaryDistances(cav(0.4, 0.05, yaw));
  EXPECT_NEAR(d.left, 0.15 - top, 1e-12);
  EXPECT_NEAR(d.right, bottom + 0.15, 1e-12);
  EXPECT_NEAR(d.min, 0.15 - top, 1e-12);
}

TEST(PathTrackerTest, BoundaryDistanceCgTermCanWin) {
  // A short left bound beside the box centre: CG distance 0.10 - W/2 = 0.06 beats every vertex distance.
  ReferencePath p = straightPath();
  p.corridor.left_world = Polyline({Vec2(0.39, 0.10), Vec2(0.41, 0.10)});
  const PathTracker t(p);
  const BoundaryDistances d = t.boundaryDistances(cav(0.4, 0.0));
  EXPECT_NEAR(d.left, 0.06, 1e-12);
  EXPECT_NEAR(d.right, 0.11, 1e-12);
  EXPECT_NEAR(d.min, 0.06, 1e-12);
  // Overlap makes the CG term negative.
  EXPECT_NEAR(t.boundaryDistances(cav(0.4, 0.07)).left, 0.03 - 0.04, 1e-12);
}

TEST(PathTrackerTest, CrossesBoundary) {
  const PathTracker t(straightPath());
  EXPECT_FALSE(t.crossesBoundary(cav(0.4, 0.0)));
  EXPECT_TRUE(t.crossesBoundary(cav(0.4, 0.13)));            // left vertex at 0.17
  EXPECT_TRUE(t.crossesBoundary(cav(0.4, -0.12, 0.2)));      // right
  EXPECT_FALSE(t.crossesBoundary(cav(0.4, 0.5)));            // wholly beyond: no crossing (SPEC §6.1)
  EXPECT_TRUE(t.crossesBoundary(cav(0.8, 0.15, 1.0)));       // over the last bound point (and the padding)
  EXPECT_FALSE(t.crossesBoundary(cav(1.2, 0.15)));           // beyond the bound's end
}

TEST(PathTrackerTest, EntryAndExitSegmentsOnOpenPathsOnly) {
  const PathTracker t(straightPath());
  expectNear(t.entrySegment()[0], Vec2(0, 0.15));
  expectNear(t.entrySegment()[1], Vec2(0, -0.15));
  expectNear(t.exitSegment()[0], Vec2(0.8, 0.15));
  expectNear(t.exitSegment()[1], Vec2(0.8, -0.15));
  EXPECT_TRUE(t.touchesEntry(cav(0.0, 0.0)));
  EXPECT_FALSE(t.touchesEntry(cav(0.2, 0.0)));
  EXPECT_TRUE(t.touchesExit(cav(0.85, 0.02, 0.3)));
  EXPECT_FALSE(t.touchesExit(cav(0.6, 0.0)));
  EXPECT_FALSE(t.touchesEntry(cav(-0.5, 0.0)));  // wholly beyond: not touching

  const PathTracker loop(squareLoop());
  EXPECT_FALSE(loop.touchesEntry(cav(0.0, 0.0)));
  EXPECT_FALSE(loop.touchesExit(cav(0.0, 0.0)));
}

TEST(PathTrackerTest, RejectsDegeneratePaths) {
  ReferencePath p = straightPath();
  p.center_world = Polyline({Vec2(0, 0)});
  EXPECT_THROW(PathTracker{p}, Error);
  p = straightPath();
  p.center_world = Polyline({Vec2(0, 0), Vec2(0.1, 0), Vec2(0.1, 0)});
  EXPECT_THROW(PathTracker{p}, Error);
  p = straightPath();
  p.corridor.left_world = Polyline();
  EXPECT_THROW(PathTracker{p}, Error);
}

}  // namespace
}  // namespace xpmarl
