// Seeded random maps for the meadow builder's property tests and benchmarks (ROS-free).
#pragma once

#include "aura_cartographer/map_file.h"

#include <cstdint>
#include <string>

namespace aura {
namespace ltm {

struct RandomMapSpec {
  enum class Kind {
    kScatter,     // obstacles of every shape dropped anywhere, in random order
    kStructured,  // a street grid of buildings (rectangles and L shapes) with lampposts
  };
  Kind kind = Kind::kScatter;
  int obstacles = 20;
  double size = 100.0;         // m, border extent
  bool star_border = false;    // a star-shaped many-vertex border instead of a rectangle
  bool degenerate = true;      // collinear vertices, touching obstacles, obstacles touching the border
  int max_obstacle_vertices = 12;
  bool convex_only = false;    // only convex obstacles (MissionLab's benchmark case)
  int terrain_regions = 0;     // rectangular regions of other terrains, some sharing borders
};

// A valid map (it went through parseMap: the loader's validation holds). Obstacles that cannot
// be placed without overlapping are skipped, so the map may hold fewer than asked.
MapFile randomMap(uint32_t seed, const RandomMapSpec& spec);

}  // namespace ltm
}  // namespace aura
