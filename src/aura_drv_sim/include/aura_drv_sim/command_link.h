// The link that carries the host's setpoints to the drive, as a world's sensor_faults make it
// (`{link: commands, fault: lossy, drop, delay, from, to}`): while such a fault is in force a
// setpoint is lost with probability `drop` (one seeded draw per setpoint, in the order they
// come, so that a run repeats) or reaches the drive `delay` seconds after it was sent. Outside
// every fault a setpoint goes through at once. ROS-free: the message type is a parameter.
#pragma once

#include <aura_cartographer/map_file.h>

#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

namespace aura {
namespace drv {

template <class Setpoint>
class CommandLink {
 public:
  enum class Fate { kNow, kLater, kLost };

  CommandLink(const std::vector<ltm::SensorFault>& faults, uint32_t seed) : rng_(seed * 2246822519u + 101u) {
    for (const ltm::SensorFault& f : faults)
      if (f.kind == ltm::SensorFault::Kind::kLinkLossy) faults_.push_back(f);
  }

  // The fault in force at t, if any (the first the world lists).
  const ltm::SensorFault* active(double t) const {
    for (const ltm::SensorFault& f : faults_)
      if (f.activeAt(t)) return &f;
    return nullptr;
  }

  // A setpoint sent at t: through now, queued for later (due()), or lost.
  Fate send(double t, const Setpoint& s) {
    const ltm::SensorFault* f = active(t);
    if (!f) return Fate::kNow;
    ++sent_;
    // Drawn for every setpoint under a fault, lost or not: the draws stay in step with the
    // setpoints whatever the fraction.
    const double u = static_cast<double>(rng_() >> 8) * (1.0 / 16777216.0);
    if (u < f->drop) {
      ++lost_;
      return Fate::kLost;
    }
    if (f->delay <= 0.0) return Fate::kNow;
    queue_.emplace_back(t + f->delay, s);
    return Fate::kLater;
  }

  // The queued setpoints due by t, in the order they were sent (none overtakes one sent before it).
  std::vector<Setpoint> due(double t) {
    std::vector<Setpoint> out;
    while (!queue_.empty() && queue_.front().first <= t + 1e-9) {
      out.push_back(std::move(queue_.front().second));
      queue_.pop_front();
    }
    return out;
  }

  unsigned sent() const { return sent_; }  // under a fault
  unsigned lost() const { return lost_; }

 private:
  std::vector<ltm::SensorFault> faults_;
  std::mt19937 rng_;
  std::deque<std::pair<double, Setpoint>> queue_;  // (due, setpoint): first in, first out, as on a wire
  unsigned sent_ = 0, lost_ = 0;
};

}  // namespace drv
}  // namespace aura
