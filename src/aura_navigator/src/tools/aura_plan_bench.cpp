// aura_plan_bench: the navigator against the exact Euclidean optimum (bench/plan_bench.sh).
// Random convex obstacles at the density of the MissionLab case (200 in 1000 x 1000 ft; robot
// radius 1.5 ft, margin 0.5 ft), maps of growing size, random valid queries; for A*-1 and A*-3,
// raw, improved (the text's one pass, and iterated with continuous slides), the funnel option
// and OMPL RRT*/PRM* (fixed budgets): planning time and
// path length as a ratio to the shortest path for a disk robot of radius r + m (reduced
// visibility graph over the obstacles grown by arcs, computed here).
//   aura_plan_bench [--sizes 10,30,100,200,300,1000] [--queries 50] [--ompl-queries 10]
//                   [--ompl-time 0.1] [--corner arc|extend] [--repeat 3] [--seed 7]
//                   [--methods a1_improved,exact_funnel,...]   (default: all; for profiling one)
//                   [--dump FILE]   (every method's path per query, exact hex floats: to compare builds)
#include "aura_navigator/navigator.h"

#include "aura_cartographer/random_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>

using namespace aura;
using geom::Vec2;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

struct Method {
  std::string name;
  nav::PlanOptions opt;
  bool ompl = false;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {10, 30, 100, 200, 300, 1000};
  int queries = 50, ompl_queries = 10, repeat = 3;
  double ompl_time = 0.1;
  unsigned seed = 7;
  std::set<std::string> only;
  std::string dump_file;
  ltm::BuildParams bp;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "aura_plan_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--sizes") {
      sizes.clear();
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) sizes.push_back(std::stoi(t));
    } else if (a == "--queries") queries = std::stoi(next());
    else if (a == "--ompl-queries") ompl_queries = std::stoi(next());
    else if (a == "--ompl-time") ompl_time = std::stod(next());
    else if (a == "--repeat") repeat = std::max(1, std::stoi(next()));
    else if (a == "--seed") seed = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--methods") {
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) only.insert(t);
    }
    else if (a == "--dump") dump_file = next();
    else if (a == "--corner") {
      const auto c = ltm::parseCornerMode(next());
      if (!c) return 2;
      bp.corner = *c;
    } else {
      std::cerr << "aura_plan_bench: unknown option " << a << "\n";
      return 2;
    }
  }
  std::vector<Method> methods;
  {
    nav::PlanOptions o;
    o.improve = false;
    methods.push_back({"a1_raw", o});
    o.improve = true;
    methods.push_back({"a1_improved", o});
    // Beyond the text's one pass: continuous slides, tautness and straightening until stable.
    o.slide = "continuous";
    o.iterate_until_stable = true;
    methods.push_back({"a1_iterated", o});
    o.slide = "ends";
    o.iterate_until_stable = false;
    o.funnel = true;
    o.channel = "astar";
    methods.push_back({"a1_funnel", o});
    o.channel = "exact";
    methods.push_back({"exact_funnel", o});
    o = nav::PlanOptions();
    o.search = nav::Search::kA3;
    o.improve = false;
    methods.push_back({"a3_raw", o});
    o.improve = true;
    methods.push_back({"a3_improved", o});
    o.slide = "continuous";
    o.iterate_until_stable = true;
    methods.push_back({"a3_iterated", o});
    o.slide = "ends";
    o.iterate_until_stable = false;
    o.funnel = true;
    o.channel = "astar";
    methods.push_back({"a3_funnel", o});
    o = nav::PlanOptions();
    o.planner = "rrtstar";
    o.ompl_time = ompl_time;
    o.ompl_seed = seed;
    methods.push_back({"ompl_rrtstar", o, true});
    o.planner = "prmstar";
    methods.push_back({"ompl_prmstar", o, true});
  }
  if (!only.empty())
    methods.erase(std::remove_if(methods.begin(), methods.end(), [&](const Method& m) { return !only.count(m.name); }),
                  methods.end());
  FILE* dump = nullptr;
  if (!dump_file.empty() && !(dump = std::fopen(dump_file.c_str(), "w"))) {
    std::cerr << "aura_plan_bench: cannot write " << dump_file << "\n";
    return 2;
  }
  std::cout << std::fixed;
  std::cout << "corner mode " << ltm::toString(bp.corner) << "; one core; " << queries << " queries per map (OMPL: "
            << ompl_queries << ", " << ompl_time << " s each); time = fastest of " << repeat << " runs\n";
  for (int n : sizes) {
    ltm::RandomMapSpec spec;
    spec.obstacles = n;
    spec.size = 304.8 * std::sqrt(n / 200.0);
    spec.convex_only = true;
    spec.degenerate = false;
    auto map = std::make_shared<ltm::MapFile>(ltm::randomMap(seed + static_cast<unsigned>(n), spec));
    const auto t0 = std::chrono::steady_clock::now();
    auto data = std::make_shared<ltm::MeadowMapData>(ltm::buildMeadowMap(*map, bp));
    const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    nav::Navigator navr(data, map);
    const auto t1 = std::chrono::steady_clock::now();
    nav::VisibilityGraph vg(navr);
    const double vg_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    std::cout << "\n== " << map->obstacles.size() << " obstacles, " << std::setprecision(0) << spec.size / 0.3048 << " x "
              << spec.size / 0.3048 << " ft: " << data->meadows.size() << " meadows, " << navr.portals().size()
              << " passable links (built in " << std::setprecision(1) << build_ms << " ms); visibility graph "
              << vg.vertices() << " vertices, " << vg.edges() << " edges (" << vg_ms << " ms)\n";
    std::mt19937 rng(seed * 31 + static_cast<unsigned>(n));
    const auto box = geom::boundingBox(map->border);
    std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
    std::vector<std::pair<Vec2, Vec2>> qs;
    std::vector<double> opt_len;
    while (static_cast<int>(qs.size()) < queries) {
      const Vec2 a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
      if (!navr.invalidReason(a, nav::PlanOptions()).empty() || !navr.invalidReason(b, nav::PlanOptions()).empty()) continue;
      if ((a - b).norm() < 0.25 * spec.size) continue;  // across the map, not next door
      const auto ex = vg.shortest(a, b);
      if (!ex.found) continue;
      qs.push_back({a, b});
      opt_len.push_back(ex.length);
    }
    std::map<std::string, std::vector<double>> ratio, ms, search_ms, improve_ms, cost, expanded;
    for (const Method& m : methods) {
      const int nq = m.ompl ? std::min(ompl_queries, queries) : queries;
      for (int q = 0; q < nq; ++q) {
        nav::PathResult best;
        double t_best = 1e300, ts = 1e300, ti = 1e300;
        for (int k = 0; k < (m.ompl ? 1 : repeat); ++k) {
          const auto s = std::chrono::steady_clock::now();
          const auto r = navr.plan(qs[static_cast<size_t>(q)].first, qs[static_cast<size_t>(q)].second, m.opt);
          const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s).count();
          if (t < t_best) {
            t_best = t;
            best = r;
          }
          ts = std::min(ts, r.ms_search);
          ti = std::min(ti, r.ms_improve);
        }
        if (dump) {
          std::fprintf(dump, "%d %s %d %s %a", n, m.name.c_str(), q, nav::toString(best.status).c_str(), best.cost);
          for (const Vec2& p : best.waypoints) std::fprintf(dump, " %a,%a", p.x(), p.y());
          std::fprintf(dump, "\n");
        }
        if (best.status != nav::Status::kOk) {
          std::cout << "  " << m.name << " query " << q << ": " << nav::toString(best.status) << ": " << best.reason << "\n";
          continue;
        }
        ratio[m.name].push_back(best.length / opt_len[static_cast<size_t>(q)]);
        ms[m.name].push_back(t_best);
        search_ms[m.name].push_back(ts);
        improve_ms[m.name].push_back(ti);
        cost[m.name].push_back(best.cost);
        expanded[m.name].push_back(best.nodes_expanded);
      }
    }
    std::cout << "  " << std::left << std::setw(14) << "method" << std::right << std::setw(9) << "median" << std::setw(9)
              << "p90" << std::setw(9) << "worst" << std::setw(12) << "ms/query" << std::setw(11) << "search" << std::setw(11)
              << "improve" << std::setw(10) << "expanded" << "   (length / optimum)\n";
    for (const Method& m : methods) {
      const auto& r = ratio[m.name];
      if (r.empty()) continue;
      std::cout << "  " << std::left << std::setw(14) << m.name << std::right << std::setprecision(4) << std::setw(9) << median(r)
                << std::setw(9) << quantile(r, 0.9) << std::setw(9) << *std::max_element(r.begin(), r.end()) << std::setprecision(3)
                << std::setw(12) << mean(ms[m.name]) << std::setw(11) << mean(search_ms[m.name]) << std::setw(11)
                << mean(improve_ms[m.name]) << std::setprecision(0) << std::setw(10) << mean(expanded[m.name]) << "\n";
    }
    // The text's relative findings (L4312-4355): per-query ratios, averaged.
    if (search_ms["a1_improved"].empty() || search_ms["a3_improved"].empty()) continue;
    std::vector<double> sr, ir;
    int cheaper = 0, dearer = 0;
    std::vector<double> saving;
    for (size_t q = 0; q < search_ms["a1_improved"].size() && q < search_ms["a3_improved"].size(); ++q) {
      sr.push_back(search_ms["a3_improved"][q] / search_ms["a1_improved"][q]);
      if (improve_ms["a1_improved"][q] > 0) ir.push_back(improve_ms["a3_improved"][q] / improve_ms["a1_improved"][q]);
      const double c1 = cost["a1_improved"][q], c3 = cost["a3_improved"][q];
      if (c3 < c1 - 1e-9) {
        ++cheaper;
        saving.push_back(1 - c3 / c1);
      } else if (c3 > c1 + 1e-9) {
        ++dearer;
      }
    }
    std::cout << std::setprecision(2) << "  A*-3 / A*-1: search time x" << mean(sr) << " (text: 4.55, L4320), improvement time x"
              << mean(ir) << " (text: 0.58, L4336); improved A*-3 cheaper in " << cheaper << " of " << sr.size()
              << " queries (by " << std::setprecision(1) << 100 * mean(saving) << "% on average; text: 8, 7, 2%, L4355), dearer in "
              << dearer << "\n";
  }
  if (dump) std::fclose(dump);
  return 0;
}
