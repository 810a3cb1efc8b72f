// The meadow builder against the invariants of digest §1.3 and scenarios 1-3 of §9: every
// shipped map in every corner mode, the Table 6 analogue in all nine modes, and 1,000 seeded
// random maps (scattered and structured, random obstacle order, degenerate cases) in rotating
// modes. A failure names the map (or seed), the modes and the broken invariant.
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/meadow_check.h"
#include "aura_cartographer/random_map.h"

#include <gtest/gtest.h>

#include "test_util.h"

#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

using namespace aura;
using namespace aura::ltm;
using geom::Vec2;

namespace {

std::vector<std::string> shippedMaps() { return aura::test::yamlFiles(std::string(AURA_ROOT) + "/maps"); }

std::string describe(const BuildParams& p) {
  return toString(p.corner) + " " + toString(p.split) + "/" + toString(p.victim) +
         (p.multi_terrain ? " multi-terrain" : " single-terrain");
}

void expectValid(const MapFile& map, const BuildParams& p, const std::string& what, MeadowMapData* out = nullptr) {
  MeadowMapData m;
  try {
    m = buildMeadowMap(map, p);
  } catch (const BuildError& e) {
    ADD_FAILURE() << what << " (" << describe(p) << "): " << e.what();
    return;
  }
  const auto problems = checkMeadowMap(map, m);
  for (const std::string& pr : problems) ADD_FAILURE() << what << " (" << describe(p) << "): " << pr;
  EXPECT_GT(m.stats.meadows, 0) << what;
  if (out) *out = std::move(m);
}

MapFile mapOf(const std::string& yaml) { return parseMap(yaml, "fixture.yaml"); }

}  // namespace

TEST(MeadowBuilder, EveryShippedMapInEveryCornerMode) {
  const auto maps = shippedMaps();
  ASSERT_GE(maps.size(), 3u);
  for (const std::string& path : maps) {
    const MapFile map = loadMap(path);
    for (CornerMode c : {CornerMode::kArc, CornerMode::kExtend, CornerMode::kChop})
      for (bool multi : {true, false}) {
        BuildParams p;
        p.corner = c;
        p.multi_terrain = multi;
        expectValid(map, p, path);
      }
  }
}

// Scenario 1: the Table 6 analogue in all nine modes, reported beside the text's 29-38 meadows
// (Table 6, L4293-4310). The text's corners were extended or chopped; extension is used here.
TEST(MeadowBuilder, Table6AnalogueInAllNineModes) {
  const MapFile map = loadMap(std::string(AURA_ROOT) + "/maps/table6_indoor.yaml");
  const int text_meadows[3][3] = {{29, 38, 35}, {37, 37, 38}, {31, 38, 34}};
  std::cout << "Table 6 analogue (extend corners):  mode            meadows (text)  splits  merges\n";
  int most_opposite = 0, fewest = 1 << 30;
  int si = 0;
  for (SplitMode s : {SplitMode::kMost, SplitMode::kLeast, SplitMode::kFirst}) {
    int vi = 0;
    for (VictimMode v : {VictimMode::kOpposite, VictimMode::kLeftmost, VictimMode::kRightmost}) {
      BuildParams p;
      p.corner = CornerMode::kExtend;
      p.multi_terrain = false;
      p.split = s;
      p.victim = v;
      MeadowMapData m;
      expectValid(map, p, "table6_indoor", &m);
      std::cout << "                                    " << std::left << std::setw(16)
                << (toString(s) + "/" + toString(v)) << std::right << std::setw(4) << m.stats.meadows << " ("
                << text_meadows[si][vi] << ")  " << std::setw(6) << m.stats.splits << "  " << std::setw(6)
                << m.stats.merges << "\n";
      // The same order of size as the text's decompositions of its Fig. 18 map.
      EXPECT_GE(m.stats.meadows, 15);
      EXPECT_LE(m.stats.meadows, 60);
      if (s == SplitMode::kMost && v == VictimMode::kOpposite) most_opposite = m.stats.meadows;
      fewest = std::min(fewest, m.stats.meadows);
      ++vi;
    }
    ++si;
  }
  // SHOULD (scenario 1): most/opposite gives the fewest or nearly the fewest meadows.
  EXPECT_LE(most_opposite, fewest + 3);
}

TEST(MeadowBuilder, ThousandRandomMapsHoldEveryInvariant) {
  const SplitMode splits[] = {SplitMode::kMost, SplitMode::kLeast, SplitMode::kFirst};
  const VictimMode victims[] = {VictimMode::kOpposite, VictimMode::kLeftmost, VictimMode::kRightmost};
  const CornerMode corners[] = {CornerMode::kArc, CornerMode::kExtend, CornerMode::kChop};
  int built = 0, meadows = 0, bridges = 0, merged = 0, zones = 0;
  for (uint32_t seed = 0; seed < 1000; ++seed) {
    RandomMapSpec spec;
    spec.kind = seed % 5 == 4 ? RandomMapSpec::Kind::kStructured : RandomMapSpec::Kind::kScatter;
    spec.star_border = seed % 3 == 1;
    spec.obstacles = 2 + static_cast<int>(seed % 29);
    spec.size = 30.0 + (seed % 7) * 20.0;
    spec.terrain_regions = seed % 4 == 2 ? 1 + static_cast<int>(seed % 3) : 0;  // a quarter multi-terrain
    MapFile map = randomMap(seed, spec);
    // Whatever the order of the obstacles: shuffle them.
    std::mt19937 rng(seed);
    std::shuffle(map.obstacles.begin(), map.obstacles.end(), rng);
    BuildParams p;
    p.split = splits[seed % 3];
    p.victim = victims[(seed / 3) % 3];
    p.corner = corners[(seed / 9) % 3];
    MeadowMapData m;
    expectValid(map, p, "random map seed " + std::to_string(seed), &m);
    if (m.stats.meadows > 0) ++built;
    meadows += m.stats.meadows;
    bridges += m.stats.bridges;
    merged += m.stats.merged_into_border;
    zones += static_cast<int>(m.transition_zones.size());
  }
  EXPECT_EQ(built, 1000);
  std::cout << "1000 random maps: " << meadows << " meadows, " << bridges << " obstacle links, " << merged
            << " obstacles merged into the border, " << zones << " transition zones\n";
  EXPECT_GT(zones, 100);  // and multi-terrain maps
  EXPECT_GT(bridges, 1000);  // the maps really exercise attachment
  EXPECT_GT(merged, 100);    // and merging into the border
}

TEST(MeadowBuilder, ObstacleOrderDoesNotChangeTheFreeSpace) {
  for (uint32_t seed = 0; seed < 50; ++seed) {
    RandomMapSpec spec;
    spec.obstacles = 25;
    MapFile map = randomMap(1000 + seed, spec);
    const MeadowMapData a = buildMeadowMap(map);
    std::reverse(map.obstacles.begin(), map.obstacles.end());
    const MeadowMapData b = buildMeadowMap(map);
    EXPECT_NEAR(a.stats.free_area, b.stats.free_area, 1e-6 * a.stats.free_area) << "seed " << seed;
    EXPECT_TRUE(checkMeadowMap(map, b).empty()) << "seed " << seed;
  }
}

// Scenario 2 (Fig. 17c): two 30-degree tips point at each other across a corridor, 3 m apart.
// Extended, each tip grows d / sin(15 deg) = 2.36 m and the passage closes; chopped at
// 2r = 0.91 m it stays open; the arc keeps 3 - 2d = 1.78 m.
TEST(MeadowBuilder, ExtensionClosesAPassageThatChoppingKeepsOpen) {
  const double t = 1.0 / std::tan(15.0 * M_PI / 180.0);  // tip height for a 2 m base
  const double H = 3.0 + 2 * t;
  std::ostringstream y;
  y << "name: tips\nunits: meters\nborder: [[0, 0], [20, 0], [20, " << H << "], [0, " << H << "]]\n"
    << "obstacles:\n"
    << "  - {name: lower, height: 1, polygon: [[9, 0], [11, 0], [10, " << t << "]]}\n"
    << "  - {name: upper, height: 1, polygon: [[11, " << H << "], [9, " << H << "], [10, " << H - t << "]]}\n";
  const MapFile map = mapOf(y.str());
  BuildParams p;
  p.multi_terrain = false;
  p.corner = CornerMode::kExtend;
  EXPECT_EQ(buildMeadowMap(map, p).stats.components, 2) << "extension closes the passage";
  p.corner = CornerMode::kChop;
  MeadowMapData chop = buildMeadowMap(map, p);
  EXPECT_EQ(chop.stats.components, 1) << "chopping keeps it open";
  EXPECT_TRUE(checkMeadowMap(map, chop).empty());
  p.corner = CornerMode::kArc;
  EXPECT_EQ(buildMeadowMap(map, p).stats.components, 1);
  // Arc loses the least free space, extension the most.
  p.corner = CornerMode::kArc;
  const double arc = buildMeadowMap(map, p).stats.free_area;
  EXPECT_GT(arc, chop.stats.free_area);
}

// Scenario 3: an obstacle closer to a wall than 2d merges into the border; farther, it is tied
// to it by a link.
TEST(MeadowBuilder, ObstaclesNearTheWallMergeIntoTheBorder) {
  const double d = kDefaultRobotRadiusM + kDefaultSafetyMarginM;
  for (double gap : {1.5 * d, 2.5 * d}) {
    std::ostringstream y;
    y << "name: near\nunits: meters\nborder: [[0, 0], [20, 0], [20, 10], [0, 10]]\n"
      << "obstacles:\n  - {name: box, height: 1, polygon: [[" << gap << ", 4], [" << gap + 2 << ", 4], [" << gap + 2
      << ", 6], [" << gap << ", 6]]}\n";
    const MapFile map = mapOf(y.str());
    const MeadowMapData m = buildMeadowMap(map);
    EXPECT_TRUE(checkMeadowMap(map, m).empty());
    if (gap < 2 * d) {
      EXPECT_EQ(m.stats.merged_into_border, 1);
      EXPECT_EQ(m.stats.bridges, 0);
    } else {
      EXPECT_EQ(m.stats.merged_into_border, 0);
      EXPECT_EQ(m.stats.bridges, 1);
      int bridge_edges = 0;
      for (const BuiltMeadow& md : m.meadows)
        for (const BuiltEdge& e : md.edges) bridge_edges += e.kind == "bridge";
      EXPECT_EQ(bridge_edges % 2, 0) << "a link's two coincident copies";
    }
  }
}

TEST(MeadowBuilder, EveryGrownVertexPointsToItsOriginal) {
  const MapFile map = loadMap(std::string(AURA_ROOT) + "/maps/umass_grc_outdoor.yaml");
  for (CornerMode c : {CornerMode::kArc, CornerMode::kExtend, CornerMode::kChop}) {
    BuildParams p;
    p.corner = c;
    const MeadowMapData m = buildMeadowMap(map, p);
    const double d = m.robot_radius + m.safety_margin;
    size_t near = 0, all = 0;
    for (const BuiltMeadow& md : m.meadows)
      for (size_t i = 0; i < md.polygon.size(); ++i) {
        const Vec2& o = m.originals[static_cast<size_t>(md.original_vertex[i])].position;
        const double dist = (md.polygon[i] - o).norm();
        ++all;
        // Offset vertices lie d (arc, chop: at most the chop's reach) from their original;
        // intersection points of two grown shapes point to the nearest original.
        if (dist <= (c == CornerMode::kExtend ? 4.0 : 2 * d)) ++near;
        EXPECT_GE(dist, d - 1e-6) << "a C-space vertex is d or more from every original vertex";
      }
    EXPECT_GE(near, all * 9 / 10) << toString(c);
  }
}

TEST(MeadowBuilder, AMapWithNoFreeSpaceIsRefusedWithItsReason) {
  const MapFile map = mapOf("name: tight\nunits: meters\nborder: [[0, 0], [1, 0], [1, 1], [0, 1]]\n");
  try {
    buildMeadowMap(map);
    FAIL() << "a 1 m room has no room for a 0.9 m robot";
  } catch (const BuildError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fixture.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("no free space"), std::string::npos) << what;
  }
}
