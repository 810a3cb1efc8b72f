// Equality harness for the meadow builder: builds a fixed set of maps in every mode and prints
// one line per build with a hash of everything the build produced (every meadow's polygon bits,
// back-pointers, edges with kind, link and neighbour, terrain, component; the transition zones;
// the free space; the split, merge, link and border-merge counts), or of the error it raised.
// Two builds of the library are compared by diffing their outputs:
//   bench/meadow_hash.sh            (builds this against devel/lib/libaura_ltm.so)
// The set: the 1,000 random maps of test_meadow_builder (shuffled as there) in all 27 corner,
// concave and victim modes, every map in maps/ in every mode, single and multi-terrain, and
// larger random maps (the 200-obstacle benchmark map, scattered and structured maps up to 1,600
// obstacles) in every corner mode.
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"
#include "aura_cartographer/random_map.h"

#include <dirent.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace aura;
using namespace aura::ltm;

namespace {

struct Hash {
  uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ULL;
    }
  }
  void d(double x) { bytes(&x, sizeof x); }
  void i(long long x) { bytes(&x, sizeof x); }
  void s(const std::string& x) {
    i(static_cast<long long>(x.size()));
    bytes(x.data(), x.size());
  }
  void v(const geom::Vec2& p) {
    d(p.x());
    d(p.y());
  }
  void poly(const geom::Polygon& p) {
    i(static_cast<long long>(p.size()));
    for (const auto& q : p) v(q);
  }
};

uint64_t hashOf(const MeadowMapData& m) {
  Hash h;
  h.i(static_cast<long long>(m.meadows.size()));
  for (const BuiltMeadow& md : m.meadows) {
    h.i(md.id);
    h.poly(md.polygon);
    for (int o : md.original_vertex) h.i(o);
    for (const BuiltEdge& e : md.edges) {
      h.i(e.passable);
      h.i(e.neighbor);
      h.i(e.link_id);
      h.s(e.kind);
    }
    h.s(md.terrain);
    h.d(md.traversability);
    h.i(md.transition_zone);
    h.i(md.component);
    for (int l : md.visible_landmarks) h.i(l);
  }
  for (const BuiltTransitionZone& z : m.transition_zones) {
    h.i(z.meadow_id);
    h.s(z.terrain_a);
    h.s(z.terrain_b);
    h.i(z.meadow_a);
    h.i(z.meadow_b);
    h.v(z.shared_start);
    h.v(z.shared_end);
    h.d(z.width);
    for (const auto& f : z.forbidden_zones) h.poly(f);
  }
  for (const auto& c : m.free_space)
    for (const auto& p : c) h.poly(p);
  const BuildStats& s = m.stats;
  for (long long x : {s.originals, s.cspace_vertices, s.components, s.merged_into_border, s.bridges, s.splits, s.merges,
                      s.meadows})
    h.i(x);
  h.d(s.free_area);
  return h.h;
}

void run(const std::string& label, const MapFile& map, const BuildParams& p) {
  char line[512];
  try {
    const MeadowMapData m = buildMeadowMap(map, p);
    std::snprintf(line, sizeof line, "%s %s %s/%s %s meadows=%d splits=%d merges=%d bridges=%d hash=%016" PRIx64,
                  label.c_str(), toString(p.corner).c_str(), toString(p.split).c_str(), toString(p.victim).c_str(),
                  p.multi_terrain ? "multi" : "single", m.stats.meadows, m.stats.splits, m.stats.merges,
                  m.stats.bridges, hashOf(m));
  } catch (const std::exception& e) {
    Hash h;
    h.s(e.what());
    std::snprintf(line, sizeof line, "%s %s %s/%s %s ERROR hash=%016" PRIx64, label.c_str(), toString(p.corner).c_str(),
                  toString(p.split).c_str(), toString(p.victim).c_str(), p.multi_terrain ? "multi" : "single", h.h);
  }
  std::puts(line);
}

const CornerMode kCorners[] = {CornerMode::kArc, CornerMode::kExtend, CornerMode::kChop};
const SplitMode kSplits[] = {SplitMode::kMost, SplitMode::kLeast, SplitMode::kFirst};
const VictimMode kVictims[] = {VictimMode::kOpposite, VictimMode::kLeftmost, VictimMode::kRightmost};

void allModes(const std::string& label, const MapFile& map, bool both_terrain_modes) {
  for (CornerMode c : kCorners)
    for (SplitMode s : kSplits)
      for (VictimMode v : kVictims)
        for (bool multi : {true, false}) {
          if (!multi && !both_terrain_modes) continue;
          BuildParams p;
          p.corner = c;
          p.split = s;
          p.victim = v;
          p.multi_terrain = multi;
          run(label, map, p);
        }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : ".";
  const bool quick = argc > 2 && std::strcmp(argv[2], "quick") == 0;
  // maps/
  std::vector<std::string> files;
  if (DIR* d = opendir((root + "/maps").c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") files.push_back(root + "/maps/" + n);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) allModes(f.substr(f.rfind('/') + 1), loadMap(f), true);
  // The gtest's 1,000 random maps, shuffled the same way.
  for (uint32_t seed = 0; seed < (quick ? 100u : 1000u); ++seed) {
    RandomMapSpec spec;
    spec.kind = seed % 5 == 4 ? RandomMapSpec::Kind::kStructured : RandomMapSpec::Kind::kScatter;
    spec.star_border = seed % 3 == 1;
    spec.obstacles = 2 + static_cast<int>(seed % 29);
    spec.size = 30.0 + (seed % 7) * 20.0;
    spec.terrain_regions = seed % 4 == 2 ? 1 + static_cast<int>(seed % 3) : 0;
    MapFile map = randomMap(seed, spec);
    std::mt19937 rng(seed);
    std::shuffle(map.obstacles.begin(), map.obstacles.end(), rng);
    allModes("random" + std::to_string(seed), map, false);
  }
  // Larger maps, every corner mode, default split modes (and all modes on the 200-obstacle map).
  {
    RandomMapSpec spec;
    spec.obstacles = 200;
    spec.size = 304.8;
    spec.convex_only = true;
    spec.degenerate = false;
    for (uint32_t seed : {7u, 8u, 9u}) allModes("convex200_" + std::to_string(seed), randomMap(seed, spec), false);
  }
  struct Big {
    uint32_t seed;
    int n;
    double size;
    bool structured;
  };
  std::vector<Big> bigs = {{1700, 1600, 1000, false}, {1101, 1000, 790, false}, {400, 300, 433, false},
                           {1224, 1024, 960, true},   {456, 256, 480, true},    {1800, 1600, 1200, true}};
  if (quick) bigs.resize(2);
  for (const Big& b : bigs) {
    RandomMapSpec spec;
    spec.obstacles = b.n;
    spec.size = b.size;
    if (b.structured) spec.kind = RandomMapSpec::Kind::kStructured;
    const MapFile map = randomMap(b.seed, spec);
    for (CornerMode c : kCorners) {
      BuildParams p;
      p.corner = c;
      run((b.structured ? "structured" : "scatter") + std::to_string(b.n) + "_" + std::to_string(b.seed), map, p);
    }
  }
  return 0;
}
