#include "env/observation.h"

#include "core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace xpmarl {
namespace {

VehicleView vehicle(double x, double y, double yaw, double vx, double vy, double length = 0.16, double width = 0.08) {
  return VehicleView{OrientedBox{Vec2(x, y), yaw, length, width}, Vec2(vx, vy)};
}

// SPEC §4.3 in its own (polar) form: r = |q - p| (cos(alpha - psi), sin(alpha - psi)), alpha = atan2(q - p).
std::array<double, 2> egoPolar(double qx, double qy, double px, double py, double psi) {
  const double dx = qx - px, dy = qy - py;
  const double rho = std::sqrt(dx * dx + dy * dy);
  const double alpha = std::atan2(dy, dx);
  return {rho * std::cos(alpha - psi), rho * std::sin(alpha - psi)};
}

// SPEC §2.1 vertex k of a box, written out: body offsets (+L/2,+W/2), (+L/2,-W/2), (-L/2,-W/2), (-L/2,+W/2).
std::array<double, 2> vertex(int k, double cx, double cy, double yaw, double length, double width) {
  const double sx[4] = {0.5, 0.5, -0.5, -0.5};
  const double sy[4] = {0.5, -0.5, -0.5, 0.5};
  const double bx = sx[k] * length, by = sy[k] * width;
  return {cx + bx * std::cos(yaw) - by * std::sin(yaw), cy + bx * std::sin(yaw) + by * std::cos(yaw)};
}

TEST(ObservationTest, Sizes) {
  EXPECT_EQ(kObservationSize, 32);
  EXPECT_EQ(kXpObservationSize, 36);
}

// Ego agent 0, another agent 1, and a larger SUMO background vehicle 2 that is nearer to the ego than agent 1.
TEST(ObservationTest, FullVectorOfAConstructedScene) {
  const double ex = 1.0, ey = 2.0, eyaw = 0.5;
  const double ax = 1.3, ay = 2.1, ayaw = 1.2, avx = 0.1, avy = -0.2;
  const double bx = 0.9, by = 1.85, byaw = -2.0, bvx = -0.5, bvy = 0.05, bl = 0.30, bw = 0.12;
  const std::vector<VehicleView> all{vehicle(ex, ey, eyaw, 0.3, 0.4), vehicle(ax, ay, ayaw, avx, avy),
                                     vehicle(bx, by, byaw, bvx, bvy, bl, bw)};
  const std::array<int, 2> nb = nearestNeighbours(0, all);
  ASSERT_EQ(nb, (std::array<int, 2>{2, 1}));

  EgoFeatures f;
  f.short_term_world = {Vec2(1.15, 2.08), Vec2(1.30, 2.16), Vec2(1.45, 2.24)};
  f.center_distance = 0.012;
  f.left_distance = 0.05;
  f.right_distance = 0.18;
  double obs[kObservationSize];
  for (double& v : obs) v = -99.0;
  buildObservation(0, all, f, nb, ObservationDef{}, obs);

  std::vector<double> want;
  want.push_back(0.5 / 1.0);  // |(0.3, 0.4)|
  const double st[3][2] = {{1.15, 2.08}, {1.30, 2.16}, {1.45, 2.24}};
  for (const auto& q : st) {
    const auto r = egoPolar(q[0], q[1], ex, ey, eyaw);
    want.push_back(r[0] / 1.6);
    want.push_back(r[1] / 1.6);
  }
  want.push_back(0.012 / 0.45);
  want.push_back(0.05 / 0.45);
  want.push_back(0.18 / 0.45);
  struct Other {
    double x, y, yaw, vx, vy, l, w;
  };
  const Other others[2] = {{bx, by, byaw, bvx, bvy, bl, bw}, {ax, ay, ayaw, avx, avy, 0.16, 0.08}};
  for (const Other& o : others) {
    for (int k = 0; k < 4; ++k) {
      const auto v = vertex(k, o.x, o.y, o.yaw, o.l, o.w);
      const auto r = egoPolar(v[0], v[1], ex, ey, eyaw);
      want.push_back(r[0] / 1.6);
      want.push_back(r[1] / 1.6);
    }
    const double speed = std::sqrt(o.vx * o.vx + o.vy * o.vy);
    want.push_back(speed * std::cos(o.yaw - eyaw) / 1.0);
    want.push_back(speed * std::sin(o.yaw - eyaw) / 1.0);
    want.push_back(std::sqrt((o.x - ex) * (o.x - ex) + (o.y - ey) * (o.y - ey)) / 0.45);
  }
  ASSERT_EQ(want.size(), 32u);
  for (int i = 0; i < kObservationSize; ++i) EXPECT_NEAR(obs[i], want[i], 1e-12) << "index " << i;

  // Spot values worked by hand: neighbour 1 (the background vehicle) is 0.1803 m away, neighbour 2 0.3162 m.
  EXPECT_NEAR(obs[20], std::sqrt(0.01 + 0.0225) / 0.45, 1e-12);
  EXPECT_NEAR(obs[31], std::sqrt(0.09 + 0.01) / 0.45, 1e-12);
  // Neighbour 2's velocity: |(0.1, -0.2)| = 0.2236 along the relative heading 0.7 rad.
  EXPECT_NEAR(obs[29], 0.22360679774997896 * 0.7648421872844885, 1e-12);
  EXPECT_NEAR(obs[30], 0.22360679774997896 * 0.644217687237691, 1e-12);
}

TEST(ObservationTest, NonDefaultNormalisers) {
  const std::vector<VehicleView> all{vehicle(0, 0, 0, 1.0, 0), vehicle(1, 0, 0, 0, 0), vehicle(0, 2, 0, 0, 0)};
  EgoFeatures f;
  f.short_term_world = {Vec2(0.2, 0), Vec2(0.4, 0), Vec2(0.6, 0)};
  f.center_distance = 0.1;
  ObservationDef def;
  def.position_norm = 2.0;
  def.speed_norm = 0.5;
  def.distance_norm = 1.0;
  double obs[kObservationSize];
  buildObservation(0, all, f, nearestNeighbours(0, all), def, obs);
  EXPECT_DOUBLE_EQ(obs[0], 2.0);
  EXPECT_DOUBLE_EQ(obs[1], 0.1);
  EXPECT_DOUBLE_EQ(obs[7], 0.1);
  EXPECT_DOUBLE_EQ(obs[10], (1.0 + 0.08) / 2.0);  // front-left vertex of the vehicle at (1, 0)
  EXPECT_DOUBLE_EQ(obs[20], 1.0);
  EXPECT_DOUBLE_EQ(obs[31], 2.0);
}

TEST(ObservationTest, ReversingEgoObservesPositiveSpeed) {
  // Heading +x, moving along -x at 0.6 m/s.
  const std::vector<VehicleView> all{vehicle(0, 0, 0.0, -0.6, 0.0), vehicle(1, 0, 0, 0, 0), vehicle(2, 0, 0, 0, 0)};
  EgoFeatures f;
  f.short_term_world = {Vec2(0.1, 0), Vec2(0.2, 0), Vec2(0.3, 0)};
  double obs[kObservationSize];
  buildObservation(0, all, f, nearestNeighbours(0, all), ObservationDef{}, obs);
  EXPECT_NEAR(obs[0], 0.6, 1e-12);
}

TEST(ObservationTest, NeighbourVelocityUsesSpeedAndRelativeHeadingNotVelocityDirection) {
  // Neighbour heading +y (pi/2 relative) but sliding along +x: observed as (0, |v|).
  const std::vector<VehicleView> all{vehicle(0, 0, 0.0, 0, 0), vehicle(0.5, 0, 1.5707963267948966, 0.4, 0.0)};
  EgoFeatures f;
  f.short_term_world = {Vec2(0.1, 0), Vec2(0.2, 0), Vec2(0.3, 0)};
  double obs[kObservationSize];
  buildObservation(0, all, f, nearestNeighbours(0, all), ObservationDef{}, obs);
  EXPECT_NEAR(obs[18], 0.0, 1e-12);
  EXPECT_NEAR(obs[19], 0.4, 1e-12);
  // A reversing neighbour also reports a positive speed along its heading.
  const std::vector<VehicleView> rev{vehicle(0, 0, 0.0, 0, 0), vehicle(0.5, 0, 0.0, -0.3, 0.0)};
  buildObservation(0, rev, f, nearestNeighbours(0, rev), ObservationDef{}, obs);
  EXPECT_NEAR(obs[18], 0.3, 1e-12);
  EXPECT_NEAR(obs[19], 0.0, 1e-12);
}

TEST(ObservationTest, NearestNeighboursAscendingNeverEgo) {
  const std::vector<VehicleView> all{vehicle(0, 0, 0, 0, 0), vehicle(3, 0, 0, 0, 0), vehicle(1, 0, 0, 0, 0),
                                     vehicle(0, 2, 0, 0, 0), vehicle(0.5, 0.5, 0, 0, 0)};
  EXPECT_EQ(nearestNeighbours(0, all), (std::array<int, 2>{4, 2}));
  EXPECT_EQ(nearestNeighbours(1, all), (std::array<int, 2>{2, 4}));
  EXPECT_EQ(nearestNeighbours(3, all), (std::array<int, 2>{4, 0}));
  // A vehicle exactly at the ego's centre is a neighbour at distance 0; the ego itself never is.
  const std::vector<VehicleView> same{vehicle(0, 0, 0, 0, 0), vehicle(0, 0, 1, 0, 0), vehicle(5, 0, 0, 0, 0)};
  EXPECT_EQ(nearestNeighbours(0, same), (std::array<int, 2>{1, 2}));
  EXPECT_EQ(nearestNeighbours(1, same), (std::array<int, 2>{0, 2}));
}

TEST(ObservationTest, NearestNeighboursTiesGoToTheLowerIndex) {
  const std::vector<VehicleView> all{vehicle(0, 0, 0, 0, 0), vehicle(0, 1, 0, 0, 0), vehicle(1, 0, 0, 0, 0),
                                     vehicle(-1, 0, 0, 0, 0), vehicle(0, -1, 0, 0, 0)};
  EXPECT_EQ(nearestNeighbours(0, all), (std::array<int, 2>{1, 2}));
  const std::vector<VehicleView> tail{vehicle(0, 0, 0, 0, 0), vehicle(0, 2, 0, 0, 0), vehicle(1, 0, 0, 0, 0),
                                      vehicle(-1, 0, 0, 0, 0)};
  EXPECT_EQ(nearestNeighbours(0, tail), (std::array<int, 2>{2, 3}));
}

TEST(ObservationTest, MissingNeighboursAreMaskedAsFarAndStill) {
  const std::vector<VehicleView> two{vehicle(0, 0, 0, 0.2, 0), vehicle(0.4, 0, 0, 0.1, 0)};
  EXPECT_EQ(nearestNeighbours(0, two), (std::array<int, 2>{1, kNoNeighbour}));
  const std::vector<VehicleView> one{vehicle(0, 0, 0, 0.2, 0)};
  EXPECT_EQ(nearestNeighbours(0, one), (std::array<int, 2>{kNoNeighbour, kNoNeighbour}));

  EgoFeatures f;
  f.short_term_world = {Vec2(0.1, 0), Vec2(0.2, 0), Vec2(0.3, 0)};
  double obs[kObservationSize];
  buildObservation(0, two, f, nearestNeighbours(0, two), ObservationDef{}, obs);
  EXPECT_NEAR(obs[20], 0.4 / 0.45, 1e-12);
  for (int i = 21; i < 29; ++i) EXPECT_EQ(obs[i], 1.0) << i;
  EXPECT_EQ(obs[29], 0.0);
  EXPECT_EQ(obs[30], 0.0);
  EXPECT_EQ(obs[31], 1.0);
}

TEST(ObservationTest, RejectsBadInput) {
  const std::vector<VehicleView> all{vehicle(0, 0, 0, 0, 0), vehicle(1, 0, 0, 0, 0), vehicle(2, 0, 0, 0, 0)};
  EgoFeatures f;
  double obs[kObservationSize];
  EXPECT_THROW(nearestNeighbours(3, all), Error);
  EXPECT_THROW(nearestNeighbours(-1, all), Error);
  EXPECT_THROW(buildObservation(0, all, f, {1, 7}, ObservationDef{}, obs), Error);
  EXPECT_THROW(buildObservation(0, all, f, {0, 1}, ObservationDef{}, obs), Error);
  ObservationDef three;
  three.neighbours = 3;
  EXPECT_THROW(buildObservation(0, all, f, {1, 2}, three, obs), Error);
}

}  // namespace
}  // namespace xpmarl
