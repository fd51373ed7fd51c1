// IndexedPolyline::closest is Polyline::closest bit for bit (segment, t, distance, ties), near and far, on
// random polylines and on the CPM paths; the joint query of several points gives each point's distance bit for bit.
#include "geometry/indexed_polyline.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "core/error.h"
#include "geometry/intersection.h"

#include "sim/co_simulation.h"

namespace xpmarl {
namespace {

void expectSame(const Polyline& line, const IndexedPolyline& indexed, const Vec2& q) {
  const ClosestPoint a = line.closest(q), b = indexed.closest(q);
  ASSERT_EQ(a.segment, b.segment) << q.transpose();
  ASSERT_EQ(a.t, b.t) << q.transpose();
  ASSERT_EQ(a.distance, b.distance) << q.transpose();
  ASSERT_EQ(a.point, b.point) << q.transpose();
}

TEST(IndexedPolyline, EqualsTheScanOnRandomPolylines) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> pts{Vec2(0, 0)};
    const int n = 2 + static_cast<int>(rng() % 300);
    for (int i = 1; i < n; ++i) {
      // Wandering steps of up to 0.2 m, some repeated points (zero-length segments), some sharp reversals.
      const Vec2 step = rng() % 10 == 0 ? Vec2::Zero() : Vec2(0.2 * u(rng), 0.2 * u(rng));
      pts.push_back(pts.back() + step);
    }
    const Polyline line(pts);
    const IndexedPolyline indexed(line, 0.05 + 0.3 * (u(rng) + 1.0));
    for (int k = 0; k < 300; ++k) expectSame(line, indexed, Vec2(4 * u(rng), 4 * u(rng)));
    for (int k = 0; k < 20; ++k) expectSame(line, indexed, Vec2(60 * u(rng), 60 * u(rng)));  // far away
    for (const Vec2& p : pts) expectSame(line, indexed, p);  // on a vertex: ties between two segments
  }
}

TEST(IndexedPolyline, EqualsTheScanOnTheCpmPaths) {
  const std::string net = XPMARL_SOURCE_DIR "/sumo_net/";
  CoSimulationDef def;
  def.sumo.net_file = net + "cpm.net.xml";
  def.sumo.route_files = {net + "cpm_loops.rou.xml", net + "cpm_intersection.rou.xml"};
  def.sumo.additional_files = {net + "cpm_vtypes.add.xml"};
  CoSimulation sim(def);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(-0.5, 5.0), y(-0.5, 4.5);
  for (const ReferencePath& p : sim.paths())
    for (const Polyline* line : {&p.center_world, &p.corridor.left_world, &p.corridor.right_world}) {
      const IndexedPolyline indexed(*line);
      for (int k = 0; k < 200; ++k) expectSame(*line, indexed, Vec2(x(rng), y(rng)));
    }
}

// A cluster of points as an agent's box gives them (centre first), and clusters spread far wider than a box: every
// point's joint distance is its own query's, bit for bit, and the scan's.
TEST(IndexedPolyline, JointDistancesEqualTheSingleQueries) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> pts{Vec2(0, 0)};
    const int n = 2 + static_cast<int>(rng() % 300);
    for (int i = 1; i < n; ++i) pts.push_back(pts.back() + (rng() % 10 == 0 ? Vec2::Zero() : Vec2(0.2 * u(rng), 0.2 * u(rng))));
    const Polyline line(pts);
    const IndexedPolyline indexed(line, 0.05 + 0.3 * (u(rng) + 1.0));
    for (int k = 0; k < 200; ++k) {
      const std::size_t count = 1 + rng() % IndexedPolyline::kMaxJointPoints;
      const double spread = k % 4 == 0 ? 3.0 : 0.1;  // a box's corners, or points cells apart
      const Vec2 centre(4 * u(rng), 4 * u(rng));
      std::vector<Vec2> q{centre};
      for (std::size_t j = 1; j < count; ++j) q.push_back(centre + spread * Vec2(u(rng), u(rng)));
      std::vector<double> d(count, -1.0);
      indexed.distances(q.data(), count, d.data());
      for (std::size_t j = 0; j < count; ++j) {
        ASSERT_EQ(d[j], indexed.closest(q[j]).distance) << q[j].transpose();
        ASSERT_EQ(d[j], line.closest(q[j]).distance) << q[j].transpose();
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 10000);
  const IndexedPolyline short_line(Polyline({Vec2(0, 0), Vec2(1, 0)}));  // below the grid's size: scanned
  const std::array<Vec2, 2> q{Vec2(0.5, 0.5), Vec2(2, 0)};
  std::array<double, 2> d{};
  short_line.distances(q.data(), q.size(), d.data());
  EXPECT_EQ(d[0], 0.5);
  EXPECT_EQ(d[1], 1.0);
  const std::vector<Vec2> too_many(IndexedPolyline::kMaxJointPoints + 1, Vec2::Zero());
  std::vector<double> out(too_many.size());
  EXPECT_THROW(short_line.distances(too_many.data(), too_many.size(), out.data()), Error);
}

// SPEC §4.4's box distance from the joint query equals the five single scans, bit for bit, for boxes of CPM size
// near and across random lines.
TEST(IndexedPolyline, BoxDistanceEqualsTheScan) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> pts{Vec2(0, 0)};
    for (int i = 1; i < 200; ++i) pts.push_back(pts.back() + Vec2(0.1 + 0.05 * u(rng), 0.05 * u(rng)));
    const Polyline line(pts);
    const IndexedPolyline indexed(line);
    for (int k = 0; k < 300; ++k) {
      const OrientedBox box{Vec2(10 * (u(rng) + 1.0), 0.5 * u(rng)), 3.2 * u(rng), 0.16, 0.08};
      ASSERT_EQ(boxDistanceToPolyline(box, indexed), boxDistanceToPolyline(box, line)) << box.center_world.transpose();
    }
  }
}

// The crossing test over the grid's cells answers as the scan over every segment, on boxes that touch, cross, lie
// beside and beyond random wandering lines (zero-length segments and reversals included).
TEST(IndexedPolyline, BoxCrossingEqualsTheScan) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int crossing = 0, clear = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> pts{Vec2(0, 0)};
    const int n = 2 + static_cast<int>(rng() % 300);
    for (int i = 1; i < n; ++i) pts.push_back(pts.back() + (rng() % 10 == 0 ? Vec2::Zero() : Vec2(0.2 * u(rng), 0.2 * u(rng))));
    const Polyline line(pts);
    const IndexedPolyline indexed(line, 0.05 + 0.3 * (u(rng) + 1.0));
    for (int k = 0; k < 300; ++k) {
      const Vec2 at = k % 3 == 0 ? pts[rng() % pts.size()] + 0.1 * Vec2(u(rng), u(rng)) : Vec2(4 * u(rng), 4 * u(rng));
      const OrientedBox box{at, 3.2 * u(rng), 0.05 + 0.4 * (u(rng) + 1.0), 0.08};
      const bool expected = boxCrossesPolyline(box, line);
      ASSERT_EQ(boxCrossesPolyline(box, indexed), expected) << at.transpose();
      ++(expected ? crossing : clear);
    }
  }
  EXPECT_GT(crossing, 1000);  // both answers are exercised
  EXPECT_GT(clear, 1000);
}

}  // namespace
}  // namespace xpmarl
