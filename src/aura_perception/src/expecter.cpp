// The Expecter (Ch. VII §5.1, L3315-3323). How the bound is computed, beyond the text:
//
// A robot at x with heading t sees a map point p where a robot at the origin facing +x sees the
// point R(-t) (p - x), at the same height: the camera mount becomes a fixed offset. So the set of
// robot-frame positions of the landmark over the whole map is the sweep, over the heading wedge,
// of the rotations about the origin of G = {p - x : p in the landmark's footprint, x in the
// polygon}, a convex polygon (a Minkowski sum). Its radial extent is the text's closest / farthest
// map point (L3318) and its angular extent the heading limits applied at the vertices (L3319).
//
// A pixel coordinate is a linear-fractional function of the 3-D point (u = cx + fx X / Z), hence
// both quasi-convex and quasi-concave where Z > 0: over a convex set in front of the camera its
// extremes lie at the set's extreme points, and over the convex hull of any set they equal those
// over the set. The sweep is covered by convex pieces, one per heading cell of at most
// kHeadingCell: over [a, b] every rotated point lies in the triangle of its two end rotations and
// the meeting point of their tangents, so the hull of the copies of G rotated by -a, -b and (scaled
// by 1 / cos((b - a) / 2)) by the mid angle holds the piece. Each piece, extended over the
// landmark's height interval to a prism, is clipped to the half-space in front of the camera
// (depth >= kNearDepth); its image is the convex hull of the projections of the clipped prism's
// vertices, and the window is the box of those hulls clipped to the image rectangle.
// The bound therefore holds for any landmark height (the text's rule assumes the feature above
// the camera), any camera pitch (the projection is then not monotonic in heading) and a landmark
// partly behind the camera, where projecting a few candidate poses would not.
//
// A long ground segment is cut into pieces that each subtend at most kSegmentPieceAngle from the
// map centre, so that the clipping to the front of the camera follows the segment (the hull of a
// long segment's rotated copies reaches far off the segment near the robot).
#include "aura_perception/expecter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace aura {
namespace vision {

namespace {

using Poly = std::vector<Vec2>;

constexpr double kPi = 3.14159265358979323846;
// m: a point in front of the camera, as PinholeCamera::project's default.
constexpr double kNearDepth = 1e-3;
// rad: the heading cells, fixed in the map frame so that a narrower wedge is covered by sub-cells
// of the wider wedge's cells (a pruned map never gets a larger window). Over 10 degrees the
// tangent meeting point lies 0.4 % beyond the radius.
constexpr double kHeadingCell = 10.0 * kPi / 180.0;
constexpr double kSegmentPieceAngle = 10.0 * kPi / 180.0;  // rad
constexpr int kMaxSegmentPieces = 72;
// The post's cross-section is bounded by the regular polygon circumscribing its circle.
constexpr int kPostSides = 8;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Counter-clockwise convex hull without repeated or collinear vertices (monotone chain); one or
// two points when the input is degenerate.
Poly convexHull(Poly p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  Poly h(2 * p.size());
  std::size_t k = 0;
  for (const Vec2& q : p) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], q - h[k - 2]) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {
    const Vec2& q = p[i - 1];
    while (k >= lower && cross2(h[k - 1] - h[k - 2], q - h[k - 2]) <= 0) --k;
    h[k++] = q;
  }
  h.resize(k - 1);
  return h;
}

Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 e = b - a;
  const double l2 = e.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(e) / l2, 0.0, 1.0) : 0.0;
  return a + t * e;
}

// Distance from p to a convex counter-clockwise polygon (0 inside).
double distanceToPolygon(const Poly& hull, const Vec2& p) {
  const std::size_t n = hull.size();
  if (n == 1) return (p - hull[0]).norm();
  bool inside = n >= 3;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % n];
    if (cross2(b - a, p - a) < 0) inside = false;
    best = std::min(best, (p - closestOnSegment(a, b, p)).norm());
  }
  return inside ? 0.0 : best;
}

struct Box {
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0;
  double u1 = -std::numeric_limits<double>::infinity(), v1 = u1;
  bool empty() const { return u0 > u1 || v0 > v1; }
  void add(double u, double v) {
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  void merge(const Box& o) {
    add(o.u0, o.v0);
    add(o.u1, o.v1);
  }
  bool meets(const Box& o) const { return u0 <= o.u1 && o.u0 <= u1 && v0 <= o.v1 && o.v0 <= v1; }
  Box clippedTo(const Box& o) const {
    Box c;
    c.u0 = std::max(u0, o.u0);
    c.u1 = std::min(u1, o.u1);
    c.v0 = std::max(v0, o.v0);
    c.v1 = std::min(v1, o.v1);
    return c;
  }
};

// The camera of a robot at the origin facing +x: optical coordinates of robot-frame points.
class RobotFrameCamera {
 public:
  RobotFrameCamera(const Intrinsics& k, const CameraMount& mount) : k_(k) {
    const CameraPose pose = CameraPose::fromRobot(0.0, 0.0, 0.0, mount);
    optical_from_robot_ = pose.world_from_optical.transpose();
    offset_ = -optical_from_robot_ * pose.position;
  }
  Vec3 toOptical(const Vec2& q, double z) const {
    return optical_from_robot_.col(0) * q.x() + optical_from_robot_.col(1) * q.y() +
           optical_from_robot_.col(2) * z + offset_;
  }
  void addProjection(const Vec3& o, Poly* px) const {
    px->emplace_back(k_.fx * o.x() / o.z() + k_.cx, k_.fy * o.y() / o.z() + k_.cy);
  }
  // No point of conv(o) is seen: all of them lie behind the near plane or beyond the plane through
  // the optical centre and one image border.
  bool outsideView(const std::vector<Vec3>& o) const {
    const double l = k_.cx + 0.5, r = k_.width - 0.5 - k_.cx, t = k_.cy + 0.5, b = k_.height - 0.5 - k_.cy;
    bool behind = true, left = true, right = true, above = true, below = true;
    for (const Vec3& p : o) {
      behind = behind && p.z() < kNearDepth;
      left = left && k_.fx * p.x() + l * p.z() < 0;
      right = right && -k_.fx * p.x() + r * p.z() < 0;
      above = above && k_.fy * p.y() + t * p.z() < 0;
      below = below && -k_.fy * p.y() + b * p.z() < 0;
    }
    return behind || left || right || above || below;
  }
  // The in-front end of segment a-b and, when it crosses the near plane, the crossing.
  void addClipped(const Vec3& a, const Vec3& b, Poly* px) const {
    if (a.z() >= kNearDepth) addProjection(a, px);
    if ((a.z() < kNearDepth) != (b.z() < kNearDepth)) {
      Vec3 c = a + (kNearDepth - a.z()) / (b.z() - a.z()) * (b - a);
      c.z() = kNearDepth;
      addProjection(c, px);
    }
  }

 private:
  Intrinsics k_;
  Mat3 optical_from_robot_;
  Vec3 offset_;
};

// Pixels whose convex hull is the image of conv(pts) x [z0, z1] (robot frame) clipped to the front
// of the camera (a convex set in front of the camera projects to a convex set).
Poly prismImage(const RobotFrameCamera& cam, const Poly& pts, double z0, double z1) {
  Poly px;
  std::vector<Vec3> o;
  o.reserve(2 * pts.size());
  for (const Vec2& q : pts) {
    o.push_back(cam.toOptical(q, z0));
    if (z1 != z0) o.push_back(cam.toOptical(q, z1));
  }
  if (cam.outsideView(o)) return px;
  if (std::all_of(o.begin(), o.end(), [](const Vec3& p) { return p.z() >= kNearDepth; })) {
    for (const Vec3& p : o) cam.addProjection(p, &px);
    return px;
  }
  // Vertices of the clipped prism: those of the prism in front, and the near plane's crossings of
  // its bottom, top and vertical edges.
  const Poly hull = convexHull(pts);
  const std::size_t n = hull.size();
  std::vector<Vec3> lo(n), hi(n);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = cam.toOptical(hull[i], z0);
    hi[i] = cam.toOptical(hull[i], z1);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    cam.addClipped(lo[i], lo[j], &px);
    if (z1 != z0) {
      cam.addClipped(hi[i], hi[j], &px);
      cam.addClipped(lo[i], hi[i], &px);
    }
  }
  return px;
}

// The part of a convex polygon where coordinate `axis` is >= bound (sign 1) or <= bound (sign -1).
Poly clipAxis(const Poly& poly, int axis, double bound, double sign) {
  Poly out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + da / (da - db) * (b - a));
  }
  return out;
}

Box boxOf(const Poly& px) {
  Box b;
  for (const Vec2& p : px) b.add(p.x(), p.y());
  return b;
}

void appendRotated(const Poly& g, double angle, double scale, Poly* out) {
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  for (const Vec2& p : g) out->emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

// Calls f with point sets whose hulls together hold R(-t) g for every g in conv(g) and every
// heading t in [lo, lo + width].
template <class F>
void forEachHeadingCell(const Poly& g, double lo, double width, F&& f) {
  Poly pts;
  pts.reserve(3 * g.size());
  if (width <= 0.0) {
    appendRotated(g, -lo, 1.0, &pts);
    f(pts);
    return;
  }
  const double hi = lo + width;
  for (double j = std::floor(lo / kHeadingCell); j * kHeadingCell < hi; j += 1.0) {
    const double a = std::max(lo, j * kHeadingCell), b = std::min(hi, (j + 1.0) * kHeadingCell);
    if (b <= a) continue;
    pts.clear();
    appendRotated(g, -a, 1.0, &pts);
    appendRotated(g, -b, 1.0, &pts);
    appendRotated(g, -0.5 * (a + b), 1.0 / std::cos(0.5 * (b - a)), &pts);
    f(pts);
  }
}

// Parameters along [a, b] (0 at a, |b - a| at b) that cut it into pieces each subtending at most
// kSegmentPieceAngle from `eye`.
std::vector<double> segmentCuts(const Vec2& a, const Vec2& b, const Vec2& eye) {
  const double len = (b - a).norm();
  if (len <= 0.0) return {0.0, 0.0};
  const Vec2 dir = (b - a) / len;
  const double foot = (eye - a).dot(dir);
  const double dist = std::max(std::fabs(cross2(dir, eye - a)), 1e-6);
  const double psi0 = std::atan((0.0 - foot) / dist), psi1 = std::atan((len - foot) / dist);
  const int n = std::clamp(static_cast<int>(std::ceil((psi1 - psi0) / kSegmentPieceAngle)), 1, kMaxSegmentPieces);
  std::vector<double> cuts(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = foot + dist * std::tan(psi0 + (psi1 - psi0) * i / n);
    cuts[i] = std::clamp(t, 0.0, len);
  }
  cuts.front() = 0.0;
  cuts.back() = len;
  return cuts;
}

// The landmark seen from one pose: both ends, clipped to the front of the camera.
void projectFromLikelyPose(const uncertainty::PoseRegion& sum, const LandmarkExtent& lm, const Intrinsics& k,
                           const CameraMount& mount, ExpectedWindow* w) {
  const PinholeCamera cam(k, CameraPose::fromRobot(sum.center.x(), sum.center.y(), sum.heading, mount));
  const bool vertical = lm.kind == LandmarkExtent::Kind::kVertical;
  Vec3 a = cam.toOptical(vertical ? Vec3(lm.base.x(), lm.base.y(), lm.bottom_z) : Vec3(lm.a.x(), lm.a.y(), 0.0));
  Vec3 b = cam.toOptical(vertical ? Vec3(lm.base.x(), lm.base.y(), lm.top_z) : Vec3(lm.b.x(), lm.b.y(), 0.0));
  if (a.z() < kNearDepth && b.z() < kNearDepth) return;
  if (a.z() < kNearDepth) a = b + (kNearDepth - b.z()) / (a.z() - b.z()) * (a - b);
  if (b.z() < kNearDepth) b = a + (kNearDepth - a.z()) / (b.z() - a.z()) * (b - a);
  w->likely_in_front = true;
  w->likely_a = Vec2(k.fx * a.x() / a.z() + k.cx, k.fy * a.y() / a.z() + k.cy);
  w->likely_b = Vec2(k.fx * b.x() / b.z() + k.cx, k.fy * b.y() / b.z() + k.cy);
}

}  // namespace

LandmarkExtent LandmarkExtent::vertical(const Vec2& base, double bottom_z, double top_z, double radius) {
  LandmarkExtent e;
  e.kind = Kind::kVertical;
  e.base = base;
  e.bottom_z = std::min(bottom_z, top_z);
  e.top_z = std::max(bottom_z, top_z);
  e.radius = std::max(radius, 0.0);
  return e;
}

LandmarkExtent LandmarkExtent::groundSegment(const Vec2& a, const Vec2& b) {
  LandmarkExtent e;
  e.kind = Kind::kGroundSegment;
  e.a = a;
  e.b = b;
  return e;
}

ExpectedWindow expect(const uncertainty::PoseRegion& sum, const LandmarkExtent& lm, const Intrinsics& k,
                      const CameraMount& mount, double margin_px) {
  ExpectedWindow w;
  projectFromLikelyPose(sum, lm, k, mount, &w);
  Box image;
  image.add(-0.5, -0.5);
  image.add(k.width - 0.5, k.height - 0.5);

  const Poly polygon = convexHull(sum.polygon.empty() ? Poly{sum.center} : sum.polygon);
  Poly away;  // -polygon: the offsets p - x are p + away
  for (const Vec2& v : polygon) away.push_back(-v);
  const double lo = sum.heading - std::max(sum.cw, 0.0);
  const double width = std::min(std::max(sum.cw, 0.0) + std::max(sum.ccw, 0.0), 2.0 * kPi);
  const RobotFrameCamera cam(k, mount);

  Box bound;
  // Each convex piece's image is clipped to the image rectangle before its box joins the bound, so
  // the window holds the part of the landmark's image that lies in the image, not its box.
  auto addPart = [&](const Poly& g, double z0, double z1) {
    forEachHeadingCell(g, lo, width, [&](const Poly& pts) {
      Poly px = prismImage(cam, pts, z0, z1);
      Box b = boxOf(px);
      if (b.empty() || !b.meets(image)) return;
      const bool left = b.u0 < image.u0, top = b.v0 < image.v0, right = b.u1 > image.u1, bottom = b.v1 > image.v1;
      if (left || top || right || bottom) {
        px = convexHull(px);
        if (left) px = clipAxis(px, 0, image.u0, 1.0);
        if (right) px = clipAxis(px, 0, image.u1, -1.0);
        if (top) px = clipAxis(px, 1, image.v0, 1.0);
        if (bottom) px = clipAxis(px, 1, image.v1, -1.0);
        if (px.empty()) return;
        b = boxOf(px).clippedTo(image);
      }
      w.cut_left |= left;
      w.cut_top |= top;
      w.cut_right |= right;
      w.cut_bottom |= bottom;
      bound.merge(b);
    });
  };

  if (lm.kind == LandmarkExtent::Kind::kVertical) {
    if (distanceToPolygon(polygon, lm.base) <= lm.radius) {
      w.visible = w.landmark_in_map = true;
      w.cut_left = w.cut_top = w.cut_right = w.cut_bottom = true;
      w.u0 = image.u0, w.v0 = image.v0, w.u1 = image.u1, w.v1 = image.v1;
      return w;
    }
    Poly pts;
    const double r = lm.radius / std::cos(kPi / kPostSides);
    for (int i = 0; i < (lm.radius > 0.0 ? kPostSides : 1); ++i) {
      const Vec2 rim = lm.base + r * Vec2(std::cos(2 * kPi * i / kPostSides), std::sin(2 * kPi * i / kPostSides));
      for (const Vec2& v : away) pts.push_back(rim + v);
    }
    addPart(convexHull(pts), lm.bottom_z, lm.top_z);
  } else {
    const std::vector<double> cuts = segmentCuts(lm.a, lm.b, sum.center);
    const double len = (lm.b - lm.a).norm();
    const Vec2 dir = len > 0.0 ? Vec2((lm.b - lm.a) / len) : Vec2::Zero();
    Poly pts;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      pts.clear();
      for (const Vec2& v : away) {
        pts.push_back(lm.a + cuts[i] * dir + v);
        pts.push_back(lm.a + cuts[i + 1] * dir + v);
      }
      addPart(convexHull(pts), 0.0, 0.0);
    }
  }

  if (bound.empty()) return w;
  w.visible = true;
  margin_px = std::max(margin_px, 0.0);
  w.u0 = std::max(bound.u0 - margin_px, image.u0);
  w.v0 = std::max(bound.v0 - margin_px, image.v0);
  w.u1 = std::min(bound.u1 + margin_px, image.u1);
  w.v1 = std::min(bound.v1 + margin_px, image.v1);
  return w;
}

}  // namespace vision
}  // namespace aura
