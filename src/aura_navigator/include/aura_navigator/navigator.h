// AuRA's navigator (Arkin 1987, Ch. IV §4-§5, Figs. 23-25, 35), ROS-free: A* over points on
// the passable edges of the meadow map (A*-1: edge midpoints; A*-3: the midpoint and two points
// set back from the ends, L1565), cost = distance x traversability (L1573), the admissible
// straight-line heuristic over the best terrain (L1571); then the 1987 path improvement
// (tautness, straightness, clean-up; Fig. 24, L1591-1593) and, on multi-terrain maps, the
// transition-zone procedure of Fig. 35 (per-terrain improvement, tandem slide, hill-climbing
// relaxation in 3.0 ft steps, L4359, re-straightening). Beyond the text: the exact shortest path
// inside the chosen channel of meadows (funnel), and the exact Euclidean optimum over the free
// configuration space (visibility graph), which tests and benchmarks measure paths against.
//
// Units: metres. Every choice the text leaves open is a field of PlanOptions, with the digest
// item (ch4_planning.md §10, A11-A22) it settles.
#pragma once

#include "aura_cartographer/geometry.h"
#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace aura {
namespace nav {

using geom::Polygon;
using geom::Vec2;

enum class Search { kA1, kA3 };
enum class Status { kOk, kNoPath, kInvalidStart, kInvalidGoal, kInvalidMap };

std::string toString(Search s);            // "a1" | "a3"
std::optional<Search> parseSearch(const std::string& s);
std::string toString(Status s);            // "ok" | "no_path" | "invalid_start" | ...

struct PlanOptions {
  Search search = Search::kA1;
  bool improve = true;       // the 1987 improvement (Fig. 24 / Fig. 35)
  bool funnel = false;       // beyond the text: exact shortest path in the channel instead
  // Which channel the funnel pulls the string through: "exact" (found by an exact interval
  // search over the meadows, so the result is the Euclidean optimum; used when every open
  // meadow has the same traversability) or "astar" (the raw A* path's channel).
  std::string channel = "exact";
  // Slide margin s: tautness, clean-up and the tandem slide stop s short of a passable edge's
  // ends (L1634); it limits sliding only, it is not a clearance (L1710). The text ran 1 ft and
  // 10 ft (Fig. 26, L1705). Separate from the growth margin of the C-space (A18).
  double slide_margin = 0.3048;
  double triad_margin = -1.0;    // A*-3 set-back from an edge's ends; negative = slide_margin (A13)
  // Beyond the text's one pass (both off by default, which is the text and what the scenarios
  // hold): A16's iterate_until_stable, tautness over every node and straightening again until a
  // pass changes nothing (or gains under 1 mm); and the slide: "ends" (the text, L1591: the
  // midpoint or either end s short) or "continuous" (also the best point anywhere between those
  // ends for the node's two segments).
  bool iterate_until_stable = false;
  std::string slide = "ends";
  bool relax = true;             // hill-climbing relaxation of transition-zone crossings (L1872)
  double relax_step = 0.9144;    // 3.0 ft, "about the diameter of the robot" (L4359)
  int max_relax_sweeps = 1000;   // a bound on the hill climb (it terminates anyway: strict descent)
  // The modern baseline (beyond the text): plan the same configuration space with OMPL instead,
  // with the same collision checking (a state is free when it lies in a passable meadow; a
  // motion when its segment walks through passable meadows). "aura" | "rrtstar" | "prmstar".
  std::string planner = "aura";
  double ompl_time = 0.5;        // s of planning (a fixed budget: the optimizers use all of it)
  unsigned ompl_seed = 1;        // OMPL's random seed (taken once per process)
  std::set<std::string> impassable_terrain;    // mission-planner override (L1066-1070)
  // Obstacles reported from short-term memory (discs: centre, radius, m), grown by r + m like the
  // map's: no arc or improved segment may come closer. One the robot stands within is shrunk to
  // leave it just outside (dropped only when it stands in its disc itself); one that holds the
  // goal makes the goal unreachable.
  std::vector<std::pair<Vec2, double>> blockers;
  // How blockers are planned round: true (the text's local path reorientation, L2057-2063) adds
  // them to the map as obstacles (12-gons round the discs) and decomposes the free space again,
  // so that meadows and their links go round them; false, or when that map cannot be built,
  // the standing meadows are searched with every node and segment kept out of the grown discs.
  bool redecompose = true;
  // m added to every blocker's radius (beyond the text): the room a route that already failed
  // near these obstacles is given on the next try. The navigator node raises it with each global
  // replan of a mission (~blocker_margin_step per replan): a gap between a cone and a building
  // that the planner's r + m allows but the reactive fields never let the robot through is then
  // closed, instead of being retried until the replans run out.
  double blocker_margin = 0.0;
  // A blocker whose disc comes within this many metres of a mapped obstacle or the border is
  // taken for that obstacle or wall seen again by the sonar (long-term memory has it already)
  // and dropped; 0 = keep every blocker (the default).
  double known_tolerance = 0.0;
  std::map<std::string, double> traversability;  // per-terrain overrides of the map's factors
  // Beyond the text (0 = off, the text): a start in no passable meadow but within this many
  // metres of one is moved to the nearest point of free space first (a replan from a believed
  // pose that dead-reckoning drift has put outside the border or inside a grown margin). The
  // move is reported in PathResult::start_moved / start_note.
  double start_snap = 0.0;
};

// One stage of the improvement and the cost it left (scenario 8's monotone chain).
struct StageCost {
  std::string stage;  // raw | terrain_improvement | tz_slide | cleanup | relaxation | final
  double cost = 0.0;
};

struct PathResult {
  Status status = Status::kNoPath;
  std::string reason;  // words; empty when ok
  std::vector<Vec2> waypoints;                 // start ... goal
  std::vector<int> waypoint_portal;            // per waypoint: index into portals(); -1 start, goal, funnel corners
  std::vector<std::vector<int>> leg_meadows;   // per leg: meadow ids crossed, in order
  std::vector<double> leg_cost;                // per leg: length x traversability, m
  double length = 0.0;                         // m
  double cost = 0.0;                           // m, length x traversability
  double raw_length = 0.0, raw_cost = 0.0;     // of the A* path before any improvement
  std::vector<Vec2> raw_waypoints;
  std::vector<StageCost> stages;
  int nodes_expanded = 0;
  int tz_crossings = 0;
  double ms_search = 0.0, ms_improve = 0.0;
  double start_moved = 0.0;  // m the start was moved by PlanOptions::start_snap (0: not moved)
  std::string start_note;    // why it was moved, in words
  // Planned over a re-decomposition with the blockers as obstacles (PlanOptions::redecompose);
  // leg_meadows and leg_cost still name this navigator's own meadows.
  bool redecomposed = false;
  int redecomposed_meadows = 0;
};

// Meadows crossed by a straight segment, and its cost, if it stays in passable free space.
struct SegmentWalk {
  bool clear = false;
  std::vector<int> meadows;
  double cost = 0.0;
};

class Navigator {
 public:
  // The meadow map and the map it was built from (for the reasons of invalid starts and goals).
  Navigator(std::shared_ptr<const ltm::MeadowMapData> meadows, std::shared_ptr<const ltm::MapFile> map);

  PathResult plan(const Vec2& start, const Vec2& goal, const PlanOptions& options = PlanOptions()) const;

  // Why q cannot be a start or goal ("" when it can): outside the border, inside an obstacle,
  // within the grown margin, in a forbidden zone, on impassable terrain.
  std::string invalidReason(const Vec2& q, const PlanOptions& options) const;

  // Walks segment a-b through the meadows (starting in `from`, or wherever a lies when -1);
  // not clear when it leaves free space, crosses an impassable edge or enters a meadow whose
  // traversability is infinite under `tau`.
  SegmentWalk walk(const Vec2& a, const Vec2& b, const std::vector<double>& tau, int from = -1,
                   const std::vector<char>* allowed = nullptr) const;

  // Meadow containing q (boundary counts), or -1; several on shared edges: the lowest id.
  int locate(const Vec2& q) const;
  std::vector<int> locateAll(const Vec2& q) const;
  // Within d of a mapped obstacle or the border, inside an obstacle, or outside the border.
  bool nearMapped(const Vec2& c, double d) const;

  // Width of the way the straight leg a-b runs along (the hall, sidewalk or path of the
  // L1066-1145 fact base): at samples every `step` m along the leg (both ends included), the
  // extent perpendicular to the leg of the free configuration space of the sample's own
  // terrain (meadows of that terrain, transition zones excluded), plus 2(r + m) to give the
  // physical width between walls, obstacles and terrain borders again; the narrowest sample,
  // at most `cap` m. Samples inside a transition zone are skipped; 0 when every one is.
  double wayWidth(const Vec2& a, const Vec2& b, double step = 0.5, double cap = 1000.0) const;

  // Per-meadow traversability under the options (infinite = impassable).
  std::vector<double> traversability(const PlanOptions& options) const;
  // Why the options name a terrain type the map does not know (a typo would otherwise change
  // nothing), or empty when every name is one of the map's types.
  std::string unknownTerrain(const PlanOptions& options) const;

  // Units positions and distances are given in inside reasons (the map file's, for people).
  void setReportUnits(double metres_per_unit, const std::string& name) {
    report_scale_ = metres_per_unit;
    report_unit_ = name;
  }

  const ltm::MeadowMapData& meadows() const { return *meadows_; }
  const ltm::MapFile& map() const { return *map_; }

  struct Portal {
    int link = -1;
    int m1 = -1, e1 = -1;  // meadow and edge index on one side (polygon[e1] -> polygon[e1+1] = a -> b)
    int m2 = -1, e2 = -1;  // the other side
    Vec2 a, b;
    bool tz = false;       // a passable side of a transition zone
  };
  const std::vector<Portal>& portals() const { return portals_; }

 private:
  struct Impl;
  std::shared_ptr<const ltm::MeadowMapData> meadows_;
  std::shared_ptr<const ltm::MapFile> map_;
  std::vector<Portal> portals_;
  // Per meadow, the portal ids on its boundary: portal_list_[first_portal_[m] .. first_portal_[m+1]-1]
  // (one array, so that A* reads a meadow's portals without chasing a list per meadow).
  std::vector<int> first_portal_, portal_list_;
  std::vector<char> tz_meadow_;  // per meadow: a transition zone
  std::vector<geom::Box> boxes_;
  // uniform grid of meadow boxes for locate()
  Vec2 grid_lo_{0, 0};
  double grid_h_ = 1.0;
  long grid_nx_ = 1, grid_ny_ = 1;
  std::vector<std::vector<int>> grid_;
  std::vector<int> tz_of_meadow_;  // transition-zone index per meadow, or -1
  double report_scale_ = 1.0;
  std::string report_unit_ = "m";
  std::string fmt(const Vec2& q) const;
  std::string invalidReason(const Vec2& q, const std::vector<double>& tau) const;
  // The walk behind walk(). holding: the meadows that hold a, when the caller knows them (else
  // they are located); record: list the meadows crossed (the improvement's clear-segment tests
  // need only clear and cost); wall: set to the edge (interior on its left) the segment left free
  // space through, when it did so through a wall away from the edge's ends.
  SegmentWalk walkImpl(const Vec2& a, const Vec2& b, const std::vector<double>& tau, int from,
                       const std::vector<char>* allowed, const std::vector<int>* holding, bool record,
                       std::optional<std::pair<Vec2, Vec2>>* wall) const;
  void buildMesh();
  // all_open: no meadow is closed under tau (then the corners are the static ones).
  std::optional<std::vector<Vec2>> anyAngle(const Vec2& start, const Vec2& goal, const std::vector<double>& tau,
                                            bool all_open, int* expanded) const;
  // The meadows flattened for the exact search and the segment walks: one contiguous run of
  // corners per meadow, so a step through a meadow reads one block instead of chasing its
  // polygon, edge, twin and vertex lists (the steps are what both spend their time on).
  struct Corner {
    Vec2 p;            // polygon vertex i; edge i runs from it to the next corner
    int through = -1;  // the meadow beyond edge i when the edge is passable, else -1
    int twin = -1;     // edge i's index in that meadow, or -1
    int go = -1;       // `through` when the edge has its twin (the exact search crosses it), else -1
    int vertex = -1;   // mesh vertex id of p
  };
  std::vector<Corner> corners_;
  std::vector<int> first_corner_;                 // per meadow, and one past the end
  std::vector<Vec2> mesh_points_;
  // Per mesh vertex, the meadows having it: vertex_meadow_list_[vertex_meadow_first_[v] ..
  // vertex_meadow_first_[v+1]-1], in increasing id (one array: no list to chase per vertex).
  std::vector<int> vertex_meadow_first_, vertex_meadow_list_;
  std::vector<char> static_corner_;               // per mesh vertex: an end of an impassable edge
  // A* search nodes on the portals, per (variant, set-back), made once and kept.
  struct SlotSet {
    std::vector<Vec2> p;
    std::vector<int> portal;
    std::vector<int> first;  // per portal, and one past the end: its slots are first[i] .. first[i+1]-1
  };
  std::shared_ptr<const SlotSet> slotSet(Search search, double set_back) const;
  mutable std::mutex slot_mu_;
  mutable std::vector<std::pair<std::pair<int, double>, std::shared_ptr<const SlotSet>>> slot_cache_;
  std::vector<double> default_tau_;  // traversability without mission overrides
  // Figures of a traversability vector the searches need: the least and greatest finite factor
  // (1 when none is), and whether every meadow is open.
  struct TauStats {
    double min = 1.0, max = 1.0;
    bool all_open = true;
  };
  static TauStats tauStats(const std::vector<double>& tau);
  TauStats default_tau_stats_;
  PathResult planOmpl(const Vec2& start, const Vec2& goal, const PlanOptions& o, const std::vector<double>& tau) const;
};

// The exact Euclidean shortest path from a to b in the closed free configuration space (the
// polygons with holes the meadows tile), by a visibility graph over its vertices. Empty when
// there is none. O(V^2 E): for tests and benchmarks, not for planning.
struct ExactPath {
  bool found = false;
  double length = 0.0;
  std::vector<Vec2> waypoints;
};
ExactPath exactShortestPath(const std::vector<std::vector<Polygon>>& free_space, const Vec2& a, const Vec2& b);

// The same optimum, fast enough for benchmarks on large maps: the reduced visibility graph
// (segments between free-space reflex vertices that are tangent at both ends, kept when they
// walk clear through the meadows), built once per map; queries join start and goal to it.
class VisibilityGraph {
 public:
  explicit VisibilityGraph(const Navigator& nav);
  ExactPath shortest(const Vec2& a, const Vec2& b) const;
  size_t vertices() const { return v_.size(); }
  size_t edges() const;

 private:
  const Navigator& nav_;
  std::vector<double> tau_;
  std::vector<Vec2> v_, prev_, next_;
  std::vector<std::vector<std::pair<int, double>>> adj_;
  bool tangent(size_t i, const Vec2& other) const;
};

// Segment a-b lies in the closed free space (within tol).
bool segmentInFreeSpace(const std::vector<std::vector<Polygon>>& free_space, const Vec2& a, const Vec2& b,
                        double tol = 1e-6);

}  // namespace nav
}  // namespace aura
