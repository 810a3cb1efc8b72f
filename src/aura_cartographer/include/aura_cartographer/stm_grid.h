// Short-term memory's top level (Ch. IV §5, L1970-1977, L2002-2004; digest ch4_planning.md §6.1, §6.3, A23,
// A24), ROS-free: a sonar occupancy grid in the Moravec-Elfes manner. Cells hold a value in
// [-1, +1] (-1 very likely empty, +1 very likely occupied, 0 no information; A23); no single
// reading is trusted: each reading's wedge adds evidence of emptiness inside its range and of
// occupancy on its arc, and a cell's magnitude grows with confirming data and shrinks with
// contradicting data (kept internally as log-odds, the value being tanh(L / 2) = 2p - 1). The
// grid lives in a "local-global" frame anchored to the current leg and moves with each new leg
// (L1970, L1977): 64 x 64 cells of 1 ft by default (A24).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace aura {
namespace ltm {

struct StmGridParams {
  int width = 64, height = 64;    // cells (A24)
  double resolution = 0.3048;     // m per cell: 1 ft (A24)
  double half_angle = 0.2182;     // rad: half the sonar cone (12.5 deg)
  double min_range = 0.2743;      // m: 0.9 ft, the sensor's minimum (L2826)
  double max_range = 7.7724;      // m: 25.5 ft; a reading there is "no echo": emptiness only
  double arc_depth = 0.2286;      // m: half-thickness of the occupied arc, 0.75 ft (at least 0.6 cell: the arc must meet cell centres)
  double empty_gain = 0.4;        // log-odds per full-strength empty evidence
  double occupied_gain = 0.9;     // log-odds per full-strength occupied evidence
  double clamp = 6.0;             // |log-odds| at most this (values within +-0.995)
};

// One obstacle the grid holds: a connected group of cells at or above the threshold.
struct StmObstacle {
  Eigen::Vector2d centre;  // m, map frame
  double radius = 0;       // m, enclosing the cells
  double certainty = 0;    // mean value of its cells, 0..1
  int cells = 0;
};

class StmGrid {
 public:
  explicit StmGrid(const StmGridParams& p = StmGridParams());

  // Moves the grid to a new leg (L1977): cleared, its centre at `centre` (map frame), its x axis
  // along `yaw`.
  void reanchor(const Eigen::Vector2d& centre, double yaw);

  // Slides the grid by whole cells along its own axes (dx, dy cells), keeping what it holds
  // where the old and new grids overlap; cells it moves onto are unknown. Beyond the text: its
  // 64 x 64 ft grid (A24) is shorter than many legs, so it follows the robot along a long leg.
  void shift(int dx, int dy);
  // Shifts the grid so that `p` (map frame) sits at cell (keep_x, keep_y) when it lies outside
  // [lo_x, hi_x) x [lo_y, hi_y) in cells; returns whether it moved.
  bool follow(const Eigen::Vector2d& p, int lo_x, int hi_x, int lo_y, int hi_y, int keep_x, int keep_y);

  // One reading from a transducer at `origin` (map frame) pointing along `bearing` (rad, map).
  // Returns false (and counts it) for a reading that is not a finite non-negative number.
  bool addReading(const Eigen::Vector2d& origin, double bearing, double range);

  double value(int ix, int iy) const;  // [-1, 1]
  bool known(int ix, int iy) const;    // some reading has touched it
  // The cell holding a map-frame point, or false when outside.
  bool cellOf(const Eigen::Vector2d& p, int* ix, int* iy) const;
  Eigen::Vector2d cellCentre(int ix, int iy) const;  // map frame

  // nav_msgs/OccupancyGrid view (A23): round(50 (v + 1)) in 0..100, -1 where unknown; row-major
  // from the grid's origin corner, as OccupancyGrid wants.
  std::vector<int8_t> occupancyView() const;
  // The grid's lower-left corner and orientation in the map frame.
  Eigen::Vector2d originCorner() const;
  double yaw() const { return yaw_; }

  // Connected groups (8-neighbour) of cells with value >= threshold (A26: +0.5). With tile > 0
  // each group is cut into its parts within tile x tile cell squares of the grid (beyond the
  // text): a wall seen along its length is then a row of small discs on the wall, which the
  // planner can tell from the map's own wall, rather than one disc as wide as the wall is long
  // that swallows the way beside it.
  std::vector<StmObstacle> obstacles(double threshold = 0.5, int tile = 0) const;

  const StmGridParams& params() const { return p_; }
  long dropped() const { return dropped_; }

 private:
  StmGridParams p_;
  Eigen::Vector2d centre_{0, 0};
  double yaw_ = 0;
  std::vector<float> logodds_;
  std::vector<uint8_t> known_;
  long dropped_ = 0;
};

// A ring's readings taken in once per viewpoint (beyond the text). Log-odds updates assume
// independent readings, but a robot standing still reads the same thing from the same place
// scan after scan: before a cone 8 m off, the edges of the 3.5 m arc it reads (Elfes weight 0.5)
// crossed the threshold too, and the arcs of a few cones closed a lot's gaps (random field 13).
// A sensor's reading is new evidence unless it comes from within `distance` (m) and `angle`
// (rad) of where that sensor's last admitted reading came from and reads within `range` (m) of
// it. distance 0: every reading is admitted.
class ViewpointGate {
 public:
  explicit ViewpointGate(double distance = 0.0, double angle = 0.035, double range = 0.05)
      : distance_(distance), angle_(angle), range_(range) {}
  // Whether sensor `i`'s reading is new evidence (then it becomes the sensor's last); readings
  // that are not finite are admitted (the grid drops and counts them).
  bool admit(size_t i, const Eigen::Vector2d& origin, double bearing, double range);
  void reset() { last_.clear(); }  // the grid forgot what it held: every viewpoint is new again
  long refused() const { return refused_; }

 private:
  struct Last {
    Eigen::Vector2d origin;
    double bearing = 0, range = -1;
    bool set = false;
  };
  double distance_, angle_, range_;
  std::vector<Last> last_;
  long refused_ = 0;
};

}  // namespace ltm
}  // namespace aura
