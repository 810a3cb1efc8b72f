#include "aura_schema_manager/schemas.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aura {
namespace schema {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 6.28318530717958647692;

// Away from `from` toward `to`; when they coincide, an arbitrary but fixed direction.
Vec2 unitFrom(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  const double n = d.norm();
  return n > 1e-12 ? Vec2(d / n) : Vec2(1, 0);
}
}  // namespace

double avoidMagnitude(double d, double R, double S, double G) {
  if (d > S) return 0.0;
  if (d <= R) return kInf;
  return (S - d) / (S - R) * G;
}

Output avoidStaticObstacle(const Vec2& robot, const Vec2& centre, double R, double S, double G) {
  Output o;
  if (!(S > R)) return o;  // no sphere beyond the obstacle: no field
  const double d = (robot - centre).norm();
  const double m = avoidMagnitude(d, R, S, G);
  const Vec2 away = unitFrom(centre, robot);
  if (std::isinf(m)) {
    o.infinite = true;
    o.v = away;
  } else {
    o.v = m * away;
  }
  return o;
}

double certaintySphere(double c, double R, double S_max, double th) {
  if (!(c > th) || th >= 1.0) return 0.0;
  return R + (S_max - R) * std::min(1.0, (c - th) / (1.0 - th));
}

double certaintyGain(double c, double G_max, double th) {
  if (!(c > th)) return 0.0;
  return G_max * std::min(1.0, c);
}

Output avoidSonar(const std::vector<SonarReturn>& returns, double R, double S, double G, SonarCombine mode) {
  Output o;
  Vec2 inf_dir = Vec2::Zero();
  bool inf = false;
  Vec2 best = Vec2::Zero();
  double best_m = 0;
  for (const SonarReturn& r : returns) {
    if (!std::isfinite(r.range) || r.range < 0) continue;  // dropped upstream; never a force
    const double m = avoidMagnitude(r.range, R, S, G);
    if (m <= 0) continue;
    const Vec2 away = -r.beam.normalized();
    if (std::isinf(m)) {
      inf = true;
      inf_dir += away;
      continue;
    }
    if (mode == SonarCombine::kSum) {
      o.v += m * away;
    } else if (m > best_m) {
      best_m = m;
      best = m * away;
    }
  }
  if (inf) {
    o.infinite = true;
    const double n = inf_dir.norm();
    o.v = n > 1e-12 ? Vec2(inf_dir / n) : Vec2::Zero();  // opposite walls cancel: combine() stops
    return o;
  }
  if (mode == SonarCombine::kMax) o.v = best;
  return o;
}

Output avoidMovingObstacle(const Vec2& robot, const Vec2& vr, const Vec2& obstacle, const Vec2& vo, double R, double S, double G,
                           double horizon) {
  // Relative motion of the obstacle seen from the robot; the time of closest approach.
  const Vec2 p = obstacle - robot, w = vo - vr;
  const double w2 = w.squaredNorm();
  const double t = w2 > 1e-12 ? std::clamp(-p.dot(w) / w2, 0.0, std::max(0.0, horizon)) : 0.0;
  // Where the obstacle will be relative to where the robot will be, then the static field there.
  const Vec2 robot_t = robot + t * vr, obstacle_t = obstacle + t * vo;
  return avoidStaticObstacle(robot_t, obstacle_t, R, S, G);
}

ObstacleBinding::Step ObstacleBinding::update(const std::vector<Percept>& percepts, const Vec2& robot, const Vec2& vr) {
  Step st;
  std::map<uint32_t, bool> now;
  for (const Percept& q : percepts) {
    if (p_.moving && q.velocity.norm() < p_.min_speed) continue;  // not this schema's kind of percept
    Child c;
    c.percept = q.id;
    c.certainty = q.certainty;
    const double R = q.radius + p_.robot_radius;
    const double S_max = R + p_.sphere;
    c.sphere = p_.grow_sphere ? certaintySphere(q.certainty, R, S_max, p_.threshold) : (q.certainty > p_.threshold ? S_max : 0.0);
    c.active = c.sphere > 0;
    if (c.active) {
      c.out = p_.moving ? avoidMovingObstacle(robot, vr, q.position, q.velocity, R, c.sphere, p_.gain, p_.horizon)
                        : avoidStaticObstacle(robot, q.position, R, c.sphere, p_.gain);
    }
    auto it = acted_.find(q.id);
    now[q.id] = (it != acted_.end() && it->second) || c.active;
    st.children.push_back(c);
  }
  for (const auto& [id, acted] : acted_)
    if (!now.count(id)) {
      st.removed.push_back(id);
      if (!acted) st.phantoms.push_back(id);
    }
  acted_ = std::move(now);
  return st;
}

Output stayOnPath(const Vec2& robot, const Vec2& a, const Vec2& b, double W, double G, double P) {
  Output o;
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((robot - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  const Vec2 foot = a + t * ab;
  const double d = (foot - robot).norm();
  if (d < 1e-12) return o;  // on the centreline: nothing
  const Vec2 toward = (foot - robot) / d;
  const double half = W / 2;
  const double m = d > half ? P : (half > 0 ? d / half * G : P);
  o.v = m * toward;
  return o;
}

Output moveAhead(double heading, double G) {
  Output o;
  o.v = G * Vec2(std::cos(heading), std::sin(heading));
  return o;
}

Output moveToGoal(const Vec2& robot, const Vec2& goal, double G, double arrive) {
  Output o;
  const Vec2 d = goal - robot;
  const double n = d.norm();
  if (n <= arrive) {
    o.done = true;
    return o;
  }
  o.v = G * d / n;
  return o;
}

Output followTheLeader(double r, const Vec2& toward, double G, double well, double abandon, double r_min) {
  Output o;
  if (!std::isfinite(r) || r > abandon) {
    o.lost = true;
    return o;
  }
  const Vec2 u = toward.norm() > 1e-12 ? Vec2(toward.normalized()) : Vec2(1, 0);
  double m;
  if (r >= well) m = abandon > well ? G * (r - well) / (abandon - well) : 0.0;
  else m = well > r_min ? G * (r - well) / (well - r_min) : -G;  // negative: back away
  o.v = m * u;
  return o;
}

Noise::Noise(double gain, int persistence, double jitter, uint32_t seed)
    : gain_(gain), persistence_(std::max(1, persistence)), jitter_(std::clamp(jitter, 0.0, 1.0)), rng_(seed) {}

void Noise::draw() {
  std::uniform_real_distribution<double> ang(0.0, kTwoPi);
  const double a = ang(rng_);
  dir_ = Vec2(std::cos(a), std::sin(a));
  std::uniform_real_distribution<double> j(-jitter_, jitter_);
  left_ = std::max(1, static_cast<int>(std::lround(persistence_ * (1.0 + j(rng_)))));
}

Output Noise::step() {
  if (left_ <= 0) draw();
  --left_;
  Output o;
  o.v = gain_ * dir_;
  return o;
}

double impatientGain(double G0, double waited_s, double rate, double G_max) {
  if (!(waited_s > 0) || !(rate > 0)) return G0;
  return std::min(std::max(G0, G_max), G0 * (1.0 + rate * waited_s));
}

Sum combine(const std::vector<Output>& outs, double v_max_norm) {
  Sum s;
  Vec2 finite = Vec2::Zero(), inf_dir = Vec2::Zero();
  int infinite = 0;
  for (const Output& o : outs) {
    if (o.infinite) {
      ++infinite;
      inf_dir += o.v;
    } else {
      finite += o.v;
    }
  }
  if (infinite > 0) {
    // §8.3: the infinite pushes decide alone; if their unit directions cancel, the robot is
    // boxed in and stops.
    s.infinite = true;
    s.raw_norm = kInf;
    const double n = inf_dir.norm();
    if (n < 0.2) {
      s.boxed_in = true;
      return s;
    }
    s.v = inf_dir / n * v_max_norm;
    return s;
  }
  s.raw_norm = finite.norm();
  s.v = s.raw_norm > v_max_norm ? Vec2(finite * (v_max_norm / s.raw_norm)) : finite;
  return s;
}

MotionCommand toCommand(const Sum& s, double v_unit, double v_max) {
  MotionCommand c;
  const double n = s.v.norm();
  if (s.boxed_in || n < 1e-12) {
    c.stop = true;
    return c;
  }
  c.heading = std::atan2(s.v.y(), s.v.x());
  c.speed = std::min(n * v_unit, v_max);
  return c;
}

bool StallMonitor::update(double speed_norm) {
  if (speed_norm < floor_) ++count_;
  else count_ = 0;
  return count_ >= cycles_;
}

bool StallMonitor::update(const Vec2& sum) {
  const size_t n = static_cast<size_t>(std::max(1, cycles_));
  if (window_.size() < n) {
    window_.push_back(sum);
  } else {
    window_[next_] = sum;
    next_ = (next_ + 1) % n;
  }
  Vec2 mean = Vec2::Zero();
  for (const Vec2& v : window_) mean += v;
  mean /= static_cast<double>(window_.size());
  // count_ reaches cycles_ exactly when a full window's mean is below the floor.
  if (window_.size() == n && mean.norm() < floor_) count_ = std::max(count_ + 1, cycles_);
  else count_ = 0;
  return count_ >= cycles_;
}

bool StallMonitor::update(const Vec2& sum, const Vec2& position, double max_travel) {
  const bool by_sum = update(sum);
  // Four windows of positions: the mean of the older two against the mean of the newer two,
  // whose centres are two windows apart; the means take out the rocking and the 0.1 ft steps of
  // the encoders' odometry.
  const size_t half = 2 * static_cast<size_t>(std::max(1, cycles_)), n = 2 * half;
  bool by_travel = false;
  if (positions_.size() < n) {
    positions_.push_back(position);
    next_pos_ = positions_.size() % n;
  } else {
    positions_[next_pos_] = position;
    next_pos_ = (next_pos_ + 1) % n;
  }
  if (positions_.size() == n) {
    Vec2 older = Vec2::Zero(), newer = Vec2::Zero();
    for (size_t i = 0; i < n; ++i) (i < half ? older : newer) += positions_[(next_pos_ + i) % n];
    by_travel = (newer - older).norm() / static_cast<double>(half) < 2.0 * max_travel;
  }
  if (by_sum) return true;
  if (by_travel) count_ = std::max(count_ + 1, cycles_);
  return count_ >= cycles_;
}

PathYield::Step PathYield::update(bool stalled, const Vec2& push, const Vec2& path_dir) {
  Step st;
  if (!yielded_) {
    if (stalled) {
      if (yields_) {
        yielded_ = true;
        st.yielded = true;
      } else {
        st.blocked = true;  // a hall never yields: stop and report for a new global path (L2225-2229)
      }
    }
  } else if (push.norm() < 1e-12 || push.dot(path_dir) >= 0) {
    // Restored once the obstacle is passed: its push has a non-negative component along the
    // path (it is behind), or it has left its sphere (no push) (§8.11).
    yielded_ = false;
    st.restored = true;
  }
  st.scale = yielded_ ? factor_ : 1.0;
  return st;
}

}  // namespace schema
}  // namespace aura
