// aura_map_edit: the feature editor of long-term memory (L1512-1537), on the command line.
//   aura_map_edit MAP [--out FILE] [--dry-run] COMMAND ARGS...
// Commands (coordinates and lengths in the map file's units):
//   add-obstacle NAME HEIGHT X,Y X,Y X,Y ...     move-obstacle NAME DX DY     delete-obstacle NAME
//   add-landmark NAME CLASS X Y [HEIGHT]          move-landmark NAME DX DY     delete-landmark NAME
//   add-region NAME TYPE X,Y X,Y X,Y ...          move-region NAME DX DY       delete-region NAME
//   add-place NAME X Y                            move-place NAME DX DY        delete-place NAME
//   set-traversability TYPE VALUE
// After the change the map is validated and its meadow map rebuilt; only if both succeed is it
// written (to MAP, or --out FILE), in metres. Otherwise nothing is written and the reason is
// given: an edit never leaves a broken map behind. Exit 0 on success, 1 refused, 2 usage.
#include "aura_cartographer/command_line.h"
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/meadow_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace aura;
using namespace aura::ltm;
using geom::Vec2;

namespace {

int usage(const std::string& why) {
  std::cerr << "aura edit: " << why << "\n"
            << "usage: aura edit MAP [--out FILE] [--dry-run] COMMAND ARGS...\n"
            << "  add-obstacle NAME HEIGHT X,Y X,Y X,Y ...   move-obstacle NAME DX DY   delete-obstacle NAME\n"
            << "  add-landmark NAME CLASS X Y [HEIGHT]        move-landmark NAME DX DY   delete-landmark NAME\n"
            << "  add-region NAME TYPE X,Y X,Y X,Y ...        move-region NAME DX DY     delete-region NAME\n"
            << "  add-place NAME X Y                          move-place NAME DX DY      delete-place NAME\n"
            << "  set-traversability TYPE VALUE\n"
            << "coordinates in the map file's units\n";
  return 2;
}

double number(const std::string& s, const std::string& what) { return ltm::commandLineNumber(s, what); }

template <class T>
T* find(std::vector<T>& items, const std::string& name, const std::string& kind) {
  for (T& it : items)
    if (it.name == name) return &it;
  throw std::invalid_argument("no " + kind + " named '" + name + "'");
}
template <class T>
void erase(std::vector<T>& items, const std::string& name, const std::string& kind) {
  find(items, name, kind);
  items.erase(std::remove_if(items.begin(), items.end(), [&](const T& t) { return t.name == name; }), items.end());
}
template <class T>
void unique(const std::vector<T>& items, const std::string& name, const std::string& kind) {
  for (const T& it : items)
    if (it.name == name) throw std::invalid_argument("a " + kind + " named '" + name + "' exists already");
}

// The map with every length divided by `unit`: written back in the file's own units.
MapFile inUnits(MapFile m, double unit) {
  auto scale = [&](geom::Polygon& p) {
    for (Vec2& v : p) v /= unit;
  };
  scale(m.border);
  for (auto& o : m.obstacles) {
    scale(o.polygon);
    o.height /= unit;
  }
  for (auto& r : m.regions) scale(r.polygon);
  for (auto& l : m.landmarks) {
    l.position /= unit;
    l.height /= unit;
    l.radius /= unit;
    l.min_range /= unit;
    l.max_range /= unit;
    for (Vec2& end : l.segment) end /= unit;
  }
  for (auto& p : m.places) p.position /= unit;
  m.robot_radius /= unit;
  m.safety_margin /= unit;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 2) return usage("a map file and a command are required");
  const std::string path = args[0];
  std::string out_path = path;
  bool dry = false;
  size_t i = 1;
  while (i < args.size() && args[i].rfind("--", 0) == 0) {
    if (args[i] == "--out" && i + 1 < args.size()) {
      out_path = args[i + 1];
      i += 2;
    } else if (args[i] == "--dry-run") {
      dry = true;
      ++i;
    } else {
      return usage("unknown option " + args[i]);
    }
  }
  if (i >= args.size()) return usage("a command is required");
  const std::string cmd = args[i++];
  const std::vector<std::string> a(args.begin() + static_cast<long>(i), args.end());
  MapFile map;
  try {
    map = loadMap(path);
  } catch (const MapError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  const double unit = map.file_units == "feet" ? kMetresPerFoot : 1.0;
  auto point = [&](const std::string& xy) {
    const auto c = xy.find(',');
    if (c == std::string::npos) throw std::invalid_argument("a vertex is X,Y, not '" + xy + "'");
    return Vec2(number(xy.substr(0, c), "x") * unit, number(xy.substr(c + 1), "y") * unit);
  };
  auto polygon = [&](size_t from) {
    geom::Polygon p;
    for (size_t k = from; k < a.size(); ++k) p.push_back(point(a[k]));
    if (p.size() < 3) throw std::invalid_argument("a polygon needs three vertices or more");
    return geom::counterClockwise(p);
  };
  auto need = [&](size_t n) {
    if (a.size() < n) throw std::invalid_argument(cmd + " needs " + std::to_string(n) + " arguments");
  };
  std::string done;
  try {
    if (cmd == "add-obstacle") {
      need(5);
      unique(map.obstacles, a[0], "obstacle");
      map.obstacles.push_back({a[0], polygon(2), number(a[1], "height") * unit});
      done = "added obstacle '" + a[0] + "'";
    } else if (cmd == "move-obstacle") {
      need(3);
      const Vec2 dxy(number(a[1], "dx") * unit, number(a[2], "dy") * unit);
      for (Vec2& v : find(map.obstacles, a[0], "obstacle")->polygon) v += dxy;
      // Its corners (building_corner landmarks on its vertices) go with it.
      for (auto& l : map.landmarks)
        if (l.obstacle == a[0]) l.position += dxy;
      done = "moved obstacle '" + a[0] + "'";
    } else if (cmd == "delete-obstacle") {
      need(1);
      erase(map.obstacles, a[0], "obstacle");
      map.landmarks.erase(std::remove_if(map.landmarks.begin(), map.landmarks.end(),
                                         [&](const ltm::Landmark& l) { return l.obstacle == a[0]; }),
                          map.landmarks.end());
      done = "deleted obstacle '" + a[0] + "' (and the corners on it)";
    } else if (cmd == "add-landmark") {
      need(4);
      unique(map.landmarks, a[0], "landmark");
      ltm::Landmark l;
      l.name = a[0];
      l.cls = a[1];
      l.position = Vec2(number(a[2], "x") * unit, number(a[3], "y") * unit);
      l.height = a.size() > 4 ? number(a[4], "height") * unit : 0.0;
      map.landmarks.push_back(l);
      done = "added landmark '" + a[0] + "'";
    } else if (cmd == "move-landmark") {
      need(3);
      ltm::Landmark* l = find(map.landmarks, a[0], "landmark");
      const Vec2 d(number(a[1], "dx") * unit, number(a[2], "dy") * unit);
      l->position += d;
      for (Vec2& end : l->segment) end += d;  // a path_edge moves whole
      done = "moved landmark '" + a[0] + "'";
    } else if (cmd == "delete-landmark") {
      need(1);
      erase(map.landmarks, a[0], "landmark");
      done = "deleted landmark '" + a[0] + "'";
    } else if (cmd == "add-region") {
      need(5);
      unique(map.regions, a[0], "terrain region");
      map.regions.push_back({a[0], a[1], polygon(2)});
      done = "added terrain region '" + a[0] + "'";
    } else if (cmd == "move-region") {
      need(3);
      const Vec2 dxy(number(a[1], "dx") * unit, number(a[2], "dy") * unit);
      for (Vec2& v : find(map.regions, a[0], "terrain region")->polygon) v += dxy;
      done = "moved terrain region '" + a[0] + "'";
    } else if (cmd == "delete-region") {
      need(1);
      erase(map.regions, a[0], "terrain region");
      done = "deleted terrain region '" + a[0] + "'";
    } else if (cmd == "add-place") {
      need(3);
      unique(map.places, a[0], "place");
      map.places.push_back({a[0], Vec2(number(a[1], "x") * unit, number(a[2], "y") * unit)});
      done = "added place '" + a[0] + "'";
    } else if (cmd == "move-place") {
      need(3);
      find(map.places, a[0], "place")->position += Vec2(number(a[1], "dx") * unit, number(a[2], "dy") * unit);
      done = "moved place '" + a[0] + "'";
    } else if (cmd == "delete-place") {
      need(1);
      erase(map.places, a[0], "place");
      done = "deleted place '" + a[0] + "'";
    } else if (cmd == "set-traversability") {
      need(2);
      const double t = number(a[1], "traversability");
      map.traversability[a[0]] = t;
      done = "traversability of " + a[0] + " set to " + a[1];
    } else {
      return usage("unknown command " + cmd);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << path << ": " << cmd << " refused: " << e.what() << "\n";
    return 1;
  }
  // Validate the edited map as a file, then rebuild its meadows; write only if both hold.
  std::ostringstream raw;
  writeMap(inUnits(map, unit), raw);
  std::string text_out = raw.str();
  if (map.file_units == "feet") {
    const auto at = text_out.find("units: meters\n");
    if (at != std::string::npos) text_out.replace(at, 14, "units: feet\n");
  }
  std::istringstream text_in(text_out);
  std::ostringstream text;
  text << text_in.rdbuf();
  MapFile edited;
  try {
    edited = parseMap(text.str(), path);
  } catch (const MapError& e) {
    std::cerr << path << ": " << cmd << " refused, the map would be invalid; nothing written:\n" << e.what() << "\n";
    return 1;
  }
  MeadowMapData meadows;
  try {
    meadows = buildMeadowMap(edited);
  } catch (const BuildError& e) {
    std::cerr << path << ": " << cmd << " refused, the meadow map cannot be built; nothing written:\n" << e.what() << "\n";
    return 1;
  }
  const auto problems = checkMeadowMap(edited, meadows);
  if (!problems.empty()) {
    std::cerr << path << ": " << cmd << " refused, the rebuilt meadow map breaks an invariant: " << problems.front() << "\n";
    return 1;
  }
  if (!dry) {
    const std::string tmp = out_path + ".tmp";
    {
      std::ofstream f(tmp);
      if (!f) {
        std::cerr << "aura edit: cannot write " << tmp << "\n";
        return 1;
      }
      f << text.str();
    }
    if (std::rename(tmp.c_str(), out_path.c_str()) != 0) {
      std::cerr << "aura edit: cannot replace " << out_path << "\n";
      return 1;
    }
  }
  std::cout << path << ": " << done << "; " << meadows.stats.meadows << " meadows, " << meadows.transition_zones.size()
            << " transition zones" << (dry ? " (dry run, nothing written)" : "; written to " + out_path) << "\n";
  return 0;
}
