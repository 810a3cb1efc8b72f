// One test per rule of the map and world files (interfaces.md sections 1-2): a file that breaks
// it is refused whole, with a message naming the file, the entry and the rule.
#include "aura_cartographer/map_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace aura::ltm;

namespace {

const char* kFile = "maps/test_case.yaml";

// A small valid map; each test breaks one thing in it.
std::string base(const std::string& extra = "", const std::string& obstacles =
                     "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n",
                 const std::string& border = "[[0, 0], [100, 0], [100, 50], [0, 50]]") {
  return "name: test\nunits: feet\nborder: " + border + "\nobstacles:\n" + obstacles +
         "terrain:\n  default: concrete\n  regions:\n"
         "    - {name: lawn, type: grass, polygon: [[50, 10], [70, 10], [70, 30], [50, 30]]}\n" +
         extra;
}

// Expect `text` to be refused with a problem that contains every one of `parts` (and the file).
void expectRefused(const std::string& text, const std::vector<std::string>& parts) {
  try {
    parseMap(text, kFile);
    ADD_FAILURE() << "accepted a map that should be refused for: " << parts.front() << "\n" << text;
  } catch (const MapError& e) {
    bool found = false;
    for (const std::string& p : e.problems()) {
      EXPECT_EQ(p.rfind(kFile, 0), 0u) << "problem does not start with the file name: " << p;
      bool all = true;
      for (const std::string& part : parts) all = all && p.find(part) != std::string::npos;
      found = found || all;
    }
    EXPECT_TRUE(found) << "no problem mentions all of {" << parts.front() << ", ...}; got:\n" << e.what();
  }
}

MapFile expectAccepted(const std::string& text) {
  try {
    return parseMap(text, kFile);
  } catch (const MapError& e) {
    ADD_FAILURE() << "refused a valid map:\n" << e.what();
    return MapFile();
  }
}

}  // namespace

TEST(MapRules, BaseMapIsValid) {
  const MapFile m = expectAccepted(base());
  EXPECT_EQ(m.obstacles.size(), 1u);
  EXPECT_EQ(m.regions.size(), 1u);
  EXPECT_EQ(m.name, "test");
}

TEST(MapRules, YamlSyntaxError) { expectRefused("units: feet\nborder: [[0, 0], [1, 0]\n", {"YAML syntax error"}); }
TEST(MapRules, TopLevelMustBeMapping) { expectRefused("- 1\n- 2\n", {"must be a YAML mapping"}); }
TEST(MapRules, MissingUnits) {
  expectRefused("border: [[0, 0], [10, 0], [10, 10]]\n", {"units", "missing required key 'units'"});
}
TEST(MapRules, MissingBorder) { expectRefused("units: feet\n", {"border", "missing required key 'border'"}); }
TEST(MapRules, MissingObstacleKey) {
  expectRefused(base("", "  - {name: box, polygon: [[10, 10], [20, 10], [20, 20]]}\n"),
                {"obstacles[0] 'box'.height", "missing required key 'height'"});
}
TEST(MapRules, UnknownKey) {
  expectRefused(base("obstacle: []\n"), {"obstacle", "unknown key"});
  expectRefused(base("", "  - {name: box, height: 3, colour: red, polygon: [[10, 10], [20, 10], [20, 20]]}\n"),
                {"obstacles[0] 'box'.colour", "unknown key"});
}
TEST(MapRules, DuplicateKey) { expectRefused(base("units: meters\n"), {"units", "key appears twice"}); }
TEST(MapRules, WrongUnits) { expectRefused(base().replace(base().find("feet"), 4, "inches"), {"units", "'feet' or 'meters'"}); }
TEST(MapRules, NaNCoordinate) {
  expectRefused(base("", "  - {name: box, height: 3, polygon: [[10, .nan], [20, 10], [20, 20]]}\n"),
                {"obstacles[0] 'box'.polygon[0][1]", "finite"});
}
TEST(MapRules, InfiniteValue) {
  expectRefused(base("", "  - {name: box, height: .inf, polygon: [[10, 10], [20, 10], [20, 20]]}\n"),
                {"obstacles[0] 'box'.height", "finite"});
}
TEST(MapRules, NotANumber) {
  expectRefused(base("", "  - {name: box, height: tall, polygon: [[10, 10], [20, 10], [20, 20]]}\n"),
                {"obstacles[0] 'box'.height", "must be a number, not 'tall'"});
}
TEST(MapRules, PointNeedsTwoNumbers) {
  expectRefused(base("", "  - {name: box, height: 3, polygon: [[10, 10, 0], [20, 10], [20, 20]]}\n"),
                {"obstacles[0] 'box'.polygon[0]", "two numbers"});
}
TEST(MapRules, PolygonTooFewVertices) {
  expectRefused(base("", "  - {name: box, height: 3, polygon: [[10, 10], [20, 10]]}\n"), {"'box'.polygon", "at least 3"});
}
TEST(MapRules, DegeneratePolygonZeroArea) {
  expectRefused(base("", "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [30, 10]]}\n"),
                {"'box'.polygon", "degenerate"});
}
TEST(MapRules, DegeneratePolygonRepeatedVertex) {
  expectRefused(base("", "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [20, 10], [20, 20]]}\n"),
                {"'box'.polygon", "same point"});
}
TEST(MapRules, BorderNotSimple) {
  expectRefused(base("", "", "[[0, 0], [100, 50], [100, 0], [0, 50]]"), {"border", "not simple"});
}
TEST(MapRules, ObstacleNotSimple) {
  expectRefused(base("", "  - {name: bowtie, height: 3, polygon: [[10, 10], [20, 20], [20, 10], [10, 20]]}\n"),
                {"obstacles[0] 'bowtie'.polygon", "not simple", "edge"});
}
TEST(MapRules, ObstacleOutsideBorder) {
  expectRefused(base("", "  - {name: far, height: 3, polygon: [[110, 10], [120, 10], [120, 20]]}\n"),
                {"obstacles 'far'", "not fully inside the border"});
  expectRefused(base("", "  - {name: straddle, height: 3, polygon: [[90, 10], [120, 10], [120, 20]]}\n"),
                {"obstacles 'straddle'", "not fully inside the border"});
}
TEST(MapRules, ObstaclesOverlap) {
  expectRefused(base("", "  - {name: a, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
                         "  - {name: b, height: 3, polygon: [[15, 15], [25, 15], [25, 25], [15, 25]]}\n"),
                {"obstacles 'b'", "overlaps obstacle 'a'"});
  // One inside the other overlaps too.
  expectRefused(base("", "  - {name: a, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
                         "  - {name: b, height: 3, polygon: [[12, 12], [14, 12], [14, 14], [12, 14]]}\n"),
                {"obstacles 'b'", "overlaps obstacle 'a'"});
}
TEST(MapRules, TouchingObstaclesAndBorderAreAllowed) {
  const MapFile m = expectAccepted(base(
      "", "  - {name: a, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
          "  - {name: b, height: 3, polygon: [[20, 10], [30, 10], [30, 20], [20, 20]]}\n"
          "  - {name: wall, height: 3, polygon: [[0, 40], [40, 40], [40, 50], [0, 50]]}\n"));
  EXPECT_EQ(m.obstacles.size(), 3u);
}
TEST(MapRules, TerrainRegionsOverlap) {
  expectRefused(base("", "", "[[0, 0], [100, 0], [100, 50], [0, 50]]")
                    .append("    - {name: lawn_2, type: grass, polygon: [[60, 20], [80, 20], [80, 40], [60, 40]]}\n"),
                {"terrain.regions 'lawn_2'", "overlaps region 'lawn'"});
}
TEST(MapRules, TerrainRegionOutsideBorder) {
  expectRefused(base().append("    - {name: out, type: gravel, polygon: [[90, 40], [110, 40], [110, 60], [90, 60]]}\n"),
                {"terrain.regions 'out'", "not fully inside the border"});
}
TEST(MapRules, UnknownTerrainType) {
  expectRefused(base().append("    - {name: pond, type: water, polygon: [[80, 40], [90, 40], [90, 45]]}\n"),
                {"terrain.regions[1] 'pond'.type", "unknown terrain type 'water'"});
  std::string b = base();
  b.replace(b.find("default: concrete"), 17, "default: lava");
  expectRefused(b, {"terrain.default", "unknown terrain type 'lava'"});
}
TEST(MapRules, NewTerrainTypeDeclaredInTraversability) {
  const MapFile m = expectAccepted(
      base("traversability: {sand: 2.0}\n")
          .insert(base().find("terrain:\n  default") + std::string("terrain:\n  default: concrete\n  regions:\n").size(),
                  "    - {name: pit, type: sand, polygon: [[80, 40], [90, 40], [90, 45]]}\n"));
  EXPECT_DOUBLE_EQ(m.traversability.at("sand"), 2.0);
  EXPECT_DOUBLE_EQ(m.traversability.at("grass"), 1.5);  // defaults kept (L1890)
  EXPECT_EQ(m.terrainAt(aura::geom::Vec2(85 * kMetresPerFoot, 41 * kMetresPerFoot)), "sand");
}
TEST(MapRules, TraversabilityMustBePositive) {
  expectRefused(base("traversability: {grass: 0}\n"), {"traversability.grass", "greater than 0"});
  expectRefused(base("traversability: {grass: -1.5}\n"), {"traversability.grass", "greater than 0"});
}
TEST(MapRules, ObstacleHeightMustBePositive) {
  expectRefused(base("", "  - {name: flat, height: 0, polygon: [[10, 10], [20, 10], [20, 20]]}\n"),
                {"'flat'.height", "greater than 0"});
}
TEST(MapRules, LandmarkOutsideBorder) {
  expectRefused(base("landmarks:\n  - {name: L1, class: lamppost, position: [200, 10]}\n"),
                {"landmarks 'L1'", "outside the border"});
}
TEST(MapRules, LandmarkClassesAndTheirKeys) {
  const MapFile m = expectAccepted(base(
      "landmarks:\n"
      "  - {name: L1, class: lamppost, position: [30, 40], height: 12, radius: 0.5, min_range: 5, max_range: 80,"
      " view_heading_deg: [-45, 45]}\n"
      "  - {name: C1, class: building_corner, position: [20, 10]}\n"
      "  - {name: E1, class: path_edge, segment: [[50, 30], [70, 30]]}\n"
      "  - {name: H1, class: fire_hydrant, position: [40, 5], height: 2.5}\n"));
  ASSERT_EQ(m.landmarks.size(), 4u);
  const Landmark& l = m.landmarks[0];
  EXPECT_EQ(l.uncertaintyClass(), 1);
  EXPECT_NEAR(l.radius, 0.5 * 0.3048, 1e-12);
  EXPECT_NEAR(l.min_range, 5 * 0.3048, 1e-12);
  EXPECT_NEAR(l.max_range, 80 * 0.3048, 1e-12);
  EXPECT_TRUE(l.has_view_heading);
  EXPECT_NEAR(l.view_heading_lo, -M_PI / 4, 1e-12);
  EXPECT_NEAR(l.view_heading_hi, M_PI / 4, 1e-12);
  // A corner takes its obstacle and, without a height of its own, the obstacle's height.
  EXPECT_EQ(m.landmarks[1].uncertaintyClass(), 2);
  EXPECT_EQ(m.landmarks[1].obstacle, "box");
  EXPECT_NEAR(m.landmarks[1].height, 3 * 0.3048, 1e-12);
  // A path edge is its segment; its position is the midpoint.
  EXPECT_EQ(m.landmarks[2].uncertaintyClass(), 3);
  ASSERT_EQ(m.landmarks[2].segment.size(), 2u);
  EXPECT_NEAR(m.landmarks[2].segment[1].x(), 70 * 0.3048, 1e-12);
  EXPECT_NEAR(m.landmarks[2].position.x(), 60 * 0.3048, 1e-12);
  EXPECT_EQ(m.landmarks[3].uncertaintyClass(), 0) << "other classes stay valid, unrecognized";
}
TEST(MapRules, LandmarkRules) {
  auto lm = [](const std::string& entry) { return base("landmarks:\n  - " + entry + "\n"); };
  expectRefused(lm("{name: C1, class: building_corner, position: [15, 10]}"),
                {"landmarks 'C1'", "must stand on a vertex of an obstacle"});
  expectRefused(lm("{name: E1, class: path_edge, position: [15, 10]}"), {"landmarks[0] 'E1'", "segment"});
  expectRefused(lm("{name: E1, class: path_edge, segment: [[50, 30]]}"), {"'E1'.segment", "two points"});
  expectRefused(lm("{name: E1, class: path_edge, segment: [[50, 30], [50, 30]]}"), {"'E1'.segment", "same point"});
  expectRefused(lm("{name: E1, class: path_edge, segment: [[50, 30], [150, 30]]}"), {"landmarks 'E1'", "outside the border"});
  expectRefused(lm("{name: L1, class: lamppost, segment: [[50, 30], [60, 30]], position: [30, 40]}"),
                {"'L1'.segment", "only a path_edge"});
  expectRefused(lm("{name: L1, class: lamppost}"), {"'L1'.position", "missing required key"});
  expectRefused(lm("{name: L1, class: lamppost, position: [30, 40], radius: -1}"), {"'L1'.radius", "greater than 0"});
  expectRefused(lm("{name: L1, class: lamppost, position: [30, 40], min_range: 50, max_range: 20}"),
                {"'L1'.min_range", "less than max_range"});
  expectRefused(lm("{name: L1, class: lamppost, position: [30, 40], view_heading_deg: [10]}"),
                {"'L1'.view_heading_deg", "[lo, hi]"});
  expectRefused(lm("{name: L1, class: lamppost, position: [30, 40], view_heading_deg: [10, .nan]}"),
                {"'L1'.view_heading_deg[1]", "finite"});
  expectRefused(lm("{name: L1, class: lamppost, position: [30, 40], colour: grey}"), {"'L1'.colour", "unknown key"});
}
TEST(MapRules, PlaceInsideObstacleOrOutsideBorder) {
  expectRefused(base("places:\n  - {name: in_box, position: [15, 15]}\n"), {"places 'in_box'", "inside obstacle 'box'"});
  expectRefused(base("places:\n  - {name: away, position: [-5, 15]}\n"), {"places 'away'", "not inside the border"});
}
TEST(MapRules, DuplicateNames) {
  expectRefused(base("", "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
                         "  - {name: box, height: 3, polygon: [[30, 10], [40, 10], [40, 20], [30, 20]]}\n"),
                {"obstacles 'box'", "name is used twice"});
}
TEST(MapRules, RobotRadiusAndMargin) {
  expectRefused(base("robot: {radius: -1.5, margin: 0.5}\n"), {"robot.radius", "greater than 0"});
  expectRefused(base("robot: {radius: 1.5, margin: -0.5}\n"), {"robot.margin", "must not be negative"});
  expectRefused(base("robot: {radius: 1.5}\n"), {"robot.margin", "missing required key"});
}
TEST(MapRules, ImplausiblyLargeCoordinates) {
  expectRefused(base("", "", "[[0, 0], [1e9, 0], [1e9, 50], [0, 50]]"), {"border", "implausibly far", "units"});
}
TEST(MapRules, WrongTypes) {
  expectRefused(base("landmarks: {name: L1}\n"), {"landmarks", "must be a list"});
  expectRefused(base("", "  - just a string\n"), {"obstacles[0]", "must be a mapping"});
  expectRefused(base("places:\n  - {name: [a, b], position: [5, 5]}\n"), {"places[0].name", "non-empty text"});
}

TEST(MapRules, EveryProblemIsReportedNothingHalfLoaded) {
  const std::string text = base("places:\n  - {name: in_box, position: [15, 15]}\n",
                                "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
                                "  - {name: bad, height: -1, polygon: [[30, 10], [40, 10], [40, 20]]}\n"
                                "  - {name: far, height: 3, polygon: [[300, 10], [400, 10], [400, 20]]}\n");
  try {
    parseMap(text, kFile);
    FAIL() << "accepted";
  } catch (const MapError& e) {
    EXPECT_EQ(e.problems().size(), 3u) << e.what();
    EXPECT_EQ(e.file(), kFile);
  }
}

TEST(MapRules, LineNumbersPointAtTheEntry) {
  try {
    parseMap(base("", "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
                      "  - {name: far, height: 3, polygon: [[300, 10], [400, 10], [400, 20]]}\n"),
             kFile);
    FAIL() << "accepted";
  } catch (const MapError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].rfind(std::string(kFile) + ":6: ", 0), 0u) << e.problems()[0];
  }
}

TEST(MapLoad, FeetBecomeMetresOnceAndRingsTurnCounterClockwise) {
  const MapFile m = expectAccepted(base("robot: {radius: 1.5, margin: 0.5}\nplaces:\n  - {name: p, position: [40, 40]}\n",
                                        "  - {name: box, height: 10, polygon: [[10, 20], [20, 20], [20, 10], [10, 10]]}\n"));
  EXPECT_EQ(m.file_units, "feet");
  EXPECT_NEAR(m.border[2].x(), 100 * 0.3048, 1e-12);
  EXPECT_NEAR(m.obstacles[0].height, 3.048, 1e-12);
  EXPECT_NEAR(m.robot_radius, 0.4572, 1e-12);
  EXPECT_NEAR(m.safety_margin, 0.1524, 1e-12);
  EXPECT_NEAR(m.places[0].position.y(), 40 * 0.3048, 1e-12);
  EXPECT_TRUE(aura::geom::isCounterClockwise(m.obstacles[0].polygon));
  EXPECT_EQ(m.terrainAt(aura::geom::Vec2(60 * 0.3048, 20 * 0.3048)), "grass");
  EXPECT_EQ(m.terrainAt(aura::geom::Vec2(5 * 0.3048, 5 * 0.3048)), "concrete");
}

TEST(MapLoad, ClosedRingIsAccepted) {
  const MapFile m = expectAccepted(base("", "", "[[0, 0], [100, 0], [100, 50], [0, 50], [0, 0]]"));
  EXPECT_EQ(m.border.size(), 4u);
}

TEST(MapLoad, MissingFileIsAClearError) {
  try {
    loadMap("/nonexistent/dir/map.yaml");
    FAIL();
  } catch (const MapError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/map.yaml: cannot open"), std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------------
// World files

class WorldRules : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/aura_world_test_XXXXXX";
    dir_ = mkdtemp(tmpl);
    write("map.yaml", base("robot: {radius: 1.5, margin: 0.5}\n"));
  }
  void TearDown() override { (void)std::system(("rm -rf " + dir_).c_str()); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  std::string world(const std::string& body) { return write("world.yaml", body); }
  void expectRefused(const std::string& body, const std::vector<std::string>& parts) {
    const std::string path = world(body);
    try {
      loadWorld(path);
      ADD_FAILURE() << "accepted a world that should be refused for: " << parts.front();
    } catch (const MapError& e) {
      bool found = false;
      for (const std::string& p : e.problems()) {
        bool all = true;
        for (const std::string& part : parts) all = all && p.find(part) != std::string::npos;
        found = found || all;
      }
      EXPECT_TRUE(found) << "no problem mentions all of {" << parts.front() << ", ...}; got:\n" << e.what();
    }
  }
  std::string dir_;
};

TEST_F(WorldRules, ValidWorldLoadsWithItsMap) {
  const std::string path = world(
      "map: map.yaml\nrobot_start: {x: 5, y: 5, yaw_deg: 90}\ngoal: {x: 90, y: 40}\n"
      "unmodeled_obstacles:\n  - {shape: circle, center: [40, 40], radius: 1, height: 3}\n"
      "  - {name: crate, shape: polygon, polygon: [[30, 30], [32, 30], [32, 32]]}\n"
      "moving_obstacles:\n  - {shape: circle, radius: 1, waypoints: [[80, 5], [80, 45]], speed: 2, loop: false, yield_distance: 1}\n");
  const WorldFile w = loadWorld(path);
  EXPECT_EQ(w.map.obstacles.size(), 1u);
  EXPECT_NEAR(w.robot_start.x, 5 * 0.3048, 1e-12);
  EXPECT_NEAR(w.robot_start.yaw, M_PI / 2, 1e-12);
  EXPECT_TRUE(w.has_goal);
  ASSERT_EQ(w.unmodeled_obstacles.size(), 2u);
  EXPECT_EQ(w.unmodeled_obstacles[0].name, "unmodeled_0");
  EXPECT_NEAR(w.unmodeled_obstacles[0].radius, 0.3048, 1e-12);
  EXPECT_EQ(w.unmodeled_obstacles[1].name, "crate");
  ASSERT_EQ(w.moving_obstacles.size(), 1u);
  EXPECT_NEAR(w.moving_obstacles[0].speed, 2 * 0.3048, 1e-12);
  EXPECT_FALSE(w.moving_obstacles[0].loop);
  EXPECT_NEAR(w.moving_obstacles[0].yield_distance, 0.3048, 1e-12);
}
TEST_F(WorldRules, WorldUnitsMayDifferFromTheMap) {
  const WorldFile w = loadWorld(world("map: map.yaml\nunits: meters\nrobot_start: {x: 2, y: 2}\n"));
  EXPECT_NEAR(w.robot_start.x, 2.0, 1e-12);
}
TEST_F(WorldRules, TheServedMapIsTheWorldsOwn) {
  const std::string w = world("map: map.yaml\nrobot_start: {x: 5, y: 5}\n");
  const std::string own = dir_ + "/map.yaml";
  EXPECT_EQ(mapServedFor("", w), own) << "no map given: the world's own";
  EXPECT_EQ(mapServedFor(dir_ + "/./map.yaml", w), dir_ + "/./map.yaml") << "the same file by another spelling";
  EXPECT_EQ(mapServedFor(own, ""), own) << "no world: the map as given";
  const std::string other = write("other.yaml", base(""));
  try {
    mapServedFor(other, w);
    ADD_FAILURE() << "served a map the world is not built on";
  } catch (const MapError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("other.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(own), std::string::npos) << what;
  }
  EXPECT_THROW(mapServedFor("", ""), MapError);
  EXPECT_THROW(mapServedFor("", dir_ + "/no_world.yaml"), MapError);
}
TEST_F(WorldRules, MapNotFound) { expectRefused("map: nowhere.yaml\nrobot_start: {x: 5, y: 5}\n", {"map", "map file not found", "nowhere.yaml"}); }
TEST_F(WorldRules, BadMapIsReportedWithTheMapsName) {
  write("bad_map.yaml", "units: feet\nborder: [[0, 0], [1, 1], [1, 0], [0, 1]]\n");
  expectRefused("map: bad_map.yaml\nrobot_start: {x: 5, y: 5}\n", {"bad_map.yaml", "border", "not simple"});
}
TEST_F(WorldRules, BorderIsAWallOrOpen) {
  EXPECT_TRUE(loadWorld(world("map: map.yaml\nrobot_start: {x: 5, y: 5}\n")).border_walls);
  EXPECT_FALSE(loadWorld(world("map: map.yaml\nborder: open\nrobot_start: {x: 5, y: 5}\n")).border_walls);
  expectRefused("map: map.yaml\nborder: fence\nrobot_start: {x: 5, y: 5}\n", {"border", "'wall' or 'open'", "fence"});
}
TEST_F(WorldRules, MissingRobotStart) { expectRefused("map: map.yaml\n", {"robot_start", "missing required key"}); }
TEST_F(WorldRules, StartInsideObstacle) {
  expectRefused("map: map.yaml\nrobot_start: {x: 15, y: 15}\n", {"robot_start", "inside obstacle 'box'"});
}
TEST_F(WorldRules, StartOutsideBorder) {
  expectRefused("map: map.yaml\nrobot_start: {x: 150, y: 15}\n", {"robot_start", "outside the map's border"});
}
TEST_F(WorldRules, StartRobotDiskOverlapsObstacle) {
  expectRefused("map: map.yaml\nrobot_start: {x: 9, y: 15}\n", {"robot_start", "overlaps obstacle 'box'"});
  expectRefused("map: map.yaml\nrobot_start: {x: 1, y: 15}\n", {"robot_start", "overlaps the border"});
}
TEST_F(WorldRules, StartInsideUnmodeledObstacle) {
  expectRefused("map: map.yaml\nrobot_start: {x: 40, y: 40}\nunmodeled_obstacles:\n  - {shape: circle, center: [40, 40], radius: 1}\n",
                {"robot_start", "inside unmodeled obstacle 'unmodeled_0'"});
}
TEST_F(WorldRules, GoalInsideObstacle) {
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\ngoal: {x: 12, y: 12}\n", {"goal", "inside obstacle 'box'"});
}
TEST_F(WorldRules, UnmodeledObstacleOutsideBorder) {
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nunmodeled_obstacles:\n  - {name: c, shape: circle, center: [99.5, 25], radius: 1}\n",
                {"unmodeled_obstacles 'c'", "not fully inside"});
}
TEST_F(WorldRules, UnmodeledShapeRules) {
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nunmodeled_obstacles:\n  - {shape: blob, center: [40, 25], radius: 1}\n",
                {"unmodeled_obstacles[0].shape", "'circle' or 'polygon'"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nunmodeled_obstacles:\n  - {shape: circle, center: [40, 25], radius: 0}\n",
                {"unmodeled_obstacles[0].radius", "greater than 0"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nunmodeled_obstacles:\n  - {shape: circle, radius: 1}\n",
                {"unmodeled_obstacles[0].center", "missing required key"});
}
TEST_F(WorldRules, MovingObstacleRules) {
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [], speed: 1}\n",
                {"moving_obstacles[0].waypoints", "non-empty list"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [[40, 40]], speed: 0}\n",
                {"moving_obstacles[0].speed", "greater than 0"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [[40, 40], [140, 40]], speed: 1}\n",
                {"moving_obstacles 'moving_0'", "waypoint 1 is outside"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [[40, 40]], speed: 1, loop: maybe}\n",
                {"moving_obstacles[0].loop", "true or false"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [[40, 40]], speed: 1, start_time: -2}\n",
                {"moving_obstacles[0].start_time"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [[40, 40]], speed: 1, stop_at_end: 3}\n",
                {"moving_obstacles[0].stop_at_end", "true or false"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nmoving_obstacles:\n  - {radius: 1, waypoints: [[40, 40]], speed: 1, yield_distance: -1}\n",
                {"moving_obstacles[0].yield_distance"});
}
TEST_F(WorldRules, LandmarkOffsetsMoveTheLandmarkAndItsPost) {
  write("map.yaml", base("robot: {radius: 1.5, margin: 0.5}\n"
                         "landmarks:\n  - {name: L1, class: lamppost, position: [30, 40], height: 12}\n"
                         "  - {name: C1, class: building_corner, position: [20, 10]}\n",
                         "  - {name: box, height: 3, polygon: [[10, 10], [20, 10], [20, 20], [10, 20]]}\n"
                         "  - {name: post, height: 12, polygon: [[29.5, 39.5], [30.5, 39.5], [30.5, 40.5], [29.5, 40.5]]}\n"));
  const WorldFile w = loadWorld(world("map: map.yaml\nrobot_start: {x: 5, y: 5}\nlandmark_offsets: {L1: [4, -2]}\n"
                                      "camera_covered: [[10, 70]]\n"));
  EXPECT_NEAR(w.map.landmarks[0].position.x(), 34 * 0.3048, 1e-12);
  EXPECT_NEAR(w.map.landmarks[0].position.y(), 38 * 0.3048, 1e-12);
  EXPECT_NEAR(w.map.obstacles[1].polygon[0].x(), 33.5 * 0.3048, 1e-12) << "the lamppost's post moves with it";
  EXPECT_NEAR(w.map.obstacles[0].polygon[0].x(), 10 * 0.3048, 1e-12) << "other obstacles stay";
  ASSERT_EQ(w.camera_covered.size(), 1u);
  EXPECT_DOUBLE_EQ(w.camera_covered[0].second, 70.0);
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nlandmark_offsets: {L9: [1, 1]}\n",
                {"landmark_offsets.L9", "no landmark named 'L9'"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nlandmark_offsets: {C1: [1, 1]}\n",
                {"landmark_offsets.C1", "cannot be offset on its own"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nlandmark_offsets: {L1: [1]}\n",
                {"landmark_offsets.L1", "two numbers"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\nlandmark_offsets: {L1: [100, 0]}\n",
                {"landmark_offsets.L1", "outside the border"});
  expectRefused("map: map.yaml\nrobot_start: {x: 5, y: 5}\ncamera_covered: [[10, 5]]\n",
                {"camera_covered[0]", "later than t0"});
}
