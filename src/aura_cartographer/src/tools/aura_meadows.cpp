// aura_meadows: builds the meadow map of a map file and reports it (`./aura meadows`).
//   aura_meadows MAP [--split most|least|first] [--victim opposite|leftmost|rightmost]
//                [--corner arc|extend|chop] [--chop-distance M] [--arc-tolerance M]
//                [--single-terrain] [--single-pass-merge] [--no-wedge] [--check]
//                [--all-modes] [--json OUT] [--repeat N]
// Exit status: 0 built (and, with --check, every invariant holds); 1 the map was refused or
// could not be decomposed; 2 bad command line.
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/meadow_check.h"
#include "aura_cartographer/random_map.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

using namespace aura;
using namespace aura::ltm;

namespace {

int usage(const std::string& why) {
  std::cerr << "aura meadows: " << why << "\n"
            << "usage: aura meadows MAP [--split most|least|first] [--victim opposite|leftmost|rightmost]\n"
            << "         [--corner arc|extend|chop] [--chop-distance M] [--arc-tolerance M] [--single-terrain]\n"
            << "         [--single-pass-merge] [--no-wedge] [--check] [--all-modes] [--json OUT] [--repeat N]\n";
  return 2;
}

void jpoly(std::ostream& o, const geom::Polygon& p) {
  o << '[';
  for (size_t i = 0; i < p.size(); ++i) {
    if (i) o << ", ";
    o << '[';
    ltm::writeJsonNumber(o, p[i].x());
    o << ", ";
    ltm::writeJsonNumber(o, p[i].y());
    o << ']';
  }
  o << ']';
}

void writeJson(const MeadowMapData& m, std::ostream& o) {
  o << std::setprecision(10);
  o << "{\"units\": \"meters\", \"map\": ";
  ltm::writeJsonString(o, m.name);
  o << ", \"source_file\": ";
  ltm::writeJsonString(o, m.source_file);
  o << ", \"robot_radius\": " << m.robot_radius << ", \"safety_margin\": " << m.safety_margin;
  o << ", \"modes\": {\"corner\": \"" << toString(m.params.corner) << "\", \"split\": \"" << toString(m.params.split)
    << "\", \"victim\": \"" << toString(m.params.victim) << "\"}";
  o << ",\n \"meadows\": [";
  for (size_t i = 0; i < m.meadows.size(); ++i) {
    const BuiltMeadow& md = m.meadows[i];
    o << (i ? ",\n  " : "\n  ") << "{\"id\": " << md.id << ", \"polygon\": ";
    jpoly(o, md.polygon);
    o << ", \"terrain\": ";
    ltm::writeJsonString(o, md.terrain);
    o << ", \"traversability\": ";
    ltm::writeJsonNumber(o, md.traversability);
    o << ", \"transition_zone\": " << (md.transition_zone ? "true" : "false");
    std::vector<int> nb;
    for (const BuiltEdge& e : md.edges)
      if (e.passable && std::find(nb.begin(), nb.end(), e.neighbor) == nb.end()) nb.push_back(e.neighbor);
    o << ", \"neighbors\": [";
    for (size_t k = 0; k < nb.size(); ++k) o << (k ? ", " : "") << nb[k];
    o << "], \"edges\": [";
    for (size_t k = 0; k < md.edges.size(); ++k)
      o << (k ? ", " : "") << "{\"passable\": " << (md.edges[k].passable ? "true" : "false")
        << ", \"neighbor\": " << md.edges[k].neighbor << ", \"kind\": \"" << md.edges[k].kind << "\"}";
    o << "], \"original_vertex\": [";
    for (size_t k = 0; k < md.original_vertex.size(); ++k) o << (k ? ", " : "") << md.original_vertex[k];
    o << "], \"visible_landmarks\": [";
    for (size_t k = 0; k < md.visible_landmarks.size(); ++k) o << (k ? ", " : "") << md.visible_landmarks[k];
    o << "]}";
  }
  o << "],\n \"transition_zones\": [";
  for (size_t i = 0; i < m.transition_zones.size(); ++i) {
    const BuiltTransitionZone& t = m.transition_zones[i];
    o << (i ? ",\n  " : "\n  ") << "{\"meadow_id\": " << t.meadow_id << ", \"terrain_a\": ";
    ltm::writeJsonString(o, t.terrain_a);
    o << ", \"terrain_b\": ";
    ltm::writeJsonString(o, t.terrain_b);
    o << ", \"meadow_a\": " << t.meadow_a << ", \"meadow_b\": " << t.meadow_b << ", \"width\": " << t.width
      << ", \"shared_edge\": ";
    jpoly(o, {t.shared_start, t.shared_end});
    o << ", \"forbidden_zones\": [";
    for (size_t k = 0; k < t.forbidden_zones.size(); ++k) {
      if (k) o << ", ";
      jpoly(o, t.forbidden_zones[k]);
    }
    o << "]}";
  }
  const BuildStats& s = m.stats;
  o << "],\n \"stats\": {\"original_vertices\": " << s.originals << ", \"cspace_vertices\": " << s.cspace_vertices
    << ", \"components\": " << s.components << ", \"merged_into_border\": " << s.merged_into_border
    << ", \"bridges\": " << s.bridges << ", \"splits\": " << s.splits << ", \"merges\": " << s.merges
    << ", \"meadows\": " << s.meadows << ", \"free_area_m2\": " << s.free_area << ", \"timings_ms\": {\"cspace\": "
    << s.ms_cspace << ", \"bridge\": " << s.ms_bridge << ", \"decompose\": " << s.ms_decompose
    << ", \"merge\": " << s.ms_merge << "}},\n \"build_ms\": " << s.ms_total << "}\n";
}

void summary(const MeadowMapData& m, std::ostream& o) {
  const BuildStats& s = m.stats;
  std::map<std::string, int> by_terrain;
  int passable = 0, impassable = 0;
  for (const BuiltMeadow& md : m.meadows) {
    ++by_terrain[md.terrain];
    for (const BuiltEdge& e : md.edges) (e.passable ? passable : impassable)++;
  }
  o << std::fixed << std::setprecision(3);
  o << "meadow map of '" << m.name << "' (" << m.source_file << ")\n";
  o << "  d = r + m = " << m.robot_radius << " + " << m.safety_margin << " m; corners " << toString(m.params.corner)
    << "; split " << toString(m.params.split) << "/" << toString(m.params.victim) << "\n";
  o << "  " << s.meadows << " meadows (" << s.splits << " splits, " << s.merges << " merges), " << s.components
    << " free-space component(s), " << std::setprecision(1) << s.free_area << " m^2 free\n";
  o << "  obstacles: " << s.merged_into_border << " merged into the border, " << s.bridges << " tied to it by links\n";
  o << "  edges: " << passable << " passable, " << impassable << " impassable (counted per meadow side)\n";
  o << "  by terrain:";
  for (const auto& [t, n] : by_terrain) o << " " << t << " " << n;
  o << "\n  transition zones: " << m.transition_zones.size() << "\n";
  o << std::setprecision(3) << "  built in " << s.ms_total << " ms (configuration space " << s.ms_cspace << ", links "
    << s.ms_bridge << ", decomposition " << s.ms_decompose << ", merge " << s.ms_merge << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage("a map file is required");
  std::string map_path, json_out;
  BuildParams p;
  bool check = false, all_modes = false, random = false;
  int repeat = 1;
  uint32_t seed = 0;
  RandomMapSpec spec;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const std::string& name) -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument(name + " needs a value");
      return args[++i];
    };
    try {
      if (a == "--split") {
        auto v = parseSplitMode(value(a));
        if (!v) return usage("--split takes most, least or first");
        p.split = *v;
      } else if (a == "--victim") {
        auto v = parseVictimMode(value(a));
        if (!v) return usage("--victim takes opposite, leftmost or rightmost");
        p.victim = *v;
      } else if (a == "--corner") {
        auto v = parseCornerMode(value(a));
        if (!v) return usage("--corner takes arc, extend or chop");
        p.corner = *v;
      } else if (a == "--chop-distance") {
        p.chop_distance = std::stod(value(a));
      } else if (a == "--arc-tolerance") {
        p.arc_tolerance = std::stod(value(a));
      } else if (a == "--single-terrain") {
        p.multi_terrain = false;
      } else if (a == "--single-pass-merge") {
        p.single_pass_merge = true;
      } else if (a == "--no-wedge") {
        p.resolving_wedge = false;
      } else if (a == "--check") {
        check = true;
      } else if (a == "--all-modes") {
        all_modes = true;
      } else if (a == "--json") {
        json_out = value(a);
      } else if (a == "--random") {  // for benchmarks: a seeded random map instead of a file
        random = true;
        seed = static_cast<uint32_t>(std::stoul(value(a)));
      } else if (a == "--obstacles") {
        spec.obstacles = std::stoi(value(a));
      } else if (a == "--size") {
        spec.size = std::stod(value(a));
      } else if (a == "--structured") {
        spec.kind = RandomMapSpec::Kind::kStructured;
      } else if (a == "--convex-only") {
        spec.convex_only = true;
        spec.degenerate = false;
      } else if (a == "--max-obstacle-vertices") {
        spec.max_obstacle_vertices = std::stoi(value(a));
      } else if (a == "--repeat") {
        repeat = std::max(1, std::stoi(value(a)));
      } else if (!a.empty() && a[0] == '-') {
        return usage("unknown option " + a);
      } else if (map_path.empty()) {
        map_path = a;
      } else {
        return usage("one map file only (" + a + ")");
      }
    } catch (const std::invalid_argument& e) {
      return usage(e.what());
    }
  }
  if (map_path.empty() && !random) return usage("a map file is required");
  MapFile map;
  try {
    map = random ? randomMap(seed, spec) : loadMap(map_path);
  } catch (const MapError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  auto buildOnce = [&](const BuildParams& bp, MeadowMapData* out) -> bool {
    try {
      double best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < repeat; ++k) {
        *out = buildMeadowMap(map, bp);
        best = std::min(best, out->stats.ms_total);
      }
      out->stats.ms_total = best;  // the fastest of --repeat builds
      return true;
    } catch (const BuildError& e) {
      std::cerr << e.what() << "\n";
      return false;
    }
  };
  int status = 0;
  if (all_modes) {
    std::cout << "concave  victim     meadows  splits  merges  decompose_ms  merge_ms  total_ms  invariants\n";
    for (SplitMode s : {SplitMode::kMost, SplitMode::kLeast, SplitMode::kFirst})
      for (VictimMode v : {VictimMode::kOpposite, VictimMode::kLeftmost, VictimMode::kRightmost}) {
        BuildParams bp = p;
        bp.split = s;
        bp.victim = v;
        MeadowMapData m;
        if (!buildOnce(bp, &m)) {
          status = 1;
          continue;
        }
        const auto problems = checkMeadowMap(map, m);
        if (!problems.empty()) status = 1;
        std::cout << std::left << std::setw(9) << toString(s) << std::setw(11) << toString(v) << std::right
                  << std::setw(7) << m.stats.meadows << std::setw(8) << m.stats.splits << std::setw(8)
                  << m.stats.merges << std::fixed << std::setprecision(3) << std::setw(14) << m.stats.ms_decompose
                  << std::setw(10) << m.stats.ms_merge << std::setw(10) << m.stats.ms_total << "  "
                  << (problems.empty() ? "ok" : problems.front()) << "\n";
      }
    return status;
  }
  MeadowMapData m;
  if (!buildOnce(p, &m)) return 1;
  summary(m, std::cout);
  if (check) {
    CheckOptions opt;
    opt.check_clearance = !(p.corner == CornerMode::kChop && m.params.chop_distance < m.robot_radius + m.safety_margin);
    const auto problems = checkMeadowMap(map, m, opt);
    if (problems.empty()) {
      std::cout << "  invariants: convex, tiling, symmetric adjacency, clearance >= d, back-pointers: all hold\n";
    } else {
      for (const std::string& pr : problems) std::cout << "  INVARIANT VIOLATED: " << pr << "\n";
      status = 1;
    }
  }
  if (!json_out.empty()) {
    std::ofstream f(json_out);
    if (!f) {
      std::cerr << "aura meadows: cannot write " << json_out << "\n";
      return 1;
    }
    writeJson(m, f);
    std::cout << "  wrote " << json_out << "\n";
  }
  return status;
}
