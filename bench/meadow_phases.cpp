// Phase timings of one meadow build, the fastest of N builds per phase (the machine is shared:
// the minimum is the least disturbed figure). Built against a given libaura_ltm.so by
// bench/meadow_phases.sh so that two versions of the library can be timed back to back.
//   meadow_phases SEED OBSTACLES SIZE CORNER REPEAT [convex]
// (SEED a .yaml map file instead: that map; OBSTACLES and SIZE are then ignored.)
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/random_map.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

using namespace aura::ltm;

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: meadow_phases SEED OBSTACLES SIZE CORNER REPEAT [convex]\n");
    return 2;
  }
  RandomMapSpec spec;
  spec.obstacles = std::atoi(argv[2]);
  spec.size = std::atof(argv[3]);
  if (argc > 6 && std::strcmp(argv[6], "convex") == 0) {
    spec.convex_only = true;
    spec.degenerate = false;
  }
  const std::string first = argv[1];
  const bool file = first.size() > 5 && first.substr(first.size() - 5) == ".yaml";
  const MapFile map = file ? loadMap(first) : randomMap(static_cast<uint32_t>(std::atoi(argv[1])), spec);
  BuildParams p;
  p.corner = *parseCornerMode(argv[4]);
  const int repeat = std::atoi(argv[5]);
  const double inf = std::numeric_limits<double>::infinity();
  double t[5] = {inf, inf, inf, inf, inf};
  int meadows = 0;
  BuildStats last;
  for (int k = 0; k < repeat; ++k) {
    const MeadowMapData m = buildMeadowMap(map, p);
    const BuildStats& s = m.stats;
    const double v[5] = {s.ms_total, s.ms_cspace, s.ms_bridge, s.ms_decompose, s.ms_merge};
    for (int i = 0; i < 5; ++i) t[i] = std::min(t[i], v[i]);
    meadows = s.meadows;
    last = s;
  }
  std::printf("%d meadows  total %.3f  cspace %.3f  links %.3f  decompose %.3f  merge %.3f ms (fastest of %d each)\n",
              meadows, t[0], t[1], t[2], t[3], t[4], repeat);
  std::printf("  %d original and %d C-space vertices, %d bridges, %d splits, %d merges\n", last.originals,
              last.cspace_vertices, last.bridges, last.splits, last.merges);
  return 0;
}
