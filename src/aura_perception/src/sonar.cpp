#include "aura_perception/sonar.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace aura {
namespace perception {

namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

bool validRange(double r) { return std::isfinite(r) && r >= 0; }
// A reading at the top of the scale is "no echo" (L2838: 25.5 ft is the largest value).
bool isEcho(const RingScan& s, double r) { return validRange(r) && r < s.max_range - 0.5 * s.resolution; }

Vec2 beamDir(const RingScan& s, size_t i) {
  const double a = s.pose.yaw + s.angles[i];
  return Vec2(std::cos(a), std::sin(a));
}

}  // namespace

int nearestTransducer(const RingScan& s, double bearing) {
  int best = -1;
  double best_d = 1e300;
  for (size_t i = 0; i < s.angles.size() && i < s.ranges.size(); ++i) {
    const double d = std::fabs(wrap(s.angles[i] - bearing));
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<ObstacleTracker::Blob> ObstacleTracker::cluster(const RingScan& s) {
  const size_t n = std::min(s.ranges.size(), s.angles.size());
  // Transducers in ring order (by bearing), so that neighbours are neighbours whatever the
  // numbering.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return wrap(s.angles[a]) < wrap(s.angles[b]);
  });
  const Vec2 c(s.pose.x, s.pose.y);
  std::vector<Vec2> pt(n);
  std::vector<char> echo(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const size_t i = order[k];
    if (!isEcho(s, s.ranges[i])) continue;
    echo[k] = 1;
    pt[k] = c + (p_.ring_radius + s.ranges[i]) * beamDir(s, i);
  }
  // Neighbouring returns join when their points are within cluster_gap. Start the walk round
  // the ring just after a break, so that an object seen across the numbering's seam is one.
  auto joined = [&](size_t k) {  // k and k+1 (mod n) belong together
    const size_t j = (k + 1) % n;
    return echo[k] && echo[j] && (pt[k] - pt[j]).norm() <= p_.cluster_gap;
  };
  size_t start = 0;
  bool has_break = false;
  for (size_t k = 0; k < n; ++k)
    if (!joined(k)) {
      start = (k + 1) % n;
      has_break = true;
      break;
    }
  std::vector<Blob> out;
  std::vector<Vec2> piece;
  auto flush = [&]() {
    if (piece.empty()) return;
    Vec2 m = Vec2::Zero();
    for (const Vec2& q : piece) m += q;
    m /= static_cast<double>(piece.size());
    double r = 0;
    for (const Vec2& q : piece) r = std::max(r, (q - m).norm());
    out.push_back({m, r + p_.point_radius, static_cast<int>(piece.size())});
    piece.clear();
  };
  for (size_t step = 0; step < n; ++step) {
    const size_t k = (start + step) % n;
    if (!echo[k]) {
      flush();
      continue;
    }
    // A piece is cut where the gap breaks it or where it would grow longer than max_span.
    if (!piece.empty() && (pt[k] - piece.front()).norm() > p_.max_span) flush();
    piece.push_back(pt[k]);
    if (!joined(k) || (!has_break && step + 1 == n)) flush();
  }
  flush();
  return out;
}

// Least-squares slope of position against time over the history; zero when the history is too
// short or the apparent speed is not credible.
Vec2 ObstacleTracker::fitVelocity(const std::vector<std::pair<double, Vec2>>& h) const {
  if (h.size() < 3 || h.back().first - h.front().first < p_.velocity_min_span) return Vec2::Zero();
  double mt = 0;
  Vec2 mp = Vec2::Zero();
  for (const auto& [t, p] : h) {
    mt += t;
    mp += p;
  }
  mt /= static_cast<double>(h.size());
  mp /= static_cast<double>(h.size());
  double stt = 0;
  Vec2 stp = Vec2::Zero();
  for (const auto& [t, p] : h) {
    stt += (t - mt) * (t - mt);
    stp += (t - mt) * (p - mp);
  }
  const Vec2 v = stt > 0 ? Vec2(stp / stt) : Vec2::Zero();
  return v.norm() > p_.max_speed ? Vec2::Zero() : v;
}

void ObstacleTracker::update(const RingScan& s) {
  ++stats_.scans;
  for (double r : s.ranges)
    if (!validRange(r)) ++stats_.dropped_readings;
  const double dt = last_stamp_ < 0 ? 0.0 : std::max(0.0, s.stamp - last_stamp_);
  last_stamp_ = s.stamp;
  const Vec2 robot(s.pose.x, s.pose.y);
  const std::vector<Blob> blobs = cluster(s);

  // Greedy matching, closest pairs first, against positions predicted with each track's velocity.
  struct Pair {
    double d;
    size_t b, t;
  };
  std::vector<Pair> pairs;
  std::vector<Vec2> predicted(tracks_.size());
  for (size_t t = 0; t < tracks_.size(); ++t) predicted[t] = tracks_[t].position + tracks_[t].velocity * dt;
  for (size_t b = 0; b < blobs.size(); ++b)
    for (size_t t = 0; t < tracks_.size(); ++t) {
      const double d = (blobs[b].centre - predicted[t]).norm();
      if (d <= blobs[b].radius + tracks_[t].radius + p_.match_distance + p_.max_speed * dt) pairs.push_back({d, b, t});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<char> blob_used(blobs.size(), 0), track_seen(tracks_.size(), 0);
  for (const Pair& pr : pairs) {
    if (blob_used[pr.b] || track_seen[pr.t]) continue;
    blob_used[pr.b] = track_seen[pr.t] = 1;
    Track& t = tracks_[pr.t];
    const Blob& bl = blobs[pr.b];
    t.history.emplace_back(s.stamp, bl.centre);
    if (static_cast<int>(t.history.size()) > p_.velocity_window) t.history.erase(t.history.begin());
    t.velocity = fitVelocity(t.history);
    t.position = bl.centre;
    t.radius = bl.radius;
    t.certainty += p_.rise * (1.0 - t.certainty);
    ++t.observations;
    t.last_seen = s.stamp;
    t.observer = s.pose;
  }
  // Tracks not seen: looked through (strong evidence of absence) or merely not covered.
  const size_t n = std::min(s.ranges.size(), s.angles.size());
  for (size_t t = 0; t < tracks_.size(); ++t) {
    if (track_seen[t]) continue;
    Track& tr = tracks_[t];
    tr.position = predicted[t];
    const Vec2 d = tr.position - robot;
    const double dist = d.norm();
    const double bearing = std::atan2(d.y(), d.x());
    bool through = false;
    for (size_t i = 0; i < n; ++i) {
      if (!validRange(s.ranges[i])) continue;
      if (std::fabs(wrap(bearing - s.pose.yaw - s.angles[i])) > 0.5 * s.field_of_view) continue;
      if (p_.ring_radius + s.ranges[i] > dist - tr.radius + p_.match_distance) through = true;
    }
    // Covered by a shorter reading only: something stands in front; occluded, not refuted.
    tr.certainty *= 1.0 - (through ? p_.decay_seen_through : p_.decay_unseen);
  }
  const size_t before = tracks_.size();
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) {
                                 return t.certainty < p_.drop || (t.position - robot).norm() > p_.max_track_range;
                               }),
                tracks_.end());
  stats_.deleted += static_cast<long>(before - tracks_.size());
  for (size_t b = 0; b < blobs.size(); ++b) {
    if (blob_used[b]) continue;
    Track t;
    t.id = next_id_++;
    t.position = blobs[b].centre;
    t.radius = blobs[b].radius;
    t.certainty = p_.rise;
    t.observations = 1;
    t.first_seen = t.last_seen = s.stamp;
    t.observer = s.pose;
    t.history.emplace_back(s.stamp, t.position);
    tracks_.push_back(t);
    ++stats_.created;
  }
}

std::optional<Door> DoorFinder::update(const RingScan& s) {
  const Vec2 robot(s.pose.x, s.pose.y);
  const double half = std::tan(0.5 * s.field_of_view);
  std::optional<Door> found;
  for (int k = 0; k < 2; ++k) {
    const double bearing = k == 0 ? 0.5 * kPi : -0.5 * kPi;
    const int i = nearestTransducer(s, bearing);
    if (i < 0 || std::fabs(wrap(s.angles[static_cast<size_t>(i)] - bearing)) > 0.2) continue;
    const double r = s.ranges[static_cast<size_t>(i)];
    if (!validRange(r)) continue;
    const bool echo = isEcho(s, r);
    const Vec2 point = robot + (p_.ring_radius + r) * beamDir(s, static_cast<size_t>(i));
    Side& sd = side_[k];
    switch (sd.state) {
      case Side::kNone:
        if (echo && r <= p_.wall_max) {
          sd.state = Side::kWall;
          sd.wall_range = r;
          sd.last_wall = point;
        }
        break;
      case Side::kWall:
        if (!echo || r > sd.wall_range + p_.jump) {  // the door begins
          sd.state = Side::kOpen;
          sd.first_end = sd.last_wall;
          sd.open_range = sd.wall_range;
          sd.open_robot = robot;
        } else {
          sd.wall_range += p_.wall_smoothing * (r - sd.wall_range);
          sd.last_wall = point;
        }
        break;
      case Side::kOpen: {
        if (echo && r <= sd.open_range + 0.5 * p_.jump) {  // a marked drop: the wall again
          Vec2 a = sd.first_end, b = point;
          const double w0 = (b - a).norm();
          if (w0 > 1e-6 && p_.beam_correction) {
            // The cone's edge keeps seeing the first jamb after the axis has passed it, and meets
            // the second one before the axis does: the axis readings make the opening look
            // narrower by r tan(fov/2) at each end.
            const Vec2 u = (b - a) / w0;
            a -= u * sd.open_range * half;
            b += u * r * half;
          }
          const double w = (b - a).norm();
          if (w >= p_.min_width && w <= p_.max_width) {
            Door d;
            d.first_end = a;
            d.second_end = b;
            d.center = 0.5 * (a + b);
            d.width = w;
            Vec2 nrm((b - a).y(), -(b - a).x());
            if (nrm.dot(d.center - robot) < 0) nrm = -nrm;
            d.heading = std::atan2(nrm.y(), nrm.x());
            d.side = k;
            d.stamp = s.stamp;
            found = d;
          }
          sd.state = Side::kWall;
          sd.wall_range = r;
          sd.last_wall = point;
        } else if ((robot - sd.open_robot).norm() > p_.max_width + 2 * p_.wall_max * half) {
          sd.state = Side::kNone;  // no wall came back: the wall ended
        }
        break;
      }
    }
  }
  return found;
}

}  // namespace perception
}  // namespace aura
