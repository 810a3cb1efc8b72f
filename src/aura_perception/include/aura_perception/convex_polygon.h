// The small convex-geometry toolkit the spatial uncertainty map works with (Ch. VII, L3163,
// L3259): convex hull, half-plane and convex clipping, Minkowski sums, enclosures of disks and
// annular sectors by polygons, and a vertex cap that only ever enlarges the polygon. ROS-free.
//
// A Polygon here is convex, counter-clockwise and open (last != first). Degenerate sets are
// allowed and stay meaningful: one vertex is a point, two a segment, none the empty set.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace aura {
namespace convex {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

// {x : normal . x <= offset}
struct HalfPlane {
  Vec2 normal = Vec2::UnitX();
  double offset = 0.0;
};

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// The left normal of a direction (a rotated +90 degrees).
inline Vec2 leftNormal(const Vec2& a) { return Vec2(-a.y(), a.x()); }

// Convex hull, counter-clockwise, collinear and duplicate points dropped. The text cites Eddy's
// algorithm (ACM 523, L3163); this is Andrew's monotone chain, O(n log n).
Polygon hull(std::vector<Vec2> points);

double area(const Polygon& p);

// p clipped to the half-plane (Sutherland-Hodgman for one edge). Empty when p lies outside.
Polygon clip(const Polygon& p, const HalfPlane& h);
// The half-planes whose intersection is the convex polygon q (q needs >= 3 vertices).
std::vector<HalfPlane> halfPlanes(const Polygon& q);
// p intersected with every half-plane; empty as soon as one leaves nothing.
Polygon clip(const Polygon& p, const std::vector<HalfPlane>& hs);

// Inside or within `tolerance` (m) of the polygon.
bool contains(const Polygon& p, const Vec2& q, double tolerance = 1e-9);
// The point of p closest to q (q itself when inside). p must not be empty.
Vec2 closestPoint(const Polygon& p, const Vec2& q);
// The point of p farthest from q, always a vertex. p must not be empty.
Vec2 farthestPoint(const Polygon& p, const Vec2& q);
// max over p of dir . x. p must not be empty.
double support(const Polygon& p, const Vec2& dir);

// Minkowski sum a + b: the hull of all vertex sums (the text's "transform applied to each of the
// points ... convex hull", L3163).
Polygon minkowskiSum(const Polygon& a, const Polygon& b);

// A regular n-gon circumscribed about the disk (centre, radius): it contains the disk.
Polygon circumscribedDisk(const Vec2& centre, double radius, int n);

// A convex polygon containing the annular sector {centre + r (cos phi, sin phi) : r in [r_min,
// r_max], phi in [phi0, phi1]} (phi1 >= phi0, radians): the outer arc by `segments` circumscribed
// tangent segments, the inner arc by its chord (L3259: "the curves produced are enclosed with
// lines"). A span of 2 pi or more gives the circumscribed disk of radius r_max.
Polygon enclosingAnnularSector(const Vec2& centre, double r_min, double r_max, double phi0,
                               double phi1, int segments);

// Cut p down to at most max_vertices (>= 3) vertices while keeping it a superset: repeatedly an
// edge's two vertices are replaced by the meeting point of their neighbouring edges' lines, at
// the edge where that adds the least area. Beyond the text, which caps nothing.
Polygon reduceVertices(Polygon p, int max_vertices);

}  // namespace convex
}  // namespace aura
