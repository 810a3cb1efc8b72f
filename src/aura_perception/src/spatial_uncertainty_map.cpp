#include "aura_perception/spatial_uncertainty_map.h"

#include "aura_cartographer/map_file.h"
#include "aura_cartographer/terrain.h"
#include "aura_perception/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

namespace aura {
namespace uncertainty {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kFoot = ltm::kMetresPerFoot;  // m
constexpr double kDegree = kPi / 180.0;  // rad
constexpr double kContainTolerance = 1e-9;  // m, rad

using convex::Polygon;

Vec2 unit(double a) { return Vec2(std::cos(a), std::sin(a)); }
double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }
Vec2 rotate(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}
// [-pi, pi)
double wrap(double a) { return a - kTwoPi * std::floor((a + kPi) / kTwoPi); }

using Arc = std::pair<double, double>;  // [lo, hi], hi >= lo, rad

// The arcs [a] and [b] of the circle intersected, in a's coordinates. Where the intersection has
// two pieces (arcs together over 2 pi) the span of both is returned: a superset.
std::optional<Arc> intersectArcs(const Arc& a, const Arc& b) {
  std::optional<Arc> out;
  for (int k = -2; k <= 2; ++k) {
    const double lo = std::max(a.first, b.first + k * kTwoPi);
    const double hi = std::min(a.second, b.second + k * kTwoPi);
    if (lo > hi) continue;
    if (!out) out = Arc(lo, hi);
    else out = Arc(std::min(out->first, lo), std::max(out->second, hi));
  }
  return out;
}

// max over h in [lo, hi] of n . R(h) o: the support of the arc of sensor positions.
double arcSupport(const Vec2& n, const Vec2& o, double lo, double hi) {
  const double scale = n.norm() * o.norm();
  if (scale <= 0.0) return 0.0;
  if (hi - lo >= kTwoPi) return scale;
  const double phase = angleOf(o) - angleOf(n);  // n . R(h) o = scale cos(h + phase)
  const double x0 = lo + phase, x1 = hi + phase;
  if (kTwoPi * std::ceil(x0 / kTwoPi) <= x1) return scale;
  return scale * std::max(std::cos(x0), std::cos(x1));
}

Arc wedgeOf(const PoseRegion& r) { return Arc(r.heading - r.cw, r.heading + r.ccw); }

// The heading centre clamped into the new wedge [lo, hi] (G8).
void setWedge(PoseRegion& r, const Arc& w) {
  r.heading = std::clamp(r.heading, w.first, w.second);
  r.cw = r.heading - w.first;
  r.ccw = w.second - r.heading;
}

// alpha - h for a robot with heading h that sees, from its sensor at `o` (robot frame) and under
// bearing b, a landmark `rho` away in map direction alpha. In the robot frame the landmark is at
// rho u(alpha - h) = o + s u(b) with s > 0, so alpha - h = angle(o + s u(b)) = b + gamma, and
// |gamma| < pi/2 for rho > |o|.
double sightOffset(double b, double rho, const Vec2& o) {
  const Vec2 u = unit(b);
  const double ou = o.dot(u);
  const double s = -ou + std::sqrt(ou * ou + rho * rho - o.squaredNorm());
  return b + wrap(angleOf(o + s * u) - b);
}

// Class I/II, wedge step: the headings under which some point of the polygon sees the landmark
// at bearing beta +- tol. Exact with the sensor offset. For a robot at p the bearing falls
// strictly as its heading grows, so p admits the headings [h_p(beta + tol), h_p(beta - tol)]. The
// points with h_p = h form a half-line (the sight line for heading h); with the polygon outside
// the disk of radius |o| about the landmark every point lies on exactly one, so h_p is monotone
// along each edge and its extremes over the polygon lie at vertices. Nearer than that the step
// is skipped: no wedge bound.
bool bearingWedgeStep(PoseRegion& r, const Vec2& landmark, double beta, double tol, const Vec2& o) {
  const Polygon& poly = r.polygon;
  if ((convex::closestPoint(poly, landmark) - landmark).norm() <= o.norm() + kContainTolerance)
    return true;
  const double alpha_ref = angleOf(landmark - poly.front());
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Vec2& v : poly) {
    const Vec2 d = landmark - v;
    // Seen from a landmark outside it, a convex polygon spans less than pi: one branch.
    const double alpha = alpha_ref + wrap(angleOf(d) - alpha_ref);
    lo = std::min(lo, alpha - sightOffset(beta + tol, d.norm(), o));
    hi = std::max(hi, alpha - sightOffset(beta - tol, d.norm(), o));
  }
  const std::optional<Arc> w = intersectArcs(wedgeOf(r), Arc(lo, hi));
  if (!w) return false;
  setWedge(r, *w);
  return true;
}

// Clip the polygon to the robot positions p whose sensor p + R(h) o, for some h in the wedge,
// satisfies every half-plane n . s <= c. Each half-plane is widened by the support of the arc
// -R(h) o: exact for a single half-plane or a strip, a superset for a polygon (the wedge and the
// polygon being independent, L3086).
bool sensorHalfPlaneStep(PoseRegion& r, const std::vector<convex::HalfPlane>& sensor_region,
                         const Vec2& o, int max_vertices) {
  const Arc w = wedgeOf(r);
  Polygon p = r.polygon;
  for (convex::HalfPlane h : sensor_region) {
    h.offset += arcSupport(-h.normal, o, w.first, w.second);
    p = convex::clip(p, h);
    if (p.empty()) return false;
  }
  r.polygon = convex::reduceVertices(std::move(p), max_vertices);
  return true;
}

// Class I/II, polygon step: the sensor lies within [range_min, range_max] of the landmark and
// sees it along a direction in [h_min + beta - tol, h_max + beta + tol]; that annular sector is
// enclosed by a convex polygon (outer arc circumscribed, inner arc by its chord, L3259).
bool bearingPolygonStep(PoseRegion& r, const Vec2& landmark, double beta, double tol,
                        double range_min, double range_max, const Vec2& o, const SumParams& prm) {
  const Arc w = wedgeOf(r);
  const Polygon sector = convex::enclosingAnnularSector(
      landmark, range_min, range_max, w.first + beta - tol + kPi, w.second + beta + tol + kPi,
      prm.arc_segments);
  if (sector.size() < 3) return true;  // a zero tolerance leaves a sliver: no clip, a superset
  return sensorHalfPlaneStep(r, convex::halfPlanes(sector), o, prm.max_vertices);
}

void checkTolerance(double tol) {
  if (!(tol >= 0.0)) throw std::invalid_argument("SpatialUncertaintyMap: negative tolerance");
}

}  // namespace

PoseRegion squareRegion(const Vec2& center, double half_width, double heading, double heading_tol) {
  PoseRegion r;
  const double h = std::abs(half_width);
  r.polygon = {center + Vec2(-h, -h), center + Vec2(h, -h), center + Vec2(h, h),
               center + Vec2(-h, h)};
  r.center = center;
  r.heading = heading;
  r.cw = r.ccw = std::abs(heading_tol);
  return r;
}

GrowthRates GrowthRates::fromTable3(const ltm::TerrainErrorStats& s) {
  GrowthRates g;
  g.loss = s.mean_translational_error;                  // ft/ft = m/m
  g.inertial = s.mean_inertial_error * kFoot;           // ft -> m
  g.loss_sigma = s.translational_stddev;                // ft/ft = m/m
  g.drift = s.mean_drift * kDegree / kFoot;             // deg/ft -> rad/m
  g.drift_sigma = s.drift_stddev * kDegree / kFoot;     // deg/ft -> rad/m
  g.rot_loss = s.mean_rotational_error;                 // deg/deg = rad/rad
  g.rot_sigma = s.rotational_stddev;                    // deg/deg = rad/rad
  g.skitter = s.skitter * kFoot / kDegree;              // ft/deg -> m/rad
  g.skitter_sigma = s.skitter_stddev * kFoot / kDegree;  // ft/deg -> m/rad
  return g;
}

ltm::TerrainErrorStats worstTerrain(const ltm::TerrainErrorStats& a,
                                    const ltm::TerrainErrorStats& b) {
  ltm::TerrainErrorStats w;
  w.mean_translational_error = std::max(a.mean_translational_error, b.mean_translational_error);
  w.mean_inertial_error = std::max(a.mean_inertial_error, b.mean_inertial_error);
  w.translational_stddev = std::max(a.translational_stddev, b.translational_stddev);
  w.mean_drift = std::max(a.mean_drift, b.mean_drift);
  w.drift_stddev = std::max(a.drift_stddev, b.drift_stddev);
  w.mean_rotational_error = std::max(a.mean_rotational_error, b.mean_rotational_error);
  w.rotational_stddev = std::max(a.rotational_stddev, b.rotational_stddev);
  w.skitter = std::max(a.skitter, b.skitter);
  w.skitter_stddev = std::max(a.skitter_stddev, b.skitter_stddev);
  return w;
}

SpatialUncertaintyMap::SpatialUncertaintyMap(const SumParams& params) : params_(params) {
  region_.polygon = {Vec2::Zero()};
}

void SpatialUncertaintyMap::reset(const PoseRegion& region) {
  region_ = region;
  region_.polygon = convex::reduceVertices(convex::hull(region.polygon), params_.max_vertices);
  if (region_.polygon.empty()) region_.polygon = {region.center};
  region_.center = convex::closestPoint(region_.polygon, region.center);
  region_.heading = wrap(region.heading);
  region_.cw = std::max(0.0, region.cw);
  region_.ccw = std::max(0.0, region.ccw);
  have_odometry_ = false;
  piece_turn_ = 0.0;
  was_moving_ = inertial_pending_ = false;
}

// --- Growth (L3153-3194, digest §4.4 turn_and_run) --------------------------------------------

SpatialUncertaintyMap::TurnBand SpatialUncertaintyMap::turnBand(double theta,
                                                                const GrowthRates& r) const {
  TurnBand b;
  b.mean = theta * (1.0 - r.rot_loss);  // the mean under-rotation (L3161)
  const double e = params_.k_sigma * r.rot_sigma * std::abs(theta);
  const double over = params_.rotation_growth == RotationGrowth::kSymmetricCapped
                          ? std::min(e, r.rot_loss * std::abs(theta))  // never beyond the command
                          : 0.0;
  // A counter-clockwise turn falls short toward the clockwise side (Fig. 71b).
  b.cw = theta > 0.0 ? e : over;
  b.ccw = theta > 0.0 ? over : e;
  return b;
}

void SpatialUncertaintyMap::turnInPlace(double theta, const GrowthRates& r) {
  if (theta == 0.0) return;
  const TurnBand b = turnBand(theta, r);
  region_.heading += b.mean;
  region_.cw += b.cw;
  region_.ccw += b.ccw;
  // Skitter is directional (L3149) but small, so treated as symmetric: a disk (G5).
  const double skitter = (r.skitter + params_.k_sigma * r.skitter_sigma) * std::abs(theta);
  if (skitter > 0.0) {
    const Polygon disk = convex::circumscribedDisk(Vec2::Zero(), skitter, params_.disk_segments);
    region_.polygon = convex::reduceVertices(convex::minkowskiSum(region_.polygon, disk),
                                             params_.max_vertices);
  }
}

// A run of `distance` (m); `curve` (rad) is a heading change folded into it (continuous motion,
// beyond the text: spread evenly over the run, so the chord turns by half of it); `inertial`: the
// run owes its start/stop cycle's inertial loss.
void SpatialUncertaintyMap::run(double distance, double curve, bool inertial,
                                const GrowthRates& r) {
  const TurnBand b = curve != 0.0 ? turnBand(curve, r) : TurnBand();
  const double k = params_.k_sigma;
  const double mean = std::max(0.0, distance * (1.0 - r.loss) - (inertial ? r.inertial : 0.0));
  const double band = k * r.loss_sigma * distance;
  const double r_min = std::max(0.0, mean - band);
  const double r_max = std::min(distance, mean + band);  // never further than commanded (L3126)
  const double drift_rate =
      r.drift + (params_.drift_bound == DriftBound::kMeanPlusKSigma ? k * r.drift_sigma : 0.0);
  // Drift pulls left or right (L3147): the centre heading stays, both limits grow (G4). Beyond the
  // text: the positional sector spreads by half of it, the chord of a constant-curvature arc.
  const double drift = drift_rate * distance;
  const double spread = params_.full_drift_in_position ? drift : 0.5 * drift;
  const double mid = region_.heading + 0.5 * b.mean;
  const Polygon sector = convex::enclosingAnnularSector(
      Vec2::Zero(), r_min, r_max, mid - region_.cw - 0.5 * b.cw - spread,
      mid + region_.ccw + 0.5 * b.ccw + spread, params_.arc_segments);
  region_.polygon = convex::reduceVertices(convex::minkowskiSum(region_.polygon, sector),
                                           params_.max_vertices);
  region_.center += mean * unit(mid);
  region_.heading += b.mean;
  region_.cw += b.cw + drift;
  region_.ccw += b.ccw + drift;
}

void SpatialUncertaintyMap::finishGrowth() { region_.heading = wrap(region_.heading); }

void SpatialUncertaintyMap::turnAndRun(double theta, double distance,
                                       const ltm::TerrainErrorStats& s, bool move_started) {
  if (!(distance >= 0.0)) throw std::invalid_argument("turnAndRun: distance must be >= 0");
  const GrowthRates r = GrowthRates::fromTable3(s);
  turnInPlace(theta, r);
  if (distance > 0.0) run(distance, 0.0, move_started, r);
  finishGrowth();
}

void SpatialUncertaintyMap::applyPiece(const GrowthRates& r) {
  const double d = (last_position_ - piece_start_).norm();
  const double theta = piece_turn_;
  piece_start_ = last_position_;
  piece_turn_ = 0.0;
  if (d < params_.in_place_distance) {
    turnInPlace(theta, r);
    if (d > 0.0) run(d, 0.0, false, r);
  } else {
    run(d, theta, inertial_pending_, r);
    inertial_pending_ = false;
  }
  finishGrowth();
}

void SpatialUncertaintyMap::advance(double x, double y, double heading, bool moving,
                                    const ltm::TerrainErrorStats& s) {
  const Vec2 p(x, y);
  if (!have_odometry_) {
    have_odometry_ = true;
    piece_start_ = last_position_ = p;
    last_heading_ = heading;
    piece_turn_ = 0.0;
    was_moving_ = inertial_pending_ = moving;
    return;
  }
  if (moving && !was_moving_) inertial_pending_ = true;  // a new start/stop cycle (G6)
  piece_turn_ += wrap(heading - last_heading_);
  last_position_ = p;
  last_heading_ = heading;
  const bool stopped = was_moving_ && !moving;
  was_moving_ = moving;
  if ((p - piece_start_).norm() >= params_.piece_length ||
      std::abs(piece_turn_) >= params_.piece_turn || stopped) {
    applyPiece(GrowthRates::fromTable3(s));
  }
  if (stopped) inertial_pending_ = false;
}

void SpatialUncertaintyMap::flush(const ltm::TerrainErrorStats& s) {
  if (!have_odometry_) return;
  if ((last_position_ - piece_start_).norm() > 0.0 || piece_turn_ != 0.0)
    applyPiece(GrowthRates::fromTable3(s));
}

// --- Reduction (L3196-3263, digest §4.5, G8) --------------------------------------------------

SpatialUncertaintyMap::Outcome SpatialUncertaintyMap::finishReduction(const PoseRegion& before,
                                                                      const Vec2& center_guess) {
  region_.center = convex::closestPoint(region_.polygon, center_guess);
  region_.heading = wrap(region_.heading);
  const double a0 = convex::area(before.polygon);
  const bool shrank = area() < a0 - 1e-9 * std::max(a0, 1e-6) ||
                      region_.cw + region_.ccw < before.cw + before.ccw - 1e-12;
  return shrank ? Outcome::kReduced : Outcome::kUnchanged;
}

SpatialUncertaintyMap::Outcome SpatialUncertaintyMap::reduceBearing(const Vec2& landmark,
                                                                    double bearing, double tol,
                                                                    const Vec2& sensor_offset) {
  // No depth (L3200): the range runs from 0 to beyond every sensor position the polygon allows.
  const Vec2 far = convex::farthestPoint(region_.polygon, landmark);
  const double reach = (far - landmark).norm() + sensor_offset.norm() + 1.0;
  return reduceRangeBearing(landmark, bearing, tol, 0.0, reach, sensor_offset);
}

SpatialUncertaintyMap::Outcome SpatialUncertaintyMap::reduceRangeBearing(
    const Vec2& landmark, double bearing, double bearing_tol, double range_min, double range_max,
    const Vec2& sensor_offset) {
  checkTolerance(bearing_tol);
  if (!(range_min >= 0.0 && range_max >= range_min))
    throw std::invalid_argument("reduceRangeBearing: need 0 <= range_min <= range_max");
  const PoseRegion before = region_;
  for (int pass = 0; pass < std::max(1, params_.reduction_passes); ++pass) {
    if (!bearingWedgeStep(region_, landmark, bearing, bearing_tol, sensor_offset) ||
        !bearingPolygonStep(region_, landmark, bearing, bearing_tol, range_min, range_max,
                            sensor_offset, params_)) {
      region_ = before;
      return Outcome::kContradiction;
    }
  }
  // G8, beyond the text (L3259 leaves the centres open): the old centre's sensor projected onto
  // the central ray (within the range band), then clamped into the new polygon.
  const Vec2 sensor_shift = rotate(sensor_offset, region_.heading);
  const Vec2 toward = unit(region_.heading + bearing);  // from the sensor to the landmark
  const double t = std::clamp((landmark - region_.center - sensor_shift).dot(toward), range_min,
                              range_max);
  return finishReduction(before, landmark - t * toward - sensor_shift);
}

SpatialUncertaintyMap::Outcome SpatialUncertaintyMap::reduceLine(
    const Vec2& a, const Vec2& b, double signed_distance, double dist_tol, double relative_angle,
    double angle_tol, const Vec2& sensor_offset) {
  checkTolerance(dist_tol);
  checkTolerance(angle_tol);
  if ((b - a).norm() <= 0.0) throw std::invalid_argument("reduceLine: a == b");
  const PoseRegion before = region_;
  const Vec2 dir = (b - a).normalized();
  const Vec2 n = convex::leftNormal(dir);
  // Heading (Fig. 75c): the line runs at relative_angle from the heading, or at that plus pi; the
  // wedge keeps whichever the current wedge admits (both: the span of both, a superset).
  const double h0 = angleOf(dir) - relative_angle;
  const Arc w = wedgeOf(region_);
  std::optional<Arc> kept;
  for (double flip : {0.0, kPi}) {
    const std::optional<Arc> piece =
        intersectArcs(w, Arc(h0 + flip - angle_tol, h0 + flip + angle_tol));
    if (!piece) continue;
    if (!kept) kept = piece;
    else kept = Arc(std::min(kept->first, piece->first), std::max(kept->second, piece->second));
  }
  // Position (Fig. 75b): the sensor lies in the strip signed_distance +- dist_tol from the line.
  const double c = n.dot(a);
  bool ok = kept.has_value();
  if (ok) {
    setWedge(region_, *kept);
    const std::vector<convex::HalfPlane> strip = {{n, c + signed_distance + dist_tol},
                                                  {-n, -(c + signed_distance - dist_tol)}};
    ok = sensorHalfPlaneStep(region_, strip, sensor_offset, params_.max_vertices);
  }
  if (!ok) {
    region_ = before;
    return Outcome::kContradiction;
  }
  // G8, beyond the text: the old centre's sensor projected onto the strip's centre line.
  const Vec2 sensor_shift = rotate(sensor_offset, region_.heading);
  const Vec2 s = region_.center + sensor_shift;
  return finishReduction(before, s - (n.dot(s) - c - signed_distance) * n - sensor_shift);
}

// --- Queries ----------------------------------------------------------------------------------

double SpatialUncertaintyMap::area() const { return convex::area(region_.polygon); }

bool SpatialUncertaintyMap::contains(const Vec2& p, double heading) const {
  if (!convex::contains(region_.polygon, p, kContainTolerance)) return false;
  const Arc h(heading - kContainTolerance, heading + kContainTolerance);
  return intersectArcs(wedgeOf(region_), h).has_value();
}

bool SpatialUncertaintyMap::mayActivate(const Vec2& landmark, double d_min, double d_max,
                                        double heading_min, double heading_max) const {
  const double nearest = (convex::closestPoint(region_.polygon, landmark) - landmark).norm();
  const double farthest = (convex::farthestPoint(region_.polygon, landmark) - landmark).norm();
  if (farthest < d_min || nearest > d_max) return false;  // the polygon is connected
  double width = heading_max - heading_min;
  if (width < kTwoPi) width -= kTwoPi * std::floor(width / kTwoPi);  // counter-clockwise extent
  return intersectArcs(wedgeOf(region_), Arc(heading_min, heading_min + width)).has_value();
}

}  // namespace uncertainty
}  // namespace aura
