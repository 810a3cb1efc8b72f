#include "aura_cartographer/random_map.h"

#include "aura_cartographer/geometry.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace aura {
namespace ltm {

using geom::Polygon;
using geom::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;

Polygon star(std::mt19937& rng, const Vec2& c, double r, int n, double jag) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> ang;
  for (int i = 0; i < n; ++i) ang.push_back(2 * kPi * u(rng));
  std::sort(ang.begin(), ang.end());
  ang.erase(std::unique(ang.begin(), ang.end(), [](double a, double b) { return b - a < 0.05; }), ang.end());
  Polygon p;
  for (double a : ang) {
    const double rr = r * (1.0 - jag * u(rng));
    p.emplace_back(c.x() + rr * std::cos(a), c.y() + rr * std::sin(a));
  }
  return p;
}

Polygon rect(const Vec2& c, double w, double h, double yaw) {
  Polygon p;
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  for (const Vec2& q : {Vec2(-w / 2, -h / 2), Vec2(w / 2, -h / 2), Vec2(w / 2, h / 2), Vec2(-w / 2, h / 2)})
    p.emplace_back(c.x() + cs * q.x() - sn * q.y(), c.y() + sn * q.x() + cs * q.y());
  return p;
}

// An L-shaped building: a non-convex hexagon.
Polygon ell(const Vec2& o, double w, double h, double t) {
  return {o, o + Vec2(w, 0), o + Vec2(w, t), o + Vec2(t, t), o + Vec2(t, h), o + Vec2(0, h)};
}

void addCollinear(std::mt19937& rng, Polygon* p) {
  std::uniform_int_distribution<size_t> pick(0, p->size() - 1);
  const size_t i = pick(rng);
  const Vec2 mid = 0.5 * ((*p)[i] + (*p)[(i + 1) % p->size()]);
  p->insert(p->begin() + static_cast<long>(i) + 1, mid);
}

}  // namespace

MapFile randomMap(uint32_t seed, const RandomMapSpec& spec) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MapFile m;
  m.name = "random_" + std::to_string(seed);
  m.file_units = "meters";
  const double S = spec.size;
  if (spec.star_border) {
    m.border = geom::counterClockwise(star(rng, Vec2(S / 2, S / 2), S / 2, 8 + static_cast<int>(u(rng) * 24), 0.45));
  } else {
    m.border = {Vec2(0, 0), Vec2(S, 0), Vec2(S, S * 0.7), Vec2(0, S * 0.7)};
  }
  if (spec.degenerate && u(rng) < 0.5) addCollinear(rng, &m.border);
  const double d = m.robot_radius + m.safety_margin;
  std::vector<Polygon> placed;
  auto fits = [&](const Polygon& p) {
    if (geom::simplePolygonProblem(p, 1e-6) != "") return false;
    if (!geom::coveredBy(p, m.border)) return false;
    for (const Polygon& q : placed)
      if (geom::boundingBox(p).overlaps(geom::boundingBox(q)) && geom::intersectionArea(p, q) > 1e-9) return false;
    return true;
  };
  const geom::Box bb = geom::boundingBox(m.border);
  auto randomPoint = [&]() {
    return Vec2(bb.min.x() + u(rng) * (bb.max.x() - bb.min.x()), bb.min.y() + u(rng) * (bb.max.y() - bb.min.y()));
  };
  int attempts = 0;
  if (spec.kind == RandomMapSpec::Kind::kStructured) {
    // A street grid: blocks of buildings separated by streets a few d wide, lampposts at corners.
    const int per_side = std::max(1, static_cast<int>(std::ceil(std::sqrt(spec.obstacles / 1.3))));
    const double cell = std::min(bb.max.x() - bb.min.x(), bb.max.y() - bb.min.y()) / per_side;
    for (int i = 0; i < per_side && static_cast<int>(placed.size()) < spec.obstacles; ++i)
      for (int j = 0; j < per_side && static_cast<int>(placed.size()) < spec.obstacles; ++j) {
        const Vec2 o(bb.min.x() + i * cell + cell * 0.2, bb.min.y() + j * cell + cell * 0.2);
        const double w = cell * (0.4 + 0.3 * u(rng)), h = cell * (0.4 + 0.3 * u(rng));
        Polygon p = u(rng) < 0.4 ? ell(o, w, h, std::min(w, h) * (0.3 + 0.3 * u(rng))) : rect(o + Vec2(w / 2, h / 2), w, h, 0.0);
        if (fits(p)) placed.push_back(p);
        const Polygon lamp = rect(Vec2(bb.min.x() + i * cell + cell * 0.1, bb.min.y() + j * cell + cell * 0.1), 0.2, 0.2, 0.0);
        if (static_cast<int>(placed.size()) < spec.obstacles && fits(lamp)) placed.push_back(lamp);
      }
  } else {
    while (static_cast<int>(placed.size()) < spec.obstacles && attempts++ < spec.obstacles * 40) {
      const double kind = spec.convex_only ? 0.0 : u(rng);
      const Vec2 c = randomPoint();
      const double r = (0.3 + 4.0 * u(rng) * u(rng)) * std::max(1.0, S / 100.0);
      Polygon p;
      if (kind < 0.35) {
        p = star(rng, c, r, 3 + static_cast<int>(u(rng) * (spec.max_obstacle_vertices - 2)), 0.0);  // convex
      } else if (kind < 0.6) {
        p = star(rng, c, r, 5 + static_cast<int>(u(rng) * (spec.max_obstacle_vertices - 4)), 0.6);  // jagged
      } else if (kind < 0.8) {
        p = rect(c, 0.15 + 0.3 * u(rng), r * 3, u(rng) * kPi);  // a thin wall
      } else if (spec.degenerate && !placed.empty() && kind < 0.9) {
        // Touching: a box sharing an edge with the last obstacle's bounding box side.
        const geom::Box b = geom::boundingBox(placed.back());
        const double w = 0.5 + u(rng) * 2;
        p = {Vec2(b.max.x(), b.min.y()), Vec2(b.max.x() + w, b.min.y()), Vec2(b.max.x() + w, b.max.y()), Vec2(b.max.x(), b.max.y())};
      } else if (spec.degenerate && kind < 0.95) {
        // Near the border: a box between d and 3d from the left wall, or touching it.
        const double gap = u(rng) < 0.3 ? 0.0 : d * (1 + 2 * u(rng));
        const double y = bb.min.y() + 2 + u(rng) * (bb.max.y() - bb.min.y() - 6);
        p = {Vec2(bb.min.x() + gap, y), Vec2(bb.min.x() + gap + 1.5, y), Vec2(bb.min.x() + gap + 1.5, y + 2), Vec2(bb.min.x() + gap, y + 2)};
      } else {
        p = star(rng, c, r, 4, 0.0);
      }
      if (p.size() < 3) continue;
      p = geom::counterClockwise(p);
      if (spec.degenerate && u(rng) < 0.2) addCollinear(rng, &p);
      if (fits(p)) placed.push_back(p);
    }
  }
  for (size_t i = 0; i < placed.size(); ++i) m.obstacles.push_back({"o" + std::to_string(i), placed[i], 2.0});
  // Terrain regions: axis-aligned rectangles inside the border, not overlapping each other;
  // every other one placed flush against the previous, so that two terrains share a border.
  const char* types[] = {"grass", "gravel", "parking"};
  std::vector<Polygon> regions;
  for (int k = 0, tries = 0; k < spec.terrain_regions && tries < 200; ++tries) {
    const double w = (0.1 + 0.3 * u(rng)) * (bb.max.x() - bb.min.x()), h = (0.1 + 0.3 * u(rng)) * (bb.max.y() - bb.min.y());
    Vec2 o = randomPoint();
    if (!regions.empty() && k % 2 == 1) o = Vec2(geom::boundingBox(regions.back()).max.x(), geom::boundingBox(regions.back()).min.y());
    const Polygon r{o, o + Vec2(w, 0), o + Vec2(w, h), o + Vec2(0, h)};
    if (!geom::coveredBy(r, m.border)) continue;
    bool ok = true;
    for (const Polygon& q : regions)
      if (geom::intersectionArea(r, q) > 1e-9) ok = false;
    if (!ok) continue;
    regions.push_back(r);
    m.regions.push_back({"region_" + std::to_string(k), types[k % 3], r});
    ++k;
  }
  // Through the loader's own validation.
  std::ostringstream text;
  writeMap(m, text);
  return parseMap(text.str(), m.name + ".yaml");
}

}  // namespace ltm
}  // namespace aura
