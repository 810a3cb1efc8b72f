// AuRA's motor schemas (Arkin 1987, Ch. V §4; digest ch5_motor_schemas.md §2-§3, §8), ROS-free:
// each schema instantiation (SI) outputs one normalised velocity vector at the robot's position
// (L2172; gains against a baseline of 1.0, L3597); move-robot sums them, keeps the sum within
// bounds and turns it into a heading and a speed. Units: metres, seconds, radians; the vectors
// are dimensionless ("normal-velocity units"), turned into m/s by move-robot's v_unit.
//
// Where the text gives no formula the digest's recommendation (§8, item number given) is used
// and the comment says so.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace aura {
namespace schema {

using Vec2 = Eigen::Vector2d;

// One SI's output in one cycle.
struct Output {
  Vec2 v = Vec2::Zero();
  bool infinite = false;  // inside an obstacle's radius: v holds the unit direction of the push (§8.3)
  bool done = false;      // move-to-goal's implicit stop-when fired (§2.5)
  bool lost = false;      // follow-the-leader has no leader within its abandonment distance
};

// --- avoid-static-obstacle (§2.2, L2366-2384) ---------------------------------------------------
// Magnitude 0 beyond the sphere of influence S, (S - d)/(S - R) * G between R and S, "infinite"
// inside R (d measured from the obstacle's centre, R its radius after growth); direction away
// from the obstacle along the line from its centre through the robot.
Output avoidStaticObstacle(const Vec2& robot, const Vec2& centre, double R, double S, double G);
double avoidMagnitude(double d, double R, double S, double G);  // +inf for d <= R

// Perceptual certainty and the field (§2.2 variant A as run in Ch. V, L2416; §8.13): no field at or
// below the threshold (50%), and the sphere grows linearly with certainty above it:
// S_eff = R + (S_max - R)(c - c_th)/(1 - c_th). Returns 0 when there is no field.
double certaintySphere(double certainty, double R, double S_max, double threshold = 0.5);
// Variant B (suggested in the text): the gain in proportion to certainty above the threshold.
double certaintyGain(double certainty, double G_max, double threshold = 0.5);

// The sonar form used on HARV (§2.2, L2842, L2850; §8.4, §8.5): one repulsive vector per return inside the
// sphere, away from the sensed point along minus the beam axis, with d the reading (from the
// transducer face), R the sensor minimum (0.9 ft: collision imminent) and S on the same scale.
struct SonarReturn {
  double range;  // m
  Vec2 beam;     // unit vector of the transducer axis, same frame as the output
};
enum class SonarCombine {
  kSum,  // the text's per-return summation (faithful; walls repel more than posts)
  kMax,  // the strongest return only (later re-implementations)
};
Output avoidSonar(const std::vector<SonarReturn>& returns, double R, double S, double G, SonarCombine mode);

// avoid-moving-obstacle: named without a formula (§2.10). Extension (§8.20): avoid-static
// applied to the point of closest approach within `horizon` seconds, both moving straight on.
Output avoidMovingObstacle(const Vec2& robot, const Vec2& robot_velocity, const Vec2& obstacle, const Vec2& obstacle_velocity,
                           double R, double S, double G, double horizon);

// --- stay-on-path (§2.3, L2386-2402) -----------------------------------------------------------
// Toward the centreline: magnitude (d / (W/2)) G inside the path, the off-path gain P outside;
// d the distance to the centreline segment a-b (clamped to its ends, §8.10).
Output stayOnPath(const Vec2& robot, const Vec2& a, const Vec2& b, double W, double G, double P);

// --- move-ahead (§2.4, L2404-2408) and move-to-goal (§2.5, L2410-2414) -------------------------
Output moveAhead(double heading, double G);
// Constant magnitude G toward the goal; the implicit stop-when fires within `arrive` of it
// (§8.15: max(0.5 ft, one step of travel)): zero output, done = true.
Output moveToGoal(const Vec2& robot, const Vec2& goal, double G, double arrive);

// --- follow-the-leader (§2.7; no formula in the text: §8.16) --------------------------------
// r: the nearest reading within the spread (m), toward: unit vector to it. Toward the leader
// G (r - well)/(abandon - well) beyond the well, away G (well - r)/(well - r_min) inside it,
// nothing (lost) beyond the abandonment distance.
Output followTheLeader(double r, const Vec2& toward, double G, double well, double abandon, double r_min);

// --- noise (§2.6; §8.12) ---------------------------------------------------------------------
// Magnitude `gain` in a uniformly random direction held for `persistence` cycles (jittered by
// up to +-jitter of it); seeded, so runs repeat.
class Noise {
 public:
  Noise(double gain, int persistence, double jitter, uint32_t seed);
  Output step();  // one control cycle
  double gain() const { return gain_; }

 private:
  void draw();
  double gain_;
  int persistence_;
  double jitter_;
  std::mt19937 rng_;
  Vec2 dir_ = Vec2(1, 0);
  int left_ = 0;
};

// --- impatient waiting (Ch. VIII §2.6 only says the robot "roves impatiently") -------
// Beyond the text: a gain that grows while the robot is held up, G0 (1 + rate t) up to G_max,
// back to G0 once it moves; so a goal-directed SI presses harder against a temporary blockage.
double impatientGain(double G0, double waited_s, double rate_per_s, double G_max);

// --- Perceptual binding: the find-obstacle life-cycle (Ch. III §2.5, Ch. V §2.1, L2180-2190;
// digest §4.2, AS-15) ----------------------------------------------------------------------------
// One avoid SI bound to find-obstacle stands for a motor SI per perceived obstacle: each child
// hibernates (no output) until its percept's certainty passes the SI's threshold for action
// (Fig. 51: 70%), then acts with a sphere of influence that grows with the certainty above the
// threshold (certaintySphere, as in the Ch. V simulations); a percept that goes away takes its
// child with it, and one that goes before it ever passed the threshold was a phantom: both SIs
// deinstantiated, no motor output ever produced.
struct Percept {
  uint32_t id = 0;
  Vec2 position = Vec2::Zero();  // same frame as the robot
  double radius = 0;             // m
  double certainty = 0;          // 0..1
  Vec2 velocity = Vec2::Zero();  // m/s
};

struct BindingParams {
  double threshold = 0.7;       // threshold for action (Fig. 51)
  double robot_radius = 0.4572; // m: added to the percept's radius, so R is the contact distance
  double sphere = 0.9144;       // m: S_max beyond R (sphere of influence at full certainty)
  double gain = 1.0;
  bool grow_sphere = true;      // false: the full sphere as soon as the threshold is passed
  bool moving = false;          // avoid-moving-obstacle: the field at the point of closest approach
  double min_speed = 0.05;      // m/s: slower percepts are static to avoid-moving-obstacle
  double horizon = 5.0;         // s: look-ahead of avoid-moving-obstacle
};

class ObstacleBinding {
 public:
  explicit ObstacleBinding(const BindingParams& p = BindingParams()) : p_(p) {}
  struct Child {
    uint32_t percept = 0;
    double certainty = 0;
    bool active = false;  // past the threshold this cycle
    double sphere = 0;    // m, the sphere in force (0 while hibernating)
    Output out;
  };
  struct Step {
    std::vector<Child> children;     // one per current percept
    std::vector<uint32_t> removed;   // children whose percept went away this cycle
    std::vector<uint32_t> phantoms;  // of those, the ones that never acted
  };
  Step update(const std::vector<Percept>& percepts, const Vec2& robot, const Vec2& robot_velocity = Vec2::Zero());
  const BindingParams& params() const { return p_; }
  void setParams(const BindingParams& p) { p_ = p; }

 private:
  BindingParams p_;
  std::map<uint32_t, bool> acted_;  // percept id -> its child has produced output
};

// --- temporal delay ("patient waiting", Ch. VIII §2.6) -----------------------------------------
// Turns the robot's motion off for a set interval after it is instantiated, then lets go.
inline bool temporalDelayHolds(double since_instantiated_s, double duration_s) { return since_instantiated_s < duration_s; }

// --- move-robot (§2.9, §3.1-3.2) --------------------------------------------------------------
struct Sum {
  Vec2 v = Vec2::Zero();  // the bounded sum (normal-velocity units)
  bool infinite = false;  // some SI pushed infinitely: the sum is their unit direction x v_max_norm (§8.3)
  bool boxed_in = false;  // infinite pushes that cancel: stop (§8.3)
  double raw_norm = 0;    // |sum| before bounding
};
// The vector sum of the SIs' outputs, clipped to v_max_norm (2.0, the Ch. V display cap L2360, §8.6).
Sum combine(const std::vector<Output>& outputs, double v_max_norm = 2.0);

struct MotionCommand {
  double heading = 0;  // rad, frame of the vectors
  double speed = 0;    // m/s
  bool stop = false;
};
// Heading and speed from the sum (§3.2): speed = |V| v_unit, at most v_max.
MotionCommand toCommand(const Sum& s, double v_unit, double v_max);

// A potential-field minimum (§3.4 item 4, §8.17): |V| below v_floor for `cycles` cycles.
class StallMonitor {
 public:
  StallMonitor(double v_floor = 0.05, int cycles = 5) : floor_(v_floor), cycles_(cycles) {}
  bool update(double speed_norm);  // true while stalled
  // The same test on the mean of the last `cycles` summed vectors (beyond the text): with real
  // sonar the sum at a minimum jitters by a few tenths of a unit (0.1 ft quantization, noise,
  // a synchro-drive that turns to each new heading) while the robot goes nowhere; its mean over
  // the window is what says "not going anywhere".
  bool update(const Vec2& sum);
  // Either test, or the robot's own progress (beyond the text): over four windows its mean
  // position moved less than `max_travel` (m) a window. A robot rocking in a minimum between an
  // obstacle's push and a move-ahead (the blocked sidewalk's crate) has a mean summed vector
  // above the floor while it goes nowhere; its position says so.
  bool update(const Vec2& sum, const Vec2& position, double max_travel);
  void reset() {
    count_ = 0;
    window_.clear();
    next_ = 0;
    positions_.clear();
    next_pos_ = 0;
  }
  int count() const { return count_; }
  bool stalled() const { return count_ >= cycles_; }

 private:
  double floor_;
  int cycles_;
  int count_ = 0;
  std::vector<Vec2> window_;
  size_t next_ = 0;
  std::vector<Vec2> positions_;
  size_t next_pos_ = 0;
};

// The blocked-sidewalk protocol of Fig. 49 (L2225-2229; §3.5, §8.11) for one stay-on-path SI.
class PathYield {
 public:
  PathYield(bool yield_when_blocked, double yield_factor = 0.0) : yields_(yield_when_blocked), factor_(yield_factor) {}
  struct Step {
    double scale = 1.0;     // multiply the SI's G and P by this
    bool yielded = false;   // it lowered its field this cycle
    bool restored = false;  // it restored it this cycle
    bool blocked = false;   // a non-yielding SI (a hall) stops and reports the blockage
  };
  // stalled: move-robot's stall report; push: the blocking obstacle's repulsion (zero when it
  // has left its sphere); path_dir: the path's direction of travel.
  Step update(bool stalled, const Vec2& push, const Vec2& path_dir);
  bool yielded() const { return yielded_; }

 private:
  bool yields_;
  double factor_;
  bool yielded_ = false;
};

}  // namespace schema
}  // namespace aura
