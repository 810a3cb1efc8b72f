// Long-term memory on disk: the map file (interfaces.md section 1) and the world file that the
// simulator reads (section 2). One definition of validity for the whole project: every node,
// tool and test loads maps through this library (Python through `aura_map_tool`).
//
// Loading converts every length to metres and every angle to radians, once. A file that breaks
// any rule is refused whole: MapError carries every problem found, each naming the file, the
// line, the entry and the rule.
#pragma once

#include "aura_cartographer/geometry.h"

#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace aura {
namespace ltm {

using geom::Polygon;
using geom::Vec2;

constexpr double kMetresPerFoot = 0.3048;
// The DRV is about 3.0 ft across (L4359): radius 1.5 ft. The margin default is half a foot; the
// text's path-planning runs used 1 ft and 10 ft (Fig. 26), set per map or per request.
constexpr double kDefaultRobotRadiusM = 1.5 * kMetresPerFoot;
constexpr double kDefaultSafetyMarginM = 0.5 * kMetresPerFoot;

struct Obstacle {
  std::string name;
  Polygon polygon;  // m, counter-clockwise
  double height;    // m
};

struct TerrainRegion {
  std::string name;
  std::string type;
  Polygon polygon;  // m, counter-clockwise
};

struct Landmark {
  std::string name;
  std::string cls;  // the file's `class`
  Vec2 position;    // m
  double height;    // m, 0 when not given
};

struct Place {
  std::string name;
  Vec2 position;  // m
};

struct MapFile {
  std::string source_file;   // path it was loaded from
  std::string name;
  std::string file_units;    // units the file was written in: feet | meters
  std::string frame_id = "map";
  Polygon border;            // m, counter-clockwise
  std::vector<Obstacle> obstacles;
  std::string default_terrain = "concrete";
  std::vector<TerrainRegion> regions;
  std::map<std::string, double> traversability;  // defaults (L1890) merged with the file's
  std::vector<Landmark> landmarks;
  std::vector<Place> places;
  double robot_radius = kDefaultRobotRadiusM;     // m
  double safety_margin = kDefaultSafetyMarginM;  // m
  bool robot_given = false;  // true when the file had a `robot` entry

  // Terrain type at a point: the region containing it, else the default.
  const std::string& terrainAt(const Vec2& p) const;
  const Place* findPlace(const std::string& place_name) const;
};

struct Pose2 {
  double x = 0.0, y = 0.0;  // m
  double yaw = 0.0;         // rad, counter-clockwise from the map's x axis
};

struct UnmodeledObstacle {
  enum class Shape { kCircle, kPolygon };
  std::string name;  // from the file, or "unmodeled_<i>"
  Shape shape = Shape::kCircle;
  Vec2 center = Vec2::Zero();  // m (circle)
  double radius = 0.0;         // m (circle)
  Polygon polygon;             // m, counter-clockwise (polygon)
  double height = 0.0;         // m
};

struct MovingObstacle {
  std::string name;  // from the file, or "moving_<i>"
  double radius = 0.0;
  std::vector<Vec2> waypoints;  // m
  double speed = 0.0;           // m/s
  bool loop = true;             // true: round the waypoints; false: back and forth
  double height = 0.0;  // m
  double start_time = 0.0;      // s of simulated time it stands at its first waypoint (a door that opens later)
  bool stop_at_end = false;     // stays at its last waypoint once there (a leader who stops)
  // m: > 0, it waits while a step would bring it closer than this to the robot's body (a
  // pedestrian who stops for the robot); 0, it walks on whatever is in its way.
  double yield_distance = 0.0;
};

struct WorldFile {
  std::string source_file;
  std::string map_path;  // resolved path of the map file
  std::string file_units;
  MapFile map;
  Pose2 robot_start;
  bool has_goal = false;
  Vec2 goal = Vec2::Zero();
  std::vector<UnmodeledObstacle> unmodeled_obstacles;
  std::vector<MovingObstacle> moving_obstacles;
  // `border: wall` (default): the simulator raises the map's border as a wall (indoors).
  // `border: open`: the border is only the limit of the mapped area, as outdoors, where it is
  // "the limiting paths, or an imaginary polygon around the traversable area" (L1410).
  bool border_walls = true;
};

class MapError : public std::runtime_error {
 public:
  MapError(const std::string& file, std::vector<std::string> problems);
  const std::string& file() const { return file_; }
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::string file_;
  std::vector<std::string> problems_;
};

// Load a map file. Throws MapError naming every problem.
MapFile loadMap(const std::string& path);
// Same, from text already read; `file_name` is what messages call it.
MapFile parseMap(const std::string& yaml_text, const std::string& file_name);

// Load a world file and the map it names. Throws MapError.
WorldFile loadWorld(const std::string& path);
WorldFile parseWorld(const std::string& yaml_text, const std::string& file_name);

// Either kind, told apart by content (a world has a `map` key). Returns the problems found, or
// an empty list.
std::vector<std::string> validateFile(const std::string& path);
bool looksLikeWorld(const std::string& yaml_text);

// Write a map back as a map file in metres. Loading the result gives the same MapFile.
void writeMap(const MapFile& map, std::ostream& out);
// The loaded map as JSON (metres), for tools: what `aura_map_tool dump` prints.
void writeMapJson(const MapFile& map, std::ostream& out);
// JSON pieces for the tools' outputs: an escaped string, and a number (null when not finite).
void writeJsonString(std::ostream& out, const std::string& s);
void writeJsonNumber(std::ostream& out, double v);
void writeWorldJson(const WorldFile& world, std::ostream& out);

}  // namespace ltm
}  // namespace aura
