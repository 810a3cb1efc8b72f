// Synchro-drive kinematics and the Table 3 encoder error statistics (L3126-3151).
#include "aura_drv_sim/drive_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace aura::drv;
using aura::ltm::table3Stats;

namespace {
constexpr double kFt = 0.3048;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Pose {
  double x = 0, y = 0, th = 0;
};

// Drive the wheels with a trapezoid to `distance` (or turn to `angle`) and integrate both the
// true body (through the error model) and the encoders.
struct MoveRun {
  Pose truth;
  EncoderIntegrator enc;
};

MoveRun runMove(double distance, double angle, const std::string& terrain, std::uint32_t seed) {
  const auto stats = table3Stats(terrain);
  OdometryErrorModel err(seed);
  SynchroDrive drive;
  MoveRun r;
  const double dt = 0.002, speed = 0.35 * kFt * 3, rate = 30 * kDeg;
  double travelled = 0, turned = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double left = distance - travelled, left_a = angle - turned;
    // Brake in time: v^2 / (2a) is the stopping distance.
    const double v = left > 1e-6 ? std::min(speed, std::sqrt(2 * drive.limits().max_accel * left)) : 0.0;
    const double w = left_a > 1e-6 ? std::min(rate, std::sqrt(2 * drive.limits().max_steer_accel * left_a)) : 0.0;
    drive.command(v, w);
    drive.step(dt);
    const double vw = drive.v(), ww = drive.w();
    if (vw == 0 && ww == 0 && left <= 1e-6 && left_a <= 1e-6) break;
    travelled += vw * dt;
    turned += ww * dt;
    const BodyTwist b = err.apply(vw, ww, dt, &*stats, terrain);
    const double mid = r.truth.th + 0.5 * b.yaw_rate * dt;
    r.truth.x += (b.forward * std::cos(mid) - b.lateral * std::sin(mid)) * dt;
    r.truth.y += (b.forward * std::sin(mid) + b.lateral * std::cos(mid)) * dt;
    r.truth.th += b.yaw_rate * dt;
    r.enc.step(vw, ww, dt);
  }
  return r;
}

void meanSd(const std::vector<double>& v, double* mean, double* sd) {
  double s = 0, s2 = 0;
  for (double x : v) s += x, s2 += x * x;
  *mean = s / v.size();
  *sd = std::sqrt(std::max(0.0, s2 / v.size() - *mean * *mean));
}
}  // namespace

TEST(SynchroDrive, AccelerationAndSpeedLimits) {
  DriveLimits l;
  l.max_speed = 0.5;
  l.max_accel = 0.25;
  SynchroDrive d(l);
  d.command(2.0, 0.0);
  EXPECT_DOUBLE_EQ(d.targetV(), 0.5);
  for (int i = 0; i < 100; ++i) d.step(0.01);  // 1 s at 0.25 m/s^2
  EXPECT_NEAR(d.v(), 0.25, 1e-9);
  for (int i = 0; i < 200; ++i) d.step(0.01);
  EXPECT_NEAR(d.v(), 0.5, 1e-9);
  d.kill();
  EXPECT_EQ(d.v(), 0.0);
  EXPECT_EQ(d.targetV(), 0.0);
}

TEST(Encoders, QuantaOfTheZ80) {
  EncoderIntegrator e;
  e.set(1.234, -0.5, 0.1234);
  const EncoderReport r = e.report();
  EXPECT_EQ(r.x_tenths_ft, static_cast<int>(std::lround(1.234 / (0.1 * kFt))));
  EXPECT_EQ(r.heading_tenths_deg, static_cast<int>(std::lround(0.1234 / (0.1 * kDeg))));
  EXPECT_NEAR(r.x, 1.234, 0.05 * kFt);
}

TEST(Encoders, StraightLineAndArc) {
  EncoderIntegrator e;
  for (int i = 0; i < 1000; ++i) e.step(1.0, 0.0, 0.001);
  EXPECT_NEAR(e.x(), 1.0, 1e-9);
  EncoderIntegrator a;
  for (int i = 0; i < 10000; ++i) a.step(M_PI / 2, M_PI / 2, 0.0001);  // quarter circle, radius 1
  EXPECT_NEAR(a.x(), 1.0, 1e-6);
  EXPECT_NEAR(a.y(), 1.0, 1e-6);
  EXPECT_NEAR(a.heading(), M_PI / 2, 1e-9);
}

TEST(OdometryError, NoErrorWhenDisabledOrUnknownTerrain) {
  OdometryErrorModel m(1);
  m.setEnabled(false);
  const auto s = table3Stats("grass");
  const BodyTwist t = m.apply(0.3, 0.1, 0.01, &*s, "grass");
  EXPECT_DOUBLE_EQ(t.forward, 0.3);
  EXPECT_DOUBLE_EQ(t.yaw_rate, 0.1);
  OdometryErrorModel u(1);
  EXPECT_DOUBLE_EQ(u.apply(0.3, 0.0, 0.01, nullptr, "carpet").forward, 0.3);
}

// Many seeded 10 ft runs per terrain: the true distance falls short of the encoders' by Table 3's
// mean translational error plus the inertial error, with its standard deviation; heading drifts
// by the drift figures. Tolerances: 5% of the mean loss, 25% of each deviation (400 runs).
class Table3 : public ::testing::TestWithParam<std::string> {};

TEST_P(Table3, TenFootRuns) {
  const std::string terrain = GetParam();
  const auto s = *table3Stats(terrain);
  std::vector<double> loss, drift;
  for (std::uint32_t seed = 1; seed <= 400; ++seed) {
    const MoveRun r = runMove(10 * kFt, 0, terrain, seed);
    const double enc = r.enc.drivePosition() / kFt, truth = std::hypot(r.truth.x, r.truth.y) / kFt;
    EXPECT_LE(truth, enc) << "never further than commanded";
    loss.push_back((enc - truth - s.mean_inertial_error) / enc);
    drift.push_back(std::fabs(r.truth.th) / kDeg / enc);
  }
  double m, sd;
  meanSd(loss, &m, &sd);
  EXPECT_NEAR(m, s.mean_translational_error, 0.05 * s.mean_translational_error) << terrain;
  EXPECT_NEAR(sd, s.translational_stddev, 0.25 * s.translational_stddev) << terrain;
  meanSd(drift, &m, &sd);
  // Drift heading change accumulates per foot; |drift| of a positive normal is the normal.
  EXPECT_NEAR(m, s.mean_drift, 0.1 * s.mean_drift) << terrain;
  EXPECT_NEAR(sd, s.drift_stddev, 0.25 * s.drift_stddev) << terrain;
}

TEST_P(Table3, NinetyDegreeTurns) {
  const std::string terrain = GetParam();
  const auto s = *table3Stats(terrain);
  std::vector<double> loss, skitter;
  for (std::uint32_t seed = 1; seed <= 400; ++seed) {
    const MoveRun r = runMove(0, 90 * kDeg, terrain, seed);
    const double enc = r.enc.steerPosition() / kDeg, truth = r.truth.th / kDeg;
    EXPECT_LE(truth, enc);
    loss.push_back((enc - truth) / enc);
    skitter.push_back(std::hypot(r.truth.x, r.truth.y) / kFt / enc);
  }
  double m, sd;
  meanSd(loss, &m, &sd);
  EXPECT_NEAR(m, s.mean_rotational_error, 0.05 * s.mean_rotational_error) << terrain;
  EXPECT_NEAR(sd, s.rotational_stddev, 0.25 * s.rotational_stddev) << terrain;
  meanSd(skitter, &m, &sd);
  EXPECT_NEAR(m, s.skitter, 0.1 * s.skitter) << terrain;
  EXPECT_NEAR(sd, s.skitter_stddev, 0.3 * s.skitter_stddev) << terrain;
}

INSTANTIATE_TEST_SUITE_P(EveryTerrain, Table3, ::testing::Values("tile", "concrete", "gravel", "grass"));
