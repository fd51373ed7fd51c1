// IndexedPolyline::closest is Polyline::closest bit for bit (segment, t, distance, ties), near and far, on
// random polylines and on the CPM paths.
#include "geometry/indexed_polyline.h"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace xpmarl
