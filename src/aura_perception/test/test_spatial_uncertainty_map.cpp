// The spatial uncertainty map (Ch. VII) against the digest's reference values (ch3_ch7 §4.4
// table, §7 AS-1 to AS-7), a Monte-Carlo robot that executes commands with Table 3 errors, and
// sampled poses consistent with each landmark measurement.
#include "aura_perception/spatial_uncertainty_map.h"

#include "aura_cartographer/terrain.h"
#include "aura_perception/convex_polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace aura::uncertainty;
namespace convex = aura::convex;
using aura::ltm::TerrainErrorStats;

namespace {

constexpr double kFt = 0.3048;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TerrainErrorStats terrain(const std::string& name) { return *aura::ltm::table3Stats(name); }

SumParams paramsK(double k) {
  SumParams p;
  p.k_sigma = k;
  return p;
}

double wrapDeg(double a) { return a - 360.0 * std::floor((a + 180.0) / 360.0); }
Vec2 unit(double a) { return Vec2(std::cos(a), std::sin(a)); }
Vec2 rotate(const Vec2& v, double a) {
  return Vec2(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y());
}

// Width of the polygon along direction u.
double extent(const convex::Polygon& p, const Vec2& u) {
  return convex::support(p, u) + convex::support(p, -u);
}

bool isConvexCcw(const convex::Polygon& p) {
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()], c = p[(i + 2) % p.size()];
    if (convex::cross(b - a, c - b) < -1e-12) return false;
  }
  return true;
}

// --- A robot that executes commands with Table 3 errors (ft, deg) ------------------------------

struct TruePose {
  Vec2 p = Vec2::Zero();  // ft
  double h = 0.0;         // deg
};

class ErrorSampler {
 public:
  ErrorSampler(const TerrainErrorStats& s, unsigned seed) : s_(s), rng_(seed) {}

  // An in-place turn of theta deg: loss N(mu_r, sigma_r), never beyond the command; skitter
  // sideways (left for a counter-clockwise turn, L3149) of |theta| N(mu_s, sigma_s) ft.
  void turn(TruePose& t, double theta) {
    const double loss = std::clamp(gauss(s_.mean_rotational_error, s_.rotational_stddev), 0.0, 1.0);
    const double actual = theta * (1.0 - loss);
    const double side = std::max(0.0, gauss(s_.skitter, s_.skitter_stddev)) * std::abs(theta);
    const double mid = (t.h + 0.5 * actual) * kDeg;
    t.p += side * unit(mid + (theta > 0 ? 0.5 : -0.5) * kPi);
    t.h += actual;
  }
  // A run of d ft: loss N(mu_t, sigma_t) plus the inertial loss, never further than commanded;
  // drift N(mu_d, sigma_d) deg/ft with a random sign, along an arc of constant curvature.
  void run(TruePose& t, double d) {
    const double loss = gauss(s_.mean_translational_error, s_.translational_stddev);
    const double dist = std::clamp(d * (1.0 - loss) - s_.mean_inertial_error, 0.0, d);
    const double turn = sign() * gauss(s_.mean_drift, s_.drift_stddev) * dist * kDeg;
    const double chord = std::abs(turn) > 1e-12 ? dist * std::sin(0.5 * turn) / (0.5 * turn) : dist;
    t.p += chord * unit(t.h * kDeg + 0.5 * turn);
    t.h += turn / kDeg;
  }
  double gauss(double mean, double sd) { return std::normal_distribution<double>(mean, sd)(rng_); }
  double sign() { return std::bernoulli_distribution(0.5)(rng_) ? 1.0 : -1.0; }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  std::mt19937& rng() { return rng_; }

 private:
  TerrainErrorStats s_;
  std::mt19937 rng_;
};

bool containsTruth(const SpatialUncertaintyMap& m, const TruePose& t) {
  return m.contains(t.p * kFt, t.h * kDeg);
}

// A point uniformly inside a convex polygon (rejection from its bounding box).
Vec2 samplePolygon(const convex::Polygon& p, std::mt19937& rng) {
  Vec2 lo = p.front(), hi = p.front();
  for (const Vec2& v : p) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  for (;;) {
    const Vec2 q(ux(rng), uy(rng));
    if (convex::contains(p, q, 0.0)) return q;
  }
}

struct Pose {
  Vec2 p;
  double h;
};

std::vector<Pose> samplePrior(const PoseRegion& r, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> uh(r.heading - r.cw, r.heading + r.ccw);
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) out.push_back({samplePolygon(r.polygon, rng), uh(rng)});
  return out;
}

double bearingFrom(const Pose& q, const Vec2& landmark, const Vec2& offset) {
  const Vec2 d = landmark - (q.p + rotate(offset, q.h));
  return std::remainder(std::atan2(d.y(), d.x()) - q.h, 2.0 * kPi);
}

}  // namespace

// --- Convex toolkit ---------------------------------------------------------------------------

TEST(ConvexPolygon, HullAreaContainment) {
  std::vector<Vec2> pts = {{0, 0}, {2, 0}, {2, 1}, {0, 1}, {1, 0.5}, {1, 0}, {2, 1}};
  const convex::Polygon h = convex::hull(pts);
  ASSERT_EQ(h.size(), 4u);  // interior, collinear and duplicate points dropped
  EXPECT_TRUE(isConvexCcw(h));
  EXPECT_NEAR(convex::area(h), 2.0, 1e-12);
  EXPECT_TRUE(convex::contains(h, Vec2(1.5, 0.9)));
  EXPECT_FALSE(convex::contains(h, Vec2(2.1, 0.5)));
  EXPECT_TRUE((convex::closestPoint(h, Vec2(3, 0.5)) - Vec2(2, 0.5)).norm() < 1e-12);
  EXPECT_TRUE((convex::farthestPoint(h, Vec2(-1, -1)) - Vec2(2, 1)).norm() < 1e-12);
  EXPECT_EQ(convex::hull({{1, 1}, {2, 2}, {3, 3}}).size(), 2u);  // a segment stays a segment
}

TEST(ConvexPolygon, ClipAndMinkowski) {
  const convex::Polygon sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const convex::Polygon half = convex::clip(sq, convex::HalfPlane{Vec2(1, 1).normalized(), 0.0});
  EXPECT_NEAR(convex::area(half), 0.0, 1e-12);  // only the corner (0, 0) is left
  const convex::HalfPlane diagonal{Vec2(1, 1) / std::sqrt(2.0), 1.0 / std::sqrt(2.0)};
  const convex::Polygon tri = convex::clip(sq, diagonal);
  EXPECT_NEAR(convex::area(tri), 0.5, 1e-12);
  EXPECT_TRUE(convex::clip(sq, convex::HalfPlane{Vec2(-1, 0), -2.0}).empty());
  // Square + circumscribed octagon of radius r: contains the square dilated by r.
  const double r = 0.2;
  const convex::Polygon sum = convex::minkowskiSum(sq, convex::circumscribedDisk(Vec2::Zero(), r, 8));
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * kPi * i / 64;
    EXPECT_TRUE(convex::contains(sum, Vec2(1, 1) + r * unit(a)));
  }
  EXPECT_GT(convex::area(sum), 1.0 + 4 * r + kPi * r * r - 1e-9);
}

TEST(ConvexPolygon, AnnularSectorEnclosesItsSector) {
  std::mt19937 rng(7);
  for (double span_deg : {0.0, 10.0, 100.0, 200.0, 350.0}) {
    const double phi0 = 0.3, phi1 = phi0 + span_deg * kDeg;
    const convex::Polygon s = convex::enclosingAnnularSector(Vec2(1, 2), 3.0, 4.0, phi0, phi1, 8);
    EXPECT_TRUE(isConvexCcw(s));
    std::uniform_real_distribution<double> ur(3.0, 4.0), ua(phi0, phi1);
    for (int i = 0; i < 500; ++i)
      EXPECT_TRUE(convex::contains(s, Vec2(1, 2) + ur(rng) * unit(ua(rng)), 1e-9)) << span_deg;
  }
}

TEST(ConvexPolygon, VertexReductionKeepsASuperset) {
  const convex::Polygon circle = convex::circumscribedDisk(Vec2(5, -3), 2.0, 200);
  const convex::Polygon cut = convex::reduceVertices(circle, 64);
  EXPECT_LE(cut.size(), 64u);
  EXPECT_TRUE(isConvexCcw(cut));
  for (const Vec2& v : circle) EXPECT_TRUE(convex::contains(cut, v, 1e-9));
  EXPECT_LT(convex::area(cut), 1.01 * convex::area(circle));
}

// --- Growth -----------------------------------------------------------------------------------

TEST(SpatialUncertaintyMap, Table3ConvertedOnce) {
  const GrowthRates g = GrowthRates::fromTable3(terrain("tile"));
  EXPECT_NEAR(g.inertial, 0.0084 * kFt, 1e-15);
  EXPECT_NEAR(g.drift * kFt / kDeg, 0.27, 1e-12);           // rad/m back to deg/ft
  EXPECT_NEAR(g.skitter * kDeg / kFt, 0.0013, 1e-15);       // m/rad back to ft/deg
  EXPECT_NEAR(g.rot_sigma, 0.006, 1e-15);
}

// AS-1 (Fig. 70) and the digest's §4.4 rows: a point at the origin facing +x, 45 deg CCW, 30 ft.
TEST(SpatialUncertaintyMap, AS1PointTransformFig70) {
  struct Row {
    const char* terrain;
    double k, cx, cy, h, limit, area;
  };
  const Row rows[] = {{"tile", 2, 20.601, 20.027, 44.190, 15.84, 5.6},
                      {"tile", 3, 20.601, 20.027, 44.190, 19.71, 10.0},
                      {"concrete", 2, 20.543, 20.001, 44.235, 17.67, 5.8},
                      {"concrete", 3, 20.543, 20.001, 44.235, 22.01, 10.3}};
  for (const Row& row : rows) {
    SpatialUncertaintyMap m(paramsK(row.k));
    m.turnAndRun(45 * kDeg, 30 * kFt, terrain(row.terrain));
    const PoseRegion& r = m.region();
    SCOPED_TRACE(std::string(row.terrain) + " k=" + std::to_string(row.k));
    EXPECT_NEAR(r.center.x() / kFt, row.cx, 0.01);
    EXPECT_NEAR(r.center.y() / kFt, row.cy, 0.01);
    EXPECT_NEAR(r.heading / kDeg, row.h, 0.001);
    EXPECT_NEAR(r.cw / kDeg, row.limit, 0.006);
    EXPECT_NEAR(r.ccw / kDeg, row.limit, 0.006);
    EXPECT_NEAR(m.area() / (kFt * kFt), row.area, 0.05 * row.area);
    EXPECT_TRUE(isConvexCcw(r.polygon));
    EXPECT_TRUE(convex::contains(r.polygon, r.center));
  }
  // Tile, k = 2: the mean run of 28.7316 ft, +-0.168 ft radial band, 0.070 ft skitter.
  SpatialUncertaintyMap m(paramsK(2));
  m.turnAndRun(45 * kDeg, 30 * kFt, terrain("tile"));
  for (const Vec2& v : m.region().polygon) {
    EXPECT_GE(v.norm() / kFt, 28.48);
    EXPECT_LE(v.norm() / kFt, 28.99);
  }
}

// AS-2 (Fig. 72): 45 deg + 30 ft, 45 deg + 30 ft, 180 deg + 30 ft on tile, k = 2.
TEST(SpatialUncertaintyMap, AS2RepeatedTransformsFig72) {
  SpatialUncertaintyMap m(paramsK(2));
  const TerrainErrorStats tile = terrain("tile");
  m.turnAndRun(45 * kDeg, 30 * kFt, tile);
  double area = m.area(), limit = m.region().cw;
  m.turnAndRun(45 * kDeg, 30 * kFt, tile);
  EXPECT_GT(m.area(), area);
  EXPECT_GT(m.region().cw, limit);
  EXPECT_NEAR(m.area() / (kFt * kFt), 202.0, 0.03 * 202.0);
  EXPECT_NEAR(m.region().cw / kDeg, 31.68, 0.006);
  EXPECT_NEAR(m.region().ccw / kDeg, 31.68, 0.006);
  EXPECT_NEAR(m.region().heading / kDeg, 88.38, 0.001);
  EXPECT_NEAR(m.region().center.x() / kFt, 21.414, 0.01);
  EXPECT_NEAR(m.region().center.y() / kFt, 48.747, 0.01);
  EXPECT_TRUE(isConvexCcw(m.region().polygon));
  area = m.area();
  limit = m.region().cw;
  m.turnAndRun(180 * kDeg, 30 * kFt, tile);
  EXPECT_GT(m.area(), area);
  EXPECT_GT(m.region().cw, limit);
  EXPECT_NEAR(m.area() / (kFt * kFt), 961.0, 0.03 * 961.0);
  EXPECT_NEAR(m.region().cw / kDeg, 49.14, 0.006);
  EXPECT_NEAR(m.region().ccw / kDeg, 49.14, 0.006);
  EXPECT_NEAR(wrapDeg(m.region().heading / kDeg - 265.14), 0.0, 0.001);
  EXPECT_NEAR(m.region().center.x() / kFt, 18.980, 0.01);
  EXPECT_NEAR(m.region().center.y() / kFt, 20.119, 0.01);
  EXPECT_TRUE(isConvexCcw(m.region().polygon));
  EXPECT_TRUE(convex::contains(m.region().polygon, m.region().center));
}

// The +-1 ft start (L3886), straight on concrete, 10 + 10 + 20 ft (digest §4.4 table).
TEST(SpatialUncertaintyMap, BoxStartStraightOnConcrete) {
  struct Row {
    double k, limit, area, lateral;
  };
  for (const Row& row : {Row{2, 23.2, 52.6, 8.7}, Row{3, 28.8, 74.7, 10.5}}) {
    SpatialUncertaintyMap m(paramsK(row.k));
    m.reset(squareRegion(Vec2::Zero(), 1 * kFt, 0.0, 0.0));
    for (double d : {10.0, 10.0, 20.0}) m.turnAndRun(0.0, d * kFt, terrain("concrete"));
    const PoseRegion& r = m.region();
    EXPECT_NEAR(r.center.x() / kFt, 38.215, 0.001);
    EXPECT_NEAR(r.center.y() / kFt, 0.0, 1e-9);
    EXPECT_NEAR(r.heading, 0.0, 1e-12);
    EXPECT_NEAR(r.cw / kDeg, row.limit, 1e-6);
    EXPECT_NEAR(r.ccw / kDeg, row.limit, 1e-6);
    EXPECT_NEAR(m.area() / (kFt * kFt), row.area, 0.03 * row.area);
    EXPECT_NEAR(convex::support(r.polygon, Vec2::UnitY()) / kFt, row.lateral, 0.05);
  }
}

// Fig. 71b with the literal split (G3): a 90 deg CCW turn grows the clockwise limit by the
// rotational band; the counter-clockwise limit grows only by the run's drift.
TEST(SpatialUncertaintyMap, LiteralFig71AndDriftModes) {
  SumParams p = paramsK(2);
  p.rotation_growth = RotationGrowth::kLiteralFig71;
  SpatialUncertaintyMap m(p);
  m.turnAndRun(90 * kDeg, 10 * kFt, terrain("tile"));
  const double drift = (0.27 + 2 * 0.12) * 10;
  EXPECT_NEAR(m.region().cw / kDeg, 2 * 0.006 * 90 + drift, 1e-9);
  EXPECT_NEAR(m.region().ccw / kDeg, drift, 1e-9);
  p = paramsK(2);
  p.drift_bound = DriftBound::kMeanOnly;
  SpatialUncertaintyMap mean_only(p);
  mean_only.turnAndRun(0.0, 10 * kFt, terrain("tile"));
  EXPECT_NEAR(mean_only.region().cw / kDeg, 2.7, 1e-9);
  // The conservative spread of the positional sector by the whole drift: the same wedge, a
  // polygon wider across the run.
  p = paramsK(2);
  p.full_drift_in_position = true;
  SpatialUncertaintyMap full(p), half(paramsK(2));
  full.turnAndRun(30 * kDeg, 20 * kFt, terrain("grass"));
  half.turnAndRun(30 * kDeg, 20 * kFt, terrain("grass"));
  EXPECT_EQ(full.region().cw, half.region().cw);
  const Vec2 across = unit(half.region().heading + 0.5 * kPi);
  EXPECT_NEAR(extent(full.region().polygon, across) / extent(half.region().polygon, across), 2.0,
              0.1);
  EXPECT_GT(full.area(), 1.5 * half.area());
}

// AS-3 (Fig. 79): with no landmarks the map grows strictly with every move, until it is lost (G12).
TEST(SpatialUncertaintyMap, AS3UncheckedGrowth) {
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 1 * kFt, 0.0, 0.0));
  const double turns[] = {0, 30, -45, 60, -20, 90, -90, 10, 45, -60, 120, -30};
  double last = m.area();
  for (double t : turns) {
    m.turnAndRun(t * kDeg, 25 * kFt, terrain("gravel"));
    EXPECT_GT(m.area(), last);
    EXPECT_TRUE(isConvexCcw(m.region().polygon));
    EXPECT_LE(m.region().polygon.size(), 64u);
    EXPECT_TRUE(convex::contains(m.region().polygon, m.region().center));
    last = m.area();
  }
  EXPECT_TRUE(m.disoriented());
  // Long enough, it covers most of a 320 x 180 ft outdoor map (Fig. 36 scale).
  for (int i = 0; i < 8; ++i) m.turnAndRun(75 * kDeg, 25 * kFt, terrain("gravel"));
  EXPECT_GT(m.area() / (kFt * kFt), 0.5 * 320 * 180);
}

// AS-4: the true pose of a robot executing the commands with Table 3 errors lies in polygon x
// wedge in >= 95 % (k = 2) and >= 99 % (k = 3) of trials.
TEST(SpatialUncertaintyMap, AS4MonteCarloTurnAndRun) {
  struct Move {
    double turn_deg, run_ft;
  };
  const std::vector<Move> path = {{45, 30},    {-30, 20}, {90, 15}, {0, 25},
                                  {-120, 10}, {15, 40},  {180, 5}};
  for (const char* name : {"tile", "concrete", "grass"}) {
    for (double k : {2.0, 3.0}) {
      SpatialUncertaintyMap m(paramsK(k));
      std::vector<SpatialUncertaintyMap> after;
      for (const Move& mv : path) {
        m.turnAndRun(mv.turn_deg * kDeg, mv.run_ft * kFt, terrain(name));
        after.push_back(m);
      }
      ErrorSampler sampler(terrain(name), 1234);
      const int trials = 2000;
      int inside_end = 0, inside_single = 0;
      for (int t = 0; t < trials; ++t) {
        TruePose truth;
        for (size_t i = 0; i < path.size(); ++i) {
          sampler.turn(truth, path[i].turn_deg);
          sampler.run(truth, path[i].run_ft);
          if (i == 0 && containsTruth(after[0], truth)) ++inside_single;
        }
        if (containsTruth(after.back(), truth)) ++inside_end;
      }
      const double need = k == 2.0 ? 0.95 : 0.99;
      SCOPED_TRACE(std::string(name) + " k=" + std::to_string(k));
      EXPECT_GE(inside_single, need * trials);
      EXPECT_GE(inside_end, need * trials);
      std::printf("[ AS-4 ] %-8s k=%.0f  first move %.2f %%  whole path %.2f %%\n", name, k,
                  100.0 * inside_single / trials, 100.0 * inside_end / trials);
    }
  }
}

// AS-4 for continuous motion: odometry at 10 Hz of a curving run, a stop, a turn in place, a
// straight run, fed through advance(); the robot's true motion carries per-cycle Table 3 errors.
TEST(SpatialUncertaintyMap, AS4MonteCarloContinuousMotion) {
  struct Segment {
    double v_ftps, w_degps, seconds;  // commanded and reported by the encoders
  };
  // Each segment is one start/stop cycle.
  const std::vector<Segment> plan = {
      {0.4, 3.0, 60}, {0.0, 15.0, 6}, {0.35, 0.0, 50}, {0.4, -2.0, 50}};
  const double dt = 0.1;
  for (double k : {2.0, 3.0}) {
    const TerrainErrorStats s = terrain("concrete");
    SpatialUncertaintyMap m(paramsK(k));
    ErrorSampler sampler(s, 99);
    const int trials = 1000;
    int inside = 0;
    // The map depends only on the odometry, the same in every trial.
    double ox = 0, oy = 0, oh = 0;
    m.advance(ox, oy, oh, false, s);
    for (const Segment& seg : plan) {
      for (int i = 0; i < static_cast<int>(seg.seconds / dt); ++i) {
        oh += seg.w_degps * dt * kDeg;
        ox += seg.v_ftps * dt * kFt * std::cos(oh);
        oy += seg.v_ftps * dt * kFt * std::sin(oh);
        m.advance(ox, oy, oh, true, s);
      }
      m.advance(ox, oy, oh, false, s);
    }
    EXPECT_TRUE(convex::contains(m.region().polygon, m.region().center));
    for (int t = 0; t < trials; ++t) {
      TruePose truth;
      for (const Segment& seg : plan) {
        const double loss = sampler.gauss(s.mean_translational_error, s.translational_stddev);
        const double rot = std::clamp(
            sampler.gauss(s.mean_rotational_error, s.rotational_stddev), 0.0, 1.0);
        const double drift = sampler.sign() * sampler.gauss(s.mean_drift, s.drift_stddev);
        const double skitter = std::max(0.0, sampler.gauss(s.skitter, s.skitter_stddev));
        double inertial = s.mean_inertial_error;  // owed once per cycle
        for (int i = 0; i < static_cast<int>(seg.seconds / dt); ++i) {
          double ds = std::clamp(seg.v_ftps * dt * (1.0 - loss), 0.0, seg.v_ftps * dt);
          const double owed = std::min(ds, inertial);
          ds -= owed;
          inertial -= owed;
          const double dh = seg.w_degps * dt * (1.0 - rot) + drift * ds;
          truth.p += ds * unit((truth.h + 0.5 * dh) * kDeg);
          if (seg.v_ftps == 0.0) {  // skitter to the left of a counter-clockwise turn
            const double side = truth.h * kDeg + (seg.w_degps > 0 ? 0.5 : -0.5) * kPi;
            truth.p += skitter * std::abs(seg.w_degps * dt) * unit(side);
          }
          truth.h += dh;
        }
      }
      if (containsTruth(m, truth)) ++inside;
    }
    EXPECT_GE(inside, (k == 2.0 ? 0.95 : 0.99) * trials) << "k=" << k;
    std::printf("[ AS-4 ] continuous k=%.0f  %.2f %%  (area %.1f ft^2, wedge %.1f deg)\n", k,
                100.0 * inside / trials, m.area() / (kFt * kFt),
                (m.region().cw + m.region().ccw) / kDeg);
  }
}

// Odometry cut into pieces: a straight 10 ft run reported at 0.1 ft steps moves the centre and
// the wedge exactly as one 10 ft turn-and-run (one inertial loss per start/stop cycle, G6).
TEST(SpatialUncertaintyMap, AdvanceMatchesTurnAndRunOnAStraightRun) {
  const TerrainErrorStats s = terrain("tile");
  SpatialUncertaintyMap pieces, whole;
  pieces.advance(0, 0, 0, false, s);
  for (int i = 1; i <= 100; ++i) pieces.advance(0.1 * i * kFt, 0, 0, true, s);
  pieces.advance(10 * kFt, 0, 0, false, s);
  whole.turnAndRun(0.0, 10 * kFt, s);
  EXPECT_NEAR(pieces.region().center.x(), whole.region().center.x(), 1e-9);
  EXPECT_NEAR(pieces.region().cw, whole.region().cw, 1e-12);
  // The same lateral spread: a piece's sector spans the wedge so far plus half its own drift.
  EXPECT_NEAR(convex::support(pieces.region().polygon, Vec2::UnitY()),
              convex::support(whole.region().polygon, Vec2::UnitY()), 0.02 * kFt);
  EXPECT_NEAR(pieces.area() / whole.area(), 1.0, 0.05);
  // A second cycle owes its own inertial loss; flush() applies a partial piece at once.
  for (int i = 1; i <= 5; ++i) pieces.advance((10 + 0.1 * i) * kFt, 0, 0, true, s);
  const double before = pieces.region().center.x();
  pieces.flush(s);
  EXPECT_NEAR(pieces.region().center.x() - before, (0.5 * (1 - 0.042) - 0.0084) * kFt, 1e-9);
}

// A quarter circle of 10 ft radius reported at 10 Hz: the centre follows the mean-corrected arc
// (length L (1 - mu_t) - iota, turn 90 deg (1 - mu_r)); the heading centre is exactly that turn.
TEST(SpatialUncertaintyMap, AdvanceFoldsACurveIntoItsRuns) {
  const TerrainErrorStats s = terrain("concrete");
  SpatialUncertaintyMap m(paramsK(2));
  const double radius = 10.0, v = 0.4, dt = 0.1;  // ft, ft/s, s
  const int steps = static_cast<int>(std::round(0.5 * kPi * radius / (v * dt)));
  m.advance(0, 0, 0, false, s);
  for (int i = 1; i <= steps; ++i) {
    const double a = 0.5 * kPi * i / steps;
    m.advance(radius * std::sin(a) * kFt, radius * (1 - std::cos(a)) * kFt, a, true, s);
  }
  m.advance(radius * kFt, radius * kFt, 0.5 * kPi, false, s);
  const double turn = 0.5 * kPi * (1 - s.mean_rotational_error);
  const double length = 0.5 * kPi * radius * (1 - s.mean_translational_error) - s.mean_inertial_error;
  const Vec2 expected = length / turn * Vec2(std::sin(turn), 1 - std::cos(turn));
  EXPECT_NEAR(m.region().heading, turn, 1e-9);
  EXPECT_LT((m.region().center / kFt - expected).norm(), 0.03);
  // No skitter on a curved run: the wedge holds the rotational band and the drift only.
  const double band = 2 * s.rotational_stddev * 0.5 * kPi;
  const double drift = (s.mean_drift + 2 * s.drift_stddev) * kDeg * 0.5 * kPi * radius;
  EXPECT_NEAR(m.region().cw, band + drift, 0.01 * kDeg);  // drift on the chords
}

// --- Class I (Fig. 73) ------------------------------------------------------------------------

// AS-5: concrete, k = 2, the +-1 ft box, one 40 ft run; the lamppost at (60, 15) ft seen under
// 34.55 deg +- 1 deg from the true pose (38.215, 0), heading 0.
TEST(SpatialUncertaintyMap, AS5ClassIWedgeShrinksOneSided) {
  SpatialUncertaintyMap m(paramsK(2));
  m.reset(squareRegion(Vec2::Zero(), 1 * kFt, 0.0, 0.0));
  m.turnAndRun(0.0, 40 * kFt, terrain("concrete"));
  EXPECT_NEAR((m.region().cw + m.region().ccw) / kDeg, 46.4, 1e-6);
  const double area_before = m.area();
  EXPECT_EQ(m.reduceBearing(Vec2(60, 15) * kFt, 34.55 * kDeg, 1 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kReduced);
  const PoseRegion& r = m.region();
  EXPECT_NEAR(r.cw / kDeg, 20.6, 0.2);
  EXPECT_NEAR(r.ccw / kDeg, 14.4, 0.2);
  EXPECT_NEAR((r.cw + r.ccw) / kDeg, 35.0, 0.5);
  EXPECT_NEAR(m.area() / area_before, 1.0, 0.01);
  EXPECT_NEAR(m.area() / (kFt * kFt), 49.8, 0.03 * 49.8);
  EXPECT_TRUE(m.contains(Vec2(38.215, 0) * kFt, 0.0));
  std::printf("[ AS-5 ] cw %.3f ccw %.3f deg, area %.3f -> %.3f ft^2\n", r.cw / kDeg, r.ccw / kDeg,
              area_before / (kFt * kFt), m.area() / (kFt * kFt));
}

// Fig. 73b: a well-known heading trims a wide polygon; the wedge stays.
TEST(SpatialUncertaintyMap, ClassIHeadingTrimsPolygon) {
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 5 * kFt, 0.0, 2 * kDeg));
  const Vec2 landmark = Vec2(50, 0) * kFt;
  const Pose truth{Vec2(1, 1.5) * kFt, 1 * kDeg};
  const double beta = bearingFrom(truth, landmark, Vec2::Zero());
  EXPECT_EQ(m.reduceBearing(landmark, beta, 1 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kReduced);
  EXPECT_NEAR(m.region().cw + m.region().ccw, 4 * kDeg, 1e-9);
  EXPECT_LT(m.area(), 0.8 * 100 * kFt * kFt);
  EXPECT_TRUE(m.contains(truth.p, truth.h));
}

// Fig. 73d / Fig. 80d: both shrink, one-sided (one side of the polygon, the clockwise side of
// the wedge).
TEST(SpatialUncertaintyMap, ClassIBothShrink) {
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 5 * kFt, 0.0, 5 * kDeg));
  const Vec2 landmark = Vec2(50, 0) * kFt;
  const Pose truth{Vec2(0, 3) * kFt, 4 * kDeg};
  const double beta = bearingFrom(truth, landmark, Vec2::Zero());
  EXPECT_EQ(m.reduceBearing(landmark, beta, 1 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kReduced);
  EXPECT_LT(m.region().cw, 5 * kDeg - 1e-3);            // clockwise side cut
  EXPECT_NEAR(m.region().heading + m.region().ccw, 5 * kDeg, 1e-9);  // counter-clockwise kept
  EXPECT_LT(m.area(), 0.9 * 100 * kFt * kFt);
  EXPECT_NEAR(convex::support(m.region().polygon, Vec2::UnitY()), 5 * kFt, 1e-9);  // left side kept
  EXPECT_GT(-convex::support(m.region().polygon, -Vec2::UnitY()), 0.5 * kFt);    // right side cut
  EXPECT_TRUE(m.contains(truth.p, truth.h));
}

// Every pose of the prior consistent with the measurement survives, with the camera ahead of
// (and beside) the centre.
TEST(SpatialUncertaintyMap, ClassIKeepsEveryConsistentPoseWithSensorOffset) {
  std::mt19937 rng(42);
  for (const Vec2& offset : {Vec2(0.37, 0.0), Vec2(0.37, 0.25)}) {
    for (int trial = 0; trial < 20; ++trial) {
      SpatialUncertaintyMap m;
      m.reset(squareRegion(Vec2::Zero(), 3 * kFt, 0.0, 0.0));
      m.turnAndRun(20 * kDeg, 12 * kFt, terrain("grass"));
      const PoseRegion prior = m.region();
      const std::vector<Pose> poses = samplePrior(prior, 4000, rng);
      const Vec2 ahead(6.0, trial % 2 ? 4.0 : -4.0);  // m, robot frame
      const Vec2 landmark = prior.center + rotate(ahead, prior.heading);
      const double tol = 1.0 * kDeg;
      const double beta = bearingFrom(poses[trial], landmark, offset) + 0.5 * tol;
      ASSERT_NE(m.reduceBearing(landmark, beta, tol, offset),
                SpatialUncertaintyMap::Outcome::kContradiction);
      int consistent = 0;
      for (const Pose& q : poses) {
        const double miss = std::remainder(bearingFrom(q, landmark, offset) - beta, 2 * kPi);
        if (std::abs(miss) > tol) continue;
        ++consistent;
        EXPECT_TRUE(m.contains(q.p, q.h));
      }
      EXPECT_GT(consistent, 10);
      EXPECT_LT(m.area(), convex::area(prior.polygon));
    }
  }
}

// --- Class II (Fig. 74) -----------------------------------------------------------------------

// AS-6: the AS-5 scene with a point landmark of known height: the polygon also shrinks along the
// range, to at most twice the range band; a landmark height datum 10 ft off (the EE building's
// foundation, L3888) puts it farther than the polygon allows: a contradiction, map unchanged.
TEST(SpatialUncertaintyMap, AS6ClassIIRangeBand) {
  SpatialUncertaintyMap m(paramsK(2));
  m.reset(squareRegion(Vec2::Zero(), 1 * kFt, 0.0, 0.0));
  m.turnAndRun(0.0, 40 * kFt, terrain("concrete"));
  const SpatialUncertaintyMap grown = m;
  const Vec2 landmark = Vec2(60, 15) * kFt;
  const Pose truth{Vec2(38.215, 0) * kFt, 0.0};
  const double range = (landmark - truth.p).norm();
  const double band = 1.0 * kFt;
  const Vec2 along = (landmark - truth.p).normalized();
  EXPECT_EQ(m.reduceRangeBearing(landmark, bearingFrom(truth, landmark, Vec2::Zero()), 1 * kDeg,
                                 range - band, range + band, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kReduced);
  EXPECT_TRUE(m.contains(truth.p, truth.h));
  EXPECT_LE(extent(m.region().polygon, along), 2.0 * (2 * band));
  EXPECT_LT(extent(m.region().polygon, along), extent(grown.region().polygon, along));
  EXPECT_LT(m.area(), 0.5 * grown.area());
  std::printf("[ AS-6 ] area %.2f -> %.2f ft^2, extent along the range %.2f -> %.2f ft (band %.1f)\n",
              grown.area() / (kFt * kFt), m.area() / (kFt * kFt),
              extent(grown.region().polygon, along) / kFt, extent(m.region().polygon, along) / kFt,
              2 * band / kFt);

  // Depth from the corner's elevation: camera 3.9 ft up (G16), corner 20 ft above the path, but
  // the drawings put it 10 ft higher. The same image row then means a farther landmark.
  const double cam = 3.9, rise = 20.0 - cam, tan_elev = rise / (range / kFt);
  const double wrong = (rise + 10.0) / tan_elev * kFt;
  EXPECT_GT(wrong, range);
  SpatialUncertaintyMap bad = grown;
  EXPECT_EQ(bad.reduceRangeBearing(landmark, bearingFrom(truth, landmark, Vec2::Zero()), 1 * kDeg,
                                   wrong - band, wrong + band, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kContradiction);
  EXPECT_EQ(bad.region().polygon, grown.region().polygon);
  EXPECT_EQ(bad.region().cw, grown.region().cw);
  EXPECT_EQ(bad.region().center, grown.region().center);
}

TEST(SpatialUncertaintyMap, ClassIIKeepsEveryConsistentPoseWithSensorOffset) {
  std::mt19937 rng(5);
  const Vec2 offset(0.37, 0.1);
  for (int trial = 0; trial < 20; ++trial) {
    SpatialUncertaintyMap m;
    m.reset(squareRegion(Vec2::Zero(), 2 * kFt, 0.0, 3 * kDeg));
    m.turnAndRun(-30 * kDeg, 15 * kFt, terrain("tile"));
    const PoseRegion prior = m.region();
    const std::vector<Pose> poses = samplePrior(prior, 4000, rng);
    const Vec2 landmark = prior.center + rotate(Vec2(5.0, -2.0 + 0.2 * trial), prior.heading);
    const Pose& t = poses[trial];
    const double tol = 1.5 * kDeg, band = 0.3;
    const double beta = bearingFrom(t, landmark, offset) - 0.3 * tol;
    const double range = (landmark - t.p - rotate(offset, t.h)).norm() + 0.4 * band;
    ASSERT_NE(m.reduceRangeBearing(landmark, beta, tol, range - band, range + band, offset),
              SpatialUncertaintyMap::Outcome::kContradiction);
    int consistent = 0;
    for (const Pose& q : poses) {
      const double rq = (landmark - q.p - rotate(offset, q.h)).norm();
      if (std::abs(std::remainder(bearingFrom(q, landmark, offset) - beta, 2 * kPi)) > tol ||
          std::abs(rq - range) > band)
        continue;
      ++consistent;
      EXPECT_TRUE(m.contains(q.p, q.h));
    }
    EXPECT_GT(consistent, 5);
  }
}

// --- Class III (Fig. 75) ----------------------------------------------------------------------

// AS-7 (Fig. 68): 100 ft along a path whose edge is seen every 5 ft: the cross-path width stays
// at the edge measurement's error while the along-path length keeps growing; the wedge stays
// within the line-angle error.
TEST(SpatialUncertaintyMap, AS7ClassIIICorridor) {
  const TerrainErrorStats s = terrain("concrete");
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 1 * kFt, 0.0, 0.0));
  ErrorSampler sampler(s, 2024);
  const Vec2 a = Vec2(-10, -5) * kFt, b = Vec2(200, -5) * kFt, offset(0.37, 0.0);
  const double dist_tol = 0.5 * kFt, angle_tol = 2 * kDeg;
  TruePose truth;
  double along = 0.0;
  for (int i = 0; i < 20; ++i) {
    m.turnAndRun(0.0, 5 * kFt, s);
    sampler.run(truth, 5.0);
    const double h = truth.h * kDeg;
    const Vec2 sensor = truth.p * kFt + rotate(offset, h);
    const double d = sensor.y() - a.y() + sampler.uniform(-0.9, 0.9) * dist_tol;
    const double rel = -h + sampler.uniform(-0.9, 0.9) * angle_tol;
    ASSERT_NE(m.reduceLine(a, b, d, dist_tol, rel, angle_tol, offset),
              SpatialUncertaintyMap::Outcome::kContradiction);
    ASSERT_TRUE(containsTruth(m, truth)) << "fix " << i;
    EXPECT_LE(extent(m.region().polygon, Vec2::UnitY()), 2 * dist_tol + 0.05);
    EXPECT_LE(m.region().cw + m.region().ccw, 2 * angle_tol + 1e-12);
    const double now = extent(m.region().polygon, Vec2::UnitX());
    if (i > 0) {
      EXPECT_GT(now, along);
    }
    along = now;
  }
  EXPECT_GT(along, 3 * extent(m.region().polygon, Vec2::UnitY()));
  std::printf("[ AS-7 ] after 100 ft: along %.2f ft, across %.2f ft, wedge %.2f deg\n", along / kFt,
              extent(m.region().polygon, Vec2::UnitY()) / kFt,
              (m.region().cw + m.region().ccw) / kDeg);
}

TEST(SpatialUncertaintyMap, ClassIIIKeepsEveryConsistentPoseWithSensorOffset) {
  std::mt19937 rng(11);
  const Vec2 offset(0.37, -0.15);
  for (int trial = 0; trial < 20; ++trial) {
    SpatialUncertaintyMap m;
    m.reset(squareRegion(Vec2::Zero(), 2 * kFt, 0.0, 0.0));
    m.turnAndRun(10 * kDeg, 20 * kFt, terrain("gravel"));
    const PoseRegion prior = m.region();
    const std::vector<Pose> poses = samplePrior(prior, 4000, rng);
    const Vec2 a = prior.center + Vec2(-10.0, -2.0 - 0.1 * trial), b = a + unit(0.3 - 0.03 * trial);
    const Vec2 dir = (b - a).normalized(), n(-dir.y(), dir.x());
    const Pose& t = poses[trial];
    const double dist_tol = 0.15, angle_tol = 1.5 * kDeg;
    const double d = n.dot(t.p + rotate(offset, t.h) - a) + 0.5 * dist_tol;
    const double rel = std::atan2(dir.y(), dir.x()) - t.h - 0.5 * angle_tol;
    ASSERT_NE(m.reduceLine(a, b, d, dist_tol, rel, angle_tol, offset),
              SpatialUncertaintyMap::Outcome::kContradiction);
    int consistent = 0;
    for (const Pose& q : poses) {
      const double dq = n.dot(q.p + rotate(offset, q.h) - a);
      const double aq = std::remainder(std::atan2(dir.y(), dir.x()) - q.h - rel, kPi);
      if (std::abs(dq - d) > dist_tol || std::abs(aq) > angle_tol) continue;
      ++consistent;
      EXPECT_TRUE(m.contains(q.p, q.h));
    }
    EXPECT_GT(consistent, 5);
    EXPECT_LT(m.area(), convex::area(prior.polygon));
  }
}

// The 180 degree ambiguity of a line's direction is resolved by the wedge (Fig. 75c).
TEST(SpatialUncertaintyMap, ClassIIIResolvesDirectionByWedge) {
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 1.0, 170 * kDeg, 15 * kDeg));
  // A line along +x seen at 0 deg relative: heading 0, or 180 deg: the wedge admits only 180.
  EXPECT_EQ(m.reduceLine(Vec2(-5, -2), Vec2(5, -2), 2.0, 0.5, 0.0, 3 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kReduced);
  EXPECT_NEAR(std::remainder(m.region().heading - m.region().cw - 177 * kDeg, 2 * kPi), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(m.region().heading + m.region().ccw - 183 * kDeg, 2 * kPi), 0.0, 1e-9);
}

// --- Contradictions and queries ---------------------------------------------------------------

TEST(SpatialUncertaintyMap, ContradictionsLeaveTheMapUnchanged) {
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 1.0, 0.0, 5 * kDeg));
  const PoseRegion before = m.region();
  // A landmark straight ahead reported 90 degrees to the left.
  EXPECT_EQ(m.reduceBearing(Vec2(20, 0), 90 * kDeg, 1 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kContradiction);
  // A line 10 m to the right of a 2 m box.
  EXPECT_EQ(m.reduceLine(Vec2(0, -10), Vec2(1, -10), 0.5, 0.2, 0.0, 5 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kContradiction);
  // A line direction no heading of the wedge allows.
  EXPECT_EQ(m.reduceLine(Vec2(0, -1), Vec2(1, -1), 1.0, 0.5, 60 * kDeg, 2 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kContradiction);
  EXPECT_EQ(m.region().polygon, before.polygon);
  EXPECT_EQ(m.region().center, before.center);
  EXPECT_EQ(m.region().heading, before.heading);
  EXPECT_EQ(m.region().cw, before.cw);
  EXPECT_EQ(m.region().ccw, before.ccw);
  // A consistent measurement that cuts nothing.
  EXPECT_EQ(m.reduceBearing(Vec2(20, 0), 0.0, 30 * kDeg, Vec2::Zero()),
            SpatialUncertaintyMap::Outcome::kUnchanged);
}

// G25: a landmark's SI may activate once some part of the map is in range and some heading of
// the wedge is in the viewpoint arc.
TEST(SpatialUncertaintyMap, ActivationRange) {
  SpatialUncertaintyMap m;
  m.reset(squareRegion(Vec2::Zero(), 1.0, 0.0, 10 * kDeg));
  EXPECT_TRUE(m.mayActivate(Vec2(10, 0), 5.0, 9.5, -30 * kDeg, 30 * kDeg));
  EXPECT_FALSE(m.mayActivate(Vec2(10, 0), 5.0, 8.5, -30 * kDeg, 30 * kDeg));   // too far
  EXPECT_FALSE(m.mayActivate(Vec2(10, 0), 12.0, 20.0, -30 * kDeg, 30 * kDeg)); // too near
  EXPECT_FALSE(m.mayActivate(Vec2(10, 0), 5.0, 9.5, 20 * kDeg, 60 * kDeg));    // wrong viewpoint
  EXPECT_TRUE(m.mayActivate(Vec2(10, 0), 5.0, 9.5, 350 * kDeg, 5 * kDeg));     // arc through 0
}
