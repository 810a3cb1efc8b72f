// The spatial uncertainty map (SUM) of Ch. VII (L3078-3094). ROS-free.
//
// Growth (L3153-3194): each "turn and run" moves the polygon's every vertex and its centre by
// the Table 3 statistics of the terrain and takes the hull; the wedge keeps the largest limits.
// Reduction (L3196-3263): a Class I, II or III landmark identification slices the polygon and the
// wedge with the region the measurement allows. Digest ch3_ch7 §4.4-4.5 and G2-G12 give the
// formalization followed here; where it goes beyond the text the comment says so.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace aura {
namespace ltm {
struct TerrainErrorStats;  // aura_cartographer/terrain.h: Table 3 in ft and deg
}  // namespace ltm

namespace uncertainty {

using Vec2 = Eigen::Vector2d;

// What the robot knows of its pose: a convex polygon that holds its position with a fixed
// probability (2 or 3 sigma, L3084) with the most likely point inside it, and a compass wedge
// around the most likely heading with separate clockwise and counter-clockwise limits. Position
// and heading are independent (L3092). Metres and radians, map frame; headings counter-clockwise
// from x; the clockwise side of the wedge is toward smaller headings.
struct PoseRegion {
  std::vector<Vec2> polygon;  // convex, counter-clockwise, open (last != first)
  Vec2 center = Vec2::Zero();
  double heading = 0.0;
  double cw = 0.0, ccw = 0.0;  // >= 0
};

// A square of half side `half_width` (m) around `center`, heading +- heading_tol: a start known
// to within a bound, as in the localization experiment's +-1 ft (L3886, L3165).
PoseRegion squareRegion(const Vec2& center, double half_width, double heading, double heading_tol);

// Table 3 (L3126-3151) converted once to metres and radians.
struct GrowthRates {
  double loss = 0.0;           // mean translational loss, m per m
  double inertial = 0.0;       // m lost per start/stop cycle
  double loss_sigma = 0.0;     // m per m
  double drift = 0.0;          // rad per m
  double drift_sigma = 0.0;    // rad per m
  double rot_loss = 0.0;       // rad per rad
  double rot_sigma = 0.0;      // rad per rad
  double skitter = 0.0;        // m per rad
  double skitter_sigma = 0.0;  // m per rad
  static GrowthRates fromTable3(const ltm::TerrainErrorStats& s);
};

// G11: the element-wise worst of two terrains' statistics, for a map that straddles a boundary.
ltm::TerrainErrorStats worstTerrain(const ltm::TerrainErrorStats& a,
                                    const ltm::TerrainErrorStats& b);

// G3: how the turn's rotational band is split between the wedge's sides.
enum class RotationGrowth {
  kSymmetricCapped,  // +-k sigma_r |theta| about the mean-corrected heading, the over-rotation
                     // side capped at the commanded turn (the robot "will never go further than
                     // it is commanded", L3126)
  kLiteralFig71,     // Fig. 71b: all turn growth (k sigma_r |theta|) on the under-rotation side;
                     // the other side grows by the run's drift only
};
// G4: the drift bound per side.
enum class DriftBound { kMeanPlusKSigma, kMeanOnly };

struct SumParams {
  double k_sigma = 3.0;  // G2: 2 or 3 sigma (95-99 %, L3084)
  RotationGrowth rotation_growth = RotationGrowth::kSymmetricCapped;
  DriftBound drift_bound = DriftBound::kMeanPlusKSigma;
  // The positional sector of a run spreads by half the drift (the chord of a constant-curvature
  // arc turns by half its heading change) while the wedge takes the whole; true spreads the sector
  // by the whole drift (the conservative reading of "drift ... added", L3159-3161).
  bool full_drift_in_position = false;
  int arc_segments = 8;   // circumscribed segments for an outer arc
  int disk_segments = 8;  // the skitter disk's circumscribed polygon
  int max_vertices = 64;  // polygon cap (superset-preserving reduction)
  // Continuous motion (digest §4.4 REC, beyond the text): odometry is cut into turn-and-run
  // pieces every 1 ft, every 5 degrees, and at each stop.
  double piece_length = 0.3048;                 // m (1 ft)
  double piece_turn = 5.0 * 0.017453292519943295;  // rad (5 deg)
  double in_place_distance = 0.01;  // m: a piece that moved less is a turn in place (skitter)
  int reduction_passes = 2;         // wedge and polygon steps alternated this many times
  double lost_area = 400.0 * 0.09290304;  // m^2: G12 lost_area_ft2 = 400 (L3257)
};

class SpatialUncertaintyMap {
 public:
  enum class Outcome { kReduced, kUnchanged, kContradiction };

  explicit SpatialUncertaintyMap(const SumParams& params = SumParams());

  // A new map (the polygon is re-hulled); forgets the odometry of advance().
  void reset(const PoseRegion& region);
  const PoseRegion& region() const { return region_; }
  const SumParams& params() const { return params_; }

  // The 1987 transform (Figs. 70-72): a turn of theta (rad, CCW+) in place, then a run of
  // `distance` (m >= 0) along the new heading. `move_started`: the run starts from rest, so the
  // inertial loss applies (G6: once per start/stop cycle).
  void turnAndRun(double theta, double distance, const ltm::TerrainErrorStats& s,
                  bool move_started = true);

  // Continuous motion from successive odometry poses (encoder reports, L3055: x, y, heading in
  // the odometry frame, m and rad). The motion is cut into pieces (SumParams) and each applied as
  // a turn-and-run: a piece that hardly moved is a turn in place (with skitter); a curved run
  // folds its heading change into the run (no skitter). The inertial loss is applied once per
  // start/stop cycle, on the cycle's first run piece. Forward motion is assumed.
  void advance(double x, double y, double heading, bool moving, const ltm::TerrainErrorStats& s);
  // Applies the partial piece now, e.g. before a reduction stamped at this instant (L3057).
  void flush(const ltm::TerrainErrorStats& s);

  // Class I (Fig. 73): the sensor, at `sensor_offset` (m, robot frame: the camera sits ~0.37 m
  // ahead of the centre), sees the vertical line at `landmark` (map) under `bearing` (rad, CCW+,
  // relative to the robot's heading) +- tol.
  Outcome reduceBearing(const Vec2& landmark, double bearing, double tol,
                        const Vec2& sensor_offset);
  // Class II (Fig. 74): the same plus a range band [range_min, range_max] (m) from the sensor.
  Outcome reduceRangeBearing(const Vec2& landmark, double bearing, double bearing_tol,
                             double range_min, double range_max, const Vec2& sensor_offset);
  // Class III (Fig. 75): a ground line through a->b (map). The sensor's signed distance from it
  // (m, + left of a->b) +- dist_tol, and the line's direction a->b relative to the robot's heading
  // (rad, CCW+) +- angle_tol; the 180 degree ambiguity of the direction is resolved by the wedge.
  Outcome reduceLine(const Vec2& a, const Vec2& b, double signed_distance, double dist_tol,
                     double relative_angle, double angle_tol, const Vec2& sensor_offset);
  //
  // Classes I and II alternate a wedge step (the headings under which some polygon point sees the
  // landmark at the bearing) and a polygon step (the points some wedge heading allows), digest
  // §4.5, SumParams::reduction_passes times. The sensor offset is beyond the text, which treats
  // the camera as at the robot's centre. The wedge step handles it exactly: the admissible
  // headings are extremal at the polygon's vertices and are solved in closed form there. The step
  // is skipped while the polygon comes within |offset| of the landmark. The polygon steps are
  // conservative: the sensor's region (cone, annular sector, strip) is widened edge by edge by
  // the support of the arc of offsets R(h) offset over the wedge. That is exact for Class III's
  // strip and a superset otherwise.
  // Every reduction that would leave nothing leaves the map as it was and returns kContradiction
  // (a possible misidentification, for the caller to count). kUnchanged: consistent, but neither
  // the polygon nor the wedge shrank (the centres may still have moved toward the measurement).

  double area() const;  // m^2
  // The pose (map, m, rad) lies in polygon x wedge.
  bool contains(const Vec2& p, double heading) const;
  // L3257 / G12: the map has grown past the lost-area threshold.
  bool disoriented() const { return area() > params_.lost_area; }
  // G25: some point of the polygon lies between d_min and d_max (m) of `landmark`, and some
  // heading of the wedge lies in the viewpoint arc from heading_min counter-clockwise to
  // heading_max (rad). A landmark's find-landmark SI may then activate (L3286, L3307).
  bool mayActivate(const Vec2& landmark, double d_min, double d_max, double heading_min,
                   double heading_max) const;

 private:
  struct TurnBand {
    double mean = 0.0;          // mean-corrected turn, rad
    double cw = 0.0, ccw = 0.0;  // growth of the wedge's sides, rad
  };
  TurnBand turnBand(double theta, const GrowthRates& r) const;
  void turnInPlace(double theta, const GrowthRates& r);
  void run(double distance, double curve, bool inertial, const GrowthRates& r);
  void applyPiece(const GrowthRates& r);
  void finishGrowth();

  Outcome finishReduction(const PoseRegion& before, const Vec2& center_guess);

  SumParams params_;
  PoseRegion region_;
  // advance(): the odometry pose the current piece started at, the last one seen, the heading
  // change accumulated over the piece, whether the robot was moving, and whether the current
  // start/stop cycle still owes its inertial loss.
  bool have_odometry_ = false;
  Vec2 piece_start_ = Vec2::Zero();
  Vec2 last_position_ = Vec2::Zero();
  double last_heading_ = 0.0;
  double piece_turn_ = 0.0;
  bool was_moving_ = false;
  bool inertial_pending_ = false;
};

}  // namespace uncertainty
}  // namespace aura
