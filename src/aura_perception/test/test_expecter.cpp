// The Expecter (Ch. VII §5.1, L3315-3323) against AS-8 (digest ch3/ch7 §7): the landmark seen from
// poses sampled uniformly in the spatial uncertainty map (and from every vertex at headings across
// the wedge) always projects inside the window; a polygon gives a smaller window than its
// circumscribing disk (Fig. 69); a pruned map never gives a larger one; the margin is applied and
// the window stays inside the image. The DRV's camera: 48 degree horizontal field of view on the
// 512 x 480 frame averaged to 256 x 256, 1.19 m up, 0.37 m ahead of the centre, 10 degrees down.
#include "aura_perception/expecter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using aura::uncertainty::PoseRegion;
using namespace aura::vision;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kTolPx = 1e-6;

Intrinsics drvIntrinsics() { return Intrinsics::fromHorizontalFov(512, 480, 48.0 * kDeg).scaled(256, 256); }

CameraMount drvMount() {
  CameraMount m;
  m.position = Vec3(0.36576, 0.0, 1.18872);
  m.pitch = 0.174533;
  return m;
}

// An n-gon inscribed in the ellipse of semi-axes (along, across), the `along` axis at `angle`,
// counter-clockwise.
std::vector<Vec2> ellipseGon(const Vec2& c, double along, double across, double angle, int n = 8) {
  std::vector<Vec2> p;
  const double ca = std::cos(angle), sa = std::sin(angle);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * (i + 0.5) / n;
    const double x = along * std::cos(t), y = across * std::sin(t);
    p.push_back(c + Vec2(ca * x - sa * y, sa * x + ca * y));
  }
  return p;
}

PoseRegion region(const std::vector<Vec2>& polygon, const Vec2& centre, double heading, double cw, double ccw) {
  PoseRegion r;
  r.polygon = polygon;
  r.center = centre;
  r.heading = heading;
  r.cw = cw;
  r.ccw = ccw;
  return r;
}

// The 32-gon circumscribing the disk around the centre that holds the polygon.
PoseRegion diskRegion(const PoseRegion& r) {
  double radius = 0;
  for (const Vec2& v : r.polygon) radius = std::max(radius, (v - r.center).norm());
  PoseRegion d = r;
  d.polygon = ellipseGon(r.center, radius / std::cos(kPi / 32), radius / std::cos(kPi / 32), 0.0, 32);
  return d;
}

bool insideConvex(const std::vector<Vec2>& poly, const Vec2& p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i], q = p - poly[i];
    if (e.x() * q.y() - e.y() * q.x() < 0) return false;
  }
  return true;
}

// The part of a convex polygon on the side of the line through `p` with normal `n` that n points to.
std::vector<Vec2> clipHalfPlane(const std::vector<Vec2>& poly, const Vec2& p, const Vec2& n) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double da = (a - p).dot(n), db = (b - p).dot(n);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + da / (da - db) * (b - a));
  }
  return out;
}

struct Pose {
  double x, y, yaw;
};

// Uniform samples of polygon x wedge, plus every vertex at 17 headings spread over the wedge.
std::vector<Pose> samplePoses(const PoseRegion& r, int n, unsigned seed) {
  std::mt19937 rng(seed);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vec2& v : r.polygon) {
    x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
  }
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), ut(r.heading - r.cw, r.heading + r.ccw);
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < n) {
    const Vec2 p(ux(rng), uy(rng));
    if (insideConvex(r.polygon, p)) poses.push_back({p.x(), p.y(), ut(rng)});
  }
  for (const Vec2& v : r.polygon) {
    for (int i = 0; i <= 16; ++i) poses.push_back({v.x(), v.y(), r.heading - r.cw + (r.cw + r.ccw) * i / 16.0});
  }
  return poses;
}

// Points of the landmark seen from a camera at `eye`: a vertical at 65 heights, on its axis and at
// +-radius across the line of sight; a ground segment at 201 points.
std::vector<Vec3> landmarkPoints(const LandmarkExtent& lm, const Vec3& eye) {
  std::vector<Vec3> pts;
  if (lm.kind == LandmarkExtent::Kind::kVertical) {
    const Vec2 los = (lm.base - eye.head<2>()).normalized();
    const Vec2 across(-los.y(), los.x());
    for (int s = -1; s <= 1; ++s) {
      const Vec2 q = lm.base + s * lm.radius * across;
      for (int i = 0; i <= 64; ++i) pts.emplace_back(q.x(), q.y(), lm.bottom_z + (lm.top_z - lm.bottom_z) * i / 64.0);
    }
  } else {
    for (int i = 0; i <= 200; ++i) {
      const Vec2 q = lm.a + (lm.b - lm.a) * (i / 200.0);
      pts.emplace_back(q.x(), q.y(), 0.0);
    }
  }
  return pts;
}

struct Observed {
  int visible = 0;   // sample projections in front and inside the image
  int outside = 0;   // of those, outside the window
  double worst = 0;  // px, the farthest one outside
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
};

Observed observe(const ExpectedWindow& w, const PoseRegion& r, const LandmarkExtent& lm, int n, unsigned seed) {
  const Intrinsics k = drvIntrinsics();
  Observed o;
  for (const Pose& pose : samplePoses(r, n, seed)) {
    const PinholeCamera cam(k, CameraPose::fromRobot(pose.x, pose.y, pose.yaw, drvMount()));
    for (const Vec3& p : landmarkPoints(lm, cam.pose().position)) {
      const auto pr = cam.project(p);
      if (!pr || !k.inside(pr->u, pr->v)) continue;
      ++o.visible;
      o.u0 = std::min(o.u0, pr->u), o.u1 = std::max(o.u1, pr->u);
      o.v0 = std::min(o.v0, pr->v), o.v1 = std::max(o.v1, pr->v);
      const double out = std::max({w.visible ? 0.0 : 1e9, w.u0 - pr->u, pr->u - w.u1, w.v0 - pr->v, pr->v - w.v1});
      if (out > kTolPx) ++o.outside, o.worst = std::max(o.worst, out);
    }
  }
  return o;
}

void expectInsideImage(const ExpectedWindow& w) {
  const Intrinsics k = drvIntrinsics();
  EXPECT_GE(w.u0, -0.5);
  EXPECT_GE(w.v0, -0.5);
  EXPECT_LE(w.u1, k.width - 0.5);
  EXPECT_LE(w.v1, k.height - 0.5);
  EXPECT_LE(w.u0, w.u1);
  EXPECT_LE(w.v0, w.v1);
}

// No side more than `tol` px beyond the farthest sample projection (where the landmark is cut by
// the image border the samples reach that border too).
void expectTight(const ExpectedWindow& w, const Observed& o, double tol) {
  EXPECT_GE(w.u0, o.u0 - tol);
  EXPECT_LE(w.u1, o.u1 + tol);
  EXPECT_GE(w.v0, o.v0 - tol);
  EXPECT_LE(w.v1, o.v1 + tol);
}

bool within(const ExpectedWindow& inner, const ExpectedWindow& outer) {
  return inner.u0 >= outer.u0 - 1e-9 && inner.v0 >= outer.v0 - 1e-9 && inner.u1 <= outer.u1 + 1e-9 &&
         inner.v1 <= outer.v1 + 1e-9;
}

// A map along the road (x), 3 m long and 1 m across, heading 0 +- 5 degrees.
PoseRegion roadMap() { return region(ellipseGon(Vec2(0, 0), 1.5, 0.5, 0.0), Vec2(0, 0), 0.0, 5 * kDeg, 5 * kDeg); }

LandmarkExtent lamppost(const Vec2& base) { return LandmarkExtent::vertical(base, 0.0, 12 * kFt, 0.15); }

struct Case {
  std::string name;
  PoseRegion sum;
  LandmarkExtent lm;
  double tight_px = 1.5;  // how far beyond the samples the window may reach
};

std::vector<Case> visibleCases() {
  std::vector<Case> c;
  for (double d : {10.0, 15.0, 20.0}) c.push_back({"lamppost ahead-left " + std::to_string(d), roadMap(), lamppost(Vec2(d, 0.3 * d))});
  c.push_back({"building corner", roadMap(), LandmarkExtent::vertical(Vec2(14, -4), 0.0, 20.0)});
  c.push_back({"hydrant below the camera", roadMap(), LandmarkExtent::vertical(Vec2(8, -1.5), 0.0, 0.6, 0.12)});
  c.push_back({"path edge alongside", roadMap(), LandmarkExtent::groundSegment(Vec2(-6, 1.2), Vec2(30, 1.2))});
  c.push_back({"path edge on the right", roadMap(), LandmarkExtent::groundSegment(Vec2(-6, -2), Vec2(30, -2))});
  c.push_back({"path edge under the robot", roadMap(), LandmarkExtent::groundSegment(Vec2(-6, 0.1), Vec2(30, 0.1))});
  // Foot in view just ahead of the lens, top behind the image plane.
  c.push_back({"wall corner at the bumper",
               region(ellipseGon(Vec2(0, 0), 0.1, 0.1, 0.0), Vec2(0, 0), 0.0, 2 * kDeg, 2 * kDeg),
               LandmarkExtent::vertical(Vec2(0.75, 0.05), 0.0, 4.0), 5.0});  // 6 cm samples span pixels here
  c.push_back({"transition ahead", roadMap(), LandmarkExtent::groundSegment(Vec2(9, -6), Vec2(9, 6))});
  c.push_back({"near the border", roadMap(), lamppost(Vec2(10 * std::cos(21 * kDeg), 10 * std::sin(21 * kDeg)))});
  c.push_back({"wide wedge", region(roadMap().polygon, Vec2(0, 0), 0.0, 30 * kDeg, 30 * kDeg), lamppost(Vec2(15, 2))});
  c.push_back({"tilted map, skewed wedge",
               region(ellipseGon(Vec2(3, -2), 2.0, 0.7, 0.6, 12), Vec2(3.2, -2.1), 0.4, 12 * kDeg, 3 * kDeg),
               lamppost(Vec2(18, 8))});
  return c;
}

TEST(Expecter, EverySampleProjectionLiesInsideTheWindow) {
  const Intrinsics k = drvIntrinsics();
  unsigned seed = 1;
  for (const Case& c : visibleCases()) {
    SCOPED_TRACE(c.name);
    const ExpectedWindow w = expect(c.sum, c.lm, k, drvMount(), 0.0);
    ASSERT_TRUE(w.visible);
    EXPECT_FALSE(w.landmark_in_map);
    expectInsideImage(w);
    const Observed o = observe(w, c.sum, c.lm, 2000, seed++);
    EXPECT_GT(o.visible, 1000);
    EXPECT_EQ(o.outside, 0) << "worst " << o.worst << " px";
    expectTight(w, o, c.tight_px);
    EXPECT_LT(w.area(), 0.8 * k.width * k.height);
  }
}

TEST(Expecter, RandomMapsAndLandmarksStayInsideTheirWindows) {
  const Intrinsics k = drvIntrinsics();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int visible_windows = 0, clipped = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec2 c(4 * unit(rng) - 2, 4 * unit(rng) - 2);
    const double heading = 2 * kPi * unit(rng);
    const PoseRegion sum = region(ellipseGon(c, 0.05 + 2 * unit(rng), 0.05 + unit(rng), 2 * kPi * unit(rng), 3 + i % 14), c,
                                  heading, 40 * kDeg * unit(rng) * unit(rng), 40 * kDeg * unit(rng) * unit(rng));
    // A landmark around the robot, from 1 to 25 m off, anywhere relative to the heading.
    const double bearing = heading + 2 * kPi * unit(rng), range = 1 + 24 * unit(rng);
    const Vec2 at = c + range * Vec2(std::cos(bearing), std::sin(bearing));
    LandmarkExtent lm;
    if (i % 2 == 0) {
      lm = LandmarkExtent::vertical(at, 3 * unit(rng), 3 + 15 * unit(rng), 0.3 * unit(rng));
    } else {
      const double dir = 2 * kPi * unit(rng), len = 40 * unit(rng);
      lm = LandmarkExtent::groundSegment(at, at + len * Vec2(std::cos(dir), std::sin(dir)));
    }
    const ExpectedWindow w = expect(sum, lm, k, drvMount(), 0.0);
    if (w.landmark_in_map) continue;
    if (w.visible) {
      expectInsideImage(w);
      ++visible_windows;
      clipped += w.cut_left || w.cut_top || w.cut_right || w.cut_bottom;
    }
    const Observed o = observe(w, sum, lm, 200, 500 + i);
    EXPECT_EQ(o.outside, 0) << "trial " << i << " worst " << o.worst << " px";
  }
  EXPECT_GT(visible_windows, 60);  // the trials reach both visible and hidden, clipped and whole windows
  EXPECT_GT(clipped, 20);
  EXPECT_LT(clipped, visible_windows);
}

TEST(Expecter, LamppostWindowIsTallAndNarrowAndCutAtTheTopWhenNear) {
  const Intrinsics k = drvIntrinsics();
  // Long along the road, a heading known to +-0.5 degree (just after a Class III reduction).
  const PoseRegion sum = region(ellipseGon(Vec2(0, 0), 2.0, 0.3, 0.0), Vec2(0, 0), 0.0, 0.5 * kDeg, 0.5 * kDeg);
  const ExpectedWindow near = expect(sum, lamppost(Vec2(10, 3)), k, drvMount(), 0.0);
  const ExpectedWindow far = expect(sum, lamppost(Vec2(20, 6)), k, drvMount(), 0.0);
  ASSERT_TRUE(near.visible && far.visible);
  EXPECT_TRUE(near.cut_top);  // 12 ft at 10 m rises above the 22.6 degree half field
  EXPECT_DOUBLE_EQ(near.v0, -0.5);
  EXPECT_FALSE(far.cut_top);
  EXPECT_GT(far.height(), 1.5 * far.width());
  EXPECT_LT(far.u0, k.cx);  // left of the image centre
  EXPECT_TRUE(far.likely_in_front);
  EXPECT_TRUE(far.contains(far.likely_a.x(), far.likely_a.y()));
  EXPECT_TRUE(far.contains(far.likely_b.x(), far.likely_b.y()));
  EXPECT_LT(far.likely_b.y(), far.likely_a.y());  // the top above the foot
}

TEST(Expecter, BuildingCornerTopCutOffByTheImageTop) {
  const ExpectedWindow w = expect(roadMap(), LandmarkExtent::vertical(Vec2(14, -4), 0.0, 20.0), drvIntrinsics(), drvMount(), 0.0);
  ASSERT_TRUE(w.visible);
  EXPECT_TRUE(w.cut_top);
  EXPECT_FALSE(w.cut_bottom);
  EXPECT_DOUBLE_EQ(w.v0, -0.5);
  EXPECT_GT(w.u0, drvIntrinsics().cx);  // right of the centre
}

TEST(Expecter, PathEdgeAlongsideLeavesTheImageBelowAndStaysUnderTheHorizon) {
  const Intrinsics k = drvIntrinsics();
  const LandmarkExtent edge = LandmarkExtent::groundSegment(Vec2(-6, 1.2), Vec2(30, 1.2));
  const ExpectedWindow w = expect(roadMap(), edge, k, drvMount(), 0.0);
  ASSERT_TRUE(w.visible);
  EXPECT_TRUE(w.cut_left || w.cut_bottom);
  // The far end, 30 m off, sits about 2 degrees below the horizon, near the middle column.
  EXPECT_GT(w.v0, 60.0);
  EXPECT_LT(w.u1, 0.6 * k.width);
  EXPECT_TRUE(w.likely_in_front);  // the part ahead, clipped to the front of the camera
}

TEST(Expecter, NearTheBorderTheWindowIsClipped) {
  const ExpectedWindow w =
      expect(roadMap(), lamppost(Vec2(10 * std::cos(21 * kDeg), 10 * std::sin(21 * kDeg))), drvIntrinsics(), drvMount(), 0.0);
  ASSERT_TRUE(w.visible);
  EXPECT_TRUE(w.cut_left);
  EXPECT_DOUBLE_EQ(w.u0, -0.5);
  EXPECT_LT(w.u1, drvIntrinsics().cx);
}

TEST(Expecter, NotVisibleBehindOrBesideTheRobot) {
  const Intrinsics k = drvIntrinsics();
  const std::vector<Case> hidden = {
      {"post behind", roadMap(), lamppost(Vec2(-10, 0.5))},
      {"post at the left", roadMap(), lamppost(Vec2(0.5, 10))},
      {"edge behind", roadMap(), LandmarkExtent::groundSegment(Vec2(-20, -1), Vec2(-5, -1))},
  };
  for (const Case& c : hidden) {
    SCOPED_TRACE(c.name);
    const ExpectedWindow w = expect(c.sum, c.lm, k, drvMount(), 10.0);
    EXPECT_FALSE(w.visible);
    EXPECT_DOUBLE_EQ(w.area(), 0.0);
    EXPECT_EQ(observe(w, c.sum, c.lm, 2000, 7).visible, 0);
  }
  // The same post behind becomes visible once the wedge allows turning round.
  const PoseRegion lost = region(roadMap().polygon, Vec2(0, 0), 0.0, 180 * kDeg, 180 * kDeg);
  const ExpectedWindow w = expect(lost, lamppost(Vec2(-10, 0.5)), k, drvMount(), 0.0);
  EXPECT_TRUE(w.visible);
  EXPECT_EQ(observe(w, lost, lamppost(Vec2(-10, 0.5)), 2000, 8).outside, 0);
}

TEST(Expecter, WiderWedgeGivesAWiderWindow) {
  const Intrinsics k = drvIntrinsics();
  const ExpectedWindow narrow = expect(roadMap(), lamppost(Vec2(15, 2)), k, drvMount(), 0.0);
  const PoseRegion wide = region(roadMap().polygon, Vec2(0, 0), 0.0, 30 * kDeg, 30 * kDeg);
  const ExpectedWindow w = expect(wide, lamppost(Vec2(15, 2)), k, drvMount(), 0.0);
  ASSERT_TRUE(narrow.visible && w.visible);
  EXPECT_GT(w.width(), 3 * narrow.width());
  EXPECT_TRUE(within(narrow, w));
}

TEST(Expecter, LandmarkInsideTheMapGivesTheWholeImage) {
  const Intrinsics k = drvIntrinsics();
  const ExpectedWindow w = expect(roadMap(), lamppost(Vec2(0.5, 0.1)), k, drvMount(), 0.0);
  EXPECT_TRUE(w.visible);
  EXPECT_TRUE(w.landmark_in_map);
  EXPECT_DOUBLE_EQ(w.area(), k.width * k.height);
  // A post just outside the polygon but whose radius reaches into it counts as inside.
  const ExpectedWindow touching = expect(roadMap(), LandmarkExtent::vertical(Vec2(1.5, 0), 0, 3, 0.2), k, drvMount(), 0.0);
  EXPECT_TRUE(touching.landmark_in_map);
}

TEST(Expecter, PolygonWindowSmallerThanTheCircumscribingDiskWindow) {
  const Intrinsics k = drvIntrinsics();
  // Along the road (tall narrow windows) and across it (wide low windows), Fig. 69.
  const PoseRegion along = region(ellipseGon(Vec2(0, 0), 2.0, 0.3, 0.0), Vec2(0, 0), 0.0, 3 * kDeg, 3 * kDeg);
  const PoseRegion across = region(ellipseGon(Vec2(0, 0), 2.0, 0.3, kPi / 2), Vec2(0, 0), 0.0, 3 * kDeg, 3 * kDeg);
  for (const PoseRegion* r : {&along, &across}) {
    for (const LandmarkExtent& lm : {lamppost(Vec2(15, 4)), LandmarkExtent::vertical(Vec2(20, -3), 0.0, 3.0)}) {
      const ExpectedWindow wp = expect(*r, lm, k, drvMount(), 0.0);
      const ExpectedWindow wd = expect(diskRegion(*r), lm, k, drvMount(), 0.0);
      ASSERT_TRUE(wp.visible && wd.visible);
      EXPECT_TRUE(within(wp, wd));
      // The disk adds most across the line of sight, where the along-road map is thin.
      EXPECT_LT(wp.area(), (r == &along ? 0.8 : 0.95) * wd.area());
    }
  }
  // The along-road map's window is the taller, the across-road one's the wider.
  const ExpectedWindow wa = expect(along, lamppost(Vec2(15, 4)), k, drvMount(), 0.0);
  const ExpectedWindow wc = expect(across, lamppost(Vec2(15, 4)), k, drvMount(), 0.0);
  EXPECT_GT(wc.width(), wa.width());
}

TEST(Expecter, PrunedMapNeverGivesALargerWindow) {
  const Intrinsics k = drvIntrinsics();
  const PoseRegion full = region(ellipseGon(Vec2(0, 0), 1.5, 1.0, 0.3, 10), Vec2(0, 0), 0.0, 10 * kDeg, 10 * kDeg);
  const std::vector<LandmarkExtent> landmarks = {lamppost(Vec2(12, 4)), LandmarkExtent::vertical(Vec2(16, -5), 0.0, 20.0),
                                                 LandmarkExtent::vertical(Vec2(7, 1), 0.0, 0.6, 0.12)};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int trials = 0, smaller = 0;
  for (int i = 0; i < 40; ++i) {
    // A Class I-like cut through a point near the centre, keeping the centre's side, and a wedge
    // trimmed on either side.
    const double a = 2 * kPi * unit(rng);
    const Vec2 n(std::cos(a), std::sin(a));
    PoseRegion pruned = full;
    pruned.polygon = clipHalfPlane(full.polygon, -0.6 * unit(rng) * n, n);
    pruned.cw = full.cw * unit(rng);
    pruned.ccw = full.ccw * unit(rng);
    for (const LandmarkExtent& lm : landmarks) {
      const ExpectedWindow wf = expect(full, lm, k, drvMount(), 0.0);
      const ExpectedWindow wp = expect(pruned, lm, k, drvMount(), 0.0);
      ASSERT_TRUE(wf.visible && wp.visible);
      EXPECT_TRUE(within(wp, wf)) << "trial " << i;
      ++trials;
      if (wp.area() < wf.area() - 1e-6) ++smaller;
      if (i % 10 == 0) {
        EXPECT_EQ(observe(wp, pruned, lm, 500, 100 + i).outside, 0);
      }
    }
  }
  EXPECT_GE(smaller, trials * 9 / 10);
}

TEST(Expecter, MarginEnlargesEachSideAndClippingHoldsTheWindowInTheImage) {
  const Intrinsics k = drvIntrinsics();
  const LandmarkExtent lm = lamppost(Vec2(20, 1));
  const ExpectedWindow w0 = expect(roadMap(), lm, k, drvMount(), 0.0);
  const ExpectedWindow w20 = expect(roadMap(), lm, k, drvMount(), 20.0);  // Moravec-like
  const ExpectedWindow w60 = expect(roadMap(), lm, k, drvMount(), 60.0);  // FLF-like
  ASSERT_TRUE(w0.visible && w20.visible && w60.visible);
  ASSERT_GT(w0.u0, 20.0);
  ASSERT_LT(w0.u1, k.width - 20.5);
  ASSERT_GT(w0.v0, 20.0);
  ASSERT_LT(w0.v1, k.height - 20.5);
  EXPECT_NEAR(w20.u0, w0.u0 - 20, 1e-9);
  EXPECT_NEAR(w20.u1, w0.u1 + 20, 1e-9);
  EXPECT_NEAR(w20.v0, w0.v0 - 20, 1e-9);
  EXPECT_NEAR(w20.v1, w0.v1 + 20, 1e-9);
  EXPECT_GT(w60.area(), w20.area());
  expectInsideImage(w60);
  const ExpectedWindow huge = expect(roadMap(), lm, k, drvMount(), 1000.0);
  expectInsideImage(huge);
  EXPECT_DOUBLE_EQ(huge.area(), k.width * k.height);
  // Clipped on the side that meets the border, enlarged on the others.
  const ExpectedWindow edge0 = expect(roadMap(), lamppost(Vec2(10 * std::cos(21 * kDeg), 10 * std::sin(21 * kDeg))), k, drvMount(), 0.0);
  const ExpectedWindow edge = expect(roadMap(), lamppost(Vec2(10 * std::cos(21 * kDeg), 10 * std::sin(21 * kDeg))), k, drvMount(), 20.0);
  EXPECT_DOUBLE_EQ(edge.u0, -0.5);
  EXPECT_NEAR(edge.u1, edge0.u1 + 20, 1e-9);
  expectInsideImage(edge);
}

TEST(Expecter, ExactPoseGivesTheLandmarksOwnImage) {
  const Intrinsics k = drvIntrinsics();
  // A point map with no heading spread: the window is the box of the post's image from that pose.
  const PoseRegion exact = region({Vec2(1, 2)}, Vec2(1, 2), 0.2, 0.0, 0.0);
  const LandmarkExtent lm = LandmarkExtent::vertical(Vec2(15, 6), 0.0, 3.0);
  const ExpectedWindow w = expect(exact, lm, k, drvMount(), 0.0);
  ASSERT_TRUE(w.visible && w.likely_in_front);
  EXPECT_NEAR(w.u0, std::min(w.likely_a.x(), w.likely_b.x()), 1e-9);
  EXPECT_NEAR(w.u1, std::max(w.likely_a.x(), w.likely_b.x()), 1e-9);
  EXPECT_NEAR(w.v0, w.likely_b.y(), 1e-9);
  EXPECT_NEAR(w.v1, w.likely_a.y(), 1e-9);
  // An empty polygon stands for the centre.
  const ExpectedWindow e = expect(region({}, Vec2(1, 2), 0.2, 0.0, 0.0), lm, k, drvMount(), 0.0);
  EXPECT_NEAR(e.u0, w.u0, 1e-9);
  EXPECT_NEAR(e.v1, w.v1, 1e-9);
}

}  // namespace
