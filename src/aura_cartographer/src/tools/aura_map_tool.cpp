// aura_map_tool: the command-line face of the map loader, so that shell and Python tools use the
// one definition of validity.
//   aura_map_tool validate FILE...   report every problem of every file (what the cartographer
//                                    would refuse too); exit 1 if any
//   aura_map_tool summary FILE...    what a map or world holds, for people
//   aura_map_tool dump FILE          the loaded file as JSON, metres and radians
//   aura_map_tool write MAP          the loaded map written back as a map file in metres
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/terrain.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

using namespace aura;
using namespace aura::ltm;

namespace {

constexpr double kFeetPerMetre = 1.0 / kMetresPerFoot;

std::string both(double metres) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << metres << " m (" << metres * kFeetPerMetre << " ft)";
  return s.str();
}

std::string area(double m2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << m2 << " m^2 (" << m2 * kFeetPerMetre * kFeetPerMetre
    << " ft^2)";
  return s.str();
}

std::string point(const Vec2& p) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "(" << p.x() << ", " << p.y() << ") m";
  return s.str();
}

void summarizeMap(const MapFile& m, std::ostream& out) {
  const geom::Box box = geom::boundingBox(m.border);
  const Vec2 size = box.max - box.min;
  double obstacle_area = 0.0;
  for (const Obstacle& o : m.obstacles) obstacle_area += geom::area(o.polygon);
  const double border_area = geom::area(m.border);
  out << "map '" << m.name << "' from " << m.source_file << " (written in " << m.file_units
      << ", frame " << m.frame_id << ")\n";
  out << "  border: " << m.border.size() << " vertices, " << both(size.x()) << " x "
      << both(size.y()) << ", " << area(border_area) << "\n";
  out << "  free space: " << area(border_area - obstacle_area) << "\n";
  out << "  obstacles: " << m.obstacles.size() << "\n";
  for (const Obstacle& o : m.obstacles)
    out << "    " << std::left << std::setw(22) << o.name << o.polygon.size() << " vertices, "
        << area(geom::area(o.polygon)) << ", height " << both(o.height) << "\n";
  std::map<std::string, double> by_type;
  for (const TerrainRegion& g : m.regions) by_type[g.type] += geom::area(g.polygon);
  out << "  terrain: default " << m.default_terrain << "; " << m.regions.size() << " regions\n";
  for (const TerrainRegion& g : m.regions)
    out << "    " << std::left << std::setw(22) << g.name << std::setw(10) << g.type
        << area(geom::area(g.polygon)) << "\n";
  out << "  traversability (L1890):";
  for (const auto& kv : m.traversability) out << " " << kv.first << "=" << kv.second;
  out << "\n  Table 3 error statistics (L3130):";
  for (const auto& kv : m.traversability) {
    auto st = table3Stats(kv.first);
    if (st)
      out << " " << kv.first << " (" << st->mean_translational_error << " ft/ft, " << st->mean_drift
          << " deg/ft)";
    else
      out << " " << kv.first << " (none)";
  }
  out << "\n  landmarks: " << m.landmarks.size() << "\n";
  for (const Landmark& l : m.landmarks)
    out << "    " << std::left << std::setw(22) << l.name << std::setw(14) << l.cls << point(l.position)
        << (l.height > 0 ? ", height " + both(l.height) : std::string()) << "\n";
  out << "  places: " << m.places.size() << "\n";
  for (const Place& p : m.places)
    out << "    " << std::left << std::setw(22) << p.name << point(p.position) << " on "
        << m.terrainAt(p.position) << "\n";
  out << "  robot: radius " << both(m.robot_radius) << ", safety margin " << both(m.safety_margin)
      << (m.robot_given ? "" : " (defaults)") << "\n";
}

void summarizeWorld(const WorldFile& w, std::ostream& out) {
  out << "world " << w.source_file << " (written in " << w.file_units << ")\n";
  std::ostringstream yaw;
  yaw << std::fixed << std::setprecision(1) << w.robot_start.yaw * 180.0 / 3.14159265358979323846;
  out << "  robot start: " << point(Vec2(w.robot_start.x, w.robot_start.y)) << ", yaw " << yaw.str()
      << " deg, on " << w.map.terrainAt(Vec2(w.robot_start.x, w.robot_start.y)) << "\n";
  if (w.has_goal) out << "  goal: " << point(w.goal) << " on " << w.map.terrainAt(w.goal) << "\n";
  out << "  unmodeled obstacles (absent from the map): " << w.unmodeled_obstacles.size() << "\n";
  for (const UnmodeledObstacle& o : w.unmodeled_obstacles) {
    out << "    " << std::left << std::setw(22) << o.name;
    if (o.shape == UnmodeledObstacle::Shape::kCircle)
      out << "circle at " << point(o.center) << ", radius " << both(o.radius);
    else
      out << "polygon of " << o.polygon.size() << " vertices, " << area(geom::area(o.polygon));
    out << "\n";
  }
  out << "  moving obstacles: " << w.moving_obstacles.size() << "\n";
  for (const MovingObstacle& o : w.moving_obstacles)
    out << "    " << std::left << std::setw(22) << o.name << "radius " << both(o.radius) << ", "
        << o.waypoints.size() << " waypoints at " << o.speed << " m/s"
        << (o.loop ? ", looping" : "") << "\n";
  summarizeMap(w.map, out);
}

// What the cartographer would refuse in a file the loader accepts: a map whose free space
// cannot hold the robot, or that the meadow builder cannot decompose (with the defaults the
// cartographer uses).
std::vector<std::string> unbuildable(const std::string& path) {
  try {
    const MapFile map = looksLikeWorld(readMapText(path)) ? loadWorld(path).map : loadMap(path);
    buildMeadowMap(map, BuildParams());
  } catch (const BuildError& e) {
    return {e.what()};
  }
  return {};
}

int usage() {
  std::cerr << "usage: aura_map_tool validate FILE... | summary FILE... | dump FILE | write MAP\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  try {
    if (cmd == "validate") {
      int bad = 0;
      for (int i = 2; i < argc; ++i) {
        auto problems = validateFile(argv[i]);
        if (problems.empty()) problems = unbuildable(argv[i]);
        if (problems.empty()) {
          std::cout << argv[i] << ": ok\n";
        } else {
          ++bad;
          std::cout << argv[i] << ": refused (" << problems.size() << " problem"
                    << (problems.size() == 1 ? "" : "s") << ")\n";
          for (const auto& p : problems) std::cout << "  " << p << "\n";
        }
      }
      std::cout << (argc - 2 - bad) << " valid, " << bad << " refused\n";
      return bad ? 1 : 0;
    }
    if (cmd == "summary") {
      for (int i = 2; i < argc; ++i) {
        if (looksLikeWorld(readMapText(argv[i])))
          summarizeWorld(loadWorld(argv[i]), std::cout);
        else
          summarizeMap(loadMap(argv[i]), std::cout);
      }
      return 0;
    }
    if (cmd == "dump" && argc == 3) {
      if (looksLikeWorld(readMapText(argv[2])))
        writeWorldJson(loadWorld(argv[2]), std::cout);
      else
        writeMapJson(loadMap(argv[2]), std::cout);
      return 0;
    }
    if (cmd == "write" && argc == 3) {
      writeMap(loadMap(argv[2]), std::cout);
      return 0;
    }
  } catch (const MapError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return usage();
}
