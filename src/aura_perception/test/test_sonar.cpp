// The sonar processor (obstacle tracks with certainty, door finding) on synthetic ring scans from a
// small ray caster: 24 transducers at 15 degrees on a 1.5 ft rim, each reading the nearest of 5
// rays across its 30 degree cone, quantized to 0.1 ft, clamped to 0.9-25.5 ft (digest ch5 AS-7 model).
#include "aura_perception/sonar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace aura::perception;

namespace {

constexpr double kFt = 0.3048;
constexpr double kPi = 3.14159265358979323846;

struct Circle {
  Vec2 c;
  double r;
};
struct Segment {
  Vec2 a, b;
};
struct World {
  std::vector<Circle> circles;
  std::vector<Segment> walls;
};

double rayHit(const World& w, const Vec2& o, const Vec2& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Circle& c : w.circles) {
    const Vec2 f = o - c.c;
    const double b = f.dot(d), cc = f.squaredNorm() - c.r * c.r, disc = b * b - cc;
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0) best = std::min(best, t);
  }
  for (const Segment& s : w.walls) {
    const Vec2 e = s.b - s.a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::fabs(den) < 1e-12) continue;
    const Vec2 q = s.a - o;
    const double t = (q.x() * e.y() - q.y() * e.x()) / den, u = (q.x() * d.y() - q.y() * d.x()) / den;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

RingScan scan(const World& w, const Pose2& pose, double stamp) {
  RingScan s;
  s.stamp = stamp;
  s.pose = pose;
  const Vec2 c(pose.x, pose.y);
  for (int i = 0; i < 24; ++i) {
    const double a = i * kPi / 12;
    s.angles.push_back(a > kPi ? a - 2 * kPi : a);
    const Vec2 face = c + 1.5 * kFt * Vec2(std::cos(pose.yaw + a), std::sin(pose.yaw + a));
    double r = std::numeric_limits<double>::infinity();
    for (int k = -2; k <= 2; ++k) {
      const double b = pose.yaw + a + k * (12.5 * kPi / 180) / 2;
      r = std::min(r, rayHit(w, face, Vec2(std::cos(b), std::sin(b))));
    }
    r = std::round(r / (0.1 * kFt)) * 0.1 * kFt;
    s.ranges.push_back(std::clamp(r, s.min_range, s.max_range));
  }
  return s;
}

const Track* nearest(const ObstacleTracker& t, const Vec2& p) {
  const Track* best = nullptr;
  for (const Track& k : t.tracks())
    if (!best || (k.position - p).norm() < (best->position - p).norm()) best = &k;
  return best;
}

}  // namespace

// Fig. 51's gate: a post seen on consecutive scans passes 70% certainty on the fourth.
TEST(ObstacleTracker, CertaintyRisesWithConsistentReturns) {
  World w;
  w.circles.push_back({Vec2(2.0, 0.3), 0.2});
  ObstacleTracker tr;
  std::vector<double> c;
  for (int k = 0; k < 6; ++k) {
    tr.update(scan(w, Pose2{0, 0, 0}, 0.5 * k));
    const Track* t = nearest(tr, Vec2(2.0, 0.3));
    ASSERT_NE(t, nullptr);
    c.push_back(t->certainty);
  }
  for (size_t k = 1; k < c.size(); ++k) EXPECT_GT(c[k], c[k - 1]);
  EXPECT_LT(c[2], 0.7);
  EXPECT_GE(c[3], 0.7);
  const Track* t = nearest(tr, Vec2(2.0, 0.3));
  EXPECT_LT((t->position - Vec2(2.0, 0.3)).norm(), 0.2 + 0.15);  // on the post's near face
  EXPECT_EQ(t->observations, 6u);
  EXPECT_LT(t->velocity.norm(), 0.05);
}

// A phantom: two returns, then beams look straight through where it was; it is forgotten.
TEST(ObstacleTracker, PhantomFadesWhenBeamsSeeThrough) {
  World w;
  w.circles.push_back({Vec2(1.5, 0.0), 0.15});
  w.walls.push_back({Vec2(5, -5), Vec2(5, 5)});
  ObstacleTracker tr;
  tr.update(scan(w, Pose2{0, 0, 0}, 0.0));
  tr.update(scan(w, Pose2{0, 0, 0}, 0.5));
  const Track* t = nearest(tr, Vec2(1.5, 0));
  ASSERT_NE(t, nullptr);
  const uint32_t id = t->id;
  EXPECT_LT(t->certainty, 0.7);
  w.circles.clear();  // it was a shadow
  bool gone = false;
  for (int k = 2; k < 8 && !gone; ++k) {
    tr.update(scan(w, Pose2{0, 0, 0}, 0.5 * k));
    gone = std::none_of(tr.tracks().begin(), tr.tracks().end(), [&](const Track& x) { return x.id == id; });
  }
  EXPECT_TRUE(gone);
  EXPECT_GT(tr.stats().deleted, 0);
}

// A wall is a row of small objects, none wider than max_span, not one disk filling the hall.
TEST(ObstacleTracker, WallBecomesARowOfSmallObjects) {
  World w;
  w.walls.push_back({Vec2(-10, 1.2), Vec2(10, 1.2)});
  TrackerParams p;
  ObstacleTracker tr(p);
  const auto blobs = tr.cluster(scan(w, Pose2{0, 0, 0}, 0));
  ASSERT_GE(blobs.size(), 3u);
  for (const auto& b : blobs) {
    EXPECT_LE(b.radius, 0.5 * p.max_span + p.point_radius + 1e-9);
    // Beams facing the wall put their points on it; oblique ones fall short of it (the wide cone
    // reads the nearest surface anywhere within it, the point is placed on its axis).
    if (std::fabs(b.centre.x()) < 0.8) {
      EXPECT_NEAR(b.centre.y(), 1.2, 0.2);
    }
    EXPECT_LE(b.centre.y(), 1.2 + 0.05);
  }
}

// An object dead ahead is seen by transducers 23, 0 and 1: one object across the numbering's seam.
TEST(ObstacleTracker, ObjectAcrossTheSeamIsOne) {
  World w;
  w.circles.push_back({Vec2(1.3, 0.0), 0.25});
  ObstacleTracker tr;
  const auto blobs = tr.cluster(scan(w, Pose2{0, 0, 0}, 0));
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_GE(blobs[0].beams, 2);
  EXPECT_NEAR(blobs[0].centre.y(), 0.0, 0.1);
}

// A walker crossing in front: the track follows it and estimates its velocity.
TEST(ObstacleTracker, MovingObjectVelocity) {
  ObstacleTracker tr;
  const Vec2 v(0.0, 0.3);
  for (int k = 0; k < 20; ++k) {
    World w;
    w.circles.push_back({Vec2(2.0, -1.0) + v * (0.5 * k), 0.23});
    tr.update(scan(w, Pose2{0, 0, 0}, 0.5 * k));
  }
  const Track* t = nearest(tr, Vec2(2.0, -1.0) + v * 9.5);
  ASSERT_NE(t, nullptr);
  EXPECT_GT(t->certainty, 0.9);
  // Within half its speed: the centre moves in steps of the 15 degree beam spacing (0.5 m here).
  EXPECT_NEAR(t->velocity.y(), 0.3, 0.15);
  EXPECT_NEAR(t->velocity.x(), 0.0, 0.15);
}

// Bad readings are dropped and counted, never an obstacle.
TEST(ObstacleTracker, NonFiniteReadingsDroppedAndCounted) {
  World w;
  w.circles.push_back({Vec2(2.0, 0.0), 0.2});
  RingScan s = scan(w, Pose2{0, 0, 0}, 0);
  s.ranges[5] = std::numeric_limits<double>::quiet_NaN();
  s.ranges[6] = -1;
  s.ranges[7] = std::numeric_limits<double>::infinity();
  ObstacleTracker tr;
  tr.update(s);
  EXPECT_EQ(tr.stats().dropped_readings, 3);
  for (const Track& t : tr.tracks()) EXPECT_TRUE(std::isfinite(t.position.x()) && std::isfinite(t.position.y()));
}

// Out of the sonar's reach it is dropped from memory.
TEST(ObstacleTracker, ForgottenBeyondRange) {
  World w;
  w.circles.push_back({Vec2(1.5, 0.0), 0.2});
  ObstacleTracker tr;
  tr.update(scan(w, Pose2{0, 0, 0}, 0));
  ASSERT_FALSE(tr.tracks().empty());
  World empty;
  tr.update(scan(empty, Pose2{-10, 0, 0}, 0.5));
  EXPECT_TRUE(tr.tracks().empty());
}

namespace {
// Drive along a wall 3 ft to the robot's left (y = 3 ft + rim) with an opening [x0, x1].
std::vector<Door> driveAlongWall(double x0, double x1, double wall_end = 60 * kFt, int side = 0) {
  const double y = (side == 0 ? 1 : -1) * 4.5 * kFt;
  World w;
  w.walls.push_back({Vec2(-5 * kFt, y), Vec2(x0, y)});
  if (x1 < wall_end) w.walls.push_back({Vec2(x1, y), Vec2(wall_end, y)});
  DoorFinder f;
  std::vector<Door> doors;
  for (int k = 0; k * 0.1 * kFt * 2.5 < 50 * kFt; ++k) {  // 0.1 ft/s... one scan per 0.25 ft
    const double x = k * 0.25 * kFt;
    if (auto d = f.update(scan(w, Pose2{x, 0, 0}, 0.5 * k))) doors.push_back(*d);
  }
  return doors;
}
}  // namespace

// L2844-2848: a rise in the wall-side reading, a drop, the door at the midpoint.
TEST(DoorFinder, FindsADoorInTheWall) {
  for (int side = 0; side < 2; ++side) {
    const auto doors = driveAlongWall(20 * kFt, 26 * kFt, 60 * kFt, side);
    ASSERT_EQ(doors.size(), 1u) << "side " << side;
    const Door& d = doors[0];
    EXPECT_NEAR(d.center.x(), 23 * kFt, 0.6 * kFt);
    EXPECT_NEAR(d.center.y(), (side == 0 ? 1 : -1) * 4.5 * kFt, 0.3 * kFt);
    EXPECT_NEAR(d.width, 6 * kFt, 1.5 * kFt);
    EXPECT_NEAR(d.heading, side == 0 ? kPi / 2 : -kPi / 2, 0.1);  // through the wall, away from the robot
    EXPECT_EQ(d.side, side);
  }
}

TEST(DoorFinder, NoDoorInAPlainWallOrAtItsEnd) {
  EXPECT_TRUE(driveAlongWall(70 * kFt, 80 * kFt).empty());  // no opening within the run
  EXPECT_TRUE(driveAlongWall(20 * kFt, 100 * kFt).empty());  // the wall simply ends
  EXPECT_TRUE(driveAlongWall(20 * kFt, 21 * kFt).empty());   // a 1 ft slot is no door
}
