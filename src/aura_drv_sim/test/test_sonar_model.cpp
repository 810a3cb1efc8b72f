// The Polaroid sonar model against plain geometry: a wall at a known range and incidence.
#include "aura_drv_sim/polaroid_sonar.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace aura::drv;

namespace {
constexpr double kFt = 0.3048;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// An infinite wall through `point` with unit normal `n`, any height.
class Wall : public RayCaster {
 public:
  Wall(Eigen::Vector2d point, Eigen::Vector2d n) : p_(point), n_(n.normalized()) {}
  RayHit cast(const Eigen::Vector3d& o, const Eigen::Vector2d& d, double max_range) const override {
    RayHit h;
    const double denom = d.dot(n_);
    if (std::fabs(denom) < 1e-12) return h;
    const double t = (p_ - o.head<2>()).dot(n_) / denom;
    if (t < 0 || t > max_range) return h;
    h.hit = true;
    h.range = t;
    h.normal = n_;
    h.object = "wall";
    return h;
  }

 private:
  Eigen::Vector2d p_, n_;
};

class Nothing : public RayCaster {
 public:
  RayHit cast(const Eigen::Vector3d&, const Eigen::Vector2d&, double) const override { return RayHit(); }
};

PolaroidConfig noiseless() {
  PolaroidConfig c;
  c.noise_stddev = 0.0;
  return c;
}
}  // namespace

TEST(PolaroidSonar, WallStraightAhead) {
  PolaroidSonar s(noiseless());
  const SonarReading r = s.measure(Wall({10 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 0.0);
  EXPECT_TRUE(r.echo);
  EXPECT_NEAR(r.range, 10 * kFt, 1e-9);
  EXPECT_EQ(r.object, "wall");
}

TEST(PolaroidSonar, NearestRayOfTheConeWinsAtAnAngle) {
  PolaroidSonar s(noiseless());
  // Wall 10 ft away, sensor turned 20 deg from its normal: the cone edge (20 - 15 = 5 deg off the
  // normal) is the shortest path, 10 / cos(5 deg).
  const SonarReading r = s.measure(Wall({10 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 20 * kDeg);
  ASSERT_TRUE(r.echo);
  EXPECT_NEAR(r.range, s.quantize(10 * kFt / std::cos(5 * kDeg)), 1e-9);
}

TEST(PolaroidSonar, QuantizedToATenthOfAFoot) {
  PolaroidSonar s(noiseless());
  const SonarReading r = s.measure(Wall({7.34 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 0.0);
  EXPECT_NEAR(r.range, 7.3 * kFt, 1e-9);
  const double steps = r.range / (0.1 * kFt);
  EXPECT_NEAR(steps, std::round(steps), 1e-9);
}

TEST(PolaroidSonar, MinimumAndMaximum) {
  PolaroidSonar s(noiseless());
  // Closer than 0.9 ft reads 0.9 ft: imminent collision (L3551).
  EXPECT_NEAR(s.measure(Wall({0.3 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 0.0).range, 0.9 * kFt, 1e-9);
  // Nothing within 25.5 ft: no echo, reported as the maximum (L2826).
  const SonarReading far = s.measure(Wall({40 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 0.0);
  EXPECT_FALSE(far.echo);
  EXPECT_NEAR(far.range, 25.5 * kFt, 1e-9);
  EXPECT_FALSE(s.measure(Nothing(), Eigen::Vector3d::Zero(), 0.0).echo);
}

TEST(PolaroidSonar, SpecularLossBeyondTheCriticalAngle) {
  PolaroidConfig c = noiseless();
  c.max_incidence = 60 * kDeg;
  PolaroidSonar s(c);
  // Sensor axis 80 deg from the wall normal: even the nearest cone ray meets it at 65 deg.
  EXPECT_FALSE(s.measure(Wall({3 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 80 * kDeg).echo);
  // At 70 deg the cone edge comes in at 55 deg and returns.
  EXPECT_TRUE(s.measure(Wall({3 * kFt, 0}, {-1, 0}), Eigen::Vector3d::Zero(), 70 * kDeg).echo);
}

TEST(PolaroidSonar, PingDurationIsTheRoundTripAtMaximumRange) {
  PolaroidSonar s(noiseless());
  EXPECT_NEAR(s.pingDuration(), 2 * 25.5 * kFt / 343.0, 1e-12);
  // Three banks of eight (L2892) make one ring scan.
  EXPECT_NEAR(3 * s.pingDuration(), 0.1360, 1e-3);
}

TEST(PolaroidSonar, ParametersFromTheUrdfAndBadOnesRefused) {
  PolaroidSonar s;
  s.initialize("sonar_05", {{"bank", "2"}, {"field_of_view_deg", "20"}, {"max_range_ft", "20"}}, 1);
  EXPECT_EQ(s.bank(), 2);
  EXPECT_NEAR(s.fieldOfView(), 20 * kDeg, 1e-12);
  EXPECT_NEAR(s.maxRange(), 20 * kFt, 1e-12);
  PolaroidSonar bad;
  EXPECT_THROW(bad.initialize("sonar_06", {{"rays", "many"}}, 1), std::invalid_argument);
  EXPECT_THROW(bad.initialize("sonar_06", {{"max_range_ft", "0.5"}}, 1), std::invalid_argument);
}

TEST(PolaroidSonar, SeededNoiseIsRepeatableAndHasTheStatedSpread) {
  PolaroidConfig c;
  c.noise_stddev = 0.2 * kFt;
  PolaroidSonar a(c, 42), b(c, 42);
  const Wall w({12 * kFt, 0}, {-1, 0});
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double ra = a.measure(w, Eigen::Vector3d::Zero(), 0.0).range;
    EXPECT_EQ(ra, b.measure(w, Eigen::Vector3d::Zero(), 0.0).range);
    sum += ra;
    sum2 += ra * ra;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 12 * kFt, 0.01 * kFt);
  // Quantization adds resolution^2 / 12 of variance.
  EXPECT_NEAR(sd, std::sqrt(std::pow(0.2 * kFt, 2) + std::pow(0.1 * kFt, 2) / 12), 0.01 * kFt);
}
