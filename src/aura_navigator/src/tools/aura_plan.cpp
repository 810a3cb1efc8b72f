// aura_plan: plans a global path on a map file (`./aura plan`, interfaces.md §3).
//   aura_plan MAP --start X Y --goal X Y [--search a1|a3] [--no-improve] [--funnel]
//             [--impassable TYPE ...] [--slide-margin D] [--no-relax] [--corner arc|extend|chop]
//             [--planner aura|rrtstar|prmstar] [--ompl-time S] [--json OUT] [--repeat N]
// Coordinates and --slide-margin in the map file's units; the JSON is in metres.
// Exit status: 0 ok; 1 no path / invalid start, goal or map (the reason on stderr); 2 bad usage.
#include "aura_navigator/navigator.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace aura;

namespace {

int usage(const std::string& why) {
  std::cerr << "aura plan: " << why << "\n"
            << "usage: aura plan MAP --start X Y --goal X Y [--search a1|a3] [--no-improve] [--funnel]\n"
            << "         [--impassable TYPE ...] [--slide-margin D] [--no-relax] [--corner arc|extend|chop]\n"
            << "         [--planner aura|rrtstar|prmstar] [--ompl-time S] [--json OUT] [--repeat N]\n"
            << "  coordinates and D in the map file's units\n";
  return 2;
}


bool number(const char* s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s, &end);
  return end && *end == '\0' && end != s && std::isfinite(*out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("no map given");
  std::string map_path, json_out;
  double sx = NAN, sy = NAN, gx = NAN, gy = NAN, slide = -1;
  int repeat = 1;
  nav::PlanOptions opt;
  ltm::BuildParams bp;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto need = [&](int k) { return i + k < argc; };
    if (a == "--start" || a == "--goal") {
      if (!need(2)) return usage(a + " needs X Y");
      double x, y;
      if (!number(argv[i + 1], &x) || !number(argv[i + 2], &y)) return usage(a + " needs two numbers");
      (a == "--start" ? sx : gx) = x;
      (a == "--start" ? sy : gy) = y;
      i += 2;
    } else if (a == "--search") {
      if (!need(1)) return usage("--search needs a1 or a3");
      const auto s = nav::parseSearch(argv[++i]);
      if (!s) return usage(std::string("unknown search '") + argv[i] + "' (a1 or a3)");
      opt.search = *s;
    } else if (a == "--no-improve") {
      opt.improve = false;
    } else if (a == "--funnel") {
      opt.funnel = true;
    } else if (a == "--no-relax") {
      opt.relax = false;
    } else if (a == "--impassable") {
      if (!need(1)) return usage("--impassable needs a terrain type");
      while (i + 1 < argc && argv[i + 1][0] != '-') opt.impassable_terrain.insert(argv[++i]);
    } else if (a == "--slide-margin") {
      if (!need(1) || !number(argv[i + 1], &slide) || slide < 0) return usage("--slide-margin needs a number >= 0");
      ++i;
    } else if (a == "--corner") {
      if (!need(1)) return usage("--corner needs arc, extend or chop");
      const auto c = ltm::parseCornerMode(argv[++i]);
      if (!c) return usage(std::string("unknown corner mode '") + argv[i] + "'");
      bp.corner = *c;
    } else if (a == "--planner") {
      if (!need(1)) return usage("--planner needs aura, rrtstar or prmstar");
      opt.planner = argv[++i];
      if (opt.planner != "aura" && opt.planner != "rrtstar" && opt.planner != "prmstar")
        return usage("unknown planner '" + opt.planner + "' (aura, rrtstar, prmstar)");
    } else if (a == "--ompl-time") {
      if (!need(1) || !number(argv[i + 1], &opt.ompl_time) || opt.ompl_time <= 0) return usage("--ompl-time needs seconds > 0");
      ++i;
    } else if (a == "--json") {
      if (!need(1)) return usage("--json needs a file");
      json_out = argv[++i];
    } else if (a == "--repeat") {
      double r;
      if (!need(1) || !number(argv[i + 1], &r) || r < 1) return usage("--repeat needs a count >= 1");
      repeat = static_cast<int>(r);
      ++i;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (map_path.empty()) {
      map_path = a;
    } else {
      return usage("more than one map given");
    }
  }
  if (map_path.empty()) return usage("no map given");
  if (std::isnan(sx) || std::isnan(gx)) return usage("--start and --goal are required");

  nav::PathResult r;
  std::string status_reason;
  double unit = 1.0;
  try {
    auto map = std::make_shared<ltm::MapFile>(ltm::loadMap(map_path));
    unit = map->file_units == "feet" ? ltm::kMetresPerFoot : 1.0;
    auto meadows = std::make_shared<ltm::MeadowMapData>(ltm::buildMeadowMap(*map, bp));
    nav::Navigator navigator(meadows, map);
    navigator.setReportUnits(unit, unit == 1.0 ? "m" : "ft");
    if (slide >= 0) opt.slide_margin = slide * unit;
    const geom::Vec2 start(sx * unit, sy * unit), goal(gx * unit, gy * unit);
    double best_search = 1e300, best_improve = 1e300;
    for (int k = 0; k < repeat; ++k) {
      r = navigator.plan(start, goal, opt);
      best_search = std::min(best_search, r.ms_search);
      best_improve = std::min(best_improve, r.ms_improve);
    }
    r.ms_search = best_search;
    r.ms_improve = best_improve;
  } catch (const ltm::MapError& e) {
    r.status = nav::Status::kInvalidMap;
    r.reason = e.what();
  } catch (const ltm::BuildError& e) {
    r.status = nav::Status::kInvalidMap;
    r.reason = e.what();
  }

  if (!json_out.empty()) {
    std::ofstream o(json_out);
    if (!o) {
      std::cerr << "aura plan: cannot write " << json_out << "\n";
      return 2;
    }
    o << std::setprecision(10) << "{\"units\": \"meters\", \"status\": \"" << nav::toString(r.status) << "\", \"reason\": ";
    ltm::writeJsonString(o, r.reason);
    o << ", \"planner\": \"" << opt.planner << "\", \"search\": \"" << nav::toString(opt.search) << "\", \"improved\": "
      << (opt.improve && !opt.funnel ? "true" : "false") << ", \"funnel\": " << (opt.funnel ? "true" : "false");
    auto points = [&](const std::vector<geom::Vec2>& ps) {
      for (size_t i = 0; i < ps.size(); ++i) {
        o << (i ? ", " : "") << "[";
        ltm::writeJsonNumber(o, ps[i].x());
        o << ", ";
        ltm::writeJsonNumber(o, ps[i].y());
        o << "]";
      }
    };
    o << ",\n \"waypoints\": [";
    points(r.waypoints);
    o << "],\n \"raw_waypoints\": [";
    points(r.raw_waypoints);
    o << "],\n \"leg_meadows\": [";
    for (size_t i = 0; i < r.leg_meadows.size(); ++i) {
      o << (i ? ", " : "") << "[";
      for (size_t j = 0; j < r.leg_meadows[i].size(); ++j) o << (j ? ", " : "") << r.leg_meadows[i][j];
      o << "]";
    }
    o << "],\n \"length_m\": ";
    ltm::writeJsonNumber(o, r.length);
    o << ", \"cost\": ";
    ltm::writeJsonNumber(o, r.cost);
    o << ", \"raw_length_m\": ";
    ltm::writeJsonNumber(o, r.raw_length);
    o << ", \"raw_cost\": ";
    ltm::writeJsonNumber(o, r.raw_cost);
    o << ", \"legs\": " << (r.waypoints.size() > 1 ? r.waypoints.size() - 1 : 0) << ", \"tz_crossings\": " << r.tz_crossings
      << ", \"nodes_expanded\": " << r.nodes_expanded << ",\n \"stages\": [";
    for (size_t i = 0; i < r.stages.size(); ++i) {
      o << (i ? ", " : "") << "{\"stage\": \"" << r.stages[i].stage << "\", \"cost\": ";
      ltm::writeJsonNumber(o, r.stages[i].cost);
      o << "}";
    }
    o << "],\n \"timings_ms\": {\"search\": " << r.ms_search << ", \"improve\": " << r.ms_improve << "}}\n";
  }
  if (r.status != nav::Status::kOk) {
    std::cerr << "aura plan: " << nav::toString(r.status) << ": " << r.reason << "\n";
    return 1;
  }
  std::cout << std::fixed << std::setprecision(2) << "path: " << r.waypoints.size() - 1 << " legs, "
            << r.length / unit << (unit == 1.0 ? " m" : " ft") << ", cost " << r.cost / unit << " (raw "
            << r.raw_length / unit << ", cost " << r.raw_cost / unit << "), " << r.tz_crossings
            << " transition-zone crossings; search " << std::setprecision(3) << r.ms_search << " ms ("
            << r.nodes_expanded << " nodes), improvement " << r.ms_improve << " ms\n";
  std::cout << std::setprecision(2);
  for (const auto& w : r.waypoints) std::cout << "  (" << w.x() / unit << ", " << w.y() / unit << ")\n";
  return 0;
}
