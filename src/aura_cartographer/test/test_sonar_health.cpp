// A stuck transducer is silenced once the robot's heading has swept 90 degrees under one reading,
// and trusted again when its reading changes; real surfaces, which change as the ring turns, and
// no-echo readings never are. The world's sensor_faults are read and refused with the rule.
#include <aura_cartographer/map_file.h>
#include <aura_cartographer/sonar_health.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kRing = 24;

// A scan at `heading` (rad) reading `ranges`.
aura_msgs::SonarScan::ConstPtr scan(double heading, const std::vector<float>& ranges) {
  auto s = boost::make_shared<aura_msgs::SonarScan>();
  s->ranges = ranges;
  for (size_t i = 0; i < ranges.size(); ++i) s->angles.push_back(static_cast<float>(i * 15.0 * kDeg));
  s->max_range = 7.7724f;
  s->pose.pose.orientation.z = std::sin(0.5 * heading);
  s->pose.pose.orientation.w = std::cos(0.5 * heading);
  return s;
}

// Transducer 3 stuck at 0.27 m; the others see a wall 2 m to the robot's east, so their readings
// change as the robot turns (range along transducer i's beam, i * 15 deg from the heading).
std::vector<float> ring(double heading, float stuck = 0.2743f) {
  std::vector<float> r(kRing, 7.7724f);
  for (int i = 0; i < kRing; ++i) {
    const double c = std::cos(heading + i * 15.0 * kDeg);
    if (c > 0.3) r[i] = static_cast<float>(2.0 / c);
  }
  r[3] = stuck;
  return r;
}

TEST(SonarHealth, AStuckTransducerIsSilencedAfterTheRobotTurns90Degrees) {
  aura::SonarHealth h;
  std::vector<int> found;
  double heading = 0.0;
  for (; heading < 88.0 * kDeg; heading += 2.0 * kDeg) {
    const auto out = h.check(scan(heading, ring(heading)), &found);
    EXPECT_FLOAT_EQ(out->ranges[3], 0.2743f) << "trusted until the turn is 90 degrees";
  }
  EXPECT_TRUE(found.empty());
  const auto out = h.check(scan(92.0 * kDeg, ring(92.0 * kDeg)), &found);
  EXPECT_EQ(found, std::vector<int>{3});
  EXPECT_FLOAT_EQ(out->ranges[3], 7.7724f) << "silenced: no echo";
  EXPECT_EQ(h.stuck(), std::vector<int>{3});
  // The rest of the ring passes as it was.
  const auto in = ring(92.0 * kDeg);
  for (int i = 0; i < kRing; ++i) {
    if (i != 3) {
      EXPECT_FLOAT_EQ(out->ranges[i], in[i]) << i;
    }
  }
  // Its reading changes: trusted again.
  const auto back = h.check(scan(94.0 * kDeg, ring(94.0 * kDeg, 1.5f)));
  EXPECT_FLOAT_EQ(back->ranges[3], 1.5f);
  EXPECT_TRUE(h.stuck().empty());
  EXPECT_EQ(h.found(), 1u);
}

TEST(SonarHealth, AStraightRunAlongAWallAndOpenSpaceAreNeverStuck) {
  aura::SonarHealth h;
  // The side transducer reads a parallel wall at 1 m for a long straight run: the heading does
  // not change, so nothing says it is stuck.
  for (int k = 0; k < 500; ++k) {
    std::vector<float> r(kRing, 7.7724f);
    r[6] = 1.0f;
    const auto s = scan(0.3, r);
    EXPECT_EQ(h.check(s), s);
  }
  // No echo while the robot spins: open space, never stuck.
  for (double a = 0; a < 4 * M_PI; a += 5 * kDeg) {
    const auto s = scan(a, std::vector<float>(kRing, 7.7724f));
    EXPECT_EQ(h.check(s), s);
  }
  EXPECT_EQ(h.found(), 0u);
}

TEST(SonarHealth, ReadingsThatChangeAsTheRingTurnsAreTrusted) {
  aura::SonarHealth h;
  for (double a = 0; a < 2 * M_PI; a += 2 * kDeg) {
    auto r = ring(a, 0.0f);
    r[3] = ring(a)[4];  // transducer 3 sees the wall too
    const auto s = scan(a, r);
    h.check(s);
  }
  EXPECT_EQ(h.found(), 0u);
}

TEST(SonarHealth, AFlatWallSweptByTheConeIsNotStuck) {
  // Turning in place before a wall: transducer 0 reads the wall's nearest point within its 30
  // degree cone, quantized to 0.1 ft, which stays the same while the wall's normal is inside it.
  for (double n : {0.8, 1.2, 3.0, 7.0}) {
    aura::SonarHealth h;
    for (double a = -80 * kDeg; a <= 80 * kDeg; a += 1 * kDeg) {
      std::vector<float> r(kRing, 7.7724f);
      const double off = std::max(0.0, std::fabs(a) - 15 * kDeg);
      const double q = 0.03048;
      r[0] = static_cast<float>(std::min(7.7724, q * std::round((n / std::cos(off) - 0.4572) / q)));
      h.check(scan(a, r));
    }
    EXPECT_EQ(h.found(), 0u) << n;
  }
}

TEST(SonarHealth, OrbitingAPostAtOneRangeIsNotStuck) {
  // The robot circles a post at (0, 0) at 1.5 m, its left side (transducer 6, 90 degrees) toward
  // it: one range for the whole circle, but the echo stays on the post.
  aura::SonarHealth h;
  for (double a = 0; a < 2 * M_PI; a += 2 * kDeg) {
    auto s = boost::make_shared<aura_msgs::SonarScan>();
    s->ranges.assign(kRing, 7.7724f);
    for (int i = 0; i < kRing; ++i) s->angles.push_back(static_cast<float>(i * 15.0 * kDeg));
    s->ranges[6] = static_cast<float>(1.5 - 0.4572);
    s->max_range = 7.7724f;
    s->pose.pose.position.x = 1.5 * std::cos(a - M_PI / 2);
    s->pose.pose.position.y = 1.5 * std::sin(a - M_PI / 2);
    s->pose.pose.orientation.z = std::sin(0.5 * a);
    s->pose.pose.orientation.w = std::cos(0.5 * a);
    EXPECT_EQ(h.check(s), s) << a;
  }
  EXPECT_EQ(h.found(), 0u);
}

aura::ltm::WorldFile world(const std::string& faults) {
  const std::string map = std::string(AURA_ROOT) + "/src/aura_pilot/test/data/pilot_yard.yaml";
  return aura::ltm::parseWorld("map: " + map + "\nrobot_start: {x: 6, y: 25}\nsensor_faults:\n" + faults, "w.yaml");
}

TEST(SensorFaults, AreReadInTheFilesUnits) {
  const auto w = world("  - {sonar: 3, fault: stuck, range: 0.9, from: 10, to: 300}\n  - {sonar: 12, fault: max}\n"
                       "  - {bank: 1, fault: dead}\n  - {camera: camera, fault: frozen, from: 100, to: 160}\n");
  ASSERT_EQ(w.sensor_faults.size(), 4u);
  using K = aura::ltm::SensorFault::Kind;
  EXPECT_EQ(w.sensor_faults[0].kind, K::kSonarStuck);
  EXPECT_EQ(w.sensor_faults[0].index, 3);
  EXPECT_NEAR(w.sensor_faults[0].range, 0.9 * 0.3048, 1e-9) << "the map is in feet";
  EXPECT_TRUE(w.sensor_faults[0].activeAt(10.0));
  EXPECT_FALSE(w.sensor_faults[0].activeAt(300.0));
  EXPECT_EQ(w.sensor_faults[1].kind, K::kSonarMax);
  EXPECT_TRUE(w.sensor_faults[1].activeAt(1e6));
  EXPECT_EQ(w.sensor_faults[2].kind, K::kBankDead);
  EXPECT_EQ(w.sensor_faults[3].camera, "camera");
}

TEST(SensorFaults, ALossyLinkIsReadInSecondsAndAsAFraction) {
  const auto w = world("  - {link: commands, fault: lossy, drop: 0.2, delay: 0.5, from: 30}\n");
  ASSERT_EQ(w.sensor_faults.size(), 1u);
  EXPECT_EQ(w.sensor_faults[0].kind, aura::ltm::SensorFault::Kind::kLinkLossy);
  EXPECT_DOUBLE_EQ(w.sensor_faults[0].drop, 0.2);
  EXPECT_DOUBLE_EQ(w.sensor_faults[0].delay, 0.5) << "seconds, whatever the map's units";
  EXPECT_FALSE(w.sensor_faults[0].activeAt(29.9));
}

TEST(SensorFaults, BadEntriesAreRefusedWithTheRule) {
  const std::pair<const char*, const char*> cases[] = {
      {"  - {sonar: 3, fault: stuck}\n", "needs the range it reads"},
      {"  - {sonar: 3, fault: broken}\n", "a sonar's fault is stuck or max, not 'broken'"},
      {"  - {sonar: 2.5, fault: max}\n", "must be a whole number"},
      {"  - {sonar: 1, bank: 1, fault: dead}\n", "names exactly one of sonar, bank, camera and link"},
      {"  - {link: sonar, fault: lossy, drop: 0.2}\n", "the drive's one link is commands"},
      {"  - {link: commands, fault: lossy}\n", "drops a fraction of the setpoints (drop) or delays them"},
      {"  - {link: commands, fault: lossy, drop: 1.0}\n", "below 1"},
      {"  - {link: commands, fault: lossy, delay: -0.5}\n", "sensor_faults[0].delay"},
      {"  - {link: commands, fault: dead}\n", "a link's fault is lossy"},
      {"  - {sonar: 2, fault: max, delay: 0.5}\n", "only a lossy link has a delay"},
      {"  - {bank: 1, fault: stuck}\n", "a bank's fault is dead"},
      {"  - {camera: camera, fault: frozen, from: 50, to: 20}\n", "must be later than from"},
      {"  - {bank: 0, fault: dead, range: 1}\n", "only a stuck sonar has a range"},
      {"  - {sonar: 1, fault: max, when: 3}\n", "unknown key"},
  };
  for (const auto& c : cases) {
    try {
      world(c.first);
      ADD_FAILURE() << "accepted: " << c.first;
    } catch (const aura::ltm::MapError& e) {
      std::string all;
      for (const auto& p : e.problems()) all += p + "\n";
      EXPECT_NE(all.find(c.second), std::string::npos) << all;
      EXPECT_NE(all.find("sensor_faults[0]"), std::string::npos) << all;
    }
  }
}

}  // namespace
