// Every map shipped in maps/ loads, writes back, and loads again to the same map; every world
// shipped in aura_drv_sim/worlds/ loads with its map.
#include "aura_cartographer/map_file.h"

#include <gtest/gtest.h>

#include "test_util.h"

#include <dirent.h>

#include <algorithm>
#include <set>
#include <sstream>

using namespace aura::ltm;

namespace {

using aura::test::yamlFiles;

void expectSamePolygon(const Polygon& a, const Polygon& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i] - b[i]).norm(), 1e-12) << what << " vertex " << i;
}

void expectSameMap(const MapFile& a, const MapFile& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.frame_id, b.frame_id);
  expectSamePolygon(a.border, b.border, "border");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    EXPECT_DOUBLE_EQ(a.obstacles[i].height, b.obstacles[i].height);
    expectSamePolygon(a.obstacles[i].polygon, b.obstacles[i].polygon, a.obstacles[i].name);
  }
  EXPECT_EQ(a.default_terrain, b.default_terrain);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].name, b.regions[i].name);
    EXPECT_EQ(a.regions[i].type, b.regions[i].type);
    expectSamePolygon(a.regions[i].polygon, b.regions[i].polygon, a.regions[i].name);
  }
  EXPECT_EQ(a.traversability, b.traversability);
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (size_t i = 0; i < a.landmarks.size(); ++i) {
    EXPECT_EQ(a.landmarks[i].name, b.landmarks[i].name);
    EXPECT_EQ(a.landmarks[i].cls, b.landmarks[i].cls);
    EXPECT_LT((a.landmarks[i].position - b.landmarks[i].position).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(a.landmarks[i].height, b.landmarks[i].height);
    EXPECT_NEAR(a.landmarks[i].radius, b.landmarks[i].radius, 1e-12);
    EXPECT_NEAR(a.landmarks[i].min_range, b.landmarks[i].min_range, 1e-12);
    EXPECT_NEAR(a.landmarks[i].max_range, b.landmarks[i].max_range, 1e-12);
    EXPECT_EQ(a.landmarks[i].has_view_heading, b.landmarks[i].has_view_heading);
    EXPECT_NEAR(a.landmarks[i].view_heading_lo, b.landmarks[i].view_heading_lo, 1e-12);
    EXPECT_NEAR(a.landmarks[i].view_heading_hi, b.landmarks[i].view_heading_hi, 1e-12);
    EXPECT_EQ(a.landmarks[i].obstacle, b.landmarks[i].obstacle);
    ASSERT_EQ(a.landmarks[i].segment.size(), b.landmarks[i].segment.size());
    for (size_t k = 0; k < a.landmarks[i].segment.size(); ++k)
      EXPECT_LT((a.landmarks[i].segment[k] - b.landmarks[i].segment[k]).norm(), 1e-12);
  }
  ASSERT_EQ(a.places.size(), b.places.size());
  for (size_t i = 0; i < a.places.size(); ++i) {
    EXPECT_EQ(a.places[i].name, b.places[i].name);
    EXPECT_LT((a.places[i].position - b.places[i].position).norm(), 1e-12);
  }
  EXPECT_EQ(a.robot_given, b.robot_given);
  EXPECT_DOUBLE_EQ(a.robot_radius, b.robot_radius);
  EXPECT_DOUBLE_EQ(a.safety_margin, b.safety_margin);
}

}  // namespace

TEST(MapRoundTrip, EveryShippedMap) {
  const auto files = yamlFiles(std::string(AURA_ROOT) + "/maps");
  ASSERT_GE(files.size(), 3u) << "expected the three maps of the foundation issue";
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const MapFile a = loadMap(f);
    EXPECT_FALSE(a.obstacles.empty());
    std::stringstream written;
    writeMap(a, written);
    const MapFile b = parseMap(written.str(), f + " (written)");
    expectSameMap(a, b);
    // Writing the re-read map gives the same text: the writer is a fixed point.
    std::stringstream again;
    writeMap(b, again);
    const std::string first = written.str(), second = again.str();
    EXPECT_EQ(first.substr(first.find('\n')), second.substr(second.find('\n')));
  }
}

TEST(MapRoundTrip, EveryShippedWorld) {
  const auto files = yamlFiles(std::string(AURA_ROOT) + "/src/aura_drv_sim/worlds");
  ASSERT_GE(files.size(), 3u);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const WorldFile w = loadWorld(f);
    EXPECT_FALSE(w.unmodeled_obstacles.empty()) << "every shipped world has unmodeled obstacles";
    EXPECT_TRUE(w.has_goal);
    EXPECT_TRUE(validateFile(f).empty());
  }
}

TEST(MapRoundTrip, ShippedMapsMatchTheirDescriptions) {
  const std::string root = std::string(AURA_ROOT) + "/maps/";
  const MapFile grc = loadMap(root + "umass_grc_outdoor.yaml");
  const aura::geom::Box b = aura::geom::boundingBox(grc.border);
  EXPECT_NEAR((b.max - b.min).x() / kMetresPerFoot, 320.0, 1e-9);  // Fig. 36: about 320 x 180 ft
  EXPECT_NEAR((b.max - b.min).y() / kMetresPerFoot, 180.0, 1e-9);
  std::set<std::string> types;
  for (const auto& r : grc.regions) types.insert(r.type);
  EXPECT_EQ(types, (std::set<std::string>{"grass", "gravel", "parking"}));
  EXPECT_EQ(std::count_if(grc.regions.begin(), grc.regions.end(), [](const TerrainRegion& r) { return r.type == "grass"; }), 2);
  EXPECT_NE(grc.findPlace("ee_door"), nullptr);

  const MapFile t6 = loadMap(root + "table6_indoor.yaml");
  EXPECT_EQ(t6.border.size(), 28u);  // Fig. 16: 28 border vertices (L4269)
  EXPECT_EQ(t6.obstacles.size(), 7u);  // L4273: 7 obstacles
  const aura::geom::Box tb = aura::geom::boundingBox(t6.border);
  EXPECT_NEAR((tb.max - tb.min).x() / kMetresPerFoot, 400.0, 1e-9);
}
