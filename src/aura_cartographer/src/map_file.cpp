#include "aura_cartographer/map_file.h"

#include "aura_cartographer/terrain.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>

namespace aura {
namespace ltm {

namespace {

// Lengths below this (in the file's units) count as zero: duplicate vertices, zero areas,
// overlaps thinner than this are touching, not overlapping.
constexpr double kTolerance = 1e-6;
// No map of this project is larger than this; a coordinate beyond it means wrong units or a typo.
constexpr double kMaxCoordinateM = 1.0e5;
// How far a building_corner may stand from the obstacle vertex it names (m).
constexpr double kCornerToleranceM = 0.05;
// Any coordinate beyond this, whatever the units, is refused before geometry sees it.
constexpr double kMaxCoordinateFileUnits = 1.0e7;
constexpr double kPi = 3.14159265358979323846;

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string fmt(const Vec2& v) { return "(" + fmt(v.x()) + ", " + fmt(v.y()) + ")"; }

// Reads YAML nodes into plain values, recording every problem with file, line, entry and rule.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void problem(const YAML::Node& near, const std::string& entry, const std::string& rule) {
    int line = -1;
    if (near.IsDefined() && !near.Mark().is_null()) line = near.Mark().line + 1;
    problemAtLine(line, entry, rule);
  }

  void problemAtLine(int line, const std::string& entry, const std::string& rule) {
    std::ostringstream s;
    s << file_;
    if (line > 0) s << ":" << line;
    s << ": " << (entry.empty() ? std::string("(file)") : entry) << ": " << rule;
    problems_.push_back(s.str());
  }

  // A mapping with exactly the allowed keys, each at most once, every required key present.
  bool mapping(const YAML::Node& n, const std::string& entry,
               const std::vector<std::string>& required, const std::vector<std::string>& optional) {
    if (!n.IsMap()) {
      problem(n, entry, "must be a mapping of keys to values");
      return false;
    }
    std::set<std::string> seen;
    bool ok = true;
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) {
        problem(kv.first, join(entry, key), "key appears twice");
        ok = false;
        continue;
      }
      if (std::find(required.begin(), required.end(), key) == required.end() &&
          std::find(optional.begin(), optional.end(), key) == optional.end()) {
        std::string allowed;
        for (const auto& k : required) allowed += (allowed.empty() ? "" : ", ") + k;
        for (const auto& k : optional) allowed += (allowed.empty() ? "" : ", ") + k;
        problem(kv.first, join(entry, key), "unknown key (allowed: " + allowed + ")");
        ok = false;
      }
    }
    for (const auto& k : required) {
      if (!seen.count(k)) {
        problem(n, join(entry, k), "missing required key '" + k + "'");
        ok = false;
      }
    }
    return ok;
  }

  std::optional<double> number(const YAML::Node& n, const std::string& entry) {
    if (!n.IsScalar()) {
      problem(n, entry, "must be a number");
      return std::nullopt;
    }
    double v = 0.0;
    if (!YAML::convert<double>::decode(n, v)) {
      problem(n, entry, "must be a number, not '" + n.Scalar() + "'");
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      problem(n, entry, "must be a finite number, not " + n.Scalar());
      return std::nullopt;
    }
    return v;
  }

  std::optional<double> positive(const YAML::Node& n, const std::string& entry) {
    auto v = number(n, entry);
    if (v && *v <= 0.0) {
      problem(n, entry, "must be greater than 0, not " + fmt(*v));
      return std::nullopt;
    }
    return v;
  }

  std::optional<double> nonNegative(const YAML::Node& n, const std::string& entry) {
    auto v = number(n, entry);
    if (v && *v < 0.0) {
      problem(n, entry, "must not be negative, not " + fmt(*v));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> text(const YAML::Node& n, const std::string& entry) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      problem(n, entry, "must be a non-empty text");
      return std::nullopt;
    }
    return n.Scalar();
  }

  std::optional<bool> boolean(const YAML::Node& n, const std::string& entry) {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      problem(n, entry, "must be true or false");
      return std::nullopt;
    }
    return v;
  }

  std::optional<Vec2> point(const YAML::Node& n, const std::string& entry) {
    if (!n.IsSequence() || n.size() != 2) {
      problem(n, entry, "a point must be a list of two numbers [x, y]");
      return std::nullopt;
    }
    auto x = number(n[0], entry + "[0]");
    auto y = number(n[1], entry + "[1]");
    if (!x || !y) return std::nullopt;
    // Bounded here, before any geometry runs on it (the map's own extent check, in metres,
    // comes later and is tighter).
    if (std::fabs(*x) > kMaxCoordinateFileUnits || std::fabs(*y) > kMaxCoordinateFileUnits) {
      problem(n, entry, "coordinate " + fmt(Vec2(*x, *y)) + " is implausibly far: check `units`");
      return std::nullopt;
    }
    return Vec2(*x, *y);
  }

  // A simple polygon, returned counter-clockwise.
  std::optional<Polygon> polygon(const YAML::Node& n, const std::string& entry) {
    if (!n.IsSequence()) {
      problem(n, entry, "a polygon must be a list of points [[x, y], ...]");
      return std::nullopt;
    }
    Polygon p;
    bool ok = true;
    for (size_t i = 0; i < n.size(); ++i) {
      auto v = point(n[i], entry + "[" + std::to_string(i) + "]");
      if (v)
        p.push_back(*v);
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    // A closed ring (last == first) is accepted and opened.
    if (p.size() > 3 && (p.front() - p.back()).norm() <= kTolerance) p.pop_back();
    const std::string why = geom::simplePolygonProblem(p, kTolerance);
    if (!why.empty()) {
      problem(n, entry, why);
      return std::nullopt;
    }
    return geom::counterClockwise(p);
  }

  static std::string join(const std::string& entry, const std::string& key) {
    return entry.empty() ? key : entry + "." + key;
  }

  const std::string& file() const { return file_; }
  const std::vector<std::string>& problems() const { return problems_; }
  bool ok() const { return problems_.empty(); }

 private:
  std::string file_;
  std::vector<std::string> problems_;
};

YAML::Node parseYaml(const std::string& text, Reader& r) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) r.problemAtLine(-1, "", "the file must be a YAML mapping of keys to values");
    return root;
  } catch (const YAML::Exception& e) {
    r.problemAtLine(e.mark.is_null() ? -1 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    return YAML::Node();
  }
}

std::optional<double> unitScale(const YAML::Node& n, const std::string& entry, Reader& r,
                                std::string* units) {
  auto u = r.text(n, entry);
  if (!u) return std::nullopt;
  if (*u == "feet") {
    *units = "feet";
    return kMetresPerFoot;
  }
  if (*u == "meters") {
    *units = "meters";
    return 1.0;
  }
  r.problem(n, entry, "must be 'feet' or 'meters', not '" + *u + "'");
  return std::nullopt;
}

// The name of list entry i, for messages: "obstacles[2] 'grc_tower'".
std::string entryName(const std::string& list, size_t i, const YAML::Node& item) {
  std::string e = list + "[" + std::to_string(i) + "]";
  if (item.IsMap() && item["name"] && item["name"].IsScalar()) e += " " + inQuotes(item["name"].Scalar());
  return e;
}

int lineOf(const YAML::Node& n) {
  return n.IsDefined() && !n.Mark().is_null() ? n.Mark().line + 1 : -1;
}

void checkUniqueNames(const std::vector<std::pair<std::string, int>>& names, const std::string& list,
                      Reader& r) {
  std::map<std::string, int> first;
  for (const auto& nl : names) {
    auto it = first.find(nl.first);
    if (it != first.end())
      r.problemAtLine(nl.second, list + " " + inQuotes(nl.first),
                      "name is used twice in " + list + " (first at line " +
                          std::to_string(it->second) + ")");
    else
      first[nl.first] = nl.second;
  }
}

void scale(Polygon& p, double s) {
  for (Vec2& v : p) v *= s;
}

// Everything of a map file, in the file's units, with its lines for messages.
struct RawMap {
  MapFile m;
  double s = 1.0;  // metres per file unit
  std::vector<int> obstacle_lines, region_lines, landmark_lines, place_lines;
  int border_line = -1, default_terrain_line = -1;
};

// One landmark entry (interfaces.md section 1), in the file's units. A path_edge is placed by its
// `segment`, every other class by its `position`; the activation criteria (L3284) are optional.
std::optional<Landmark> readLandmark(const YAML::Node& l, const std::string& e, Reader& r) {
  if (!r.mapping(l, e, {"name", "class"},
                 {"position", "height", "radius", "segment", "min_range", "max_range", "view_heading_deg"}))
    return std::nullopt;
  auto name = r.text(l["name"], e + ".name");
  auto cls = r.text(l["class"], e + ".class");
  if (!name || !cls) return std::nullopt;
  Landmark lm;
  lm.name = *name;
  lm.cls = *cls;
  lm.height = 0.0;
  bool ok = true;
  auto optionalNumber = [&](const char* key, bool positive_only, double* out) {
    if (!l[key]) return;
    auto v = positive_only ? r.positive(l[key], e + "." + key) : r.nonNegative(l[key], e + "." + key);
    if (v)
      *out = *v;
    else
      ok = false;
  };
  const bool edge = lm.cls == "path_edge";
  if (edge) {
    if (l["position"]) {
      r.problem(l["position"], e + ".position", "a path_edge is placed by its segment, not by a position");
      ok = false;
    }
    if (!l["segment"]) {
      r.problem(l, e + ".segment", "missing required key 'segment' (a path_edge is a ground line [[x1, y1], [x2, y2]])");
      return std::nullopt;
    }
    const YAML::Node sg = l["segment"];
    if (!sg.IsSequence() || sg.size() != 2) {
      r.problem(sg, e + ".segment", "a segment must be a list of two points [[x1, y1], [x2, y2]]");
      return std::nullopt;
    }
    auto a = r.point(sg[0], e + ".segment[0]");
    auto b = r.point(sg[1], e + ".segment[1]");
    if (!a || !b) return std::nullopt;
    if ((*a - *b).norm() <= kTolerance) {
      r.problem(sg, e + ".segment", "the two ends of the segment are the same point");
      return std::nullopt;
    }
    lm.segment = {*a, *b};
    lm.position = 0.5 * (*a + *b);
  } else {
    if (l["segment"]) {
      r.problem(l["segment"], e + ".segment", "only a path_edge has a segment (class '" + lm.cls + "')");
      ok = false;
    }
    if (!l["position"]) {
      r.problem(l, e + ".position", "missing required key 'position'");
      return std::nullopt;
    }
    auto pos = r.point(l["position"], e + ".position");
    if (!pos) return std::nullopt;
    lm.position = *pos;
  }
  optionalNumber("height", true, &lm.height);
  optionalNumber("radius", true, &lm.radius);
  optionalNumber("min_range", false, &lm.min_range);
  optionalNumber("max_range", true, &lm.max_range);
  if (l["min_range"] && l["max_range"] && lm.max_range > 0 && lm.min_range >= lm.max_range) {
    r.problem(l["min_range"], e + ".min_range",
              "min_range " + fmt(lm.min_range) + " must be less than max_range " + fmt(lm.max_range));
    ok = false;
  }
  if (const YAML::Node vh = l["view_heading_deg"]) {
    if (!vh.IsSequence() || vh.size() != 2) {
      r.problem(vh, e + ".view_heading_deg", "must be [lo, hi] in degrees (the robot headings it can be seen from)");
      ok = false;
    } else {
      auto lo = r.number(vh[0], e + ".view_heading_deg[0]");
      auto hi = r.number(vh[1], e + ".view_heading_deg[1]");
      if (!lo || !hi) {
        ok = false;
      } else if (std::fabs(*lo - *hi) < 1e-9 || std::fabs(*lo) > 720.0 || std::fabs(*hi) > 720.0) {
        r.problem(vh, e + ".view_heading_deg", "lo and hi must differ and lie within +-720 degrees");
        ok = false;
      } else {
        lm.has_view_heading = true;
        lm.view_heading_lo = *lo * kPi / 180.0;
        lm.view_heading_hi = *hi * kPi / 180.0;
      }
    }
  }
  if (!ok) return std::nullopt;
  return lm;
}

void readMapEntries(const YAML::Node& root, Reader& r, RawMap& raw) {
  MapFile& m = raw.m;
  r.mapping(root, "",
            {"units", "border"},
            {"name", "frame_id", "obstacles", "terrain", "traversability", "landmarks", "places", "robot"});
  if (root["units"]) {
    auto s = unitScale(root["units"], "units", r, &m.file_units);
    if (s) raw.s = *s;
  }
  if (root["name"]) {
    if (auto v = r.text(root["name"], "name")) m.name = *v;
  }
  if (root["frame_id"]) {
    if (auto v = r.text(root["frame_id"], "frame_id")) m.frame_id = *v;
  }
  if (root["border"]) {
    raw.border_line = lineOf(root["border"]);
    if (auto p = r.polygon(root["border"], "border")) m.border = *p;
  }

  if (const YAML::Node obs = root["obstacles"]; obs && !obs.IsNull()) {
    if (!obs.IsSequence()) {
      r.problem(obs, "obstacles", "must be a list of {name, polygon, height}");
    } else {
      for (size_t i = 0; i < obs.size(); ++i) {
        const YAML::Node o = obs[i];
        const std::string e = entryName("obstacles", i, o);
        if (!r.mapping(o, e, {"name", "polygon", "height"}, {})) continue;
        auto name = r.text(o["name"], e + ".name");
        auto poly = r.polygon(o["polygon"], e + ".polygon");
        auto h = r.positive(o["height"], e + ".height");
        if (name && poly && h) {
          m.obstacles.push_back({*name, *poly, *h});
          raw.obstacle_lines.push_back(lineOf(o));
        }
      }
    }
  }

  // Traversability first, so that region types can be checked against it.
  m.traversability = defaultTraversability();
  if (const YAML::Node t = root["traversability"]) {
    if (!t.IsMap()) {
      r.problem(t, "traversability", "must be a mapping of terrain type to factor");
    } else {
      for (const auto& kv : t) {
        const std::string type = kv.first.Scalar();
        if (auto v = r.positive(kv.second, "traversability." + type)) m.traversability[type] = *v;
      }
      std::set<std::string> seen;
      for (const auto& kv : t)
        if (!seen.insert(kv.first.Scalar()).second)
          r.problem(kv.first, "traversability." + kv.first.Scalar(), "key appears twice");
    }
  }
  auto knownType = [&](const YAML::Node& n, const std::string& e, const std::string& type) {
    if (m.traversability.count(type)) return true;
    std::string known;
    for (const auto& kv : m.traversability) known += (known.empty() ? "" : ", ") + kv.first;
    r.problem(n, e, "unknown terrain type '" + type + "' (known: " + known +
                        "; declare a new type in `traversability`)");
    return false;
  };

  if (const YAML::Node t = root["terrain"]) {
    if (r.mapping(t, "terrain", {"default"}, {"regions"})) {
      if (auto d = r.text(t["default"], "terrain.default")) {
        raw.default_terrain_line = lineOf(t["default"]);
        if (knownType(t["default"], "terrain.default", *d)) m.default_terrain = *d;
      }
      if (const YAML::Node regs = t["regions"]; regs && !regs.IsNull()) {
        if (!regs.IsSequence()) {
          r.problem(regs, "terrain.regions", "must be a list of {name, type, polygon}");
        } else {
          for (size_t i = 0; i < regs.size(); ++i) {
            const YAML::Node g = regs[i];
            const std::string e = entryName("terrain.regions", i, g);
            if (!r.mapping(g, e, {"name", "type", "polygon"}, {})) continue;
            auto name = r.text(g["name"], e + ".name");
            auto type = r.text(g["type"], e + ".type");
            auto poly = r.polygon(g["polygon"], e + ".polygon");
            if (type && !knownType(g["type"], e + ".type", *type)) type.reset();
            if (name && type && poly) {
              m.regions.push_back({*name, *type, *poly});
              raw.region_lines.push_back(lineOf(g));
            }
          }
        }
      }
    }
  }

  if (const YAML::Node ls = root["landmarks"]; ls && !ls.IsNull()) {
    if (!ls.IsSequence()) {
      r.problem(ls, "landmarks", "must be a list of {name, class, position, height}");
    } else {
      for (size_t i = 0; i < ls.size(); ++i) {
        const YAML::Node l = ls[i];
        const std::string e = entryName("landmarks", i, l);
        if (auto lm = readLandmark(l, e, r)) {
          m.landmarks.push_back(*lm);
          raw.landmark_lines.push_back(lineOf(l));
        }
      }
    }
  }

  if (const YAML::Node ps = root["places"]; ps && !ps.IsNull()) {
    if (!ps.IsSequence()) {
      r.problem(ps, "places", "must be a list of {name, position}");
    } else {
      for (size_t i = 0; i < ps.size(); ++i) {
        const YAML::Node p = ps[i];
        const std::string e = entryName("places", i, p);
        if (!r.mapping(p, e, {"name", "position"}, {})) continue;
        auto name = r.text(p["name"], e + ".name");
        auto pos = r.point(p["position"], e + ".position");
        if (name && pos) {
          m.places.push_back({*name, *pos});
          raw.place_lines.push_back(lineOf(p));
        }
      }
    }
  }

  if (const YAML::Node rb = root["robot"]) {
    if (r.mapping(rb, "robot", {"radius", "margin"}, {})) {
      auto rad = r.positive(rb["radius"], "robot.radius");
      auto mar = r.nonNegative(rb["margin"], "robot.margin");
      if (rad && mar) {
        // Kept in file units until the whole map is scaled below.
        m.robot_radius = *rad;
        m.safety_margin = *mar;
        m.robot_given = true;
      }
    }
  }
}

// Geometric rules, on values still in the file's units.
void checkMapGeometry(Reader& r, RawMap& raw) {
  MapFile& m = raw.m;
  const double s = raw.s;
  auto checkExtent = [&](const Polygon& p, int line, const std::string& e) {
    for (const Vec2& v : p)
      if (std::fabs(v.x()) * s > kMaxCoordinateM || std::fabs(v.y()) * s > kMaxCoordinateM) {
        r.problemAtLine(line, e, "coordinate " + fmt(v) + " is implausibly far (over " +
                                     fmt(kMaxCoordinateM / 1000.0) + " km): check `units`");
        return;
      }
  };
  const bool have_border = !m.border.empty();
  if (have_border) checkExtent(m.border, raw.border_line, "border");

  std::vector<geom::Box> boxes;
  for (size_t i = 0; i < m.obstacles.size(); ++i) {
    const Obstacle& o = m.obstacles[i];
    const std::string e = "obstacles " + inQuotes(o.name);
    boxes.push_back(geom::boundingBox(o.polygon));
    if (have_border && !geom::coveredBy(o.polygon, m.border))
      r.problemAtLine(raw.obstacle_lines[i], e, "obstacle is not fully inside the border");
    for (size_t j = 0; j < i; ++j) {
      if (!boxes[i].overlaps(boxes[j])) continue;
      const double a = geom::intersectionArea(o.polygon, m.obstacles[j].polygon);
      if (a > kTolerance)
        r.problemAtLine(raw.obstacle_lines[i], e,
                        "obstacle overlaps obstacle " + inQuotes(m.obstacles[j].name) + " (by area " +
                            fmt(a) + " " + m.file_units + "^2); touching is allowed, overlapping is not");
    }
  }

  std::vector<geom::Box> rboxes;
  for (size_t i = 0; i < m.regions.size(); ++i) {
    const TerrainRegion& g = m.regions[i];
    const std::string e = "terrain.regions " + inQuotes(g.name);
    rboxes.push_back(geom::boundingBox(g.polygon));
    if (have_border && !geom::coveredBy(g.polygon, m.border))
      r.problemAtLine(raw.region_lines[i], e, "terrain region is not fully inside the border");
    for (size_t j = 0; j < i; ++j) {
      if (!rboxes[i].overlaps(rboxes[j])) continue;
      const double a = geom::intersectionArea(g.polygon, m.regions[j].polygon);
      if (a > kTolerance)
        r.problemAtLine(raw.region_lines[i], e,
                        "terrain region overlaps region " + inQuotes(m.regions[j].name) + " (by area " +
                            fmt(a) + " " + m.file_units + "^2)");
    }
  }

  for (size_t i = 0; i < m.landmarks.size(); ++i) {
    Landmark& l = m.landmarks[i];
    const std::string e = "landmarks " + inQuotes(l.name);
    if (!l.segment.empty()) {
      for (const Vec2& end : l.segment)
        if (have_border && !geom::coveredBy(end, m.border))
          r.problemAtLine(raw.landmark_lines[i], e, "segment end " + fmt(end) + " is outside the border");
    } else if (have_border && !geom::coveredBy(l.position, m.border)) {
      r.problemAtLine(raw.landmark_lines[i], e, "landmark position " + fmt(l.position) + " is outside the border");
    }
    if (l.cls == "building_corner") {
      // A vertex of an obstacle (Class II, L3226): its 3-D point is the vertex at the height.
      const Obstacle* owner = nullptr;
      for (const Obstacle& o : m.obstacles)
        for (const Vec2& v : o.polygon)
          if ((v - l.position).norm() * s <= kCornerToleranceM) owner = &o;
      bool on_border = false;
      for (const Vec2& v : m.border) on_border = on_border || (v - l.position).norm() * s <= kCornerToleranceM;
      if (!owner && on_border) {
        // A corner of the border's walls (indoors): it has no obstacle to take a height from.
        l.obstacle = "border";
        if (l.height <= 0.0)
          r.problemAtLine(raw.landmark_lines[i], e, "a building_corner on the border needs its height");
      } else if (!owner) {
        r.problemAtLine(raw.landmark_lines[i], e,
                        "a building_corner must stand on a vertex of an obstacle or of the border (within " +
                            fmt(kCornerToleranceM) + " m); none is at " + fmt(l.position));
      } else {
        l.obstacle = owner->name;
        if (l.height <= 0.0) l.height = owner->height;
      }
    }
  }
  for (size_t i = 0; i < m.places.size(); ++i) {
    const Place& p = m.places[i];
    const std::string e = "places " + inQuotes(p.name);
    if (have_border && !geom::strictlyInside(p.position, m.border))
      r.problemAtLine(raw.place_lines[i], e, "place " + fmt(p.position) + " is not inside the border");
    for (const Obstacle& o : m.obstacles)
      if (geom::coveredBy(p.position, o.polygon))
        r.problemAtLine(raw.place_lines[i], e,
                        "place " + fmt(p.position) + " is inside obstacle " + inQuotes(o.name));
  }

  auto names = [](const auto& list, const std::vector<int>& lines) {
    std::vector<std::pair<std::string, int>> out;
    for (size_t i = 0; i < list.size(); ++i) out.emplace_back(list[i].name, lines[i]);
    return out;
  };
  checkUniqueNames(names(m.obstacles, raw.obstacle_lines), "obstacles", r);
  checkUniqueNames(names(m.regions, raw.region_lines), "terrain.regions", r);
  checkUniqueNames(names(m.landmarks, raw.landmark_lines), "landmarks", r);
  checkUniqueNames(names(m.places, raw.place_lines), "places", r);
}

// Every length of the map from file units to metres: done once, here.
void toMetres(RawMap& raw) {
  MapFile& m = raw.m;
  const double s = raw.s;
  scale(m.border, s);
  for (Obstacle& o : m.obstacles) {
    scale(o.polygon, s);
    o.height *= s;
  }
  for (TerrainRegion& g : m.regions) scale(g.polygon, s);
  for (Landmark& l : m.landmarks) {
    l.position *= s;
    l.height *= s;
    l.radius *= s;
    l.min_range *= s;
    l.max_range *= s;
    for (Vec2& end : l.segment) end *= s;
  }
  for (Place& p : m.places) p.position *= s;
  if (m.robot_given) {
    m.robot_radius *= s;
    m.safety_margin *= s;
  }
}

std::string stem(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') + 1);
  return base.substr(0, base.find_last_of('.'));
}

std::string readFile(const std::string& path) { return readMapText(path); }

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

bool fileExists(const std::string& path) {
  std::ifstream in(path);
  return static_cast<bool>(in);
}

void jsonString(std::ostream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    switch (c) {
      case '"': out << "\\\""; break;
      case '\\': out << "\\\\"; break;
      case '\n': out << "\\n"; break;
      case '\t': out << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else
          out << c;
    }
  }
  out << '"';
}

void jsonPoint(std::ostream& out, const Vec2& v) { out << "[" << v.x() << ", " << v.y() << "]"; }

void jsonPolygon(std::ostream& out, const Polygon& p) {
  out << "[";
  for (size_t i = 0; i < p.size(); ++i) {
    if (i) out << ", ";
    jsonPoint(out, p[i]);
  }
  out << "]";
}

void yamlPolygon(std::ostream& out, const Polygon& p) {
  out << "[";
  for (size_t i = 0; i < p.size(); ++i) out << (i ? ", " : "") << "[" << p[i].x() << ", " << p[i].y() << "]";
  out << "]";
}

std::string yamlText(const std::string& s) {
  std::ostringstream o;
  jsonString(o, s);  // a JSON string is a valid YAML double-quoted scalar
  return o.str();
}

}  // namespace

MapError::MapError(const std::string& file, std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string msg = file + ": refused (" + std::to_string(problems.size()) + " problem" +
                          (problems.size() == 1 ? "" : "s") + ")";
        for (const auto& p : problems) msg += "\n  " + p;
        return msg;
      }()),
      file_(file),
      problems_(std::move(problems)) {}

int landmarkUncertaintyClass(const std::string& cls) {
  if (cls == "lamppost" || cls == "pole" || cls == "vertical_line") return 1;
  if (cls == "building_corner") return 2;
  if (cls == "path_edge") return 3;
  return 0;
}

int Landmark::uncertaintyClass() const { return landmarkUncertaintyClass(cls); }

const std::string& MapFile::terrainAt(const Vec2& p) const {
  for (const TerrainRegion& g : regions)
    if (geom::coveredBy(p, g.polygon)) return g.type;
  return default_terrain;
}

const Place* MapFile::findPlace(const std::string& place_name) const {
  for (const Place& p : places)
    if (p.name == place_name) return &p;
  return nullptr;
}

MapFile parseMap(const std::string& yaml_text, const std::string& file_name) {
  Reader r(file_name);
  YAML::Node root = parseYaml(yaml_text, r);
  RawMap raw;
  if (r.ok()) {
    try {
      readMapEntries(root, r, raw);
      std::size_t vertices = raw.m.border.size();
      for (const auto& o : raw.m.obstacles) vertices += o.polygon.size();
      for (const auto& g : raw.m.regions) vertices += g.polygon.size();
      if (vertices > kMaxVertices)
        r.problemAtLine(-1, "", std::to_string(vertices) + " polygon vertices; maps of more than " +
                                    std::to_string(kMaxVertices) + " are refused (the meadow builder's time grows faster than the map)");
      else
        checkMapGeometry(r, raw);
    } catch (const std::exception& e) {
      // The geometry library refuses some extreme inputs by throwing; that is a refusal too.
      r.problemAtLine(-1, "", std::string("geometry could not be checked: ") + e.what());
    }
  }
  if (!r.ok()) throw MapError(file_name, r.problems());
  raw.m.source_file = file_name;
  if (raw.m.name.empty()) raw.m.name = stem(file_name);
  toMetres(raw);
  return raw.m;
}

std::string readMapText(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw MapError(path, {path + ": cannot open the file (it does not exist)"});
  if (fs::is_directory(st)) throw MapError(path, {path + ": is a directory, not a map or world file"});
  if (!fs::is_regular_file(st)) throw MapError(path, {path + ": is not a regular file (a device or a pipe is not read)"});
  const auto size = fs::file_size(path, ec);
  auto tooLarge = [&](std::uintmax_t bytes) {
    std::ostringstream m;
    m << path << ": " << std::fixed << std::setprecision(1) << bytes / 1e6 << " MB; files over " << kMaxFileBytes / 1000000
      << " MB are refused (the loader's time and memory grow faster than the file)";
    return MapError(path, {m.str()});
  };
  if (!ec && size > kMaxFileBytes) throw tooLarge(size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path, {path + ": cannot open the file"});
  // Bounded while it is read too: a file that grows meanwhile is still refused.
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) throw tooLarge(text.size());
  }
  return text;
}

MapFile loadMap(const std::string& path) { return parseMap(readFile(path), path); }

bool looksLikeWorld(const std::string& yaml_text) {
  try {
    YAML::Node root = YAML::Load(yaml_text);
    return root.IsMap() && root["map"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

namespace {
// The world's landmarks where they really stand: each offset moves its landmark and the obstacles
// that hold the landmark's mapped position (its post). A building corner moves only with its
// building and a path edge with its terrain: neither can be offset on its own.
void applyLandmarkOffsets(WorldFile& w, int line, Reader& r) {
  MapFile& m = w.map;
  for (const auto& kv : w.landmark_offsets) {
    const std::string e = "landmark_offsets." + kv.first;
    auto it = std::find_if(m.landmarks.begin(), m.landmarks.end(), [&](const Landmark& l) { return l.name == kv.first; });
    if (it == m.landmarks.end()) {
      r.problemAtLine(line, e, "the map has no landmark named " + inQuotes(kv.first));
      continue;
    }
    if (it->cls == "building_corner" || it->cls == "path_edge") {
      r.problemAtLine(line, e, "a " + it->cls + " cannot be offset on its own (it is part of an obstacle or a terrain)");
      continue;
    }
    const Vec2 d = kv.second;
    for (Obstacle& o : m.obstacles)
      if (geom::coveredBy(it->position, o.polygon))
        for (Vec2& v : o.polygon) v += d;
    it->position += d;
    if (!m.border.empty() && !geom::strictlyInside(it->position, m.border))
      r.problemAtLine(line, e, "moves landmark " + inQuotes(it->name) + " outside the border");
  }
}

// sensor_faults (map_file.h: SensorFault); `scale` converts the file's units to metres.
void parseSensorFaults(const YAML::Node& sf, double scale, Reader& r, WorldFile* w) {
  if (!sf.IsSequence()) {
    r.problem(sf, "sensor_faults", "must be a list of {sonar: I | bank: B | camera: NAME | link: commands, fault: ..., from, to}");
    return;
  }
  for (size_t i = 0; i < sf.size(); ++i) {
    const YAML::Node f = sf[i];
    const std::string e = "sensor_faults[" + std::to_string(i) + "]";
    if (!r.mapping(f, e, {"fault"}, {"sonar", "bank", "camera", "link", "range", "drop", "delay", "from", "to"})) continue;
    const int targets = (f["sonar"] ? 1 : 0) + (f["bank"] ? 1 : 0) + (f["camera"] ? 1 : 0) + (f["link"] ? 1 : 0);
    if (targets != 1) {
      r.problem(f, e, "names exactly one of sonar, bank, camera and link");
      continue;
    }
    SensorFault x;
    x.entry = e;
    const auto fault = r.text(f["fault"], e + ".fault");
    if (!fault) continue;
    bool ok = true;
    auto index = [&](const char* key) {
      const auto v = r.nonNegative(f[key], e + "." + key);
      if (v && *v != std::floor(*v)) r.problem(f[key], e + "." + key, "must be a whole number");
      if (!v || *v != std::floor(*v) || *v > 1000) ok = false; else x.index = static_cast<int>(*v);
    };
    if (f["sonar"]) {
      index("sonar");
      if (*fault == "stuck") {
        x.kind = SensorFault::Kind::kSonarStuck;
        const auto range = f["range"] ? r.positive(f["range"], e + ".range") : std::nullopt;
        if (!f["range"]) r.problem(f, e, "a stuck sonar needs the range it reads (range)");
        if (range) x.range = *range * scale; else ok = false;
      } else if (*fault == "max") {
        x.kind = SensorFault::Kind::kSonarMax;
      } else {
        r.problem(f["fault"], e + ".fault", "a sonar's fault is stuck or max, not '" + *fault + "'");
        ok = false;
      }
    } else if (f["bank"]) {
      index("bank");
      x.kind = SensorFault::Kind::kBankDead;
      if (*fault != "dead") {
        r.problem(f["fault"], e + ".fault", "a bank's fault is dead, not '" + *fault + "'");
        ok = false;
      }
    } else if (f["link"]) {
      const auto link = r.text(f["link"], e + ".link");
      x.kind = SensorFault::Kind::kLinkLossy;
      if (link && *link != "commands") {
        r.problem(f["link"], e + ".link", "the drive's one link is commands (the host's setpoints), not '" + *link + "'");
        ok = false;
      }
      if (*fault != "lossy") {
        r.problem(f["fault"], e + ".fault", "a link's fault is lossy, not '" + *fault + "'");
        ok = false;
      }
      if (!f["drop"] && !f["delay"]) {
        r.problem(f, e, "a lossy link drops a fraction of the setpoints (drop) or delays them (delay, s), or both");
        ok = false;
      }
      if (f["drop"]) {
        const auto d = r.nonNegative(f["drop"], e + ".drop");
        if (d && *d >= 1.0) r.problem(f["drop"], e + ".drop", "is the fraction of setpoints lost, below 1, not " + fmt(*d));
        if (d && *d < 1.0) x.drop = *d; else ok = false;
      }
      if (f["delay"]) {
        const auto d = r.nonNegative(f["delay"], e + ".delay");
        if (d) x.delay = *d; else ok = false;
      }
      if (!link) ok = false;
    } else {
      const auto cam = r.text(f["camera"], e + ".camera");
      if (cam) x.camera = *cam; else ok = false;
      x.kind = SensorFault::Kind::kCameraFrozen;
      if (*fault != "frozen") {
        r.problem(f["fault"], e + ".fault", "a camera's fault is frozen, not '" + *fault + "'");
        ok = false;
      }
    }
    if (f["range"] && x.kind != SensorFault::Kind::kSonarStuck) {
      r.problem(f["range"], e + ".range", "only a stuck sonar has a range");
      ok = false;
    }
    for (const char* key : {"drop", "delay"})
      if (f[key] && x.kind != SensorFault::Kind::kLinkLossy) {
        r.problem(f[key], e + "." + key, "only a lossy link has a " + std::string(key));
        ok = false;
      }
    if (f["from"]) {
      const auto t = r.nonNegative(f["from"], e + ".from");
      if (t) x.from = *t; else ok = false;
    }
    if (f["to"]) {
      const auto t = r.nonNegative(f["to"], e + ".to");
      if (t) x.to = *t; else ok = false;
    }
    if (ok && x.to <= x.from) {
      r.problem(f, e, "to " + fmt(x.to) + " must be later than from " + fmt(x.from));
      ok = false;
    }
    if (ok) w->sensor_faults.push_back(x);
  }
}

WorldFile parseWorldUnguarded(const std::string& yaml_text, const std::string& file_name) {
  Reader r(file_name);
  YAML::Node root = parseYaml(yaml_text, r);
  WorldFile w;
  w.source_file = file_name;
  if (!r.ok()) throw MapError(file_name, r.problems());
  r.mapping(root, "", {"map", "robot_start"},
            {"name", "units", "goal", "unmodeled_obstacles", "moving_obstacles", "border", "landmark_offsets",
             "camera_covered", "sensor_faults"});
  if (root["border"]) {
    if (auto b = r.text(root["border"], "border")) {
      if (*b == "open")
        w.border_walls = false;
      else if (*b != "wall")
        r.problemAtLine(lineOf(root["border"]), "border", "border must be 'wall' or 'open', not '" + *b + "'");
    }
  }

  // The map first: its problems are reported with the map's own file name.
  bool map_ok = false;
  if (root["map"]) {
    if (auto mp = r.text(root["map"], "map")) {
      namespace fs = std::filesystem;
      const fs::path given(*mp);
      w.map_path = (given.is_absolute() ? given : fs::path(directoryOf(file_name)) / given)
                       .lexically_normal()
                       .string();
      if (!fileExists(w.map_path)) {
        r.problem(root["map"], "map", "map file not found: " + w.map_path);
      } else {
        try {
          w.map = loadMap(w.map_path);
          map_ok = true;
        } catch (const MapError& e) {
          r.problem(root["map"], "map", "the map " + w.map_path + " is refused:");
          for (const auto& p : e.problems()) r.problemAtLine(-1, "map", p);
        }
      }
    }
  }

  double s = map_ok ? (w.map.file_units == "feet" ? kMetresPerFoot : 1.0) : 1.0;
  w.file_units = map_ok ? w.map.file_units : "meters";
  if (root["units"]) {
    auto us = unitScale(root["units"], "units", r, &w.file_units);
    if (us) s = *us;
  }

  struct Checked {
    Vec2 p;
    int line;
    std::string entry;
  };
  std::optional<Checked> start, goal;
  if (const YAML::Node st = root["robot_start"]) {
    if (r.mapping(st, "robot_start", {"x", "y"}, {"yaw_deg"})) {
      auto x = r.number(st["x"], "robot_start.x");
      auto y = r.number(st["y"], "robot_start.y");
      std::optional<double> yaw = 0.0;
      if (st["yaw_deg"]) yaw = r.number(st["yaw_deg"], "robot_start.yaw_deg");
      if (x && y && yaw) {
        w.robot_start = {*x * s, *y * s, std::remainder(*yaw * kPi / 180.0, 2.0 * kPi)};
        start = Checked{Vec2(*x, *y), lineOf(st), "robot_start"};
      }
    }
  }
  if (const YAML::Node g = root["goal"]) {
    if (r.mapping(g, "goal", {"x", "y"}, {})) {
      auto x = r.number(g["x"], "goal.x");
      auto y = r.number(g["y"], "goal.y");
      if (x && y) {
        w.has_goal = true;
        w.goal = Vec2(*x * s, *y * s);
        goal = Checked{Vec2(*x, *y), lineOf(g), "goal"};
      }
    }
  }

  std::vector<int> unmodeled_lines;
  if (const YAML::Node us = root["unmodeled_obstacles"]; us && !us.IsNull()) {
    if (!us.IsSequence()) {
      r.problem(us, "unmodeled_obstacles", "must be a list of circles or polygons");
    } else {
      for (size_t i = 0; i < us.size(); ++i) {
        const YAML::Node u = us[i];
        const std::string e = entryName("unmodeled_obstacles", i, u);
        if (!u.IsMap() || !u["shape"]) {
          r.mapping(u, e, {"shape"}, {"name", "center", "radius", "polygon", "height"});
          continue;
        }
        UnmodeledObstacle o;
        o.name = "unmodeled_" + std::to_string(i);
        // Cones "just short of" the sonar height carried balls (L3579): 3 ft clears the ring.
        o.height = 3.0 * kMetresPerFoot;
        auto shape = r.text(u["shape"], e + ".shape");
        if (!shape) continue;
        bool ok = true;
        if (*shape == "circle") {
          ok = r.mapping(u, e, {"shape", "center", "radius"}, {"name", "height"});
          if (ok) {
            auto c = r.point(u["center"], e + ".center");
            auto rad = r.positive(u["radius"], e + ".radius");
            ok = c && rad;
            if (ok) {
              o.shape = UnmodeledObstacle::Shape::kCircle;
              o.center = *c * s;
              o.radius = *rad * s;
            }
          }
        } else if (*shape == "polygon") {
          ok = r.mapping(u, e, {"shape", "polygon"}, {"name", "height"});
          if (ok) {
            auto p = r.polygon(u["polygon"], e + ".polygon");
            ok = static_cast<bool>(p);
            if (ok) {
              o.shape = UnmodeledObstacle::Shape::kPolygon;
              o.polygon = *p;
              scale(o.polygon, s);
            }
          }
        } else {
          r.problem(u["shape"], e + ".shape", "must be 'circle' or 'polygon', not '" + *shape + "'");
          ok = false;
        }
        if (!ok) continue;
        if (u["name"]) {
          if (auto n = r.text(u["name"], e + ".name")) o.name = *n; else continue;
        }
        if (u["height"]) {
          if (auto h = r.positive(u["height"], e + ".height")) o.height = *h * s; else continue;
        }
        w.unmodeled_obstacles.push_back(o);
        unmodeled_lines.push_back(lineOf(u));
      }
    }
  }

  std::vector<int> moving_lines;
  if (const YAML::Node ms = root["moving_obstacles"]; ms && !ms.IsNull()) {
    if (!ms.IsSequence()) {
      r.problem(ms, "moving_obstacles", "must be a list of {shape: circle, radius, waypoints, speed, loop}");
    } else {
      for (size_t i = 0; i < ms.size(); ++i) {
        const YAML::Node mv = ms[i];
        const std::string e = entryName("moving_obstacles", i, mv);
        if (!r.mapping(mv, e, {"radius", "waypoints", "speed"}, {"shape", "name", "loop", "height", "start_time", "stop_at_end", "yield_distance"}))
          continue;
        MovingObstacle o;
        o.name = "moving_" + std::to_string(i);
        o.height = 5.5 * kMetresPerFoot;  // a walking person, the text's example of a dynamic obstacle (L439)
        bool ok = true;
        if (mv["shape"]) {
          auto shape = r.text(mv["shape"], e + ".shape");
          if (shape && *shape != "circle") {
            r.problem(mv["shape"], e + ".shape", "moving obstacles are circles; shape must be 'circle'");
            ok = false;
          }
          ok = ok && shape;
        }
        auto rad = r.positive(mv["radius"], e + ".radius");
        auto speed = r.positive(mv["speed"], e + ".speed");
        ok = ok && rad && speed;
        const YAML::Node wps = mv["waypoints"];
        if (!wps.IsSequence() || wps.size() == 0) {
          r.problem(wps, e + ".waypoints", "must be a non-empty list of points [[x, y], ...]");
          ok = false;
        } else {
          for (size_t k = 0; k < wps.size(); ++k) {
            auto p = r.point(wps[k], e + ".waypoints[" + std::to_string(k) + "]");
            if (p) o.waypoints.push_back(*p * s); else ok = false;
          }
        }
        if (mv["name"]) {
          auto n = r.text(mv["name"], e + ".name");
          if (n) o.name = *n; else ok = false;
        }
        if (mv["loop"]) {
          auto l = r.boolean(mv["loop"], e + ".loop");
          if (l) o.loop = *l; else ok = false;
        }
        if (mv["height"]) {
          auto h = r.positive(mv["height"], e + ".height");
          if (h) o.height = *h * s; else ok = false;
        }
        if (mv["start_time"]) {
          auto t = r.nonNegative(mv["start_time"], e + ".start_time");
          if (t) o.start_time = *t; else ok = false;
        }
        if (mv["stop_at_end"]) {
          auto st = r.boolean(mv["stop_at_end"], e + ".stop_at_end");
          if (st) o.stop_at_end = *st; else ok = false;
        }
        if (mv["yield_distance"]) {
          auto y = r.nonNegative(mv["yield_distance"], e + ".yield_distance");
          if (y) o.yield_distance = *y * s; else ok = false;
        }
        if (!ok) continue;
        o.radius = *rad * s;
        o.speed = *speed * s;
        w.moving_obstacles.push_back(o);
        moving_lines.push_back(lineOf(mv));
      }
    }
  }

  int offsets_line = -1;
  if (const YAML::Node lo = root["landmark_offsets"]; lo && !lo.IsNull()) {
    offsets_line = lineOf(lo);
    if (!lo.IsMap()) {
      r.problem(lo, "landmark_offsets", "must map landmark names to offsets [dx, dy]");
    } else {
      for (const auto& kv : lo) {
        const std::string e = "landmark_offsets." + kv.first.Scalar();
        if (auto d = r.point(kv.second, e)) w.landmark_offsets[kv.first.Scalar()] = *d * s;
      }
    }
  }
  if (const YAML::Node cc = root["camera_covered"]; cc && !cc.IsNull()) {
    if (!cc.IsSequence()) {
      r.problem(cc, "camera_covered", "must be a list of [t0, t1] intervals (simulated seconds)");
    } else {
      for (size_t i = 0; i < cc.size(); ++i) {
        const std::string e = "camera_covered[" + std::to_string(i) + "]";
        if (!cc[i].IsSequence() || cc[i].size() != 2) {
          r.problem(cc[i], e, "an interval is [t0, t1] in simulated seconds");
          continue;
        }
        auto t0 = r.nonNegative(cc[i][0], e + "[0]");
        auto t1 = r.nonNegative(cc[i][1], e + "[1]");
        if (t0 && t1 && *t1 <= *t0)
          r.problem(cc[i], e, "t1 " + fmt(*t1) + " must be later than t0 " + fmt(*t0));
        else if (t0 && t1)
          w.camera_covered.emplace_back(*t0, *t1);
      }
    }
  }

  if (const YAML::Node sf = root["sensor_faults"]; sf && !sf.IsNull()) parseSensorFaults(sf, s, r, &w);

  if (map_ok) applyLandmarkOffsets(w, offsets_line, r);

  // Geometry against the map, in metres; messages give the file's own coordinates.
  if (map_ok) {
    const MapFile& m = w.map;
    const double radius = m.robot_radius;
    auto inObstacle = [&](const Vec2& p) -> std::string {
      for (const Obstacle& o : m.obstacles)
        if (geom::coveredBy(p, o.polygon)) return "obstacle " + inQuotes(o.name);
      for (const UnmodeledObstacle& o : w.unmodeled_obstacles) {
        const bool in = o.shape == UnmodeledObstacle::Shape::kCircle
                            ? (p - o.center).norm() <= o.radius
                            : geom::coveredBy(p, o.polygon);
        if (in) return "unmodeled obstacle " + inQuotes(o.name);
      }
      return "";
    };
    if (start) {
      const Vec2 p(w.robot_start.x, w.robot_start.y);
      const std::string e = start->entry;
      if (!geom::strictlyInside(p, m.border)) {
        r.problemAtLine(start->line, e, "start " + fmt(start->p) + " is outside the map's border");
      } else {
        const std::string in = inObstacle(p);
        if (!in.empty()) {
          r.problemAtLine(start->line, e, "start " + fmt(start->p) + " is inside " + in);
        } else {
          // The whole robot disk must be clear at the start.
          std::string hit;
          if (geom::distanceToBoundary(p, m.border) < radius) hit = "the border";
          for (const Obstacle& o : m.obstacles)
            if (hit.empty() && geom::distanceToBoundary(p, o.polygon) < radius) hit = "obstacle " + inQuotes(o.name);
          for (const UnmodeledObstacle& o : w.unmodeled_obstacles) {
            if (!hit.empty()) break;
            const double d = o.shape == UnmodeledObstacle::Shape::kCircle
                                 ? (p - o.center).norm() - o.radius
                                 : geom::distanceToBoundary(p, o.polygon);
            if (d < radius) hit = "unmodeled obstacle " + inQuotes(o.name);
          }
          for (const MovingObstacle& o : w.moving_obstacles)
            if (hit.empty() && (p - o.waypoints.front()).norm() < radius + o.radius)
              hit = "moving obstacle " + inQuotes(o.name) + " at its first waypoint";
          if (!hit.empty())
            r.problemAtLine(start->line, e,
                            "the robot (radius " + fmt(radius / s) + " " + w.file_units + ") at " +
                                fmt(start->p) + " overlaps " + hit);
        }
      }
    }
    if (goal) {
      if (!geom::strictlyInside(w.goal, m.border))
        r.problemAtLine(goal->line, "goal", "goal " + fmt(goal->p) + " is outside the map's border");
      else if (const std::string in = inObstacle(w.goal); !in.empty())
        r.problemAtLine(goal->line, "goal", "goal " + fmt(goal->p) + " is inside " + in);
    }
    for (size_t i = 0; i < w.unmodeled_obstacles.size(); ++i) {
      const UnmodeledObstacle& o = w.unmodeled_obstacles[i];
      const bool inside = o.shape == UnmodeledObstacle::Shape::kCircle
                              ? geom::strictlyInside(o.center, m.border) &&
                                    geom::distanceToBoundary(o.center, m.border) >= o.radius
                              : geom::coveredBy(o.polygon, m.border);
      if (!inside)
        r.problemAtLine(unmodeled_lines[i], "unmodeled_obstacles " + inQuotes(o.name),
                        "unmodeled obstacle is not fully inside the map's border");
    }
    for (size_t i = 0; i < w.moving_obstacles.size(); ++i) {
      const MovingObstacle& o = w.moving_obstacles[i];
      for (size_t k = 0; k < o.waypoints.size(); ++k)
        if (!geom::strictlyInside(o.waypoints[k], m.border))
          r.problemAtLine(moving_lines[i], "moving_obstacles " + inQuotes(o.name),
                          "waypoint " + std::to_string(k) + " is outside the map's border");
    }
    std::vector<std::pair<std::string, int>> names;
    for (size_t i = 0; i < w.unmodeled_obstacles.size(); ++i)
      names.emplace_back(w.unmodeled_obstacles[i].name, unmodeled_lines[i]);
    for (size_t i = 0; i < w.moving_obstacles.size(); ++i)
      names.emplace_back(w.moving_obstacles[i].name, moving_lines[i]);
    checkUniqueNames(names, "unmodeled and moving obstacles", r);
  }
  if (!r.ok()) throw MapError(file_name, r.problems());
  return w;
}

}  // namespace

WorldFile parseWorld(const std::string& yaml_text, const std::string& file_name) {
  try {
    return parseWorldUnguarded(yaml_text, file_name);
  } catch (const MapError&) {
    throw;
  } catch (const std::exception& e) {
    throw MapError(file_name, {file_name + ": geometry could not be checked: " + e.what()});
  }
}

WorldFile loadWorld(const std::string& path) { return parseWorld(readFile(path), path); }

std::string mapServedFor(const std::string& map, const std::string& world) {
  if (world.empty()) {
    if (map.empty()) throw MapError("(no file)", {"map: neither a map nor a world was given"});
    return map;
  }
  const std::string own = loadWorld(world).map_path;  // throws MapError naming the world's problems
  if (map.empty()) return own;
  namespace fs = std::filesystem;
  std::error_code e1, e2;
  const fs::path a = fs::weakly_canonical(map, e1), b = fs::weakly_canonical(own, e2);
  if (e1 || e2 || a != b)
    throw MapError(map, {"map: the world " + world + " is built on the map " + own + ", not on " + map +
                         "; give the world's own map or none"});
  return map;
}

std::vector<std::string> validateFile(const std::string& path) {
  try {
    const std::string text = readFile(path);
    if (looksLikeWorld(text))
      parseWorld(text, path);
    else
      parseMap(text, path);
  } catch (const MapError& e) {
    return e.problems();
  }
  return {};
}

void writeMap(const MapFile& m, std::ostream& out) {
  const auto old_precision = out.precision(17);
  out << "# Written by aura_cartographer from " << m.source_file << "\n";
  out << "name: " << yamlText(m.name) << "\n";
  out << "units: meters\n";
  out << "frame_id: " << yamlText(m.frame_id) << "\n";
  out << "border: ";
  yamlPolygon(out, m.border);
  out << "\nobstacles:";
  if (m.obstacles.empty()) out << " []";
  out << "\n";
  for (const Obstacle& o : m.obstacles) {
    out << "  - {name: " << yamlText(o.name) << ", height: " << o.height << ", polygon: ";
    yamlPolygon(out, o.polygon);
    out << "}\n";
  }
  out << "terrain:\n  default: " << yamlText(m.default_terrain) << "\n  regions:";
  if (m.regions.empty()) out << " []";
  out << "\n";
  for (const TerrainRegion& g : m.regions) {
    out << "    - {name: " << yamlText(g.name) << ", type: " << yamlText(g.type) << ", polygon: ";
    yamlPolygon(out, g.polygon);
    out << "}\n";
  }
  out << "traversability: {";
  bool first = true;
  for (const auto& kv : m.traversability) {
    out << (first ? "" : ", ") << yamlText(kv.first) << ": " << kv.second;
    first = false;
  }
  out << "}\nlandmarks:";
  if (m.landmarks.empty()) out << " []";
  out << "\n";
  for (const Landmark& l : m.landmarks) {
    out << "  - {name: " << yamlText(l.name) << ", class: " << yamlText(l.cls);
    if (l.segment.size() == 2)
      out << ", segment: [[" << l.segment[0].x() << ", " << l.segment[0].y() << "], [" << l.segment[1].x() << ", "
          << l.segment[1].y() << "]]";
    else
      out << ", position: [" << l.position.x() << ", " << l.position.y() << "]";
    if (l.height > 0.0) out << ", height: " << l.height;
    if (l.radius > 0.0) out << ", radius: " << l.radius;
    if (l.min_range > 0.0) out << ", min_range: " << l.min_range;
    if (l.max_range > 0.0) out << ", max_range: " << l.max_range;
    if (l.has_view_heading)
      out << ", view_heading_deg: [" << l.view_heading_lo * 180.0 / kPi << ", " << l.view_heading_hi * 180.0 / kPi << "]";
    out << "}\n";
  }
  out << "places:";
  if (m.places.empty()) out << " []";
  out << "\n";
  for (const Place& p : m.places)
    out << "  - {name: " << yamlText(p.name) << ", position: [" << p.position.x() << ", "
        << p.position.y() << "]}\n";
  if (m.robot_given)
    out << "robot: {radius: " << m.robot_radius << ", margin: " << m.safety_margin << "}\n";
  out.precision(old_precision);
}

namespace {
void jsonMapBody(const MapFile& m, std::ostream& out) {
  out << "\"source_file\": ";
  jsonString(out, m.source_file);
  out << ", \"name\": ";
  jsonString(out, m.name);
  out << ", \"units\": \"meters\", \"file_units\": ";
  jsonString(out, m.file_units);
  out << ", \"frame_id\": ";
  jsonString(out, m.frame_id);
  out << ",\n \"border\": ";
  jsonPolygon(out, m.border);
  out << ",\n \"obstacles\": [";
  for (size_t i = 0; i < m.obstacles.size(); ++i) {
    out << (i ? ",\n   " : "\n   ") << "{\"name\": ";
    jsonString(out, m.obstacles[i].name);
    out << ", \"height\": " << m.obstacles[i].height << ", \"polygon\": ";
    jsonPolygon(out, m.obstacles[i].polygon);
    out << "}";
  }
  out << "],\n \"terrain\": {\"default\": ";
  jsonString(out, m.default_terrain);
  out << ", \"regions\": [";
  for (size_t i = 0; i < m.regions.size(); ++i) {
    out << (i ? ",\n   " : "\n   ") << "{\"name\": ";
    jsonString(out, m.regions[i].name);
    out << ", \"type\": ";
    jsonString(out, m.regions[i].type);
    out << ", \"polygon\": ";
    jsonPolygon(out, m.regions[i].polygon);
    out << "}";
  }
  out << "]},\n \"traversability\": {";
  bool first = true;
  for (const auto& kv : m.traversability) {
    out << (first ? "" : ", ");
    jsonString(out, kv.first);
    out << ": " << kv.second;
    first = false;
  }
  out << "},\n \"landmarks\": [";
  for (size_t i = 0; i < m.landmarks.size(); ++i) {
    out << (i ? ", " : "") << "{\"name\": ";
    jsonString(out, m.landmarks[i].name);
    out << ", \"class\": ";
    jsonString(out, m.landmarks[i].cls);
    const Landmark& l = m.landmarks[i];
    out << ", \"uncertainty_class\": " << l.uncertaintyClass() << ", \"position\": ";
    jsonPoint(out, l.position);
    out << ", \"height\": " << l.height << ", \"radius\": " << l.radius;
    if (l.segment.size() == 2) {
      out << ", \"segment\": [";
      jsonPoint(out, l.segment[0]);
      out << ", ";
      jsonPoint(out, l.segment[1]);
      out << "]";
    }
    if (!l.obstacle.empty()) {
      out << ", \"obstacle\": ";
      jsonString(out, l.obstacle);
    }
    out << ", \"min_range\": " << l.min_range << ", \"max_range\": " << l.max_range;
    if (l.has_view_heading) out << ", \"view_heading\": [" << l.view_heading_lo << ", " << l.view_heading_hi << "]";
    out << "}";
  }
  out << "],\n \"places\": [";
  for (size_t i = 0; i < m.places.size(); ++i) {
    out << (i ? ", " : "") << "{\"name\": ";
    jsonString(out, m.places[i].name);
    out << ", \"position\": ";
    jsonPoint(out, m.places[i].position);
    out << "}";
  }
  out << "],\n \"robot\": {\"radius\": " << m.robot_radius << ", \"margin\": " << m.safety_margin
      << ", \"given\": " << (m.robot_given ? "true" : "false") << "}";
}
}  // namespace

void writeMapJson(const MapFile& m, std::ostream& out) {
  const auto old_precision = out.precision(17);
  out << "{\"kind\": \"map\", ";
  jsonMapBody(m, out);
  out << "}\n";
  out.precision(old_precision);
}

void writeWorldJson(const WorldFile& w, std::ostream& out) {
  const auto old_precision = out.precision(17);
  out << "{\"kind\": \"world\", \"source_file\": ";
  jsonString(out, w.source_file);
  out << ", \"units\": \"meters\", \"file_units\": ";
  jsonString(out, w.file_units);
  out << ", \"map_path\": ";
  jsonString(out, w.map_path);
  out << ", \"border\": \"" << (w.border_walls ? "wall" : "open") << "\"";
  out << ",\n \"robot_start\": {\"x\": " << w.robot_start.x << ", \"y\": " << w.robot_start.y
      << ", \"yaw\": " << w.robot_start.yaw << "}";
  out << ",\n \"goal\": ";
  if (w.has_goal)
    jsonPoint(out, w.goal);
  else
    out << "null";
  out << ",\n \"landmark_offsets\": {";
  bool first_offset = true;
  for (const auto& kv : w.landmark_offsets) {
    out << (first_offset ? "" : ", ");
    jsonString(out, kv.first);
    out << ": ";
    jsonPoint(out, kv.second);
    first_offset = false;
  }
  out << "},\n \"camera_covered\": [";
  for (size_t i = 0; i < w.camera_covered.size(); ++i)
    out << (i ? ", " : "") << "[" << w.camera_covered[i].first << ", " << w.camera_covered[i].second << "]";
  out << "]";
  out << ",\n \"unmodeled_obstacles\": [";
  for (size_t i = 0; i < w.unmodeled_obstacles.size(); ++i) {
    const UnmodeledObstacle& o = w.unmodeled_obstacles[i];
    out << (i ? ",\n   " : "\n   ") << "{\"name\": ";
    jsonString(out, o.name);
    out << ", \"height\": " << o.height;
    if (o.shape == UnmodeledObstacle::Shape::kCircle) {
      out << ", \"shape\": \"circle\", \"center\": ";
      jsonPoint(out, o.center);
      out << ", \"radius\": " << o.radius;
    } else {
      out << ", \"shape\": \"polygon\", \"polygon\": ";
      jsonPolygon(out, o.polygon);
    }
    out << "}";
  }
  out << "],\n \"moving_obstacles\": [";
  for (size_t i = 0; i < w.moving_obstacles.size(); ++i) {
    const MovingObstacle& o = w.moving_obstacles[i];
    out << (i ? ",\n   " : "\n   ") << "{\"name\": ";
    jsonString(out, o.name);
    out << ", \"radius\": " << o.radius << ", \"speed\": " << o.speed
        << ", \"loop\": " << (o.loop ? "true" : "false") << ", \"height\": " << o.height
        << ", \"start_time\": " << o.start_time << ", \"stop_at_end\": " << (o.stop_at_end ? "true" : "false")
        << ", \"yield_distance\": " << o.yield_distance << ", \"waypoints\": ";
    jsonPolygon(out, o.waypoints);
    out << "}";
  }
  out << "],\n \"map\": {";
  jsonMapBody(w.map, out);
  out << "}}\n";
  out.precision(old_precision);
}

void writeJsonString(std::ostream& out, const std::string& s) { jsonString(out, s); }

void writeJsonNumber(std::ostream& out, double v) {
  if (std::isfinite(v)) out << v;
  else out << "null";
}

}  // namespace ltm
}  // namespace aura
