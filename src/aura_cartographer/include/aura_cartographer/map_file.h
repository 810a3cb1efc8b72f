// Long-term memory on disk: the map file (interfaces.md section 1) and the world file that the
// simulator reads (section 2). One definition of validity for the whole project: every node,
// tool and test loads maps through this library (Python through `aura_map_tool`).
//
// Loading converts every length to metres and every angle to radians, once. A file that breaks
// any rule is refused whole: MapError carries every problem found, each naming the file, the
// line, the entry and the rule.
#pragma once

#include "aura_cartographer/geometry.h"

#include <limits>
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

// A landmark of long-term memory (L3280-3293), placed by hand (L3278). The recognized classes and
// the uncertainty class their identification gives (L3226-3248):
//   lamppost, pole, vertical_line: Class I, a vertical line cut off by the top of the image (a
//     bearing); lamppost and pole are cylinders of `radius`, vertical_line a line on a surface
//     (a door frame);
//   building_corner: Class II, a vertex of an obstacle (`obstacle`), with its height (a bearing,
//     and a range from the known 3-D point);
//   path_edge: Class III, a line on the ground (`segment`; a sidewalk's edge against grass).
// Any other class (fire_hydrant, ...) stays valid: drawn by the simulator, never recognized.
struct Landmark {
  std::string name;
  std::string cls;  // the file's `class`
  Vec2 position;    // m; for a path_edge the midpoint of its segment
  double height;    // m, 0 when not given
  double radius = 0.0;       // m, 0 when not given
  std::vector<Vec2> segment;  // m, path_edge only: its two ends
  std::string obstacle;       // building_corner only: the obstacle it is a vertex of
  // Activation criteria (L3284): recognition distance and acceptable headings of the robot.
  double min_range = 0.0;     // m, 0 when not given
  double max_range = 0.0;     // m, 0 when not given (no limit)
  bool has_view_heading = false;
  double view_heading_lo = 0.0, view_heading_hi = 0.0;  // rad, counter-clockwise from lo to hi

  // 1, 2 or 3 for the recognized classes, 0 for any other.
  int uncertaintyClass() const;
};

// The landmark classes the system recognizes, and the uncertainty class of each.
int landmarkUncertaintyClass(const std::string& cls);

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

// `sensor_faults: [...]`: sensors that fail during the run, for tests of what the robot does with
// bad data. One of `sonar: I` (the ring's I-th transducer, 0-based), `bank: B`, `camera: NAME` or
// `link: commands`, with `fault:` stuck (a sonar that reads `range` whatever is there), max (a
// sonar that never hears an echo), dead (a bank none of whose transducers hears one), frozen (a
// camera that sends its last frame again and again) or lossy (the link loses a fraction `drop` of
// the setpoints and delays the rest `delay` s); `from`/`to` in simulated seconds (default: the
// whole run).
struct SensorFault {
  // kLinkLossy: the link that carries the host's setpoints to the drive (`link: commands`) loses
  // a fraction `drop` of them and delivers the rest `delay` seconds late.
  enum class Kind { kSonarStuck, kSonarMax, kBankDead, kCameraFrozen, kLinkLossy };
  Kind kind = Kind::kSonarStuck;
  int index = 0;         // the sonar's or the bank's
  std::string camera;    // kCameraFrozen
  double range = 0.0;    // m, kSonarStuck
  double drop = 0.0;     // kLinkLossy: the fraction of setpoints lost, [0, 1)
  double delay = 0.0;    // kLinkLossy: s
  double from = 0.0, to = std::numeric_limits<double>::infinity();  // s
  std::string entry;     // "sensor_faults[i]", for the simulator's refusal of a sensor the robot lacks
  bool activeAt(double t) const { return t >= from && t < to; }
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
  // `landmark_offsets: {NAME: [dx, dy]}`: where the world differs from long-term memory (a
  // landmark that stands elsewhere than mapped, L3457). Applied at load to this world's copy of
  // the map: the landmark moves, and so does any obstacle that holds its mapped position (a
  // lamppost's post). m.
  std::map<std::string, Vec2> landmark_offsets;
  // `camera_covered: [[t0, t1], ...]`: simulated seconds during which the camera sees nothing
  // (a lens covered), for tests of what the robot does without vision.
  std::vector<std::pair<double, double>> camera_covered;
  std::vector<SensorFault> sensor_faults;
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

// The largest map or world file read. YAML parsing grows faster than linearly in the file's
// size, so a bound on the bytes is a bound on the loader's time and memory (docs/meadow_map.md).
constexpr std::size_t kMaxFileBytes = 10u * 1000u * 1000u;
// The most polygon vertices a map may hold (border, obstacles and terrain regions together).
// The meadow builder's time grows faster than the square of the obstacles: 4,000 vertices took
// under a second to validate, 16,000 about 8 s, 32,000 over two minutes (bench/loader_limits.py).
// Checked once the YAML is read, before any geometry.
constexpr std::size_t kMaxVertices = 20000u;

// The text of a map or world file. Throws MapError when the path is not a regular file (a
// directory, a device such as /dev/zero), cannot be read, or holds more than kMaxFileBytes.
std::string readMapText(const std::string& path);

// Load a map file. Throws MapError naming every problem.
MapFile loadMap(const std::string& path);
// Same, from text already read; `file_name` is what messages call it.
MapFile parseMap(const std::string& yaml_text, const std::string& file_name);

// Load a world file and the map it names. Throws MapError.
WorldFile loadWorld(const std::string& path);
WorldFile parseWorld(const std::string& yaml_text, const std::string& file_name);

// The map file to serve beside a world: `map` when the world is empty; the world's own `map:`
// when `map` is empty; `map` when both name the same file. Throws MapError when neither is
// given, when the world is refused, or when the two disagree (a robot that believed another
// map than the world it drives in would be lost without a word).
std::string mapServedFor(const std::string& map, const std::string& world);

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
