// The training scenario's corridors against the reference's (SigmaRL 1.2.0): the shared left/right bounds of
// the 24 intersection paths, as dumped from the reference environment into
// ../shared/reference-data/cpm_intersection_paths/, must match ours within 5 mm both ways (every reference
// point near our bound, every point of our bound near the reference's). Skips where ../shared is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sim/co_simulation.h"

namespace xpmarl {
namespace {

const std::string kNet = XPMARL_SOURCE_DIR "/sumo_net/";
const std::string kReference =
    XPMARL_SOURCE_DIR "/../shared/reference-data/cpm_intersection_paths/intersection_paths_ref.json";

Polyline polylineOf(const nlohmann::json& points) {
  std::vector<Vec2> out;
  for (const auto& p : points) out.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
  return Polyline(std::move(out));
}

// Largest distance of a point of one polyline to the other, both ways.
double deviation(const Polyline& a, const Polyline& b) {
  double d = 0;
  for (const Vec2& p : a.points()) d = std::max(d, b.distance(p));
  for (const Vec2& p : b.points()) d = std::max(d, a.distance(p));
  return d;
}

TEST(CorridorParity, IntersectionPathBoundsMatchTheReferenceWithin5mm) {
  if (!std::filesystem::exists(kReference))
    GTEST_SKIP() << "reference data not found (a clone without ../shared): " << kReference;
  std::ifstream in(kReference);
  const nlohmann::json ref = nlohmann::json::parse(in);
  CoSimulationDef def;
  def.sumo.net_file = kNet + "cpm.net.xml";
  def.sumo.route_files = {kNet + "cpm_intersection.rou.xml"};
  def.sumo.additional_files = {kNet + "cpm_vtypes.add.xml"};
  CoSimulation sim(def);
  ASSERT_EQ(ref.size(), 24u);
  double worst = 0;
  for (int k = 0; k < 24; ++k) {
    const nlohmann::json& r = ref.at(std::to_string(k));
    const ReferencePath& p = sim.paths()[sim.pathIndex("intersection_" + std::to_string(k))];
    const double left = deviation(polylineOf(r.at("left")), p.corridor.left_world);
    const double right = deviation(polylineOf(r.at("right")), p.corridor.right_world);
    const double center = deviation(polylineOf(r.at("center")), p.center_world);
    EXPECT_LT(left, 5e-3) << "path " << k << " left bound";
    EXPECT_LT(right, 5e-3) << "path " << k << " right bound";
    EXPECT_LT(center, 1e-3) << "path " << k << " centre line";
    worst = std::max({worst, left, right});
    std::printf("path %2d: left %.2f mm, right %.2f mm, centre %.3f mm\n", k, left * 1e3, right * 1e3, center * 1e3);
  }
  std::printf("largest bound deviation: %.2f mm\n", worst * 1e3);
}

}  // namespace
}  // namespace xpmarl
