// AuRA's sonar processing (Ch. VI §3, L2836-2850; digest ch6 §6, A25), ROS-free:
//   ObstacleTracker: ring scans -> perceived obstacles, each with a certainty that rises with
//     repeated consistent returns and falls when they stop (the find-obstacle perceptual schema
//     of Ch. III §2.5 / Fig. 51: motor SIs act only once it passes their threshold, L2180-2190).
//   DoorFinder: the hard-coded door-finding strategy of L2844-2848 (wall on one side, a large
//     rise in the wall-side reading where the door begins, a marked drop where the wall comes
//     back, the door at the midpoint of the two wall ends).
// Frames: scans carry the robot's pose in the odometric frame; tracks and doors are in that frame.
// Units: metres, seconds, radians.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace aura {
namespace perception {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

// One ring scan as the processor sees it.
struct RingScan {
  double stamp = 0;              // s
  std::vector<double> ranges;    // m, per transducer; non-finite readings are dropped and counted
  std::vector<double> angles;    // rad, bearing of each transducer in the robot frame
  double min_range = 0.2743;     // m: 0.9 ft, the Polaroid's minimum (L2838)
  double max_range = 7.7724;     // m: 25.5 ft, "no echo"
  double resolution = 0.03048;   // m: 0.1 ft quantization
  double field_of_view = 0.5236; // rad: full cone width (the Polaroid's ~30 degrees, digest ch6 §6.1)
  Pose2 pose;                    // robot pose (odom) when the scan was taken
};

// --- Perceived obstacles -----------------------------------------------------------------------
// The text turns every return into a repulsive vector (L2842) and says no more about tracking; the
// choices below are ours (digest ch5 §4.2 life-cycle, ch6 A25) and are parameters:
// - a return is a point on a surface at ring_radius + reading from the centre, along the beam;
// - neighbouring transducers whose points lie within cluster_gap form one object, cut into
//   pieces no longer than max_span so that a wall becomes a row of small obstacles, not one
//   huge disk that would fill the hall;
// - an object matches the nearest track (its position predicted with its velocity) within the
//   two radii plus match_distance; a match raises the certainty c <- c + rise (1 - c);
// - a track a beam looks straight through (the reading is longer than the track's distance) is
//   strong evidence of absence (digest ch6 §6.5: "the absence of an expected surface tells more
//   than the presence of one"): c <- c (1 - decay_seen_through); a track no beam covered this
//   scan fades slowly, c <- c (1 - decay_unseen); it is forgotten below drop or beyond max_range.
struct TrackerParams {
  double ring_radius = 0.4572;        // m: transducer faces on the 1.5 ft rim (drv.urdf)
  double cluster_gap = 0.3048;        // m: 1 ft between the points of neighbouring beams
  double max_span = 0.6096;           // m: 2 ft, the longest piece one object may cover
  double point_radius = 0.0762;       // m: 0.25 ft, the radius given to a single return
  double match_distance = 0.3048;     // m: 1 ft gate beyond the radii
  double rise = 0.3;                  // per consistent scan: 0.3, 0.51, 0.66, 0.76 (70% on the 4th, Fig. 51)
  double decay_seen_through = 0.5;    // per scan a beam sees past the track
  double decay_unseen = 0.05;         // per scan no beam covers it
  double drop = 0.05;                 // forgotten below this certainty
  double max_track_range = 7.7724;    // m: beyond the sonar's reach from the robot, dropped
  int velocity_window = 8;            // scans the velocity is fitted over (least squares): a centre
                                      // jumps between beams 15 degrees apart, so a two-scan difference is noise
  double velocity_min_span = 1.0;     // s: no velocity from a shorter history
  double max_speed = 1.5;             // m/s: faster apparent motion is a mismatch, not motion
};

struct Track {
  uint32_t id = 0;
  Vec2 position = Vec2::Zero();  // m, odom
  double radius = 0;             // m, enclosing radius of the points that support it
  double certainty = 0;          // 0..1
  uint32_t observations = 0;
  Vec2 velocity = Vec2::Zero();  // m/s, odom
  double first_seen = 0, last_seen = 0;  // s
  Pose2 observer;                // robot pose at the scan that last saw it
  std::vector<std::pair<double, Vec2>> history;  // (stamp, position) of the last sightings
};

struct TrackerStats {
  long scans = 0;
  long dropped_readings = 0;  // non-finite or negative ranges
  long created = 0, deleted = 0;
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const TrackerParams& p = TrackerParams()) : p_(p) {}
  // One scan: cluster, match, update certainties, forget.
  void update(const RingScan& s);
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerStats& stats() const { return stats_; }
  void clear() { tracks_.clear(); }

  // The objects one scan holds (exposed for tests): centre, radius.
  struct Blob {
    Vec2 centre;
    double radius;
    int beams;
  };
  std::vector<Blob> cluster(const RingScan& s);

 private:
  Vec2 fitVelocity(const std::vector<std::pair<double, Vec2>>& history) const;
  TrackerParams p_;
  std::vector<Track> tracks_;
  TrackerStats stats_;
  uint32_t next_id_ = 1;
  double last_stamp_ = -1;
};

// --- Door finding (L2844-2848) ----------------------------------------------------------------
struct DoorParams {
  double ring_radius = 0.4572;  // m: transducer faces on the 1.5 ft rim (drv.urdf)
  double wall_max = 2.4384;     // m: a wall counts within 8 ft of the side transducer (not in the text)
  double jump = 0.6096;         // m: "a large sonar reading increase": 2 ft beyond the wall
  double min_width = 0.9144;    // m: 3 ft, narrower openings are not doors for the DRV
  double max_width = 3.6576;    // m: 12 ft, wider is the wall's end, not a door
  double wall_smoothing = 0.3;  // of the running wall distance
  bool beam_correction = true;  // widen each end by r tan(fov/2): the cone sees a jamb before its axis does
};

struct Door {
  Vec2 first_end = Vec2::Zero(), second_end = Vec2::Zero(), center = Vec2::Zero();  // m, odom
  double width = 0;    // m
  double heading = 0;  // rad, odom: through the door, away from the robot's side of the wall
  int side = 0;        // 0 left, 1 right
  double stamp = 0;    // s, when the wall came back
};

class DoorFinder {
 public:
  explicit DoorFinder(const DoorParams& p = DoorParams()) : p_(p) {}
  // One scan; a door when this scan completes one.
  std::optional<Door> update(const RingScan& s);

 private:
  struct Side {
    enum { kNone, kWall, kOpen } state = kNone;
    double wall_range = 0;                  // running wall distance (reading)
    Vec2 last_wall = Vec2::Zero();          // where the axis last met the wall
    Vec2 first_end = Vec2::Zero();
    Vec2 along = Vec2::Zero();              // direction of travel along the wall at the opening
    double open_range = 0;                  // the wall distance when the opening began
    Vec2 open_robot = Vec2::Zero();         // robot position when the opening began
  };
  DoorParams p_;
  Side side_[2];
};

// The transducer whose bearing is nearest `bearing` (robot frame), or -1.
int nearestTransducer(const RingScan& s, double bearing);

}  // namespace perception
}  // namespace aura
