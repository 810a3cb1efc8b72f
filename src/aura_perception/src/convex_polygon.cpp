#include "aura_perception/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aura {
namespace convex {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& q) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((q - a).dot(d) / len2, 0.0, 1.0);
  return a + t * d;
}

}  // namespace

Polygon hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  Polygon h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);  // the last point repeats the first
  return h;
}

double area(const Polygon& p) {
  double twice = 0.0;
  for (size_t i = 0; i < p.size(); ++i) twice += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * std::abs(twice);
}

Polygon clip(const Polygon& p, const HalfPlane& h) {
  if (p.size() == 1) return h.normal.dot(p[0]) <= h.offset ? p : Polygon{};
  std::vector<Vec2> out;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    const double da = h.normal.dot(a) - h.offset;
    const double db = h.normal.dot(b) - h.offset;
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
      out.push_back(a + (b - a) * (da / (da - db)));
  }
  return hull(std::move(out));
}

std::vector<HalfPlane> halfPlanes(const Polygon& q) {
  std::vector<HalfPlane> hs;
  for (size_t i = 0; i < q.size(); ++i) {
    const Vec2 d = q[(i + 1) % q.size()] - q[i];
    if (d.norm() <= 0.0) continue;
    HalfPlane h;
    h.normal = Vec2(d.y(), -d.x()) / d.norm();  // outward for a counter-clockwise polygon
    h.offset = h.normal.dot(q[i]);
    hs.push_back(h);
  }
  return hs;
}

Polygon clip(const Polygon& p, const std::vector<HalfPlane>& hs) {
  Polygon out = p;
  for (const HalfPlane& h : hs) {
    if (out.empty()) break;
    out = clip(out, h);
  }
  return out;
}

bool contains(const Polygon& p, const Vec2& q, double tolerance) {
  if (p.empty()) return false;
  if (p.size() <= 2) return (closestOnSegment(p.front(), p.back(), q) - q).norm() <= tolerance;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 d = p[(i + 1) % p.size()] - p[i];
    const double len = d.norm();
    if (len <= 0.0) continue;
    if (cross(d, q - p[i]) / len < -tolerance) return false;
  }
  return true;
}

Vec2 closestPoint(const Polygon& p, const Vec2& q) {
  if (p.size() >= 3 && contains(p, q, 0.0)) return q;
  Vec2 best = p.front();
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 c = closestOnSegment(p[i], p[(i + 1) % p.size()], q);
    const double d2 = (c - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

Vec2 farthestPoint(const Polygon& p, const Vec2& q) {
  return *std::max_element(p.begin(), p.end(), [&q](const Vec2& a, const Vec2& b) {
    return (a - q).squaredNorm() < (b - q).squaredNorm();
  });
}

double support(const Polygon& p, const Vec2& dir) {
  double s = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : p) s = std::max(s, dir.dot(v));
  return s;
}

Polygon minkowskiSum(const Polygon& a, const Polygon& b) {
  std::vector<Vec2> sums;
  sums.reserve(a.size() * b.size());
  for (const Vec2& u : a)
    for (const Vec2& v : b) sums.push_back(u + v);
  return hull(std::move(sums));
}

Polygon circumscribedDisk(const Vec2& centre, double radius, int n) {
  if (radius <= 0.0) return {centre};
  n = std::max(n, 3);
  const double r = radius / std::cos(kPi / n);
  Polygon p;
  for (int i = 0; i < n; ++i) p.push_back(centre + r * unit((2.0 * i + 1.0) * kPi / n));
  return p;
}

Polygon enclosingAnnularSector(const Vec2& centre, double r_min, double r_max, double phi0,
                               double phi1, int segments) {
  const double span = std::max(0.0, phi1 - phi0);
  if (r_max <= 0.0) return {centre};
  if (span >= 2.0 * kPi) return circumscribedDisk(centre, r_max, std::max(segments, 8));
  // Tangent segments of at most 90 degrees each, so that every tangent meets its neighbour near
  // the arc; between consecutive tangent points the arc lies in the triangle they make with the
  // tangents' meeting point.
  const int n = std::max({segments, 1, static_cast<int>(std::ceil(span / (0.5 * kPi)))});
  const double a = span / n;
  const double r_vertex = r_max / std::cos(0.5 * a);
  std::vector<Vec2> pts = {centre + r_max * unit(phi0), centre + r_max * unit(phi1),
                           centre + std::max(0.0, r_min) * unit(phi0),
                           centre + std::max(0.0, r_min) * unit(phi1)};
  for (int i = 0; i < n; ++i) pts.push_back(centre + r_vertex * unit(phi0 + (i + 0.5) * a));
  // For a span beyond 180 degrees the hull of the outer arc holds the centre, hence the inner arc;
  // below it, the inner arc lies between its chord and the outer arc.
  return hull(std::move(pts));
}

Polygon reduceVertices(Polygon p, int max_vertices) {
  const size_t cap = static_cast<size_t>(std::max(max_vertices, 3));
  while (p.size() > cap) {
    const size_t n = p.size();
    size_t best = n;
    double best_added = std::numeric_limits<double>::infinity();
    Vec2 best_x = Vec2::Zero();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& a = p[(i + n - 1) % n];
      const Vec2& b = p[i];
      const Vec2& c = p[(i + 1) % n];
      const Vec2& d = p[(i + 2) % n];
      const Vec2 d1 = b - a, d2 = d - c;
      const double den = cross(d1, d2);
      if (den <= 0.0) continue;  // the neighbouring edges' lines do not meet beyond edge b-c
      const double t = cross(c - b, d2) / den;
      if (t < 0.0) continue;
      const Vec2 x = b + t * d1;
      const double added = 0.5 * std::abs(cross(c - b, x - b));
      if (added < best_added) {
        best_added = added;
        best = i;
        best_x = x;
      }
    }
    if (best == n) break;
    const size_t next = (best + 1) % n;
    p[best] = best_x;
    p.erase(p.begin() + static_cast<std::ptrdiff_t>(next));
  }
  return p;
}

}  // namespace convex
}  // namespace aura
