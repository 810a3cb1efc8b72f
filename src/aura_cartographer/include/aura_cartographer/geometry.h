// Plain 2-D polygon predicates used by the map loader (and later the meadow builder).
// ROS-free; Boost.Geometry does the robust work so that collinear vertices, touching
// polygons and spikes are classified the same way everywhere.
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace aura {
namespace geom {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;  // open ring (last vertex != first), any orientation

// Signed area: positive for counter-clockwise rings.
double signedArea(const Polygon& p);
double area(const Polygon& p);
bool isCounterClockwise(const Polygon& p);
// Returns the ring in counter-clockwise order (reversed when clockwise).
Polygon counterClockwise(Polygon p);

// Why a ring is not a valid simple polygon, or "" when it is. `tolerance` is the length below
// which two consecutive vertices count as the same point and the area below which (tolerance^2)
// the polygon counts as degenerate.
std::string simplePolygonProblem(const Polygon& p, double tolerance);

// Point strictly inside (false on the boundary).
bool strictlyInside(const Vec2& q, const Polygon& p);
// Point inside or on the boundary.
bool coveredBy(const Vec2& q, const Polygon& p);
// Every point of `inner` lies inside `outer` or on its boundary.
bool coveredBy(const Polygon& inner, const Polygon& outer);
// Area of the intersection of two simple polygons (0 when they only touch).
double intersectionArea(const Polygon& a, const Polygon& b);
// Distance from q to the boundary of p (also when q is inside p).
double distanceToBoundary(const Vec2& q, const Polygon& p);

struct Box {
  Vec2 min, max;
  bool overlaps(const Box& o, double slack = 0.0) const {
    return min.x() <= o.max.x() + slack && o.min.x() <= max.x() + slack &&
           min.y() <= o.max.y() + slack && o.min.y() <= max.y() + slack;
  }
};
Box boundingBox(const Polygon& p);

// Triangles covering a simple polygon exactly (ear clipping, O(n^2)); each triangle
// counter-clockwise. Collinear vertices are kept (as zero-area ears are skipped, not emitted).
std::vector<std::array<Vec2, 3>> triangulate(const Polygon& p);

}  // namespace geom
}  // namespace aura
