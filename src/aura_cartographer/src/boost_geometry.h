// Private to aura_ltm: the Boost.Geometry types the library's sources share, and conversions
// from its plain polygons.
#pragma once

// GCC 12 reports false -Wmaybe-uninitialized warnings deep inside Boost.Geometry (1.74).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "aura_cartographer/geometry.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <utility>

namespace aura {
namespace bgeo {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false /*counter-clockwise*/, false /*open*/>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BLine = bg::model::linestring<BPoint>;
using BBox = bg::model::box<BPoint>;
using BoxValue = std::pair<BBox, int>;
using PointValue = std::pair<BPoint, int>;

// A polygon (any orientation) as a corrected Boost polygon.
inline BPolygon toBoost(const geom::Polygon& p) {
  BPolygon out;
  for (const geom::Vec2& v : geom::counterClockwise(p)) out.outer().emplace_back(v.x(), v.y());
  bg::correct(out);
  return out;
}

// A polygon's boundary as a closed linestring.
inline BLine ringLine(const geom::Polygon& p) {
  BLine l;
  for (const geom::Vec2& v : p) l.emplace_back(v.x(), v.y());
  if (!p.empty()) l.emplace_back(p.front().x(), p.front().y());
  return l;
}

}  // namespace bgeo
}  // namespace aura
