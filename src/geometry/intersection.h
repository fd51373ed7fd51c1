// Exact geometric predicates between segments, oriented boxes and polylines (all in one frame).
// Closed sets: touching counts as intersecting/overlapping, so collision checks are conservative.
#pragma once

#include "geometry/indexed_polyline.h"
#include "geometry/oriented_box.h"
#include "geometry/polyline.h"
#include "geometry/vec2.h"

namespace xpmarl {

// Segments [a0,a1] and [b0,b1] share at least one point (crossing, touching, or collinear overlap).
bool segmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

// Separating-axis test on the four edge normals; unlike an edge-crossing test it also catches containment.
bool boxesOverlap(const OrientedBox& a, const OrientedBox& b);

// Some box edge intersects some polyline segment. A box lying wholly on one side (even with its centre
// beyond the line) does not cross it -- SPEC §6.1 counts crossings only.
bool boxCrossesPolyline(const OrientedBox& box, const Polyline& line);

// SPEC §4.4 idx 8/9: min over {distance(centre) - W/2, distance(each vertex)}. Unsigned, may be negative
// only through the centre term. Throws Error for an empty polyline.
double boxDistanceToPolyline(const OrientedBox& box, const Polyline& line);
double boxDistanceToPolyline(const OrientedBox& box, const IndexedPolyline& line);  // the same, faster

}  // namespace xpmarl
