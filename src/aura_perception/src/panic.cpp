#include "aura_perception/panic.h"

#include <cmath>
#include <limits>

namespace aura {
namespace perception {

namespace {
double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}
bool valid(double r) { return std::isfinite(r) && r >= 0; }
}  // namespace

std::vector<int> leadingSonars(const Scan& s, double direction, double sector) {
  std::vector<int> out;
  for (size_t i = 0; i < s.ranges.size() && i < s.angles.size(); ++i)
    if (std::fabs(wrap(s.angles[i] - direction)) <= sector + 1e-9) out.push_back(static_cast<int>(i));
  return out;
}

PanicStop::Decision PanicStop::update(const Scan& s, std::optional<double> direction) {
  Decision d;
  const double dir = direction ? *direction : frozen_direction_;
  if (!direction && !frozen_) return d;  // not moving: nothing to freeze
  int worst = -1;
  double worst_r = std::numeric_limits<double>::infinity();
  for (int i : leadingSonars(s, dir, p_.sector)) {
    const double r = s.ranges[static_cast<size_t>(i)];
    if (valid(r) && r < worst_r) {
      worst_r = r;
      worst = i;
    }
  }
  if (!frozen_) {
    if (worst >= 0 && worst_r < p_.stop_range) {
      frozen_ = true;
      frozen_direction_ = dir;
      d.kind = Decision::kStop;
      d.sonar = worst;
      d.range = worst_r;
    }
    return d;
  }
  // Frozen: the stream of stops goes on until the way the robot wants to go is clear.
  if (direction) frozen_direction_ = *direction;
  if (worst >= 0 && worst_r < p_.stop_range + p_.release_margin) {
    d.kind = Decision::kStop;
    d.sonar = worst;
    d.range = worst_r;
  } else {
    frozen_ = false;
    d.kind = Decision::kRelease;
  }
  return d;
}

std::optional<Blockage> blockage(const Scan& s, double heading, const PanicParams& p) {
  Blockage b;
  b.min_range = std::numeric_limits<double>::infinity();
  for (int i : leadingSonars(s, heading, p.sector)) {
    const double r = s.ranges[static_cast<size_t>(i)];
    if (valid(r) && r < p.blockage_range) {
      b.sonars.push_back(i);
      b.min_range = std::min(b.min_range, r);
    }
  }
  if (b.sonars.empty()) return std::nullopt;
  return b;
}

PanicAvoid::Decision PanicAvoid::update(const Scan& s, double speed, double motion_direction, double turn_rate) {
  Decision d;
  const size_t n = s.ranges.size();
  if (std::fabs(turn_rate) > p_.turning_rate) {
    history_.clear();
    confirmations_.assign(n, 0);
    return d;
  }
  const bool moving = speed > p_.moving_speed;
  if (confirmations_.size() != n || (!history_.empty() && history_.back().ranges.size() != n)) {
    confirmations_.assign(n, 0);
    history_.clear();
  }
  history_.push_back(s);
  if (history_.size() > static_cast<size_t>(std::max(2, p_.rate_window))) history_.erase(history_.begin());
  if (history_.size() >= static_cast<size_t>(std::max(2, p_.rate_window))) {
    for (size_t i = 0; i < n; ++i) {
      // The range rate: a least-squares slope over the window.
      double st = 0, sr = 0, stt = 0, str = 0, jump = 0, last_t = 0, last_r = -1;
      int k = 0;
      for (const Scan& h : history_) {
        const double r = h.ranges[i];
        if (!valid(r)) continue;
        const double t = h.stamp - s.stamp;
        // The fastest change between two scans of the window: a jump spoils the whole fit.
        if (last_r >= 0 && t - last_t > 1e-9) jump = std::max(jump, std::fabs(r - last_r) / (t - last_t));
        last_t = t;
        last_r = r;
        st += t;
        sr += r;
        stt += t * t;
        str += t * r;
        ++k;
      }
      const double den = k * stt - st * st;
      const bool watched = !moving || std::fabs(wrap(s.angles[i] - motion_direction)) <= p_.sector + 1e-9;
      if (!watched || k < static_cast<int>(history_.size()) || den <= 1e-12 || !valid(s.ranges[i])) {
        confirmations_[i] = 0;
        continue;
      }
      const double rate = (k * str - st * sr) / den;  // m/s, negative when closing
      // Closing speed of the object itself: the range rate less the robot's own approach.
      const double own = speed * std::cos(wrap(s.angles[i] - motion_direction));
      const double closing = -rate - std::max(0.0, own);
      // A window holding a change faster than anything walks or rolls here is a range jump (a
      // beam swinging from a far surface to a near one as the ring turns), not an approach.
      const bool approaching = closing > p_.closing_speed && jump < p_.max_closing_speed + speed && -rate > 1e-9 &&
                               s.ranges[i] / -rate < p_.ttc;
      confirmations_[i] = approaching ? confirmations_[i] + 1 : 0;
      if (confirmations_[i] >= p_.confirm_scans && !d.avoid) {
        d.avoid = true;
        d.sonar = static_cast<int>(i);
        d.range = s.ranges[i];
        d.closing = closing;
      }
    }
  }
  if (d.avoid) {
    // Turn 90 degrees toward the side with more sonar clearance.
    const double bearing = s.angles[static_cast<size_t>(d.sonar)];
    auto clearance = [&](double dir) {
      double m = std::numeric_limits<double>::infinity();
      for (int i : leadingSonars(s, dir, 0.5))
        if (valid(s.ranges[static_cast<size_t>(i)])) m = std::min(m, s.ranges[static_cast<size_t>(i)]);
      return m;
    };
    const double left = wrap(bearing + M_PI / 2), right = wrap(bearing - M_PI / 2);
    d.heading = clearance(left) >= clearance(right) ? left : right;
    d.distance = p_.avoid_distance;
    for (int& c : confirmations_) c = 0;
    history_.clear();
  }
  return d;
}

}  // namespace perception
}  // namespace aura
