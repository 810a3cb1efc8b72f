#include "aura_cartographer/geometry.h"

// GCC 12 reports a false -Wmaybe-uninitialized deep inside Boost.Geometry's rescale policy
// (boost 1.74, inlined into is_valid); the warning is about the library, not this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace aura {
namespace geom {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false /*counter-clockwise*/, false /*open*/>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BLine = bg::model::linestring<BPoint>;

namespace {

BPolygon toBoost(const Polygon& p) {
  BPolygon out;
  out.outer().reserve(p.size());
  for (const Vec2& v : counterClockwise(p)) out.outer().emplace_back(v.x(), v.y());
  return out;
}

BLine boundaryOf(const Polygon& p) {
  BLine line;
  for (const Vec2& v : p) line.emplace_back(v.x(), v.y());
  if (!p.empty()) line.emplace_back(p.front().x(), p.front().y());
  return line;
}

}  // namespace

double signedArea(const Polygon& p) {
  double a = 0.0;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

double area(const Polygon& p) { return std::fabs(signedArea(p)); }

bool isCounterClockwise(const Polygon& p) { return signedArea(p) > 0.0; }

Polygon counterClockwise(Polygon p) {
  if (signedArea(p) < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

std::string simplePolygonProblem(const Polygon& p, double tolerance) {
  const size_t n = p.size();
  if (n < 3) {
    std::ostringstream s;
    s << "a polygon needs at least 3 vertices, this one has " << n;
    return s.str();
  }
  for (size_t i = 0; i < n; ++i) {
    if ((p[i] - p[(i + 1) % n]).norm() <= tolerance) {
      std::ostringstream s;
      s << "polygon is degenerate: vertices " << i << " and " << (i + 1) % n
        << " are the same point (" << p[i].x() << ", " << p[i].y() << ")";
      return s.str();
    }
  }
  // Non-adjacent edges must not meet; adjacent edges must not fold back on each other (spike).
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
    const Vec2 u = a - b, w = c - b;
    const double cross = u.x() * w.y() - u.y() * w.x();
    if (std::fabs(cross) <= tolerance * std::max(u.norm(), w.norm()) && u.dot(w) > 0.0) {
      std::ostringstream s;
      s << "polygon is degenerate: it folds back on itself at vertex " << (i + 1) % n << " ("
        << b.x() << ", " << b.y() << ")";
      return s.str();
    }
  }
  BPolygon bp = toBoost(p);
  bg::validity_failure_type failure;
  if (!bg::is_valid(bp, failure)) {
    if (failure != bg::failure_few_points) {
      // Boost may name another symptom first (a bow tie has "wrong orientation"); the cause
      // worth naming is the pair of edges that meet.
      // Find the two offending edges so the message can name them.
      for (size_t i = 0; i < n; ++i) {
        for (size_t j = i + 2; j < n; ++j) {
          if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
          bg::model::segment<BPoint> e1(BPoint(p[i].x(), p[i].y()),
                                        BPoint(p[(i + 1) % n].x(), p[(i + 1) % n].y()));
          bg::model::segment<BPoint> e2(BPoint(p[j].x(), p[j].y()),
                                        BPoint(p[(j + 1) % n].x(), p[(j + 1) % n].y()));
          if (bg::intersects(e1, e2)) {
            std::ostringstream s;
            s << "polygon is not simple: edge " << i << "-" << (i + 1) % n << " meets edge " << j
              << "-" << (j + 1) % n;
            return s.str();
          }
        }
      }
      return "polygon is not simple: it intersects itself";
    }
    std::ostringstream s;
    s << "polygon is not simple (" << bg::validity_failure_type_message(failure) << ")";
    return s.str();
  }
  if (area(p) <= tolerance * tolerance) return "polygon is degenerate: its area is zero";
  return "";
}

bool strictlyInside(const Vec2& q, const Polygon& p) {
  return bg::within(BPoint(q.x(), q.y()), toBoost(p));
}

bool coveredBy(const Vec2& q, const Polygon& p) {
  return bg::covered_by(BPoint(q.x(), q.y()), toBoost(p));
}

bool coveredBy(const Polygon& inner, const Polygon& outer) {
  return bg::covered_by(toBoost(inner), toBoost(outer));
}

double intersectionArea(const Polygon& a, const Polygon& b) {
  BMulti out;
  bg::intersection(toBoost(a), toBoost(b), out);
  return bg::area(out);
}

double distanceToBoundary(const Vec2& q, const Polygon& p) {
  return bg::distance(BPoint(q.x(), q.y()), boundaryOf(p));
}

Box boundingBox(const Polygon& p) {
  Box b{Vec2::Constant(INFINITY), Vec2::Constant(-INFINITY)};
  for (const Vec2& v : p) {
    b.min = b.min.cwiseMin(v);
    b.max = b.max.cwiseMax(v);
  }
  return b;
}

namespace {
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
// q in the closed triangle abc (counter-clockwise).
bool inTriangle(const Vec2& q, const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0;
}
}  // namespace

std::vector<std::array<Vec2, 3>> triangulate(const Polygon& poly) {
  const Polygon p = counterClockwise(poly);
  std::vector<size_t> idx(p.size());
  for (size_t i = 0; i < p.size(); ++i) idx[i] = i;
  std::vector<std::array<Vec2, 3>> out;
  size_t guard = 0;
  while (idx.size() > 3 && guard < 4 * p.size() * p.size()) {
    ++guard;
    bool clipped = false;
    for (size_t k = 0; k < idx.size(); ++k) {
      const size_t ip = idx[(k + idx.size() - 1) % idx.size()], ic = idx[k], in = idx[(k + 1) % idx.size()];
      const Vec2 &a = p[ip], &b = p[ic], &c = p[in];
      const double turn = cross(a, b, c);
      if (turn < 0) continue;  // reflex
      bool ear = true;
      if (turn > 0) {
        for (size_t j : idx) {
          if (j == ip || j == ic || j == in) continue;
          if (p[j] == a || p[j] == b || p[j] == c) continue;
          if (inTriangle(p[j], a, b, c)) {
            ear = false;
            break;
          }
        }
      }
      if (!ear) continue;
      if (turn > 0) out.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<long>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not simple: give what was clipped
  }
  if (idx.size() == 3 && cross(p[idx[0]], p[idx[1]], p[idx[2]]) > 0) out.push_back({p[idx[0]], p[idx[1]], p[idx[2]]});
  return out;
}

}  // namespace geom
}  // namespace aura
