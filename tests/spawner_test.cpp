#include "env/spawner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace xpmarl {
namespace {

constexpr double kSpacing = 0.08;
constexpr double kPi = 3.14159265358979323846;

// n points every 0.08 m along +x from (x0, y0).
ReferencePath straightPath(int n, double x0 = 0.0, double y0 = 0.0) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(x0 + i * kSpacing, y0);
  ReferencePath p;
  p.name = "straight";
  p.center_world = Polyline(std::move(pts));
  return p;
}

// n points every 0.08 m of arc, counter-clockwise on a circle of radius 1 about (cx, cy).
ReferencePath arcPath(int n, double cx = 0.0, double cy = 0.0) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(cx + std::cos(i * kSpacing), cy + std::sin(i * kSpacing));
  ReferencePath p;
  p.name = "arc";
  p.center_world = Polyline(std::move(pts));
  return p;
}

// Index of the centre point equal to position, or -1.
int pointIndex(const ReferencePath& path, const Vec2& position) {
  const auto& pts = path.center_world.points();
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i] == position) return static_cast<int>(i);
  return -1;
}

void expectOnPath(const ReferencePath& path, const Spawn& s, int lo, int hi, double max_speed) {
  const int k = pointIndex(path, s.state.pose.position_world);
  ASSERT_GE(k, lo);
  ASSERT_LT(k, hi);
  const auto& pts = path.center_world.points();
  const Vec2 d = pts[k + 1] - pts[k];
  EXPECT_EQ(s.state.pose.yaw, std::atan2(d.y(), d.x()));
  EXPECT_GE(s.state.speed(), 0.0);
  EXPECT_LT(s.state.speed(), max_speed);
  // The velocity points along the heading.
  EXPECT_NEAR(s.state.velocity_world.x(), s.state.speed() * std::cos(s.state.pose.yaw), 1e-12);
  EXPECT_NEAR(s.state.velocity_world.y(), s.state.speed() * std::sin(s.state.pose.yaw), 1e-12);
  EXPECT_EQ(s.state.yaw_rate, 0.0);
  EXPECT_EQ(s.state.steering, 0.0);
}

TEST(SpawnerTest, PointRanges) {
  SpawnRule away;
  EXPECT_EQ(Spawner(away, 1).pointRange(100), std::make_pair(3, 97));
  EXPECT_EQ(Spawner(away, 1).pointRange(7), std::make_pair(3, 4));
  SpawnRule first;
  first.range = SpawnRule::Range::FirstHalf;
  EXPECT_EQ(Spawner(first, 1).pointRange(100), std::make_pair(6, 50));
  EXPECT_EQ(Spawner(first, 1).pointRange(13), std::make_pair(6, 6));  // empty
}

TEST(SpawnerTest, AwayFromEndsOnAStraightPath) {
  const std::vector<ReferencePath> paths{straightPath(20)};
  Spawner spawner(SpawnRule{}, 11);
  std::vector<int> hits(20, 0);
  for (int i = 0; i < 2000; ++i) {
    const Spawn s = spawner.draw(paths, {0}, {});
    EXPECT_EQ(s.path, 0);
    expectOnPath(paths[0], s, 3, 17, 1.0);
    EXPECT_EQ(s.state.pose.yaw, 0.0);
    ++hits[pointIndex(paths[0], s.state.pose.position_world)];
  }
  // Every index of [3, 17) is reached, nothing outside it.
  for (int k = 0; k < 20; ++k) {
    if (k >= 3 && k < 17)
      EXPECT_GT(hits[k], 0) << k;
    else
      EXPECT_EQ(hits[k], 0) << k;
  }
}

TEST(SpawnerTest, FirstHalfOnAnArcWithSegmentHeading) {
  const std::vector<ReferencePath> paths{arcPath(40)};
  SpawnRule rule;
  rule.range = SpawnRule::Range::FirstHalf;
  rule.max_speed = 0.5;
  Spawner spawner(rule, 3);
  std::vector<int> hits(40, 0);
  for (int i = 0; i < 2000; ++i) {
    const Spawn s = spawner.draw(paths, {0}, {});
    expectOnPath(paths[0], s, 6, 20, 0.5);
    const int k = pointIndex(paths[0], s.state.pose.position_world);
    // Chord heading on a CCW circle: angle of the chord's midpoint + pi/2.
    EXPECT_NEAR(s.state.pose.yaw, wrapAngle(k * kSpacing + kSpacing / 2 + kPi / 2), 1e-12);
    ++hits[k];
  }
  for (int k = 0; k < 40; ++k) {
    if (k >= 6 && k < 20)
      EXPECT_GT(hits[k], 0) << k;
    else
      EXPECT_EQ(hits[k], 0) << k;
  }
}

TEST(SpawnerTest, PathsDrawnFromTheCandidatesOnly) {
  const std::vector<ReferencePath> paths{straightPath(30, 0, 0), arcPath(30, 5, 5), straightPath(30, 0, 3)};
  Spawner spawner(SpawnRule{}, 5);
  int on_two = 0;
  for (int i = 0; i < 400; ++i) {
    const Spawn s = spawner.draw(paths, {2, 0}, {});
    ASSERT_TRUE(s.path == 0 || s.path == 2) << s.path;
    on_two += s.path == 2;
    expectOnPath(paths[s.path], s, 3, 27, 1.0);
  }
  EXPECT_GT(on_two, 0);
  EXPECT_LT(on_two, 400);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(spawner.draw(paths, {1}, {}).path, 1);
  EXPECT_THROW(spawner.draw(paths, {}, {}), Error);
}

TEST(SpawnerTest, MinimumSpacingToOccupiedCentres) {
  const std::vector<ReferencePath> paths{straightPath(100)};  // 7.92 m
  SpawnRule rule;
  Spawner spawner(rule, 21);
  std::vector<Vec2> occupied{Vec2(4.0, 0.0), Vec2(1.0, 0.05)};
  for (int i = 0; i < 12; ++i) {
    const Spawn s = spawner.draw(paths, {0}, occupied);
    expectOnPath(paths[0], s, 3, 97, 1.0);
    for (const Vec2& o : occupied)
      EXPECT_GE((o - s.state.pose.position_world).norm(), rule.min_center_distance) << "agent " << i;
    occupied.push_back(s.state.pose.position_world);
  }
}

TEST(SpawnerTest, SameSeedSameSequenceOtherSeedDifferent) {
  const std::vector<ReferencePath> paths{straightPath(60), arcPath(60, 3, 0)};
  auto sequence = [&](std::uint64_t seed) {
    Spawner spawner(SpawnRule{}, seed);
    std::vector<Spawn> out;
    std::vector<Vec2> occupied;
    for (int i = 0; i < 10; ++i) {
      out.push_back(spawner.draw(paths, {0, 1}, occupied));
      occupied.push_back(out.back().state.pose.position_world);
    }
    return out;
  };
  const std::vector<Spawn> a = sequence(42), b = sequence(42), c = sequence(43);
  bool differs = false;
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(a[i].path, b[i].path);
    EXPECT_EQ(a[i].state.pose.position_world, b[i].state.pose.position_world);
    EXPECT_EQ(a[i].state.pose.yaw, b[i].state.pose.yaw);
    EXPECT_EQ(a[i].state.velocity_world, b[i].state.velocity_world);
    differs = differs || a[i].path != c[i].path || a[i].state.pose.position_world != c[i].state.pose.position_world ||
              a[i].state.velocity_world != c[i].state.velocity_world;
  }
  EXPECT_TRUE(differs);
}

TEST(SpawnerTest, FullMapThrowsInsteadOfLooping) {
  const std::vector<ReferencePath> paths{straightPath(30)};
  SpawnRule rule;
  rule.max_tries = 50;
  Spawner spawner(rule, 1);
  const std::vector<Vec2> occupied = paths[0].center_world.points();
  try {
    spawner.draw(paths, {0}, occupied);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot place"), std::string::npos) << msg;
    EXPECT_NE(msg.find("after 50 tries"), std::string::npos) << msg;
  }
}

TEST(SpawnerTest, PathTooShortForTheRangeThrows) {
  SpawnRule rule;
  rule.range = SpawnRule::Range::FirstHalf;
  rule.max_tries = 20;
  Spawner spawner(rule, 1);
  const std::vector<ReferencePath> paths{straightPath(13)};  // [6, 6): no spawn point
  EXPECT_THROW(spawner.draw(paths, {0}, {}), Error);
  const std::vector<ReferencePath> tiny{straightPath(6)};  // [3, 3)
  SpawnRule few;
  few.max_tries = 20;
  EXPECT_THROW(Spawner(few, 1).draw(tiny, {0}, {}), Error);
}

}  // namespace
}  // namespace xpmarl
