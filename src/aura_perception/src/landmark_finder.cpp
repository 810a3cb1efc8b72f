#include "aura_perception/landmark_finder.h"

#include "aura_perception/convex_polygon.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace aura {
namespace vision {

namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }
double wrapHalf(double a) { return std::remainder(a, kPi); }

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// The counter-clockwise arc from lo to hi and the wedge [h - cw, h + ccw] share a heading.
bool arcsMeet(double lo, double hi, double h, double cw, double ccw) {
  const double span = std::fmod(std::fmod(hi - lo, 2 * kPi) + 2 * kPi, 2 * kPi);
  const double w0 = h - cw, width = cw + ccw;
  if (width >= 2 * kPi || span == 0.0) return true;
  auto inArc = [&](double a) { return std::fmod(std::fmod(a - lo, 2 * kPi) + 2 * kPi, 2 * kPi) <= span; };
  auto inWedge = [&](double a) { return std::fmod(std::fmod(a - w0, 2 * kPi) + 2 * kPi, 2 * kPi) <= width; };
  return inArc(w0) || inArc(w0 + width) || inWedge(lo) || inWedge(hi);
}

// The part of an image segment inside the image, and its length.
double visibleLength(const Intrinsics& k, Vec2 a, Vec2 b) {
  // Clip by parameter against the four borders (Liang-Barsky).
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double lo[2] = {-0.5, -0.5}, hi[2] = {k.width - 0.5, k.height - 0.5};
  for (int i = 0; i < 2; ++i) {
    if (std::fabs(d(i)) < 1e-12) {
      if (a(i) < lo[i] || a(i) > hi[i]) return 0.0;
      continue;
    }
    double ta = (lo[i] - a(i)) / d(i), tb = (hi[i] - a(i)) / d(i);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0 ? (t1 - t0) * d.norm() : 0.0;
}

// Direction difference of two undirected image lines, in [0, pi/2].
double lineAngle(double a, double b) { return std::fabs(wrapHalf(a - b)); }

// The horizontal distance from the optical centre at which the ray through (u, v) reaches the
// height z (nothing when it does not go that way).
std::optional<double> rangeAtHeight(const PinholeCamera& cam, double u, double v, double z) {
  const Vec3 r = cam.ray(u, v);
  const double dz = z - cam.pose().position.z();
  if (std::fabs(r.z()) < 1e-9 || dz / r.z() <= 0) return std::nullopt;
  const double t = dz / r.z();
  return t * std::hypot(r.x(), r.y());
}

// The constellation match of a corner crowded by other vertical landmarks: the pose's error moves
// all their predictions nearly alike (a heading error exactly so; a position error by its size
// over each range), so each line within the gate of `predicted` proposes a common shift, and the
// shift under which the most of the neighbours' predictions also land on a line wins (a joint
// compatibility test restricted to one shift, beyond the text). The line's index, or -1 when no
// shift is confirmed by a neighbour or two shifts explain the scene equally well (a regular row
// of corners, which a shift by one spacing maps onto itself).
int matchConstellation(const std::vector<double>& lines, double predicted, double range,
                       const std::vector<double>& neighbours, const std::vector<double>& neighbour_ranges, double gate,
                       double pixel, double position_error) {
  struct Hypothesis {
    int line;
    double shift;
    int support;
  };
  std::vector<Hypothesis> h;
  for (size_t j = 0; j < lines.size(); ++j) {
    const double shift = wrap(lines[j] - predicted);
    if (std::fabs(shift) > gate) continue;
    int support = 0;
    for (size_t n = 0; n < neighbours.size(); ++n) {
      const double tol = 2.0 * pixel + position_error * std::fabs(1.0 / range - 1.0 / neighbour_ranges[n]);
      const double at = neighbours[n] + shift;
      for (size_t k = 0; k < lines.size(); ++k)
        if (k != j && std::fabs(wrap(lines[k] - at)) <= tol) {
          ++support;
          break;
        }
    }
    h.push_back({static_cast<int>(j), shift, support});
  }
  int best = -1;
  for (size_t i = 0; i < h.size(); ++i)
    if (best < 0 || h[i].support > h[best].support ||
        (h[i].support == h[best].support && std::fabs(h[i].shift) < std::fabs(h[best].shift)))
      best = static_cast<int>(i);
  if (best < 0 || h[best].support == 0) return -1;
  // A rival: another shift (not the same edge's fragments) as well supported.
  for (const Hypothesis& o : h)
    if (std::fabs(wrap(o.shift - h[best].shift)) > 2.0 * pixel && o.support >= h[best].support) return -1;
  return h[best].line;
}

}  // namespace

LandmarkExtent extentOf(const ltm::Landmark& lm) {
  if (lm.segment.size() == 2) return LandmarkExtent::groundSegment(lm.segment[0], lm.segment[1]);
  // A door frame is a strip about 0.1 m across (the simulator's, the text's dark frames).
  const double radius = lm.cls == "vertical_line" ? std::max(lm.radius, 0.05) : lm.radius;
  return LandmarkExtent::vertical(lm.position, 0.0, std::max(lm.height, 0.1), radius);
}

FindLandmarkSI::FindLandmarkSI(std::string id, ltm::Landmark landmark, double certainty_threshold)
    : id_(std::move(id)), lm_(std::move(landmark)), threshold_(certainty_threshold) {
  min_range_ = lm_.min_range;
  max_range_ = lm_.max_range;
  has_heading_ = lm_.has_view_heading;
  heading_lo_ = lm_.view_heading_lo;
  heading_hi_ = lm_.view_heading_hi;
}

void FindLandmarkSI::setCriteria(double min_range, double max_range, bool has_heading, double lo, double hi) {
  if (min_range > 0) min_range_ = min_range;
  if (max_range > 0) max_range_ = max_range;
  if (has_heading) {
    has_heading_ = true;
    heading_lo_ = lo;
    heading_hi_ = hi;
  }
}

void FindLandmarkSI::rediscover() {
  activation_ = 0.0;
  tracking_ = false;
}

// G25: some point of the map within the activation distances, some heading of the wedge among
// the acceptable viewpoints.
bool FindLandmarkSI::mayActivate(const uncertainty::PoseRegion& sum, const FinderParams& p) const {
  const double dmin = min_range_ > 0 ? min_range_ : p.min_range, dmax = max_range_ > 0 ? max_range_ : p.max_range;
  double near = 0.0, far = 0.0;
  std::vector<Vec2> pts = sum.polygon;
  if (pts.empty()) pts.push_back(sum.center);
  if (lm_.segment.size() == 2) {
    near = std::numeric_limits<double>::infinity();
    for (const Vec2& v : pts) {
      const double d = segmentDistance(v, lm_.segment[0], lm_.segment[1]);
      near = std::min(near, d);
      far = std::max(far, d);
    }
  } else {
    near = (convex::closestPoint(pts, lm_.position) - lm_.position).norm();
    far = (convex::farthestPoint(pts, lm_.position) - lm_.position).norm();
  }
  if (near > dmax || far < dmin) return false;
  return !has_heading_ || arcsMeet(heading_lo_, heading_hi_, sum.heading, sum.cw, sum.ccw);
}

Sighting FindLandmarkSI::lookActive(const FrameContext& f, bool in_sight, const FinderParams& p, FastLineFinder& flf) {
  const cv::Mat& image = f.image;
  const Intrinsics& k = f.intrinsics;
  Sighting s;
  s.active = true;
  const double margin = p.window_margin * (f.widened ? p.lost_margin_scale : 1.0);
  s.window = expect(f.sum, extentOf(lm_), k, f.mount, margin);
  if (!s.window.visible || s.window.landmark_in_map) return s;
  const cv::Rect rect(cv::Point(static_cast<int>(std::floor(s.window.u0 + 0.5)), static_cast<int>(std::floor(s.window.v0 + 0.5))),
                      cv::Point(static_cast<int>(std::ceil(s.window.u1 + 0.5)), static_cast<int>(std::ceil(s.window.v1 + 0.5))));
  cv::Rect wide = rect;
  if (lm_.segment.size() != 2 && extentOf(lm_).radius <= 0.0) {
    // A corner with other verticals in or beside its window is matched with them (measureVertical):
    // the search reaches their lines, up to half the window beyond each.
    const PinholeCamera likely(k, CameraPose::fromRobot(f.sum.center.x(), f.sum.center.y(), f.sum.heading, f.mount));
    const int half = rect.width / 2;
    for (const Vec2& v : f.verticals) {
      if ((v - lm_.position).norm() < 1e-3) continue;
      const auto q = likely.project(Vec3(v.x(), v.y(), f.mount.position.z()));
      if (!q || q->u < rect.x - half || q->u > rect.x + rect.width + half) continue;
      const int u = static_cast<int>(std::lround(q->u));
      wide |= cv::Rect(u - half, rect.y, 2 * half + 1, rect.height);
    }
  }
  const cv::Rect clipped = wide & cv::Rect(0, 0, image.cols, image.rows);
  if (clipped.width < 3 || clipped.height < 3) return s;
  s.searched = true;
  // Buckets tuned to the line the landmark must make (L2585): its direction as seen from the
  // most likely pose, both polarities (a post is dark on one side, light on the other).
  const Vec2 d = s.window.likely_b - s.window.likely_a;
  const double expected = s.window.likely_in_front && d.norm() > 1e-6 ? std::atan2(d.y(), d.x()) : -0.5 * kPi;
  FlfParams fp = p.flf;
  fp.buckets = bucketsForLine(expected, p.bucket_width, true);
  fp.min_length = p.min_length;
  flf.find(image, clipped, fp, s.candidates);

  const PinholeCamera cam(k, CameraPose::fromRobot(0.0, 0.0, 0.0, f.mount));
  s.sensor = Vec2(cam.pose().position.x(), cam.pose().position.y());
  s.uncertainty_class = lm_.uncertaintyClass();
  s.found = lm_.segment.size() == 2 ? measureGround(cam, f, p, &s) : measureVertical(cam, f, p, &s);
  if (s.found) {
    activation_ += p.rise * (1.0 - activation_);
  } else if (in_sight) {
    activation_ *= 1.0 - p.decay;
    // Missed: near, in view, and not there (a far landmark's faint line is often lost). A post
    // or corner is in view when the most likely pose sees it a margin inside the image's sides
    // (the window of the whole map reaches past them whenever the map is wide); a ground line
    // when all the map's poses see it between them.
    const double range = lm_.segment.size() == 2 ? segmentDistance(f.sum.center, lm_.segment[0], lm_.segment[1])
                                                 : (lm_.position - f.sum.center).norm();
    auto inside = [&](const Vec2& q) { return q.x() >= margin && q.x() <= k.width - 1 - margin; };
    const bool in_view = lm_.segment.size() == 2
                             ? !s.window.cut_left && !s.window.cut_right
                             : s.window.likely_in_front && inside(s.window.likely_a) && inside(s.window.likely_b);
    s.missed = in_view && !s.ambiguous && range <= p.miss_range;
  }
  s.identified = s.found && activation_ >= threshold_;
  tracking_ = s.identified || (tracking_ && s.found);
  return s;
}

// Class I and II: a vertical line, or a post's pair of opposite edges, in the window (L3385-3389:
// "a sufficiently strong line of proper orientation"; a lamppost, two long parallel lines).
bool FindLandmarkSI::measureVertical(const PinholeCamera& cam, const FrameContext& f, const FinderParams& p,
                                     Sighting* s) const {
  const ExpectedWindow& w = s->window;
  const Intrinsics& k = cam.intrinsics();
  const uncertainty::PoseRegion& sum = f.sum;
  // The prediction from the most likely pose.
  const Vec2 sensor_map = sum.center + Eigen::Rotation2D<double>(sum.heading) * s->sensor;
  const Vec2 to = lm_.position - sensor_map;
  const double range = std::max(to.norm(), 0.5);
  const double predicted = wrap(std::atan2(to.y(), to.x()) - sum.heading);
  double spread = std::max(0.5 * (w.u1 - w.u0) / k.fx, p.pixel_tolerance / k.fx);
  // With the filter's covariance, the prediction's own spread (beyond the text): the bearing's
  // Jacobian in x, y and heading (the sensor turns with the heading about the centre).
  double gate = std::numeric_limits<double>::infinity();
  if (!f.covariance.isZero()) {
    const double q = to.squaredNorm();
    const Vec2 dsensor = Eigen::Rotation2D<double>(sum.heading + 0.5 * kPi) * s->sensor;
    Eigen::RowVector3d J(to.y() / q, -to.x() / q, 0.0);
    J(2) = J(0) * dsensor.x() + J(1) * dsensor.y() - 1.0;
    const double sigma = std::sqrt(std::max(0.0, J.dot(f.covariance * J.transpose())));
    gate = p.gate_sigmas * sigma + std::atan(p.pixel_tolerance / k.fx) + std::atan(extentOf(lm_).radius / range);
    spread = std::min(spread, std::max(sigma, p.pixel_tolerance / k.fx));
  }
  const Vec2 e = w.likely_b - w.likely_a;
  const double expected_dir = e.norm() > 1e-6 ? std::atan2(e.y(), e.x()) : -0.5 * kPi;
  const double need = std::max(p.min_length, p.min_visible_fraction * visibleLength(k, w.likely_a, w.likely_b));
  // The rows the landmark must cover, as seen from the most likely pose, clipped to the image: a
  // short line elsewhere (a bench's corner in front of the building's) is not the landmark.
  const double ev0 = std::clamp(std::min(w.likely_a.y(), w.likely_b.y()), -0.5, k.height - 0.5);
  const double ev1 = std::clamp(std::max(w.likely_a.y(), w.likely_b.y()), -0.5, k.height - 0.5);
  auto covers = [&](const Line& l) {
    const double v0 = std::min(l.p1.y(), l.p2.y()), v1 = std::max(l.p1.y(), l.p2.y());
    return ev1 - ev0 < 1.0 || std::min(v1, ev1) - std::max(v0, ev0) >= p.min_visible_fraction * (ev1 - ev0);
  };
  const double radius = extentOf(lm_).radius;
  const double half_width = std::atan(radius / range);
  const double pixel = std::atan(p.pixel_tolerance / k.fx), ltm = p.ltm_tolerance / range;

  struct Candidate {
    const Line* line;
    double bearing;
  };
  std::vector<Candidate> c;
  // The other vertical landmarks' bearings (and ranges) from the most likely pose.
  std::vector<double> others, other_ranges;
  for (const Vec2& v : f.verticals) {
    const Vec2 d = v - sensor_map;
    if ((v - lm_.position).norm() > 1e-3 && d.norm() > 0.5) {
      others.push_back(wrap(std::atan2(d.y(), d.x()) - sum.heading));
      other_ranges.push_back(d.norm());
    }
  }
  // A prediction this loose (the pose poorly known, the landmark near) admits whatever else
  // stands in the window: a landmark a metre off in LTM, seen from two metres, passes any gate.
  if (std::isfinite(gate) && gate > p.max_gate) {
    s->ambiguous = true;
    return false;
  }
  // Another vertical landmark predicted inside the gate: the pose's error moves both predictions
  // alike, so nearness to them cannot tell whose a line is (a pole's edge taken for a lamppost's
  // pulls the bearing by their spacing). Neither is identified until the pose separates them.
  std::vector<size_t> crowd;
  if (std::isfinite(gate))
    for (size_t i = 0; i < others.size(); ++i)
      if (std::fabs(wrap(others[i] - predicted)) < gate + pixel + 2.0 * half_width) crowd.push_back(i);
  // A post's pair of edges is not matched as a constellation: a crowded post waits.
  if (!crowd.empty() && radius > 0) {
    s->ambiguous = true;
    return false;
  }
  auto theirs = [&](double b) {
    for (double o : others)
      if (std::fabs(wrap(b - o)) < std::fabs(wrap(b - predicted))) return true;
    return false;
  };
  bool outside_gate = false;
  if (!crowd.empty()) {
    // A corner among others (a pillar's, a row of wall corners): matched as a constellation.
    std::vector<Candidate> lines;
    for (const Line& l : s->candidates) {
      if (l.length < need || lineAngle(l.direction, expected_dir) > p.max_angle || !covers(l)) continue;
      if (auto b = cam.verticalLineBearing(l.p1, l.p2)) lines.push_back({&l, wrap(*b)});
    }
    std::vector<double> crowd_bearings, crowd_ranges;
    for (size_t i : crowd) {
      crowd_bearings.push_back(others[i]);
      crowd_ranges.push_back(other_ranges[i]);
    }
    // The position's largest standard deviation (the 2x2 covariance's larger eigenvalue).
    const double a = f.covariance(0, 0), b = f.covariance(0, 1), d = f.covariance(1, 1);
    const double sigma_xy = std::sqrt(std::max(0.0, 0.5 * (a + d) + std::hypot(0.5 * (a - d), b)));
    std::vector<double> line_bearings;
    for (const Candidate& l : lines) line_bearings.push_back(l.bearing);
    const int chosen = matchConstellation(line_bearings, predicted, range, crowd_bearings, crowd_ranges, gate, pixel,
                                          p.gate_sigmas * sigma_xy);
    if (chosen < 0) {
      s->ambiguous = true;
      return false;
    }
    c.push_back(lines[chosen]);
  }
  // Alone, only the landmark's own window counts (the search may have reached past it).
  auto inWindow = [&](const Line& l) {
    const double u = 0.5 * (l.p1.x() + l.p2.x());
    return u >= w.u0 - 1.0 && u <= w.u1 + 1.0;
  };
  for (const Line& l : s->candidates) {
    if (!crowd.empty()) break;
    if (!inWindow(l) || l.length < need || lineAngle(l.direction, expected_dir) > p.max_angle || !covers(l)) continue;
    if (auto b = cam.verticalLineBearing(l.p1, l.p2)) {
      if (theirs(*b)) continue;
      if (std::fabs(wrap(*b - predicted)) <= gate)
        c.push_back({&l, wrap(*b)});
      else
        outside_gate = true;
    }
  }
  // Lines of the landmark's make in its window, none where it must be: a contradiction.
  if (c.empty()) s->rejected = outside_gate;
  // Several such lines apart, where the prediction cannot tell them (a wide heading wedge, a far
  // row of corners): which is the landmark is not known, and a wrong choice would corrupt the map.
  const double apart = 2.0 * (std::atan(p.pixel_tolerance / k.fx) + half_width);
  for (size_t i = 0; i < c.size(); ++i)
    for (size_t j = i + 1; j < c.size(); ++j)
      if (std::fabs(wrap(c[i].bearing - c[j].bearing)) > std::max(apart, 2.0 * half_width + apart) &&
          gate > 3.0 * apart && !(radius > 0 && std::fabs(wrap(c[i].bearing - c[j].bearing)) < 3.0 * 2.0 * half_width + apart)) {
        s->ambiguous = true;
        return false;
      }
  auto weight = [&](double b) {
    const double z = wrap(b - predicted) / spread;
    return std::exp(-0.5 * z * z);
  };
  double best = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    // Alone: the post's axis lies within its angular half-width of the edge.
    const double score = c[i].line->strength() * weight(c[i].bearing);
    if (score > best) {
      best = score;
      s->lines = {*c[i].line};
      s->bearing = c[i].bearing;
      s->bearing_tolerance = pixel + ltm + half_width;
    }
    if (radius <= 0) continue;
    for (size_t j = i + 1; j < c.size(); ++j) {
      // A pair of opposite edges about the post's width apart: its axis between them.
      const Line &a = *c[i].line, &b = *c[j].line;
      if (std::cos(a.gradient_direction - b.gradient_direction) > -0.5) continue;
      const double gap = std::fabs(wrap(c[i].bearing - c[j].bearing));
      // A round post's edges are its diameter apart, a square one's up to sqrt(2) times its side
      // (seen across a diagonal); a pixel either way for the edges' placement. Two posts side by
      // side make a wider pair, the gap between them, whose middle is neither's axis.
      const double px = std::atan(1.0 / k.fx);
      if (gap > 1.5 * 2.0 * half_width + 2.0 * px || gap < 0.7 * 2.0 * half_width - 2.0 * px) continue;
      const double mid = wrap(c[i].bearing + 0.5 * wrap(c[j].bearing - c[i].bearing));
      const double pair = 2.0 * (a.strength() + b.strength()) * weight(mid);
      if (pair > best) {
        best = pair;
        s->lines = {a, b};
        s->bearing = mid;
        s->bearing_tolerance = pixel + ltm;
      }
    }
  }
  if (best <= 0.0) return false;
  s->strength = 0.0;
  for (const Line& l : s->lines) s->strength += l.strength();
  if (s->uncertainty_class != 2) return true;

  // Class II: the range from a visible end of the corner's vertical edge, whose height is known
  // (L3240: the roof's corner at the building's height, the base on the ground).
  const Line& l = s->lines.front();
  const Vec2 top = l.p1.y() < l.p2.y() ? l.p1 : l.p2, bottom = l.p1.y() < l.p2.y() ? l.p2 : l.p1;
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  bool measured = false;
  // A line-support region stops short of a junction (the corner's base meeting the ground's
  // line): the true end lies up to end_shortfall beyond the found end, and no more than the pixel
  // tolerance before it (measured on the rendered GRC: bottoms 0.3-5 px short, never past).
  auto band = [&](const Vec2& q, double z, double beyond) {
    auto r0 = rangeAtHeight(cam, q.x(), q.y() - (beyond < 0 ? p.end_shortfall : p.pixel_tolerance), z);
    auto r1 = rangeAtHeight(cam, q.x(), q.y() + (beyond > 0 ? p.end_shortfall : p.pixel_tolerance), z);
    if (!r0 || !r1) return;
    lo = std::max(lo, std::min(*r0, *r1) - p.ltm_tolerance);
    hi = std::min(hi, std::max(*r0, *r1) + p.ltm_tolerance);
    measured = true;
  };
  // An end counts only where the line stops inside the window: a line the window cuts goes on.
  if (!w.cut_top && top.y() > w.v0 + p.pixel_tolerance) band(top, lm_.height, -1.0);
  if (!w.cut_bottom && bottom.y() < w.v1 - p.pixel_tolerance) band(bottom, 0.0, +1.0);
  if (measured && !f.covariance.isZero()) {
    // A band the filter's prediction cannot reach came from a line cut short (an occluded base).
    const Vec2 dsensor = Eigen::Rotation2D<double>(sum.heading + 0.5 * kPi) * s->sensor;
    const Vec2 u = to / range;
    const Eigen::RowVector3d J(-u.x(), -u.y(), -u.dot(dsensor));
    const double sr = std::sqrt(std::max(0.0, J.dot(f.covariance * J.transpose())));
    if (hi < range - p.gate_sigmas * sr || lo > range + p.gate_sigmas * sr) measured = false;
  }
  if (measured && hi > lo && lo > 0.0 && hi - lo < range) {
    s->range_min = lo;
    s->range_max = hi;
  }
  return true;
}

// Class III: the ground line in the window (L3246): the collinear fragments of the longest strong
// line near the expected image line, read on the ground up to ground_range.
bool FindLandmarkSI::measureGround(const PinholeCamera& cam, const FrameContext& f, const FinderParams& p,
                                   Sighting* s) const {
  const ExpectedWindow& w = s->window;
  const uncertainty::PoseRegion& sum = f.sum;
  if (!w.likely_in_front) return false;
  const Vec2 e = w.likely_b - w.likely_a;
  if (e.norm() < 1e-6) return false;
  const double expected_dir = std::atan2(e.y(), e.x());
  const Vec2 normal = Vec2(-e.y(), e.x()).normalized();
  const double sigma = std::max(10.0, 0.25 * std::max(w.u1 - w.u0, w.v1 - w.v0));
  const double max_angle = p.max_angle + sum.cw + sum.ccw;
  const Line* best = nullptr;
  double best_score = 0.0;
  for (const Line& l : s->candidates) {
    if (lineAngle(l.direction, expected_dir) > max_angle) continue;
    const double off = normal.dot(0.5 * (l.p1 + l.p2) - w.likely_a) / sigma;
    const double score = l.strength() * std::exp(-0.5 * off * off);
    if (score > best_score) {
      best_score = score;
      best = &l;
    }
  }
  if (!best) return false;
  // Its collinear fragments (L2613: the fragments of one edge), merged along its direction.
  const Vec2 dir = (best->p2 - best->p1).normalized(), n(-dir.y(), dir.x());
  double t0 = 0.0, t1 = best->length;
  s->lines.clear();
  for (const Line& l : s->candidates) {
    if (lineAngle(l.direction, best->direction) > 0.0524) continue;  // 3 deg
    if (std::fabs(n.dot(l.p1 - best->p1)) > 2.5 || std::fabs(n.dot(l.p2 - best->p1)) > 2.5) continue;
    t0 = std::min({t0, dir.dot(l.p1 - best->p1), dir.dot(l.p2 - best->p1)});
    t1 = std::max({t1, dir.dot(l.p1 - best->p1), dir.dot(l.p2 - best->p1)});
    s->lines.push_back(l);
  }
  // Ground points along it, near enough for the image to place them well.
  const Vec3 c3 = cam.pose().position;
  const Vec2 cam_xy(c3.x(), c3.y());
  std::optional<Vec2> g0, g1;
  Vec2 q0, q1;
  const int samples = 24;
  for (int i = 0; i <= samples; ++i) {
    const Vec2 q = best->p1 + (t0 + (t1 - t0) * i / samples) * dir;
    auto g = cam.groundPoint(q.x(), q.y());
    if (!g || (*g - cam_xy).norm() > p.ground_range) continue;
    if (!g0) {
      g0 = g;
      q0 = q;
    }
    g1 = g;
    q1 = q;
  }
  if (!g0 || !g1 || (*g1 - *g0).norm() < p.min_ground_length) return false;
  // The map line's direction as the robot should see it resolves the line's two senses.
  const Vec2 m = lm_.segment[1] - lm_.segment[0];
  const double predicted = std::atan2(m.y(), m.x()) - sum.heading;
  auto read = [&](const Vec2& a, const Vec2& b, double* dist, double* angle) {
    Vec2 d = (b - a).normalized();
    if (std::cos(std::atan2(d.y(), d.x()) - predicted) < 0) d = -d;
    *angle = std::atan2(d.y(), d.x());
    *dist = Vec2(-d.y(), d.x()).dot(s->sensor - a);
  };
  read(*g0, *g1, &s->line_distance, &s->line_angle);
  // Tolerances: the line's ends moved across it by the pixel tolerance, every way.
  double dd = 0.0, da = 0.0;
  const Vec2 across = n * p.pixel_tolerance;
  for (int a = -1; a <= 1; a += 2)
    for (int b = -1; b <= 1; b += 2) {
      auto ga = cam.groundPoint(q0.x() + a * across.x(), q0.y() + a * across.y());
      auto gb = cam.groundPoint(q1.x() + b * across.x(), q1.y() + b * across.y());
      if (!ga || !gb || (*gb - *ga).norm() < 1e-3) return false;
      double di, an;
      read(*ga, *gb, &di, &an);
      dd = std::max(dd, std::fabs(di - s->line_distance));
      da = std::max(da, std::fabs(wrap(an - s->line_angle)));
    }
  s->line_distance_tolerance = dd + p.ltm_tolerance;
  s->line_angle_tolerance = da + p.ltm_tolerance / std::max((*g1 - *g0).norm(), 1.0);
  if (!f.covariance.isZero()) {
    // Against the filter's prediction (beyond the text): another line of the ground (the next
    // edge, a shadow, the grass's texture) is refused.
    const Vec2 n = Vec2(-m.y(), m.x()).normalized();
    const Vec2 sensor_map = sum.center + Eigen::Rotation2D<double>(sum.heading) * s->sensor;
    const Vec2 dsensor = Eigen::Rotation2D<double>(sum.heading + 0.5 * kPi) * s->sensor;
    const Eigen::RowVector3d Jd(n.x(), n.y(), n.dot(dsensor));
    const double sd = std::sqrt(std::max(0.0, Jd.dot(f.covariance * Jd.transpose())));
    const double sa = std::sqrt(std::max(0.0, f.covariance(2, 2)));
    const double d_pred = n.dot(sensor_map - lm_.segment[0]);
    if (std::fabs(s->line_distance - d_pred) > p.gate_sigmas * sd + s->line_distance_tolerance ||
        std::fabs(wrapHalf(s->line_angle - predicted)) > p.gate_sigmas * sa + s->line_angle_tolerance) {
      s->rejected = true;
      return false;
    }
  }
  s->strength = 0.0;
  for (const Line& l : s->lines) s->strength += l.strength();
  return true;
}

}  // namespace vision
}  // namespace aura
