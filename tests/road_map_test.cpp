#include "map/road_map.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace xpmarl {
namespace {

LaneData lane(const std::string& id, const std::string& edge, std::vector<Vec2> shape, double width = 0.15,
              std::vector<LaneLink> links = {}) {
  LaneData d;
  d.id = id;
  d.edge_id = edge;
  d.shape_world = std::move(shape);
  d.width = width;
  d.internal = !id.empty() && id[0] == ':';
  d.links = std::move(links);
  double len = 0;
  for (std::size_t i = 1; i < d.shape_world.size(); ++i) len += (d.shape_world[i] - d.shape_world[i - 1]).norm();
  d.length = len;
  return d;
}

std::string noGroup(const std::string&) { return ""; }
std::string group7(const std::string&) { return "7"; }

std::vector<std::string> idsOf(const RoadMap& map, const RoadCorridor& c) {
  std::vector<std::string> out;
  for (int l : c.lanes_left_to_right) out.push_back(map.lanes()[l].id);
  return out;
}

using Ids = std::vector<std::string>;

// Two single-lane edges along +x, 0.15 m apart: E1 on y = 0 (right), E2 on y = 0.15 (left).
std::vector<LaneData> sideBySide() {
  return {lane("E1_0", "E1", {Vec2(0, 0), Vec2(0.5, 0), Vec2(1, 0)}),
          lane("E2_0", "E2", {Vec2(0, 0.15), Vec2(0.5, 0.15), Vec2(1, 0.15)})};
}

TEST(RoadMapTest, RoadGroupMakesOneCorridorOrderedLeftToRight) {
  const RoadMap map = RoadMap::build(sideBySide(), group7);
  ASSERT_EQ(map.corridors().size(), 1u);
  EXPECT_EQ(idsOf(map, map.corridors()[0]), (Ids{"E2_0", "E1_0"}));
  EXPECT_EQ(map.lane("E1_0").corridor, 0);
  EXPECT_EQ(map.lane("E2_0").corridor, 0);
  for (const std::string id : {"E1_0", "E2_0"}) {
    const int l = map.laneIndex(id);
    const Polyline& left = map.leftBoundary(l);
    const Polyline& right = map.rightBoundary(l);
    ASSERT_EQ(left.size(), 3u);
    ASSERT_EQ(right.size(), 3u);
    // Left bound: E2 shifted by +w/2 = 0.075 (y = 0.225); right bound: E1 shifted by -0.075 (y = -0.075).
    for (double x : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      EXPECT_NEAR(map.lane("E2_0").center_world.distance(left.pointAt(x)), 0.075, 1e-12) << id << " " << x;
      EXPECT_NEAR(map.lane("E1_0").center_world.distance(right.pointAt(x)), 0.075, 1e-12) << id << " " << x;
      EXPECT_NEAR(left.pointAt(x).y(), 0.225, 1e-12);
      EXPECT_NEAR(right.pointAt(x).y(), -0.075, 1e-12);
    }
    EXPECT_NEAR((left.points().front() - Vec2(0, 0.225)).norm(), 0, 1e-12);
    EXPECT_NEAR((right.points().back() - Vec2(1, -0.075)).norm(), 0, 1e-12);
  }
}

TEST(RoadMapTest, RoadGroupOrderDoesNotDependOnLaneIds) {
  // Same geometry with the ids swapped: the left lane now sorts first.
  std::vector<LaneData> lanes = sideBySide();
  std::swap(lanes[0].shape_world, lanes[1].shape_world);
  const RoadMap map = RoadMap::build(lanes, group7);
  ASSERT_EQ(map.corridors().size(), 1u);
  EXPECT_EQ(idsOf(map, map.corridors()[0]), (Ids{"E1_0", "E2_0"}));
  EXPECT_NEAR(map.leftBoundary(map.laneIndex("E2_0")).points()[1].y(), 0.225, 1e-12);
  EXPECT_NEAR(map.rightBoundary(map.laneIndex("E1_0")).points()[1].y(), -0.075, 1e-12);
}

TEST(RoadMapTest, WithoutRoadGroupEachEdgeIsACorridor) {
  const RoadMap map = RoadMap::build(sideBySide(), noGroup);
  ASSERT_EQ(map.corridors().size(), 2u);
  EXPECT_NE(map.lane("E1_0").corridor, map.lane("E2_0").corridor);
  EXPECT_EQ(idsOf(map, map.corridors()[map.lane("E1_0").corridor]), Ids{"E1_0"});
  EXPECT_EQ(idsOf(map, map.corridors()[map.lane("E2_0").corridor]), Ids{"E2_0"});
  const int e1 = map.laneIndex("E1_0");
  EXPECT_NEAR(map.leftBoundary(e1).points()[1].y(), 0.075, 1e-12);
  EXPECT_NEAR(map.rightBoundary(e1).points()[1].y(), -0.075, 1e-12);
  const int e2 = map.laneIndex("E2_0");
  EXPECT_NEAR(map.leftBoundary(e2).points()[1].y(), 0.225, 1e-12);
  EXPECT_NEAR(map.rightBoundary(e2).points()[1].y(), 0.075, 1e-12);
  // Different groups are different corridors too.
  const RoadMap split = RoadMap::build(sideBySide(), [](const std::string& e) { return e == "E1" ? "1" : "2"; });
  EXPECT_EQ(split.corridors().size(), 2u);
}

TEST(RoadMapTest, MultiLaneEdgeIsOneCorridor) {
  const RoadMap map = RoadMap::build({lane("M_0", "M", {Vec2(0, 0), Vec2(1, 0)}, 0.1),
                                      lane("M_1", "M", {Vec2(0, 0.1), Vec2(1, 0.1)}, 0.1)},
                                     noGroup);
  ASSERT_EQ(map.corridors().size(), 1u);
  EXPECT_EQ(idsOf(map, map.corridors()[0]), (Ids{"M_1", "M_0"}));
  EXPECT_EQ(map.lane("M_0").index_on_edge, 0);
  EXPECT_EQ(map.lane("M_1").index_on_edge, 1);
  EXPECT_EQ(map.lane("M_1").edge_id, "M");
  for (const std::string id : {"M_0", "M_1"}) {
    EXPECT_NEAR(map.leftBoundary(map.laneIndex(id)).points()[0].y(), 0.15, 1e-12);
    EXPECT_NEAR(map.rightBoundary(map.laneIndex(id)).points()[0].y(), -0.05, 1e-12);
  }
}

TEST(RoadMapTest, UnknownLaneAndShortShapeThrow) {
  const RoadMap map = RoadMap::build(sideBySide(), noGroup);
  EXPECT_THROW(map.laneIndex("nope_0"), Error);
  EXPECT_THROW(RoadMap::build({lane("P_0", "P", {Vec2(0, 0)})}, noGroup), Error);
}

// A (0,0)->(1,0), junction-internal :J_0_0 (1,0)->(1.3,0), B (1.3,0)->(2.3,0).
std::vector<LaneData> aThroughJToB() {
  return {lane("A_0", "A", {Vec2(0, 0), Vec2(1, 0)}, 0.1, {{"B_0", ":J_0_0"}}),
          lane(":J_0_0", ":J_0", {Vec2(1, 0), Vec2(1.3, 0)}, 0.1, {{"B_0", ""}}),
          lane("B_0", "B", {Vec2(1.3, 0), Vec2(2.3, 0)}, 0.1)};
}

TEST(RoadMapTest, ReferencePathThroughAnInternalLane) {
  const RoadMap map = RoadMap::build(aThroughJToB(), noGroup);
  const ReferencePath p = map.referencePath("r", {"A", "B"});
  EXPECT_EQ(p.name, "r");
  EXPECT_EQ(p.edges, (Ids{"A", "B"}));
  EXPECT_FALSE(p.is_loop);
  // Joints are de-duplicated (0, 1, 1.3, 2.3), then split: 5 + 2 + 5 segments.
  const auto& pts = p.center_world.points();
  ASSERT_EQ(pts.size(), 13u);
  const std::vector<double> xs{0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.15, 1.3, 1.5, 1.7, 1.9, 2.1, 2.3};
  for (std::size_t i = 0; i < xs.size(); ++i) {
    EXPECT_NEAR(pts[i].x(), xs[i], 1e-12) << i;
    EXPECT_EQ(pts[i].y(), 0.0) << i;
  }
  EXPECT_NEAR(p.center_world.length(), 2.3, 1e-12);
  ASSERT_EQ(p.spans.size(), 3u);
  EXPECT_EQ(p.spans[0].lane, map.laneIndex("A_0"));
  EXPECT_EQ(p.spans[1].lane, map.laneIndex(":J_0_0"));
  EXPECT_EQ(p.spans[2].lane, map.laneIndex("B_0"));
  EXPECT_NEAR(p.spans[0].s_begin, 0.0, 1e-12);
  EXPECT_NEAR(p.spans[0].s_end, 1.0, 1e-12);
  EXPECT_NEAR(p.spans[1].s_begin, 1.0, 1e-12);
  EXPECT_NEAR(p.spans[1].s_end, 1.3, 1e-12);
  EXPECT_NEAR(p.spans[2].s_begin, 1.3, 1e-12);
  EXPECT_NEAR(p.spans[2].s_end, 2.3, 1e-12);
  EXPECT_EQ(p.spanAt(-1.0).lane, map.laneIndex("A_0"));
  EXPECT_EQ(p.spanAt(0.5).lane, map.laneIndex("A_0"));
  EXPECT_EQ(p.spanAt(1.0).lane, map.laneIndex(":J_0_0"));  // a boundary belongs to the next lane
  EXPECT_EQ(p.spanAt(1.2).lane, map.laneIndex(":J_0_0"));
  EXPECT_EQ(p.spanAt(2.0).lane, map.laneIndex("B_0"));
  EXPECT_EQ(p.spanAt(9.0).lane, map.laneIndex("B_0"));
  // The corridor bounds follow the lanes' bounds at +-w/2 over the whole path.
  EXPECT_NEAR(p.corridor.left_world.length(), 2.3, 1e-12);
  EXPECT_NEAR((p.corridor.left_world.points().front() - Vec2(0, 0.05)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.corridor.left_world.points().back() - Vec2(2.3, 0.05)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.corridor.right_world.points().front() - Vec2(0, -0.05)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.corridor.right_world.points().back() - Vec2(2.3, -0.05)).norm(), 0, 1e-12);
}

TEST(RoadMapTest, ReferencePathPicksTheLanesThatLink) {
  // Two-lane edge A: only the left lane A_1 continues to B.
  const RoadMap map = RoadMap::build({lane("A_0", "A", {Vec2(0, 0), Vec2(1, 0)}, 0.1),
                                      lane("A_1", "A", {Vec2(0, 0.1), Vec2(1, 0.1)}, 0.1, {{"B_0", ""}}),
                                      lane("B_0", "B", {Vec2(1, 0.1), Vec2(2, 0.1)}, 0.1)},
                                     noGroup);
  const ReferencePath p = map.referencePath("left", {"A", "B"});
  ASSERT_EQ(p.spans.size(), 2u);
  EXPECT_EQ(p.spans[0].lane, map.laneIndex("A_1"));
  EXPECT_EQ(p.spans[1].lane, map.laneIndex("B_0"));
  EXPECT_EQ(p.center_world.points().front(), Vec2(0, 0.1));
  // A single edge starts on its rightmost lane.
  EXPECT_EQ(map.referencePath("one", {"A"}).spans.at(0).lane, map.laneIndex("A_0"));
}

TEST(RoadMapTest, ClosedLoopRepeatsTheFirstPoint) {
  // A unit square, counter-clockwise; the closing link goes through an internal lane.
  const RoadMap map = RoadMap::build({lane("L1_0", "L1", {Vec2(0, 0), Vec2(1, 0)}, 0.1, {{"L2_0", ""}}),
                                      lane("L2_0", "L2", {Vec2(1, 0), Vec2(1, 1)}, 0.1, {{"L3_0", ""}}),
                                      lane("L3_0", "L3", {Vec2(1, 1), Vec2(0, 1)}, 0.1, {{"L1_0", ":C_0_0"}}),
                                      lane(":C_0_0", ":C", {Vec2(0, 1), Vec2(0, 0)}, 0.1, {{"L1_0", ""}})},
                                     noGroup);
  const ReferencePath p = map.referencePath("loop", {"L1", "L2", "L3"});
  EXPECT_TRUE(p.is_loop);
  EXPECT_EQ(p.edges, (Ids{"L1", "L2", "L3"}));
  const auto& pts = p.center_world.points();
  ASSERT_EQ(pts.size(), 21u);
  EXPECT_EQ(pts.front(), Vec2(0, 0));
  EXPECT_EQ(pts.back(), pts.front());
  EXPECT_TRUE(p.center_world.isClosed());
  EXPECT_NEAR(p.center_world.length(), 4.0, 1e-12);
  ASSERT_EQ(p.spans.size(), 4u);
  EXPECT_EQ(p.spans[3].lane, map.laneIndex(":C_0_0"));
  EXPECT_NEAR(p.spans[3].s_end, 4.0, 1e-12);
  EXPECT_EQ(p.corridor.left_world.points().back(), p.corridor.left_world.points().front());
  EXPECT_EQ(p.corridor.right_world.points().back(), p.corridor.right_world.points().front());

  // Without the closing link it is an open path.
  EXPECT_FALSE(map.referencePath("open", {"L1", "L2"}).is_loop);

  // A route that repeats its first edge at the end is the same loop.
  const ReferencePath q = map.referencePath("loop2", {"L1", "L2", "L3", "L1"});
  EXPECT_TRUE(q.is_loop);
  EXPECT_EQ(q.edges, (Ids{"L1", "L2", "L3"}));
  EXPECT_EQ(q.center_world.points(), p.center_world.points());
  EXPECT_EQ(q.spans.size(), 4u);
}

TEST(RoadMapTest, LoopWithAGapStillEndsOnTheFirstPoint) {
  // L3 stops 0.1 m short of L1's start and links to it directly: the first point is appended.
  const RoadMap map = RoadMap::build({lane("L1_0", "L1", {Vec2(0, 0), Vec2(1, 0)}, 0.1, {{"L2_0", ""}}),
                                      lane("L2_0", "L2", {Vec2(1, 0), Vec2(1, 1)}, 0.1, {{"L3_0", ""}}),
                                      lane("L3_0", "L3", {Vec2(1, 1), Vec2(0, 0.1)}, 0.1, {{"L1_0", ""}})},
                                     noGroup);
  const ReferencePath p = map.referencePath("loop", {"L1", "L2", "L3"});
  EXPECT_TRUE(p.is_loop);
  EXPECT_EQ(p.center_world.points().back(), Vec2(0, 0));
  EXPECT_NEAR((p.center_world.points()[p.center_world.size() - 2] - Vec2(0, 0.1)).norm(), 0, 1e-12);
  ASSERT_EQ(p.spans.size(), 3u);
}

TEST(RoadMapTest, ZeroLengthJointLaneAddsNoPoints) {
  // A junction lane of no length between A and B (as SUMO makes at straight joints).
  const RoadMap map = RoadMap::build({lane("A_0", "A", {Vec2(0, 0), Vec2(1, 0)}, 0.1, {{"B_0", ":J_0_0"}}),
                                      lane(":J_0_0", ":J_0", {Vec2(1, 0), Vec2(1, 0)}, 0.1, {{"B_0", ""}}),
                                      lane("B_0", "B", {Vec2(1, 0), Vec2(2, 0)}, 0.1)},
                                     noGroup);
  const ReferencePath p = map.referencePath("r", {"A", "B"});
  EXPECT_EQ(p.center_world.size(), 11u);
  EXPECT_NEAR(p.center_world.length(), 2.0, 1e-12);
  // The bounds do not pass through the joint's single point on the centre line.
  ASSERT_EQ(p.corridor.left_world.size(), 3u);
  for (const Vec2& q : p.corridor.left_world.points()) EXPECT_NEAR(q.y(), 0.05, 1e-12);
  ASSERT_EQ(p.corridor.right_world.size(), 3u);
  for (const Vec2& q : p.corridor.right_world.points()) EXPECT_NEAR(q.y(), -0.05, 1e-12);
  // Nothing can stand on a lane of no length: it gets no span.
  ASSERT_EQ(p.spans.size(), 2u);
  EXPECT_EQ(p.spans[0].lane, map.laneIndex("A_0"));
  EXPECT_EQ(p.spans[1].lane, map.laneIndex("B_0"));
  EXPECT_EQ(p.spans[0].s_end, p.spans[1].s_begin);
  EXPECT_EQ(p.spanAt(0.5).lane, map.laneIndex("A_0"));
  EXPECT_EQ(p.spanAt(1.0).lane, map.laneIndex("B_0"));
  EXPECT_EQ(p.spanAt(1.5).lane, map.laneIndex("B_0"));
}

TEST(RoadMapTest, RouteErrorsNameTheRoute) {
  const RoadMap map = RoadMap::build(aThroughJToB(), noGroup);
  auto messageOf = [&](const std::string& name, const std::vector<std::string>& edges) -> std::string {
    try {
      map.referencePath(name, edges);
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(messageOf("r_unknown", {"A", "X"}), "route 'r_unknown': unknown edge 'X'");
  EXPECT_EQ(messageOf("r_back", {"B", "A"}), "route 'r_back': edge 'B' has no link to edge 'A'");
  EXPECT_EQ(messageOf("r_empty", {}), "route 'r_empty' has no edges");
}

TEST(RoadMapTest, LongSegmentsAreSubdividedEvenly) {
  const RoadMap map = RoadMap::build({lane("S_0", "S", {Vec2(0, 0), Vec2(1, 0)}),
                                      lane("T_0", "T", {Vec2(0, 1), Vec2(0.3, 1.4)}),
                                      lane("F_0", "F", {Vec2(0, 2), Vec2(0.1, 2), Vec2(0.2, 2), Vec2(0.25, 2)})},
                                     noGroup);
  const ReferencePath s = map.referencePath("s", {"S"});
  ASSERT_EQ(s.center_world.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR((s.center_world.points()[i] - Vec2(0.2 * i, 0)).norm(), 0, 1e-12) << i;
  // 0.5 m diagonal: 3 pieces of 1/6 m.
  const ReferencePath t = map.referencePath("t", {"T"});
  ASSERT_EQ(t.center_world.size(), 4u);
  EXPECT_NEAR((t.center_world.points()[1] - Vec2(0.1, 1 + 0.4 / 3)).norm(), 0, 1e-12);
  // Short segments are kept as they are.
  const ReferencePath f = map.referencePath("f", {"F"});
  ASSERT_EQ(f.center_world.size(), 4u);
  EXPECT_NEAR((f.center_world.points()[3] - Vec2(0.25, 2)).norm(), 0, 1e-12);
  // The lanes themselves keep their shape.
  EXPECT_EQ(map.lane("S_0").center_world.size(), 2u);
}

TEST(RoadMapTest, InternalLanesBetweenTheSameCorridorsFormOneCorridor) {
  // Two-lane edges P -> Q along +x; each lane crosses the junction on its own internal lane.
  const RoadMap map =
      RoadMap::build({lane("P_0", "P", {Vec2(0, 0), Vec2(1, 0)}, 0.15, {{"Q_0", ":K_0_0"}}),
                      lane("P_1", "P", {Vec2(0, 0.15), Vec2(1, 0.15)}, 0.15, {{"Q_1", ":K_0_1"}}),
                      lane(":K_0_0", ":K_0", {Vec2(1, 0), Vec2(1.2, 0)}, 0.15, {{"Q_0", ""}}),
                      lane(":K_0_1", ":K_0", {Vec2(1, 0.15), Vec2(1.2, 0.15)}, 0.15, {{"Q_1", ""}}),
                      lane(":K_1_0", ":K_1", {Vec2(5, 5), Vec2(6, 5)}, 0.15),  // linked from nowhere
                      lane("Q_0", "Q", {Vec2(1.2, 0), Vec2(2, 0)}, 0.15),
                      lane("Q_1", "Q", {Vec2(1.2, 0.15), Vec2(2, 0.15)}, 0.15)},
                     noGroup);
  ASSERT_EQ(map.corridors().size(), 4u);
  const int k = map.lane(":K_0_0").corridor;
  EXPECT_EQ(map.lane(":K_0_1").corridor, k);
  EXPECT_EQ(idsOf(map, map.corridors()[k]), (Ids{":K_0_1", ":K_0_0"}));
  EXPECT_NE(map.lane("P_0").corridor, k);
  EXPECT_NE(map.lane("Q_0").corridor, k);
  EXPECT_EQ(idsOf(map, map.corridors()[map.lane(":K_1_0").corridor]), Ids{":K_1_0"});
  EXPECT_NEAR(map.leftBoundary(map.laneIndex(":K_0_0")).points()[0].y(), 0.225, 1e-12);
  EXPECT_NEAR(map.rightBoundary(map.laneIndex(":K_0_1")).points()[0].y(), -0.075, 1e-12);
  EXPECT_TRUE(map.lane(":K_0_0").internal);
  // The path from P's right lane goes through :K_0_0.
  const ReferencePath p = map.referencePath("pq", {"P", "Q"});
  ASSERT_EQ(p.spans.size(), 3u);
  EXPECT_EQ(p.spans[1].lane, map.laneIndex(":K_0_0"));
}

}  // namespace
}  // namespace xpmarl
