// The navigator against the MUST lines of scenarios 4-13 (digest ch4_planning.md §9) and, on
// 1,000 random start/goal pairs over random maps, against the exact Euclidean optimum.
#include "aura_navigator/navigator.h"

#include "aura_cartographer/random_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace aura;
using aura::geom::Vec2;
using aura::nav::Navigator;
using aura::nav::PlanOptions;
using aura::nav::Search;
using aura::nav::Status;

namespace {

constexpr double kFt = ltm::kMetresPerFoot;

struct Fixture {
  std::shared_ptr<ltm::MapFile> map;
  std::shared_ptr<ltm::MeadowMapData> meadows;
  std::unique_ptr<Navigator> nav;
};

Fixture load(const ltm::MapFile& m, const ltm::BuildParams& bp = ltm::BuildParams()) {
  Fixture f;
  f.map = std::make_shared<ltm::MapFile>(m);
  f.meadows = std::make_shared<ltm::MeadowMapData>(ltm::buildMeadowMap(*f.map, bp));
  f.nav = std::make_unique<Navigator>(f.meadows, f.map);
  return f;
}
Fixture loadFile(const std::string& name, const ltm::BuildParams& bp = ltm::BuildParams()) {
  return load(ltm::loadMap(std::string(AURA_ROOT) + "/maps/" + name), bp);
}
// A seeded random map in a 40 m square, its corners alternately extended and arced; false (and
// nothing loaded) when the obstacles leave no free space (the builder's own tests cover refusals).
bool loadRandom(uint32_t seed, int obstacles, int max_vertices, Fixture* f) {
  ltm::RandomMapSpec spec;
  spec.obstacles = obstacles;
  spec.size = 40.0;
  if (max_vertices > 0) spec.max_obstacle_vertices = max_vertices;
  ltm::BuildParams bp;
  bp.corner = seed % 2 ? ltm::CornerMode::kExtend : ltm::CornerMode::kArc;
  try {
    *f = load(ltm::randomMap(seed, spec), bp);
  } catch (const ltm::BuildError&) {
    return false;
  }
  return true;
}
Vec2 ft(double x, double y) { return Vec2(x * kFt, y * kFt); }

// Index of the longest leg of a path (its first waypoint).
size_t longestLeg(const std::vector<Vec2>& w) {
  size_t longest = 0;
  for (size_t i = 0; i + 1 < w.size(); ++i)
    if ((w[i + 1] - w[i]).norm() > (w[longest + 1] - w[longest]).norm()) longest = i;
  return longest;
}

double chainCost(const Navigator& nav, const std::vector<double>& tau, const std::vector<Vec2>& w, size_t i, size_t j) {
  double c = 0;
  for (size_t k = i; k < j; ++k) c += nav.walk(w[k], w[k + 1], tau).cost;
  return c;
}

// Every point of the path lies in a meadow with finite traversability (sampled every 5 cm).
void expectInPassableMeadows(const Navigator& nav, const std::vector<double>& tau, const std::vector<Vec2>& w) {
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    const double len = (w[i + 1] - w[i]).norm();
    const int n = std::max(2, static_cast<int>(len / 0.05));
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = w[i] + (w[i + 1] - w[i]) * (static_cast<double>(k) / n);
      bool ok = false;
      for (int m : nav.locateAll(q))
        if (std::isfinite(tau[static_cast<size_t>(m)])) ok = true;
      ASSERT_TRUE(ok) << "path point (" << q.x() << ", " << q.y() << ") of leg " << i << " is in no passable meadow";
    }
  }
}

}  // namespace

// Scenario 4 (Fig. 26 analogue, start lower left, goal upper right): improvement never costs
// more, interior nodes stay on their passable edges s from the ends, and no node can be dropped.
TEST(Navigator, Scenario4ImprovementOnTheTable6Map) {
  for (auto corner : {ltm::CornerMode::kExtend, ltm::CornerMode::kArc}) {
    ltm::BuildParams bp;
    bp.corner = corner;
    Fixture f = loadFile("table6_indoor.yaml", bp);
    double cost_1ft = 0;
    for (double margin_ft : {1.0, 10.0}) {
      PlanOptions o;
      o.slide_margin = margin_ft * kFt;
      const auto r = f.nav->plan(ft(20, 20), ft(380, 380), o);
      ASSERT_EQ(r.status, Status::kOk) << r.reason;
      EXPECT_LE(r.cost, r.raw_cost + 1e-9);
      const auto tau = f.nav->traversability(o);
      for (size_t i = 1; i + 1 < r.waypoints.size(); ++i) {
        const int p = r.waypoint_portal[i];
        ASSERT_GE(p, 0);
        const auto& P = f.nav->portals()[static_cast<size_t>(p)];
        const double len = (P.b - P.a).norm();
        const double da = (r.waypoints[i] - P.a).norm(), db = (r.waypoints[i] - P.b).norm();
        EXPECT_NEAR(da + db, len, 1e-7) << "node " << i << " is off its passable edge";
        EXPECT_GE(std::min(da, db), std::min(o.slide_margin, len / 2) - 1e-7) << "node " << i;
      }
      for (size_t i = 0; i + 2 < r.waypoints.size(); ++i) {
        const auto w = f.nav->walk(r.waypoints[i], r.waypoints[i + 2], tau);
        EXPECT_FALSE(w.clear && w.cost <= chainCost(*f.nav, tau, r.waypoints, i, i + 2) + 1e-9)
            << "node " << i + 1 << " could still be dropped";
      }
      expectInPassableMeadows(*f.nav, tau, r.waypoints);
      // A SHOULD of scenario 4 (the text's "normally"): the wider margin limits the slides, so its
      // path is normally no cheaper; the one-pass improvement can find a cheaper one by chance,
      // so it is held in the text's own corner mode only and reported in the other.
      if (margin_ft == 1.0) cost_1ft = r.cost;
      else if (corner == ltm::CornerMode::kExtend) EXPECT_GE(r.cost, cost_1ft - 1e-9) << "a 10 ft slide margin costs at least the 1 ft one";
      else std::cout << "arc corners: 1 ft margin cost " << cost_1ft << ", 10 ft " << r.cost << "\n";
    }
  }
}

// Scenario 5: A*-3's node set holds A*-1's, so its raw path is never dearer.
TEST(Navigator, Scenario5A3RawNeverDearerThanA1Raw) {
  Fixture f = loadFile("table6_indoor.yaml");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(5 * kFt, 395 * kFt);
  int n = 0, cheaper = 0;
  while (n < 60) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    PlanOptions o;
    o.improve = false;
    if (!f.nav->invalidReason(a, o).empty() || !f.nav->invalidReason(b, o).empty()) continue;
    const auto r1 = f.nav->plan(a, b, o);
    o.search = Search::kA3;
    const auto r3 = f.nav->plan(a, b, o);
    ASSERT_EQ(r1.status, Status::kOk) << r1.reason;
    ASSERT_EQ(r3.status, Status::kOk) << r3.reason;
    EXPECT_LE(r3.raw_cost, r1.raw_cost + 1e-9);
    if (r3.raw_cost < r1.raw_cost - 1e-6) ++cheaper;
    ++n;
  }
  EXPECT_GT(cheaper, 0) << "A*-3 should sometimes find a cheaper raw path";
}

// Scenario 8 (the GRC analogue, Fig. 36): perpendicular crossings, no point in a forbidden zone
// or outside the passable meadows, and the cost chain raw >= ... >= final.
TEST(Navigator, Scenario8MultiTerrainOnTheGrcMap) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  ASSERT_FALSE(f.meadows->transition_zones.empty());
  const std::vector<std::pair<Vec2, Vec2>> queries = {
      {ft(60, 60), ft(160, 60)},   // grass -> gravel -> grass
      {ft(60, 60), ft(270, 100)},  // grass -> concrete: the EE door
      {ft(20, 10), ft(270, 100)},  // concrete -> parking -> concrete
      {ft(160, 60), ft(117, 8)},   // grass -> gravel path south
      {ft(250, 40), ft(50, 110)},  // parking -> concrete
  };
  int crossings = 0;
  for (Search s : {Search::kA1, Search::kA3}) {
    for (const auto& [a, b] : queries) {
      PlanOptions o;
      o.search = s;
      const auto r = f.nav->plan(a, b, o);
      ASSERT_EQ(r.status, Status::kOk) << r.reason;
      for (size_t i = 1; i < r.stages.size(); ++i)
        EXPECT_LE(r.stages[i].cost, r.stages[i - 1].cost + 1e-9) << r.stages[i].stage << " after " << r.stages[i - 1].stage;
      const auto tau = f.nav->traversability(o);
      expectInPassableMeadows(*f.nav, tau, r.waypoints);
      for (size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
        // Sampled points are in no forbidden zone.
        for (int k = 0; k <= 200; ++k) {
          const Vec2 q = r.waypoints[i] + (r.waypoints[i + 1] - r.waypoints[i]) * (k / 200.0);
          for (const auto& z : f.meadows->transition_zones)
            for (const auto& fz : z.forbidden_zones) ASSERT_FALSE(geom::strictlyInside(q, fz));
        }
        // A leg wholly inside a zone, from side to side, is a crossing: perpendicular.
        const auto& ms = r.leg_meadows[i];
        if (ms.size() == 1 && f.meadows->meadows[static_cast<size_t>(ms[0])].transition_zone &&
            r.waypoint_portal[i] >= 0 && r.waypoint_portal[i + 1] >= 0) {
          for (const auto& z : f.meadows->transition_zones) {
            if (z.meadow_id != ms[0]) continue;
            const Vec2 u = (z.shared_end - z.shared_start).normalized();
            const Vec2 d = (r.waypoints[i + 1] - r.waypoints[i]).normalized();
            EXPECT_LT(std::fabs(std::asin(std::clamp(u.dot(d), -1.0, 1.0))), 1e-6) << "crossing not perpendicular";
            ++crossings;
          }
        }
      }
    }
  }
  EXPECT_GE(crossings, 6);
}

// Scenario 11: the relaxation stops, and then no +-3 ft move of a crossing lowers the cost.
TEST(Navigator, Scenario11RelaxationEndsAtALocalMinimum) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions o;
  const auto tau = f.nav->traversability(o);
  int checked = 0;
  for (const auto& [a, b] : std::vector<std::pair<Vec2, Vec2>>{{ft(60, 60), ft(160, 60)}, {ft(60, 60), ft(270, 100)}, {ft(20, 10), ft(270, 100)}}) {
    const auto r = f.nav->plan(a, b, o);
    ASSERT_EQ(r.status, Status::kOk) << r.reason;
    for (size_t i = 1; i + 2 < r.waypoints.size(); ++i) {
      const auto& ms = r.leg_meadows[i];
      if (ms.size() != 1 || !f.meadows->meadows[static_cast<size_t>(ms[0])].transition_zone) continue;
      const auto& P = f.nav->portals()[static_cast<size_t>(r.waypoint_portal[i])];
      const auto& Q = f.nav->portals()[static_cast<size_t>(r.waypoint_portal[i + 1])];
      const Vec2 u = (P.b - P.a).normalized();
      for (int dir : {-1, 1}) {
        const Vec2 x = r.waypoints[i] + dir * o.relax_step * u, y = r.waypoints[i + 1] + dir * o.relax_step * u;
        auto inside = [&](const Navigator::Portal& R, const Vec2& q) {
          const double len = (R.b - R.a).norm(), t = (q - R.a).dot(R.b - R.a) / len;
          return t >= o.slide_margin - 1e-9 && t <= len - o.slide_margin + 1e-9;
        };
        if (!inside(P, x) || !inside(Q, y)) continue;
        const auto w1 = f.nav->walk(r.waypoints[i - 1], x, tau), w2 = f.nav->walk(x, y, tau), w3 = f.nav->walk(y, r.waypoints[i + 2], tau);
        if (!w1.clear || !w2.clear || !w3.clear) continue;
        const double moved = w1.cost + w2.cost + w3.cost;
        EXPECT_GE(moved, chainCost(*f.nav, tau, r.waypoints, i - 1, i + 2) - 1e-9) << "a 3 ft move lowers the cost";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
  // With no zone crossed the relaxation changes nothing.
  Fixture g = loadFile("table6_indoor.yaml");
  PlanOptions with, without;
  without.relax = false;
  const auto r1 = g.nav->plan(ft(20, 20), ft(380, 380), with), r2 = g.nav->plan(ft(20, 20), ft(380, 380), without);
  ASSERT_EQ(r1.waypoints.size(), r2.waypoints.size());
  for (size_t i = 0; i < r1.waypoints.size(); ++i) EXPECT_EQ(r1.waypoints[i], r2.waypoints[i]);
}

// A terrain name the map does not know (a typo such as "gras") is refused by name, not ignored.
TEST(Navigator, UnknownTerrainNamesAreRefused) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions typo;
  typo.impassable_terrain = {"gras"};
  const auto r = f.nav->plan(ft(117, 60), ft(8, 60), typo);
  EXPECT_EQ(r.status, Status::kInvalidMap);
  EXPECT_NE(r.reason.find("'gras'"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("grass"), std::string::npos) << "the known types are listed: " << r.reason;
  EXPECT_TRUE(r.waypoints.empty());
  PlanOptions factor;
  factor.traversability = {{"mud", 2.0}};
  EXPECT_EQ(f.nav->plan(ft(117, 60), ft(8, 60), factor).status, Status::kInvalidMap);
  // A type of the defaults the map does not happen to use is a name it knows.
  PlanOptions tile;
  tile.impassable_terrain = {"tile"};
  EXPECT_EQ(f.nav->plan(ft(117, 60), ft(8, 60), tile).status, Status::kOk);
}

// Scenario 12: grass impassable after rain (L1066-1070).
TEST(Navigator, Scenario12ImpassableGrass) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions o;
  o.impassable_terrain = {"grass"};
  const auto tau = f.nav->traversability(o);
  auto crossesGrass = [&](const nav::PathResult& r) {
    for (const auto& leg : r.leg_meadows)
      for (int m : leg)
        if (f.meadows->meadows[static_cast<size_t>(m)].terrain == "grass") return true;
    return false;
  };
  for (Search s : {Search::kA1, Search::kA3}) {
    o.search = s;
    // From the gravel path to the west sidewalk: straight across grass_west when it is open.
    PlanOptions open;
    open.search = s;
    const auto across = f.nav->plan(ft(117, 60), ft(8, 60), open);
    ASSERT_EQ(across.status, Status::kOk) << across.reason;
    EXPECT_TRUE(crossesGrass(across));
    const auto r = f.nav->plan(ft(117, 60), ft(8, 60), o);
    ASSERT_EQ(r.status, Status::kOk) << r.reason;
    for (const auto& leg : r.leg_meadows)
      for (int m : leg) {
        const auto& md = f.meadows->meadows[static_cast<size_t>(m)];
        EXPECT_NE(md.terrain, "grass");
        EXPECT_TRUE(std::isfinite(tau[static_cast<size_t>(m)]));
      }
    expectInPassableMeadows(*f.nav, tau, r.waypoints);
    EXPECT_FALSE(crossesGrass(r));
    EXPECT_LE(across.cost, r.cost + 1e-9) << "closing grass cannot make the trip cheaper";
  }
  const auto on_grass = f.nav->plan(ft(20, 10), ft(60, 60), o);
  EXPECT_EQ(on_grass.status, Status::kInvalidGoal);
  EXPECT_NE(on_grass.reason.find("grass"), std::string::npos) << on_grass.reason;

  // A goal that only a grass band leads to: the navigator fails with a reason.
  ltm::MapFile m = ltm::parseMap(
      "name: band\nunits: feet\nborder: [[0, 0], [100, 0], [100, 40], [0, 40]]\n"
      "terrain:\n  default: concrete\n  regions:\n    - {name: band, type: grass, polygon: [[40, 0], [60, 0], [60, 40], [40, 40]]}\n",
      "band.yaml");
  Fixture g = load(m);
  const auto through = g.nav->plan(ft(10, 20), ft(90, 20), PlanOptions());
  ASSERT_EQ(through.status, Status::kOk) << through.reason;
  EXPECT_GE(through.tz_crossings, 2);
  const auto refused = g.nav->plan(ft(10, 20), ft(90, 20), o);
  EXPECT_EQ(refused.status, Status::kNoPath);
  EXPECT_NE(refused.reason.find("grass"), std::string::npos) << refused.reason;
}

// Scenario 13: invalid starts and goals are refused before search, with their reasons.
TEST(Navigator, Scenario13InvalidStartsAndGoals) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  const Vec2 ok = ft(20, 10);
  struct Case {
    Vec2 q;
    std::string words;
  };
  std::vector<Case> cases = {
      {ft(40, 140), "inside obstacle grc_tower"},
      {ft(400, 50), "outside the map border"},
      {ft(19.5, 140), "within the robot radius plus safety margin"},
      {ft(0.5, 50), "within the robot radius plus safety margin"},
  };
  // The centre of a forbidden zone, if the map has one.
  for (const auto& z : f.meadows->transition_zones)
    for (const auto& fz : z.forbidden_zones) {
      Vec2 c(0, 0);
      for (const Vec2& v : fz) c += v;
      c /= static_cast<double>(fz.size());
      if (f.nav->locate(c) < 0 && cases.size() < 5) cases.push_back({c, "forbidden zone"});
    }
  EXPECT_EQ(cases.size(), 5u) << "the GRC map should have a forbidden zone";
  for (const auto& c : cases) {
    const auto g = f.nav->plan(ok, c.q);
    EXPECT_EQ(g.status, Status::kInvalidGoal);
    EXPECT_NE(g.reason.find(c.words), std::string::npos) << g.reason;
    EXPECT_EQ(g.nodes_expanded, 0) << "rejected before search";
    const auto s = f.nav->plan(c.q, ok);
    EXPECT_EQ(s.status, Status::kInvalidStart);
    EXPECT_NE(s.reason.find(c.words), std::string::npos) << s.reason;
  }
}

// 1,000 random start/goal pairs over random maps: every path stays in the free configuration
// space and costs at least the exact Euclidean optimum; the funnel path is within the same
// bounds and no longer than the raw path.
TEST(Navigator, ThousandRandomQueriesStayFreeAndNeverBeatTheOptimum) {
  int queries = 0, maps = 0;
  double worst_ratio = 0, sum_ratio = 0, sum_funnel = 0;
  for (uint32_t seed = 1; queries < 1000; ++seed) {
    Fixture f;
    if (!loadRandom(seed, 1 + static_cast<int>(seed % 8), 7, &f)) continue;
    ++maps;
    std::mt19937 rng(seed);
    const auto box = geom::boundingBox(f.map->border);
    std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
    for (int k = 0, tries = 0; k < 10 && tries < 200; ++tries) {
      const Vec2 a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
      if (!f.nav->invalidReason(a, PlanOptions()).empty() || !f.nav->invalidReason(b, PlanOptions()).empty()) continue;
      const auto ex = nav::exactShortestPath(f.meadows->free_space, a, b);
      for (int variant = 0; variant < 5; ++variant) {
        PlanOptions o;
        o.search = variant == 1 || variant == 4 ? Search::kA3 : Search::kA1;
        o.funnel = variant == 2;
        // 3, 4: the improvement beyond the text's one pass (A16's iterate_until_stable and the
        // continuous slide), for A*-1 and A*-3.
        o.iterate_until_stable = variant >= 3;
        o.slide = variant >= 3 ? "continuous" : "ends";
        const auto r = f.nav->plan(a, b, o);
        // (Not asserted: that they are never dearer than one pass; they are hill climbs and, on
        // some queries, settle on a dearer chain. They are better on the median: plan_bench.sh.)
        if (!ex.found) {
          EXPECT_NE(r.status, Status::kOk) << "seed " << seed << ": a path where the exact search finds none";
          continue;
        }
        ASSERT_EQ(r.status, Status::kOk) << "seed " << seed << ": " << r.reason;
        for (size_t i = 0; i + 1 < r.waypoints.size(); ++i)
          ASSERT_TRUE(nav::segmentInFreeSpace(f.meadows->free_space, r.waypoints[i], r.waypoints[i + 1], 1e-5))
              << "seed " << seed << " leg " << i << " leaves the free space";
        EXPECT_GE(r.length, ex.length - 1e-6) << "seed " << seed;
        if (variant == 2) {
          // The funnel in the exact channel is the optimum itself.
          EXPECT_NEAR(r.length, ex.length, 1e-6 * std::max(1.0, ex.length)) << "seed " << seed << " query " << k;
          sum_funnel += r.length / std::max(ex.length, 1e-9);
        }
        if (variant == 0) {
          worst_ratio = std::max(worst_ratio, r.length / std::max(ex.length, 1e-9));
          sum_ratio += r.length / std::max(ex.length, 1e-9);
        }
      }
      if (ex.found) ++k, ++queries;
    }
  }
  std::cout << queries << " queries on " << maps << " random maps: A*-1 improved / optimum mean " << sum_ratio / queries
            << ", worst " << worst_ratio << "; funnel / optimum mean " << sum_funnel / queries << "\n";
}

TEST(Navigator, SegmentWalkStopsAtObstaclesAndCountsTerrain) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  const auto tau = f.nav->traversability(PlanOptions());
  EXPECT_FALSE(f.nav->walk(ft(10, 140), ft(70, 140), tau).clear) << "through the GRC tower";
  const auto w = f.nav->walk(ft(5, 10), ft(5, 110), tau);
  EXPECT_TRUE(w.clear);
  EXPECT_NEAR(w.cost, 100 * kFt, 1e-6) << "all concrete";
}

// Obstacles reported from short-term memory are planned around (the replan of L2043).
TEST(Navigator, ReplansAroundReportedObstacles) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions o;
  const auto first = f.nav->plan(ft(20, 10), ft(270, 100), o);
  ASSERT_EQ(first.status, Status::kOk) << first.reason;
  // Block the middle of the longest leg.
  const size_t longest = longestLeg(first.waypoints);
  const Vec2 c = 0.5 * (first.waypoints[longest] + first.waypoints[longest + 1]);
  o.blockers = {{c, 1.0}};
  const auto second = f.nav->plan(ft(20, 10), ft(270, 100), o);
  ASSERT_EQ(second.status, Status::kOk) << second.reason;
  // (Not necessarily dearer: A*-1 over edge midpoints is not optimal, and the detour may find a
  // better channel.)
  const double grown = 1.0 + f.meadows->robot_radius + f.meadows->safety_margin;
  for (size_t i = 0; i + 1 < second.waypoints.size(); ++i) {
    const Vec2 a = second.waypoints[i], d = second.waypoints[i + 1] - a;
    const double t = std::clamp((c - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    EXPECT_GE((a + t * d - c).norm(), grown - 1e-6) << "leg " << i << " passes the reported obstacle";
  }
  o.blockers = {{ft(270, 100), 0.5}};
  const auto at_goal = f.nav->plan(ft(20, 10), ft(270, 100), o);
  EXPECT_EQ(at_goal.status, Status::kNoPath);
  EXPECT_NE(at_goal.reason.find("blocked"), std::string::npos) << at_goal.reason;
}

// The robot stopped close to what blocked it stands inside the obstacle's grown disc: the disc
// shrinks to leave it just outside, and the path still goes round (it was dropped, and the
// local detour went straight through the bench that stopped the robot on the GRC mission).
TEST(Navigator, ABlockerTheRobotStandsNextToIsStillPlannedAround) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions o;
  const auto first = f.nav->plan(ft(20, 10), ft(270, 100), o);
  ASSERT_EQ(first.status, Status::kOk) << first.reason;
  const size_t longest = longestLeg(first.waypoints);
  const Vec2 a = first.waypoints[longest], b = first.waypoints[longest + 1];
  const Vec2 u = (b - a).normalized();
  const Vec2 c = 0.5 * (a + b);
  const double rad = 0.3, gap = 0.8;  // the robot 0.8 m short of the obstacle's centre
  ASSERT_LT(gap, rad + f.meadows->robot_radius + f.meadows->safety_margin) << "the start must be inside the grown disc";
  const Vec2 start = c - gap * u;
  o.blockers = {{c, rad}};
  const auto r = f.nav->plan(start, b, o);
  ASSERT_EQ(r.status, Status::kOk) << r.reason;
  for (size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const Vec2 p = r.waypoints[i], d = r.waypoints[i + 1] - p;
    const double t = std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
    EXPECT_GE((p + t * d - c).norm(), gap - 3e-3) << "leg " << i << " goes through the obstacle the robot stands next to";
  }
  EXPECT_GT(r.waypoints.size(), 2u) << "not the straight line through it";
}

// Local path reorientation as the text has it (L2057-2063): the obstacles STM holds go into the
// map and the free space is decomposed again. A crate on a sidewalk across a lawn sits on the
// midpoints of the sidewalk's long edges, the only links A*-1 has between sidewalk and grass:
// with the discs merely kept out of the standing meadows there is no A*-1 route; over the new
// meadows there is one, round the crate on the grass, clear of it by r + m.
TEST(Navigator, BlockersAreDecomposedIntoTheMapAgain) {
  ltm::MapFile m = ltm::loadMap(std::string(AURA_ROOT) + "/src/aura_pilot/test/data/sidewalk_lawn.yaml");
  Fixture f = load(m);
  PlanOptions o;
  const Vec2 crate = ft(34.5, 15.5), start = ft(28, 15), goal = ft(64, 15);
  o.blockers = {{crate - Vec2(0, 0.3), 0.45}, {crate + Vec2(0, 0.3), 0.45}};
  o.redecompose = false;
  const auto kept_out = f.nav->plan(start, goal, o);
  EXPECT_EQ(kept_out.status, Status::kNoPath) << "A*-1 over the standing meadows has no way round";
  o.redecompose = true;
  const auto r = f.nav->plan(start, goal, o);
  ASSERT_EQ(r.status, Status::kOk) << r.reason;
  EXPECT_TRUE(r.redecomposed);
  EXPECT_GT(r.redecomposed_meadows, static_cast<int>(f.meadows->meadows.size()));
  const double clear = 0.45 + f.meadows->robot_radius + f.meadows->safety_margin;
  for (size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
    const Vec2 p = r.waypoints[i], d = r.waypoints[i + 1] - p;
    for (const auto& [c, rad] : o.blockers) {
      const double t = std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
      EXPECT_GE((p + t * d - c).norm(), clear - 1e-6) << "leg " << i;
    }
  }
  // The legs name the standing map's meadows, in passable free space.
  ASSERT_EQ(r.leg_meadows.size() + 1, r.waypoints.size());
  for (const auto& lm : r.leg_meadows) {
    ASSERT_FALSE(lm.empty());
    for (int id : lm) EXPECT_LT(id, static_cast<int>(f.meadows->meadows.size()));
  }
  expectInPassableMeadows(*f.nav, f.nav->traversability(o), r.waypoints);
}

// A replan after a failure gives the reported obstacles more room (blocker_margin): every leg
// keeps r + m + the margin from them, so a gap the reactive layer could not pass is closed; the
// margin never makes a free goal unreachable.
TEST(Navigator, BlockerMarginWidensTheReportedObstacles) {
  Fixture f = load(ltm::loadMap(std::string(AURA_ROOT) + "/src/aura_pilot/test/data/pilot_yard.yaml"));
  const Vec2 cone = ft(48.0, 43.6), start = ft(43.6, 42.3), goal = ft(72.0, 25.0);
  const double rad = 0.6 * kFt, grow = f.meadows->robot_radius + f.meadows->safety_margin;
  auto clearance = [&](const aura::nav::PathResult& r) {
    double best = 1e9;
    for (size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
      const Vec2 p = r.waypoints[i], d = r.waypoints[i + 1] - p;
      const double t = std::clamp((cone - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p + t * d - cone).norm());
    }
    return best;
  };
  for (double margin : {0.0, 0.3, 0.6, 0.9}) {
    PlanOptions o;
    o.blockers = {{cone, rad}};
    o.blocker_margin = margin;
    const auto r = f.nav->plan(start, goal, o);
    ASSERT_EQ(r.status, Status::kOk) << margin << ": " << r.reason;
    // (the disc shrinks to leave the start just outside when the robot stands within it)
    EXPECT_GE(clearance(r), std::min(rad + margin + grow, (start - cone).norm()) - 1e-3) << "margin " << margin;
  }
  PlanOptions o;
  o.blockers = {{goal + Vec2(rad + grow + 0.2, 0), rad}};
  o.blocker_margin = 0.9;
  const auto near_goal = f.nav->plan(start, goal, o);
  EXPECT_EQ(near_goal.status, Status::kOk) << near_goal.reason;
}

// The OMPL baseline plans the same configuration space with the same collision checking.
TEST(Navigator, OmplBaselineStaysInTheSameFreeSpace) {
  ltm::BuildParams bp;
  bp.corner = ltm::CornerMode::kExtend;
  Fixture f = loadFile("table6_indoor.yaml", bp);
  const Vec2 a = ft(20, 20), b = ft(380, 380);
  const auto ex = nav::exactShortestPath(f.meadows->free_space, a, b);
  ASSERT_TRUE(ex.found);
  for (const char* planner : {"rrtstar", "prmstar"}) {
    PlanOptions o;
    o.planner = planner;
    o.ompl_time = 0.2;
    const auto r = f.nav->plan(a, b, o);
    ASSERT_EQ(r.status, Status::kOk) << planner << ": " << r.reason;
    for (size_t i = 0; i + 1 < r.waypoints.size(); ++i)
      ASSERT_TRUE(nav::segmentInFreeSpace(f.meadows->free_space, r.waypoints[i], r.waypoints[i + 1], 1e-5)) << planner;
    EXPECT_GE(r.length, ex.length - 1e-6) << planner;
    std::cout << planner << " (0.2 s): " << r.length / ex.length << " x the optimum\n";
  }
  PlanOptions bad;
  bad.planner = "dijkstra";
  EXPECT_EQ(f.nav->plan(a, b, bad).status, Status::kInvalidMap);
}

// The benchmark's fast optimum (reduced visibility graph through the meadows) agrees with the
// independent one (full visibility graph over the free-space polygons).
TEST(Navigator, ReducedVisibilityGraphMatchesTheExactOptimum) {
  int compared = 0;
  for (uint32_t seed = 300; seed < 330; ++seed) {
    Fixture f;
    if (!loadRandom(seed, 2 + static_cast<int>(seed % 6), 0, &f)) continue;
    const nav::VisibilityGraph vg(*f.nav);
    std::mt19937 rng(seed);
    const auto box = geom::boundingBox(f.map->border);
    std::uniform_real_distribution<double> ux(box.min.x(), box.max.x()), uy(box.min.y(), box.max.y());
    for (int k = 0; k < 20; ++k) {
      const Vec2 a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
      if (f.nav->locate(a) < 0 || f.nav->locate(b) < 0) continue;
      const auto e1 = nav::exactShortestPath(f.meadows->free_space, a, b);
      const auto e2 = vg.shortest(a, b);
      ASSERT_EQ(e1.found, e2.found) << "seed " << seed;
      if (e1.found) {
        EXPECT_NEAR(e1.length, e2.length, 1e-6 * std::max(1.0, e1.length)) << "seed " << seed;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200);
}

// The width of the way a leg runs along (the pilot's leg_width fact): walls to walls across
// the leg within the leg's terrain, not the chord of whichever meadow the decomposition made.
TEST(Navigator, WayWidthIsWallToWallWithinTheTerrain) {
  const std::string yaml =
      "name: way_width\nunits: feet\nframe_id: map\n"
      "border: [[0, 0], [100, 0], [100, 30], [0, 30]]\n"
      "obstacles:\n  - {name: block, polygon: [[20, 8], [80, 8], [80, 30], [20, 30]], height: 10}\n"
      "terrain:\n  default: tile\n  regions:\n    - {name: lawn, type: grass, polygon: [[85, 0], [100, 0], [100, 30], [85, 30]]}\n"
      "robot: {radius: 1.5, margin: 0.5}\n";
  for (const auto corner : {ltm::CornerMode::kArc, ltm::CornerMode::kExtend}) {
    ltm::BuildParams bp;
    bp.corner = corner;
    Fixture f = load(ltm::parseMap(yaml, "way_width.yaml"), bp);
    const double tol = 0.02;
    // The 8 ft hall between the wall and the block, whichever way the hall was cut up.
    EXPECT_NEAR(f.nav->wayWidth(ft(25, 4), ft(75, 4)), 8 * kFt, tol);
    EXPECT_NEAR(f.nav->wayWidth(ft(30, 3), ft(70, 5)), 8 * kFt, 0.01 * 8 * kFt + tol) << "a slanted leg: nearly 8 ft";
    // The 30 ft room west of the block, across a leg running east.
    EXPECT_NEAR(f.nav->wayWidth(ft(5, 15), ft(10, 15)), 30 * kFt, tol);
    // A leg from the room into the hall: the narrowest sample is in the hall, seen obliquely
    // (at most 8 ft / cos of the leg's slant; less near the block's corner, never under 8 ft).
    const double oblique = f.nav->wayWidth(ft(5, 15), ft(40, 4));
    EXPECT_GE(oblique, 8 * kFt - tol);
    EXPECT_LE(oblique, 8 * kFt / std::cos(std::atan2(11.0, 35.0)) + tol);
    // North-south in the 5 ft strip of tile between the block and the lawn: the terrain border counts.
    EXPECT_NEAR(f.nav->wayWidth(ft(82.5, 12), ft(82.5, 26)), 5 * kFt, tol);
    // A very long way: capped.
    EXPECT_NEAR(f.nav->wayWidth(ft(5, 15), ft(10, 15), 0.5, 2.0), 2.0, 1e-9);
  }
}

// Beyond the text: a replan from a believed pose that drift has put just outside free space
// starts at the nearest free point (start_snap); off by default, and never further than asked.
TEST(Navigator, StartSnapMovesADriftedStartIntoFreeSpace) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions o;
  const Vec2 goal = ft(270, 100);
  // Find a start just outside free space: a point 0.3 m off the end of a meadow edge, outside every meadow.
  Vec2 drifted;
  bool found = false;
  for (const auto& m : f.meadows->meadows) {
    for (size_t i = 0; i < m.polygon.size() && !found; ++i) {
      if (m.edges[i].passable) continue;
      const Vec2 a = m.polygon[i], b = m.polygon[(i + 1) % m.polygon.size()];
      const Vec2 mid = 0.5 * (a + b), out = Vec2((b - a).y(), -(b - a).x()).normalized();  // outward (CCW ring)
      const Vec2 q = mid + 0.3 * out;
      if (f.nav->locate(q) < 0 && !f.nav->invalidReason(q, o).empty()) {
        drifted = q;
        found = true;
      }
    }
    if (found) break;
  }
  ASSERT_TRUE(found);
  EXPECT_EQ(f.nav->plan(drifted, goal, o).status, Status::kInvalidStart) << "off by default (scenario 13)";
  o.start_snap = 0.1;
  EXPECT_EQ(f.nav->plan(drifted, goal, o).status, Status::kInvalidStart) << "0.3 m off is further than 0.1 m";
  o.start_snap = 1.0;
  const auto r = f.nav->plan(drifted, goal, o);
  ASSERT_EQ(r.status, Status::kOk) << r.reason;
  EXPECT_GT(r.start_moved, 0.0);
  EXPECT_LE(r.start_moved, 0.3 + 1.1e-3) << "the nearest point, nudged 1 mm inside";
  EXPECT_NE(r.start_note.find("start moved"), std::string::npos);
  EXPECT_TRUE(f.nav->invalidReason(r.waypoints.front(), o).empty()) << "the path starts in free space";
  EXPECT_LE((r.waypoints.front() - drifted).norm(), 0.3 + 1.1e-3);
}

// An obstacle STM reports on a mapped wall or building is that one seen again: with
// known_tolerance it is dropped, so it cannot close a passage the map knows to be open.
TEST(Navigator, BlockersOnMappedObstaclesAreKnown) {
  Fixture f = loadFile("umass_grc_outdoor.yaml");
  PlanOptions o;
  const auto plain = f.nav->plan(ft(20, 10), ft(270, 100), o);
  ASSERT_EQ(plain.status, Status::kOk) << plain.reason;
  // A disc on the first vertex of every mapped obstacle, and one on the border.
  for (const auto& ob : f.map->obstacles) o.blockers.push_back({ob.polygon.front(), 0.3});
  o.blockers.push_back({f.map->border.front(), 0.3});
  const auto crowded = f.nav->plan(ft(20, 10), ft(270, 100), o);
  o.known_tolerance = 0.3;
  const auto known = f.nav->plan(ft(20, 10), ft(270, 100), o);
  ASSERT_EQ(known.status, Status::kOk) << known.reason;
  ASSERT_EQ(known.waypoints.size(), plain.waypoints.size());
  for (size_t i = 0; i < known.waypoints.size(); ++i) EXPECT_LT((known.waypoints[i] - plain.waypoints[i]).norm(), 1e-9);
  (void)crowded;
  EXPECT_TRUE(f.nav->nearMapped(f.map->obstacles.front().polygon.front(), 0.3));
  EXPECT_TRUE(f.nav->nearMapped(Vec2(-5, -5), 0.3)) << "outside the border";
  // An obstacle in the open is kept whatever the tolerance.
  EXPECT_FALSE(f.nav->nearMapped(ft(5, 60), 0.3)) << "the open concrete west of the GRC";
}
