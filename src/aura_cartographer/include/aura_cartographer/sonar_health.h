// A stuck transducer found and silenced (beyond the text, which trusts every reading). The ring
// turns with the robot: a surface ahead of a transducer changes its range as the beam sweeps
// across it. A reading that stays the same while the robot's heading spans
// `stuck_turn` and the point it puts the echo at moves by `stuck_spread` is not the world's: the
// echo goes round with the robot. (A robot that orbits a post or a corner keeps one range to it
// too, but the echo's point stays put.) Such a transducer's readings are replaced by "no echo"
// until the reading changes again (it may have come loose). Every consumer of the raw ring (panic
// monitor, schema manager, sonar processor, short-term memory) passes its scans through its own
// SonarHealth: the same scans give the same verdicts in each, in lockstep as out of it.
//
// A transducer that never hears an echo (always the maximum, a dead bank) is not found: open
// space reads the same. The ring's overlapping cones are what cover for it.
//
// Metres and radians; ROS-free but for the message type it filters.
#pragma once

#include <aura_msgs/SonarScan.h>

#include <boost/make_shared.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace aura {

struct SonarHealthParams {
  // rad (90 deg) of heading under one reading. A flat surface square to the beam keeps one reading
  // while its normal is within the 30 degree cone and a little beyond (48 degrees in all at 1 m,
  // 37 at 7 m, before the range grows by a quantum): twice that is no surface.
  double stuck_turn = 1.5707963267948966;
  double tolerance = 0.01524;              // m: half a quantum of 0.1 ft (L2894): the same reading
  double stuck_spread = 0.3048;            // m (1 ft): how far the echo's point must have gone round
  double ring_radius = 0.4572;             // m: the transducers' faces on the 1.5 ft rim (drv.urdf)
};

class SonarHealth {
 public:
  explicit SonarHealth(const SonarHealthParams& p = SonarHealthParams()) : p_(p) {}

  // The scan with every stuck transducer's reading set to the maximum (no echo); the same
  // pointer when none is. `newly` (if given) gets the transducers found stuck by this scan.
  aura_msgs::SonarScan::ConstPtr check(const aura_msgs::SonarScan::ConstPtr& scan, std::vector<int>* newly = nullptr) {
    const auto& q = scan->pose.pose.orientation;
    const double heading = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    const double max_range = scan->max_range > 0 ? scan->max_range : 7.7724;
    const double px = scan->pose.pose.position.x, py = scan->pose.pose.position.y;
    if (state_.size() != scan->ranges.size()) state_.assign(scan->ranges.size(), Transducer());
    boost::shared_ptr<aura_msgs::SonarScan> out;
    for (size_t i = 0; i < scan->ranges.size(); ++i) {
      Transducer& t = state_[i];
      const double r = scan->ranges[i];
      // Where the echo puts the surface (odom frame).
      const double beam = heading + (i < scan->angles.size() ? scan->angles[i] : 0.0);
      const double hx = px + (p_.ring_radius + r) * std::cos(beam), hy = py + (p_.ring_radius + r) * std::sin(beam);
      if (!std::isfinite(r) || r >= max_range - p_.tolerance) {
        t = Transducer();  // no echo: nothing to be stuck on
        continue;
      }
      if (!t.valid || std::fabs(r - t.range) > p_.tolerance) {
        t = Transducer();
        t.valid = true;
        t.range = r;
        t.heading = heading;
        t.hx = hx;
        t.hy = hy;
        continue;
      }
      const double d = std::remainder(heading - t.heading, 2.0 * M_PI);
      t.lo = std::min(t.lo, d);
      t.hi = std::max(t.hi, d);
      t.spread = std::max(t.spread, std::hypot(hx - t.hx, hy - t.hy));
      if (!t.stuck && t.hi - t.lo >= p_.stuck_turn && t.spread >= p_.stuck_spread) {
        t.stuck = true;
        ++found_;
        if (newly) newly->push_back(static_cast<int>(i));
      }
      if (t.stuck) {
        if (!out) out = boost::make_shared<aura_msgs::SonarScan>(*scan);
        out->ranges[i] = static_cast<float>(max_range);
      }
    }
    if (!out) return scan;
    return out;
  }

  // The transducers silenced now, and how many times one was found stuck so far.
  std::vector<int> stuck() const {
    std::vector<int> s;
    for (size_t i = 0; i < state_.size(); ++i)
      if (state_[i].stuck) s.push_back(static_cast<int>(i));
    return s;
  }
  unsigned found() const { return found_; }

  // "sonar 3 reads 0.27 m whatever the robot's heading: taken as no echo until it changes".
  static std::string describe(const aura_msgs::SonarScan& scan, int i) {
    return "sonar " + std::to_string(i) + " reads " + std::to_string(scan.ranges[static_cast<size_t>(i)]).substr(0, 5) +
           " m whatever the robot's heading (a stuck transducer): taken as no echo until its reading changes";
  }

 private:
  struct Transducer {
    bool valid = false, stuck = false;
    double range = 0.0;    // m: the reading held
    double heading = 0.0;  // rad: the robot's heading when it was first read
    double lo = 0.0, hi = 0.0;  // rad: the span of headings since, relative to `heading`
    double hx = 0.0, hy = 0.0;  // m, odom: where the first reading put the echo
    double spread = 0.0;        // m: how far the echo's point has gone from there since
  };
  SonarHealthParams p_;
  std::vector<Transducer> state_;
  unsigned found_ = 0;
};

}  // namespace aura
