#include "aura_cartographer/meadow_check.h"

#include "boost_geometry.h"

#include <cmath>
#include <sstream>

namespace aura {
namespace ltm {

using namespace bgeo;
using geom::Polygon;
using geom::Vec2;

namespace {
BBox boxOf(const Polygon& p, double grow) {
  const geom::Box b = geom::boundingBox(p);
  return BBox(BPoint(b.min.x() - grow, b.min.y() - grow), BPoint(b.max.x() + grow, b.max.y() + grow));
}
// Area of the intersection of two convex counter-clockwise polygons (Sutherland-Hodgman):
// robust for slivers, where a general Boolean operation is not.
double convexOverlap(const Polygon& a, const Polygon& b) {
  Polygon out = a;
  const size_t m = b.size();
  for (size_t j = 0; j < m && !out.empty(); ++j) {
    const Vec2 &p = b[j], &q = b[(j + 1) % m];
    const Vec2 e = q - p;
    auto side = [&](const Vec2& x) { return e.x() * (x.y() - p.y()) - e.y() * (x.x() - p.x()); };
    Polygon next;
    for (size_t i = 0; i < out.size(); ++i) {
      const Vec2 &u = out[i], &v = out[(i + 1) % out.size()];
      const double su = side(u), sv = side(v);
      if (su >= 0) next.push_back(u);
      if ((su >= 0) != (sv >= 0)) next.push_back(u + (v - u) * (su / (su - sv)));
    }
    out.swap(next);
  }
  return out.size() < 3 ? 0.0 : std::fabs(geom::signedArea(out));
}

}  // namespace

std::vector<std::string> checkMeadowMap(const MapFile& map, const MeadowMapData& m, const CheckOptions& opt) {
  std::vector<std::string> problems;
  auto say = [&](const std::string& s) {
    if (problems.size() < 50) problems.push_back(s);
  };
  const double d = m.robot_radius + m.safety_margin;
  double sum = 0.0;
  bgi::rtree<BoxValue, bgi::quadratic<16>> boxes;
  std::vector<BPolygon> polys;
  for (const BuiltMeadow& md : m.meadows) {
    std::ostringstream who;
    who << "meadow " << md.id;
    const size_t n = md.polygon.size();
    if (n < 3) {
      say(who.str() + ": fewer than 3 vertices");
      polys.emplace_back();
      continue;
    }
    const double a = geom::signedArea(md.polygon);
    if (!(a > 0)) say(who.str() + ": not counter-clockwise with positive area");
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &x = md.polygon[(i + n - 1) % n], &y = md.polygon[i], &z = md.polygon[(i + 1) % n];
      // The turn's sine, scale-free: at most 1e-8 rad the wrong way.
      const double lens = (y - x).norm() * (z - y).norm();
      const double turn = (y - x).x() * (z - y).y() - (y - x).y() * (z - y).x();
      if (turn < -1e-8 * lens) {
        std::ostringstream os;
        os << who.str() << ": not convex at vertex " << i << " (" << y.x() << ", " << y.y() << ")";
        say(os.str());
      }
      if (md.original_vertex.size() != n || md.original_vertex[i] < 0 ||
          md.original_vertex[i] >= static_cast<int>(m.originals.size()))
        say(who.str() + ": a vertex without an original vertex");
    }
    if (md.edges.size() != n) say(who.str() + ": edge list does not match the polygon");
    double turning = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const Vec2 e1 = md.polygon[i] - md.polygon[(i + n - 1) % n], e2 = md.polygon[(i + 1) % n] - md.polygon[i];
      turning += std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
    }
    if (std::fabs(turning - 2 * M_PI) > 1e-6) say(who.str() + ": not a simple polygon (it winds more than once)");
    sum += std::fabs(a);
    polys.push_back(toBoost(md.polygon));
    boxes.insert({boxOf(md.polygon, 0.0), md.id});
  }
  // Tiling: no overlap, and the areas add up to the free configuration space.
  if (std::fabs(sum - m.stats.free_area) > opt.area_tolerance * std::max(1.0, m.stats.free_area)) {
    std::ostringstream os;
    os << "meadow areas add up to " << sum << " m^2, free configuration space is " << m.stats.free_area << " m^2";
    say(os.str());
  }
  for (const BuiltMeadow& md : m.meadows) {
    if (md.polygon.size() < 3) continue;
    std::vector<BoxValue> hits;
    boxes.query(bgi::intersects(boxOf(md.polygon, 0.0)), std::back_inserter(hits));
    for (const BoxValue& h : hits) {
      if (h.second <= md.id) continue;
      const double ov = convexOverlap(md.polygon, m.meadows[static_cast<size_t>(h.second)].polygon);
      if (ov > opt.overlap_tolerance) {
        std::ostringstream os;
        os << "meadows " << md.id << " and " << h.second << " overlap by " << ov << " m^2";
        say(os.str());
      }
    }
  }
  // Adjacency: every passable edge has its twin in the neighbour, pointing back.
  for (const BuiltMeadow& md : m.meadows) {
    const size_t n = md.polygon.size();
    for (size_t i = 0; i < md.edges.size() && i < n; ++i) {
      const BuiltEdge& e = md.edges[i];
      if (!e.passable) continue;
      std::ostringstream who;
      who << "meadow " << md.id << " edge " << i;
      if (e.neighbor < 0 || e.neighbor >= static_cast<int>(m.meadows.size())) {
        say(who.str() + ": passable without a neighbour");
        continue;
      }
      const BuiltMeadow& nb = m.meadows[static_cast<size_t>(e.neighbor)];
      const Vec2 &a = md.polygon[i], &b = md.polygon[(i + 1) % n];
      bool twin = false;
      for (size_t k = 0; k < nb.edges.size(); ++k) {
        const Vec2 &c = nb.polygon[k], &dd = nb.polygon[(k + 1) % nb.polygon.size()];
        if (nb.edges[k].neighbor == md.id && nb.edges[k].link_id == e.link_id && (c - b).norm() < 1e-9 &&
            (dd - a).norm() < 1e-9)
          twin = true;
      }
      if (!twin) say(who.str() + ": its neighbour has no twin edge pointing back");
    }
  }
  // Transition zones (scenario 8): rectangles exactly 2r + 2m wide, traversability the sum of
  // their neighbours', long sides passable to one meadow of each terrain, forbidden zones
  // outside every meadow.
  const double width_tol = 2e-6 * std::max(1.0, m.stats.free_area > 0 ? std::sqrt(m.stats.free_area) : 1.0) + 1e-6;
  for (const BuiltTransitionZone& t : m.transition_zones) {
    std::ostringstream who;
    who << "transition zone " << t.meadow_id;
    if (t.meadow_id < 0 || t.meadow_id >= static_cast<int>(m.meadows.size())) {
      say(who.str() + ": no meadow");
      continue;
    }
    const BuiltMeadow& z = m.meadows[static_cast<size_t>(t.meadow_id)];
    if (!z.transition_zone) say(who.str() + ": its meadow is not tagged as a transition zone");
    if (z.polygon.size() != 4) {
      say(who.str() + ": not a rectangle (" + std::to_string(z.polygon.size()) + " vertices)");
      continue;
    }
    for (size_t i = 0; i < 4; ++i) {
      const Vec2 e1 = z.polygon[(i + 1) % 4] - z.polygon[i], e2 = z.polygon[(i + 2) % 4] - z.polygon[(i + 1) % 4];
      if (std::fabs(e1.normalized().dot(e2.normalized())) > 1e-6) say(who.str() + ": a corner is not a right angle");
    }
    const double w = (z.polygon[1] - z.polygon[2]).norm();
    if (std::fabs(w - 2 * d) > width_tol + 2e-6 * 2 * d + 1e-5) {
      std::ostringstream os;
      os << who.str() << ": " << w << " m wide, not 2r + 2m = " << 2 * d << " m";
      say(os.str());
    }
    double tau_a = -1, tau_b = -1;
    auto ta = map.traversability.find(t.terrain_a), tb = map.traversability.find(t.terrain_b);
    if (ta != map.traversability.end()) tau_a = ta->second;
    if (tb != map.traversability.end()) tau_b = tb->second;
    if (tau_a >= 0 && tau_b >= 0 && std::fabs(z.traversability - (tau_a + tau_b)) > 1e-9)
      say(who.str() + ": traversability is not the sum of its neighbours'");
    if (!z.edges[0].passable || !z.edges[2].passable || z.edges[1].passable || z.edges[3].passable)
      say(who.str() + ": long sides must be passable, short sides impassable");
    for (int nb : {z.edges[0].neighbor, z.edges[2].neighbor})
      if (nb >= 0 && m.meadows[static_cast<size_t>(nb)].transition_zone) say(who.str() + ": links to another zone");
    for (const Polygon& f : t.forbidden_zones) {
      const Polygon fz = geom::counterClockwise(f);
      for (const BuiltMeadow& md : m.meadows) {
        const double ov = convexOverlap(md.polygon, fz);
        if (ov > opt.overlap_tolerance) {
          std::ostringstream os;
          os << who.str() << ": a forbidden zone overlaps meadow " << md.id << " by " << ov << " m^2";
          say(os.str());
        }
      }
    }
  }
  // Clearance from every original wall and obstacle edge.
  if (opt.check_clearance) {
    const BLine border = ringLine(map.border);
    std::vector<BPolygon> obstacles;
    bgi::rtree<BoxValue, bgi::quadratic<16>> obox;
    for (size_t i = 0; i < map.obstacles.size(); ++i) {
      obstacles.push_back(toBoost(map.obstacles[i].polygon));
      obox.insert({boxOf(map.obstacles[i].polygon, 0.0), static_cast<int>(i)});
    }
    for (const BuiltMeadow& md : m.meadows) {
      if (md.polygon.size() < 3) continue;
      const BPolygon& mp = polys[static_cast<size_t>(md.id)];
      const double wall = bg::distance(mp, border);
      if (wall < d - opt.clearance_tolerance) {
        std::ostringstream os;
        os << "meadow " << md.id << " comes " << wall << " m from the border (d = " << d << " m)";
        say(os.str());
      }
      if (!bg::covered_by(mp, toBoost(map.border))) say("meadow " + std::to_string(md.id) + " leaves the border");
      std::vector<BoxValue> hits;
      obox.query(bgi::intersects(boxOf(md.polygon, d)), std::back_inserter(hits));
      for (const BoxValue& h : hits) {
        const double dist = bg::distance(mp, obstacles[static_cast<size_t>(h.second)]);
        if (dist < d - opt.clearance_tolerance) {
          std::ostringstream os;
          os << "meadow " << md.id << " comes " << dist << " m from obstacle '"
             << map.obstacles[static_cast<size_t>(h.second)].name << "' (d = " << d << " m)";
          say(os.str());
        }
      }
    }
  }
  return problems;
}

}  // namespace ltm
}  // namespace aura
