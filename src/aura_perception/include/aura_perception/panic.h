// AuRA's panic processes (Ch. VI §6.2, L2896-2906; digests ch5 §5.6, ch6 §7), ROS-free: reflexes
// on the raw sonar ring that bypass every higher level.
//   panic-stop ("freeze"): a reading in the direction of motion below the threshold (about
//     2 ft, L2902) stops the robot; stop commands flow until safe readings return.
//   blockage: any of the three leading sonars below 3.5 ft (the multi-component test, L3967),
//     a notice for the higher levels (L2902-2904).
//   panic-avoid ("flight"): a head-on approach confirmed on successive scans, time to contact
//     under a threshold: turn 90 degrees toward the clearer side and run (thresholds: digest
//     ch6 A27, the text gives none).
// Angles in the robot frame (0 ahead, counter-clockwise), ranges in metres.
#pragma once

#include <optional>
#include <vector>

namespace aura {
namespace perception {

struct PanicParams {
  double stop_range = 0.6096;     // m: 2 ft (L2902)
  double release_margin = 0.05;   // m: readings must clear stop_range by this to release (not in the text)
  double sector = 0.2618;         // rad: +-15 degrees about the direction of motion: the three leading sonars (A26)
  double blockage_range = 1.0668; // m: 3.5 ft (L3967)
  double moving_speed = 0.02;     // m/s: slower than this the robot is not moving
  double ttc = 5.0;               // s: panic-avoid time to contact (A27)
  int confirm_scans = 3;          // consecutive confirming scans (A27)
  double closing_speed = 0.061;   // m/s: 0.2 ft/s beyond the robot's own (A27)
  double max_closing_speed = 3.0; // m/s: faster is a range jump, not an approach (not in the text: a running person)
  double avoid_distance = 0.9144; // m: how far to run sideways (3 ft; not in the text)
  double turning_rate = 0.05;     // rad/s: turning faster than this, range rates are not trusted
  int rate_window = 8;            // scans the range rate is fitted over: readings come in 0.1 ft steps,
                                  // so a rate from two scans 0.14 s apart is +-0.2 m/s of noise
};

struct Scan {
  double stamp = 0;               // s
  std::vector<double> ranges;     // m; non-finite = dropped
  std::vector<double> angles;     // rad, robot frame
};

// The transducers within the sector round a direction (rad, robot frame).
std::vector<int> leadingSonars(const Scan& s, double direction, double sector);

class PanicStop {
 public:
  explicit PanicStop(const PanicParams& p = PanicParams()) : p_(p) {}
  struct Decision {
    enum Kind { kNone, kStop, kRelease } kind = kNone;
    int sonar = -1;
    double range = 0;
  };
  // direction: of motion (robot frame), or none when the robot neither moves nor is commanded to.
  // While frozen it answers kStop every scan (a continuous stream), kRelease once readings in the
  // direction of motion are safe again.
  Decision update(const Scan& s, std::optional<double> direction);
  bool frozen() const { return frozen_; }

 private:
  PanicParams p_;
  bool frozen_ = false;
  double frozen_direction_ = 0;
};

struct Blockage {
  std::vector<int> sonars;
  double min_range = 0;
};
std::optional<Blockage> blockage(const Scan& s, double heading, const PanicParams& p = PanicParams());

class PanicAvoid {
 public:
  explicit PanicAvoid(const PanicParams& p = PanicParams()) : p_(p) {}
  struct Decision {
    bool avoid = false;
    int sonar = -1;
    double range = 0;
    double heading = 0;   // rad, robot frame: +-90 degrees toward the clearer side
    double distance = 0;  // m
    double closing = 0;   // m/s: the object's own approach that set it off
  };
  // The robot's own speed toward each reading is speed * cos(bearing - motion_direction): right
  // for a small object, not for a wall seen obliquely (its range falls as speed / cos), so while
  // the robot moves only the leading sonars are watched; while it turns ranges mean nothing and
  // the window starts again.
  Decision update(const Scan& s, double speed, double motion_direction, double turn_rate = 0.0);

 private:
  PanicParams p_;
  std::vector<Scan> history_;  // the last rate_window scans
  std::vector<int> confirmations_;
};

}  // namespace perception
}  // namespace aura
