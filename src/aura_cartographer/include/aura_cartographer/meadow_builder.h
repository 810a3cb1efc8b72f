// The meadow map builder of Chapter IV §2 (Fig. 15, L1410-1508), ROS-free: configuration space
// (border shrunk, obstacles grown by d = r + m with the corner rule of Fig. 17), obstacles merged
// into the border or tied to it by two coincident passable links, recursive convex decomposition
// with an explicit stack in the nine concave/victim modes, and the clean-up merge. Multi-terrain
// maps (Fig. 33) build each terrain part the same way and tag its meadows.
//
// Every choice the text leaves open is a parameter below, with the digest's item (A1-A9) named.
#pragma once

#include "aura_cartographer/geometry.h"
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/terrain.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aura {
namespace ltm {

// How a corner around which free space wraps is approximated (Fig. 17, L1414).
enum class CornerMode {
  kExtend,  // (a) the two offset edges extended to their miter point: one vertex
  kChop,    // (b) extended, then cut perpendicular to the bisector chop_distance from the vertex
  kArc,     // beyond the text: the exact Minkowski arc, circumscribed by segments within arc_tolerance
};
enum class SplitMode { kMost, kLeast, kFirst };                // concave-vertex choice (Fig. 20, L1443)
enum class VictimMode { kOpposite, kLeftmost, kRightmost };  // split partner (Fig. 21, L1445)

struct BuildParams {
  // Growth distance d = robot_radius + safety_margin (L1412); negative = the map file's values.
  double robot_radius = -1.0;   // m
  double safety_margin = -1.0;  // m
  CornerMode corner = CornerMode::kArc;
  double arc_tolerance = 0.01;     // m: the circumscribing segments stay within this of the arc
  double chop_distance = -1.0;     // m from the original vertex; negative = max(2r, d) (A1)
  double chop_max_angle_deg = -1;  // chop only below this obstacle-side angle; negative = whenever it saves space (A2)
  SplitMode split = SplitMode::kMost;         // the text's recommendation (L1474)
  VictimMode victim = VictimMode::kOpposite;  // the text's recommendation (L1474)
  bool resolving_wedge = true;     // prefer victims that resolve the reflex angle (A7)
  bool single_pass_merge = false;  // the text's single pass; default merges to a fixpoint (A9)
  bool multi_terrain = true;       // build each terrain region separately (Fig. 33)
};

// Original (ungrown) vertices are numbered over the map: the border's first, then each
// obstacle's in file order, then each terrain region's.
struct OriginalVertex {
  geom::Vec2 position;
  std::string owner;  // "border", an obstacle's name, or "region:<name>"
};

struct BuiltEdge {
  bool passable = false;
  int neighbor = -1;         // meadow on the other side of a passable edge
  int link_id = -1;          // the passable link (split, bridge or TZ link) this edge is a copy of
  std::string kind;          // wall | obstacle | split | bridge | terrain | tz_side | tz_link
};

struct BuiltMeadow {
  int id = 0;
  geom::Polygon polygon;                 // m, counter-clockwise, convex
  std::vector<int> original_vertex;      // per polygon vertex: index into MeadowMapData::originals
  std::vector<BuiltEdge> edges;          // edges[i] from polygon[i] to polygon[i+1]
  std::string terrain;
  double traversability = 1.0;
  std::optional<TerrainErrorStats> stats;
  double unmodeled_obstacle_density = 0.0;  // per m^2; the map format has no figure yet: 0
  bool transition_zone = false;
  std::vector<int> visible_landmarks;
  int component = 0;  // connected piece of the meadow graph it belongs to
};

struct BuiltTransitionZone {
  int meadow_id = -1;
  std::string terrain_a, terrain_b;
  int meadow_a = -1, meadow_b = -1;
  geom::Vec2 shared_start, shared_end;  // the original shared border
  double width = 0.0;
  std::vector<geom::Polygon> forbidden_zones;
};

struct BuildStats {
  int originals = 0;          // original vertices
  int cspace_vertices = 0;    // vertices of the free configuration space before bridging
  int components = 0;         // connected pieces of the meadow graph (transition zones join terrains)
  int merged_into_border = 0; // obstacles whose grown shape reached the shrunken border
  int bridges = 0;            // obstacle attachments (each two coincident passable links)
  int splits = 0;
  int merges = 0;
  int meadows = 0;
  double free_area = 0.0;     // m^2 of free configuration space
  double ms_cspace = 0.0, ms_bridge = 0.0, ms_decompose = 0.0, ms_merge = 0.0, ms_total = 0.0;
};

struct MeadowMapData {
  std::string name, source_file;
  double robot_radius = 0.0, safety_margin = 0.0;
  BuildParams params;
  std::vector<OriginalVertex> originals;
  std::vector<BuiltMeadow> meadows;
  std::vector<BuiltTransitionZone> transition_zones;
  // The free configuration space the meadows tile, as polygons with holes (outer ring first,
  // counter-clockwise; holes clockwise), for checks and display.
  std::vector<std::vector<geom::Polygon>> free_space;
  BuildStats stats;
};

class BuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds the meadow map of a validated map. Throws BuildError (naming the map and the reason)
// when the map cannot be decomposed; never returns a partial map.
MeadowMapData buildMeadowMap(const MapFile& map, const BuildParams& params = BuildParams());

// The meadow containing q (on its boundary counts), or -1.
int meadowAt(const MeadowMapData& m, const geom::Vec2& q);

// Names of the modes, as on the command line.
std::string toString(CornerMode m);
std::string toString(SplitMode m);
std::string toString(VictimMode m);
std::optional<CornerMode> parseCornerMode(const std::string& s);
std::optional<SplitMode> parseSplitMode(const std::string& s);
std::optional<VictimMode> parseVictimMode(const std::string& s);

}  // namespace ltm
}  // namespace aura
