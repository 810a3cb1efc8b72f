// The pose filter: a robot driven with Table 3's errors (a drift and a loss drawn per move, as
// the simulator draws them) and fixed now and then by bearings, ranges and ground lines; the
// estimate must follow the truth, learn the move's drift, and refuse an outlier.
#include "aura_perception/pose_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace aura::uncertainty;
using Eigen::Vector2d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = 0.3048, kDeg = kPi / 180.0;

struct Truth {
  double x = 0, y = 0, h = 0;
};

// One move's errors, drawn like the simulator's (OdometryErrorModel).
struct MoveErrors {
  double loss, drift;
};

MoveErrors draw(std::mt19937& rng, const aura::ltm::TerrainErrorStats& s) {
  std::normal_distribution<double> loss(s.mean_translational_error, s.translational_stddev);
  std::normal_distribution<double> drift(s.mean_drift, s.drift_stddev);
  const double sign = std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0;
  return {loss(rng), sign * std::max(0.0, drift(rng)) * kDeg / kFoot};
}

// The sensor (0.37 m ahead) sees L: the true bearing relative to the heading.
double bearing(const Truth& t, const Vector2d& L, const Vector2d& o) {
  const Vector2d c(t.x + std::cos(t.h) * o.x() - std::sin(t.h) * o.y(), t.y + std::sin(t.h) * o.x() + std::cos(t.h) * o.y());
  return std::remainder(std::atan2(L.y() - c.y(), L.x() - c.x()) - t.h, 2 * kPi);
}

}  // namespace

TEST(PoseFilter, FollowsTheTruthAndLearnsTheDrift) {
  const auto s = *aura::ltm::table3Stats("concrete");
  std::mt19937 rng(7);
  const Vector2d o(0.37, 0.0);
  // Lampposts every 5 m, 3 m either side of the way.
  std::vector<Vector2d> posts;
  for (int i = 1; i <= 14; ++i) posts.emplace_back(5.0 * i, i % 2 ? 3.0 : -3.0);
  double worst = 0.0, worst_heading = 0.0, odometry_heading = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    PoseFilter f;
    f.reset(0, 0, 0, 0.1, 0.01, s);
    Truth t;
    const MoveErrors e = draw(rng, s);
    double enc_h = 0.0;
    // 60 m along the x axis at 5 cm steps, steering on the estimate; a bearing to the nearest
    // post ahead every metre.
    for (int i = 1; i <= 1200; ++i) {
      const double d = 0.05;
      const double turn = std::clamp(-0.5 * f.y() * d - 0.2 * f.heading(), -0.05, 0.05);
      enc_h += turn;
      t.h += turn * (1 - s.mean_rotational_error) + e.drift * d;
      t.x += d * (1 - e.loss) * std::cos(t.h);
      t.y += d * (1 - e.loss) * std::sin(t.h);
      f.predict(d, turn, false, s);
      if (i % 20 == 0) {
        for (const Vector2d& L : posts) {
          const double b = bearing(t, L, o);
          const double r = (L - Vector2d(t.x, t.y)).norm();
          if (std::fabs(b) < 0.4 && r > 3 && r < 20) {
            EXPECT_TRUE(f.updateBearing(L, o, b + std::normal_distribution<double>(0, 0.002)(rng), 0.01));
            break;
          }
        }
      }
      if (i > 400) {
        worst = std::max(worst, std::hypot(f.x() - t.x, f.y() - t.y));
        worst_heading = std::max(worst_heading, std::fabs(std::remainder(f.heading() - t.h, 2 * kPi)));
      }
    }
    odometry_heading = std::max(odometry_heading, std::fabs(std::remainder(enc_h - t.h, 2 * kPi)));
    // The drift was learnt: within a quarter of its size.
    EXPECT_NEAR(f.mean()(3), e.drift, 0.25 * std::fabs(e.drift) + 1e-3) << "trial " << trial;
  }
  EXPECT_LT(worst, 0.5) << "position error after the first 20 m";
  EXPECT_LT(worst_heading, 2.0 * kDeg);
  EXPECT_GT(odometry_heading, 10.0 * kDeg) << "the encoders alone drift far (the test would be empty otherwise)";
}

TEST(PoseFilter, RangesAndLinesFixPosition) {
  const auto s = *aura::ltm::table3Stats("tile");
  PoseFilter f;
  f.reset(0.5, -0.4, 0.05, 1.0, 0.1, s);  // the truth is (0, 0) heading 0
  const Vector2d o(0.37, 0.0);
  // A corner at (8, 3): bearing and range from the sensor at (0.37, 0).
  const Vector2d L(8, 3);
  const double r = (L - o).norm();
  EXPECT_TRUE(f.updateBearing(L, o, std::atan2(3, 8 - 0.37), 0.01));
  EXPECT_TRUE(f.updateRange(L, o, r - 0.05, r + 0.05));
  // A wall's base along y = -2 (from x = -5 to 20): the sensor is 2 m left of it, parallel.
  EXPECT_TRUE(f.updateLine(Vector2d(-5, -2), Vector2d(20, -2), o, 2.0, 0.03, 0.0, 0.01));
  EXPECT_NEAR(f.x(), 0.0, 0.1);
  EXPECT_NEAR(f.y(), 0.0, 0.05);
  EXPECT_NEAR(f.heading(), 0.0, 0.01);
}

TEST(PoseFilter, RefusesAnOutlierAndStaysPut) {
  const auto s = *aura::ltm::table3Stats("concrete");
  PoseFilter f;
  f.reset(0, 0, 0, 0.05, 0.01, s);
  const auto before = f.mean();
  // A post 10 m ahead reported 30 degrees off: beyond any gate.
  EXPECT_FALSE(f.updateBearing(Vector2d(10, 0), Vector2d(0.37, 0), 30 * kDeg, 0.02));
  EXPECT_EQ((f.mean() - before).norm(), 0.0);
  // The same post where it should be is taken.
  EXPECT_TRUE(f.updateBearing(Vector2d(10, 0), Vector2d(0.37, 0), 0.001, 0.02));
}

TEST(PoseFilter, SkitterAndTurnLossAreMeansOfATurnInPlace) {
  const auto s = *aura::ltm::table3Stats("concrete");
  PoseFilter f;
  f.reset(0, 0, 0, 0.01, 0.001, s);
  f.predict(0.0, kPi / 2, true, s);
  // A 90 deg counter-clockwise turn comes up 1.7% short (L3141) and skitters left (L3145).
  EXPECT_NEAR(f.heading(), kPi / 2 * (1 - s.mean_rotational_error), 1e-9);
  EXPECT_NEAR(f.y(), s.skitter * kFoot * 90.0, 1e-6);
  EXPECT_GT(f.covariance()(2, 2), 0.001 * 0.001);
}
