// The motor schemas' field equations (L2366-2414; digest ch5_motor_schemas.md §2, AS-1), the
// combination rules of move-robot (§3, §8.3), and the point-robot scenarios AS-3 (Fig. 50:
// head-on stall broken by noise) and AS-4 (Fig. 49: the blocked sidewalk).
#include "aura_schema_manager/schemas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace aura::schema;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(Schemas, AvoidStaticObstacleIsLinearBetweenRAndS) {
  const Vec2 c(0, 0);
  const double R = 1.5, S = 5.0, G = 2.0;
  EXPECT_EQ(avoidStaticObstacle(Vec2(5.01, 0), c, R, S, G).v.norm(), 0.0) << "beyond S: nothing";
  EXPECT_NEAR(avoidStaticObstacle(Vec2(5.0, 0), c, R, S, G).v.norm(), 0.0, 1e-12) << "0 at d = S";
  EXPECT_NEAR(avoidStaticObstacle(Vec2(0, 3.25), c, R, S, G).v.norm(), G / 2, 1e-12) << "half way: G/2";
  EXPECT_NEAR(avoidStaticObstacle(Vec2(1.5 + 1e-9, 0), c, R, S, G).v.norm(), G, 1e-6) << "G just outside R";
  // Away from the centre, along the line through the robot.
  const Output o = avoidStaticObstacle(Vec2(2, 2), c, R, S, G);
  EXPECT_NEAR(o.v.normalized().dot(Vec2(1, 1).normalized()), 1.0, 1e-12);
  // Inside R: "infinite" (a flag and a unit direction, never a huge number in the sum).
  const Output in = avoidStaticObstacle(Vec2(0, -1), c, R, S, G);
  EXPECT_TRUE(in.infinite);
  EXPECT_NEAR(in.v.y(), -1.0, 1e-12);
  EXPECT_TRUE(std::isinf(avoidMagnitude(1.5, R, S, G)));
  EXPECT_EQ(avoidStaticObstacle(Vec2(1, 0), c, 2.0, 2.0, G).v.norm(), 0.0) << "S <= R: no field";
}

TEST(Schemas, CertaintyGatesTheField) {
  // Below 50% certainty no field; above it the sphere grows linearly to its maximum (L2416).
  EXPECT_EQ(certaintySphere(0.5, 1.0, 5.0), 0.0);
  EXPECT_EQ(certaintySphere(0.3, 1.0, 5.0), 0.0);
  EXPECT_NEAR(certaintySphere(0.75, 1.0, 5.0), 3.0, 1e-12);
  EXPECT_NEAR(certaintySphere(1.0, 1.0, 5.0), 5.0, 1e-12);
  EXPECT_NEAR(certaintySphere(0.85, 1.0, 5.0, 0.7), 3.0, 1e-12) << "Fig. 51's 70% threshold";
  EXPECT_EQ(certaintyGain(0.4, 2.0), 0.0);
  EXPECT_NEAR(certaintyGain(0.8, 2.0), 1.6, 1e-12);
}

TEST(Schemas, SonarReturnsRepelAlongMinusTheBeam) {
  const double ft = 0.3048, R = 0.9 * ft, S = 2.5 * ft, G = 0.7;  // door-entry values (L3597)
  const std::vector<SonarReturn> wall = {{1.0 * ft, Vec2(0, 1)}, {1.2 * ft, Vec2(std::sin(0.26), std::cos(0.26))}};
  const Output sum = avoidSonar(wall, R, S, G, SonarCombine::kSum);
  const Output max = avoidSonar(wall, R, S, G, SonarCombine::kMax);
  EXPECT_LT(sum.v.y(), 0) << "away from the wall";
  EXPECT_GT(sum.v.norm(), max.v.norm()) << "per-return summation: two beams repel more than one";
  EXPECT_NEAR(max.v.norm(), avoidMagnitude(1.0 * ft, R, S, G), 1e-12);
  EXPECT_EQ(avoidSonar({{3.0 * ft, Vec2(1, 0)}}, R, S, G, SonarCombine::kSum).v.norm(), 0.0) << "beyond S";
  EXPECT_EQ(avoidSonar({{NAN, Vec2(1, 0)}, {-1, Vec2(1, 0)}}, R, S, G, SonarCombine::kSum).v.norm(), 0.0)
      << "a NaN or negative reading is no force";
  // A reading at the sensor minimum: collision imminent, an infinite push; two opposite ones
  // cancel and move-robot stops (boxed in).
  const Output imminent = avoidSonar({{0.9 * ft, Vec2(1, 0)}}, R, S, G, SonarCombine::kSum);
  EXPECT_TRUE(imminent.infinite);
  EXPECT_NEAR(imminent.v.x(), -1, 1e-12);
  const Output both = avoidSonar({{0.9 * ft, Vec2(1, 0)}, {0.8 * ft, Vec2(-1, 0)}}, R, S, G, SonarCombine::kSum);
  EXPECT_TRUE(combine({both, moveAhead(0, 1.0)}).boxed_in);
}

TEST(Schemas, StayOnPathPullsTowardTheCentreline) {
  const Vec2 a(0, 0), b(10, 0);
  const double W = 4, G = 1, P = 2;
  EXPECT_EQ(stayOnPath(Vec2(5, 0), a, b, W, G, P).v.norm(), 0.0) << "on the centreline";
  const Output in = stayOnPath(Vec2(5, 1), a, b, W, G, P);
  EXPECT_NEAR(in.v.y(), -0.5, 1e-12) << "d/(W/2) G toward the centre";
  EXPECT_NEAR(in.v.x(), 0.0, 1e-12);
  EXPECT_NEAR(stayOnPath(Vec2(5, -2), a, b, W, G, P).v.y(), 1.0, 1e-12) << "G at the edge";
  EXPECT_NEAR(stayOnPath(Vec2(5, 7), a, b, W, G, P).v.norm(), P, 1e-12) << "P off the path";
  // Beyond the segment's end the nearest centreline point is the end.
  const Output beyond = stayOnPath(Vec2(12, 1), a, b, W, G, P);
  EXPECT_NEAR(beyond.v.normalized().dot(Vec2(-2, -1).normalized()), 1.0, 1e-12);
}

TEST(Schemas, MoveAheadAndMoveToGoal) {
  const Output ahead = moveAhead(kPi / 4, 1.3);  // door entry: 45 degrees, gain 1.3 (L3597)
  EXPECT_NEAR(ahead.v.norm(), 1.3, 1e-12);
  EXPECT_NEAR(std::atan2(ahead.v.y(), ahead.v.x()), kPi / 4, 1e-12);
  const Output go = moveToGoal(Vec2(0, 0), Vec2(30, 40), 1.0, 0.1524);
  EXPECT_NEAR(go.v.norm(), 1.0, 1e-12) << "constant magnitude";
  EXPECT_NEAR(go.v.x(), 0.6, 1e-12);
  EXPECT_FALSE(go.done);
  const Output there = moveToGoal(Vec2(30, 39.9), Vec2(30, 40), 1.0, 0.1524);
  EXPECT_TRUE(there.done) << "the implicit stop-when";
  EXPECT_EQ(there.v.norm(), 0.0);
}

TEST(Schemas, FollowTheLeaderKeepsItsWell) {
  const double ft = 0.3048, well = 3 * ft, abandon = 8 * ft, rmin = 0.9 * ft;
  const Vec2 ahead(1, 0);
  EXPECT_NEAR(followTheLeader(well, ahead, 1.0, well, abandon, rmin).v.norm(), 0.0, 1e-12) << "in the well";
  EXPECT_NEAR(followTheLeader(abandon, ahead, 1.33, well, abandon, rmin).v.x(), 1.33, 1e-12) << "fastest at abandon";
  EXPECT_LT(followTheLeader(2 * ft, ahead, 1.0, well, abandon, rmin).v.x(), 0) << "too close: back away";
  EXPECT_TRUE(followTheLeader(9 * ft, ahead, 1.0, well, abandon, rmin).lost);
}

TEST(Schemas, NoiseHoldsARandomDirectionForItsPersistence) {
  Noise a(0.3, 5, 0.0, 42), b(0.3, 5, 0.0, 42);
  Vec2 mean = Vec2::Zero();
  Vec2 last = Vec2::Zero();
  int changes = 0;
  for (int i = 0; i < 5000; ++i) {
    const Output x = a.step(), y = b.step();
    EXPECT_NEAR(x.v.norm(), 0.3, 1e-12);
    EXPECT_EQ(x.v, y.v) << "seeded: repeatable";
    if (i > 0 && (x.v - last).norm() > 1e-12) {
      ++changes;
      EXPECT_EQ(i % 5, 0) << "a new direction only every 5 cycles";
    }
    last = x.v;
    mean += x.v;
  }
  EXPECT_GT(changes, 900);
  EXPECT_LT((mean / 5000).norm(), 0.03) << "directions uniform: no drift";
  Noise c(0.3, 5, 0.0, 43);
  EXPECT_NE(c.step().v, Noise(0.3, 5, 0.0, 42).step().v);
}

TEST(Schemas, ImpatienceGrowsTheGainWhileHeldUp) {
  EXPECT_EQ(impatientGain(1.0, 0.0, 0.1, 3.0), 1.0);
  EXPECT_NEAR(impatientGain(1.0, 10.0, 0.1, 3.0), 2.0, 1e-12);
  EXPECT_EQ(impatientGain(1.0, 100.0, 0.1, 3.0), 3.0);
}

TEST(Schemas, AvoidMovingObstacleLooksAtTheClosestApproach) {
  // An obstacle coming head on, 10 m away at 1 m/s: no field now (beyond S), but at its
  // closest approach within the horizon the static field applies.
  const Output far = avoidStaticObstacle(Vec2(0, 0), Vec2(10, 0.5), 1.0, 3.0, 1.0);
  EXPECT_EQ(far.v.norm(), 0.0);
  const Output moving = avoidMovingObstacle(Vec2(0, 0), Vec2(0, 0), Vec2(10, 0.5), Vec2(-1, 0), 1.0, 3.0, 1.0, 20.0);
  EXPECT_GT(moving.v.norm(), 0.5);
  EXPECT_LT(moving.v.y(), 0) << "sideways, away from its passing side";
}

TEST(Schemas, MoveRobotSumsClipsAndLetsInfinityDecide) {
  const Sum s = combine({moveAhead(0, 1.0), moveAhead(kPi / 2, 1.0)});
  EXPECT_NEAR(s.v.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.v.y(), 1.0, 1e-12);
  const Sum clipped = combine({moveAhead(0, 1.5), moveAhead(0, 1.5)}, 2.0);
  EXPECT_NEAR(clipped.v.norm(), 2.0, 1e-12) << "clipped to 2.0 (L2360)";
  EXPECT_NEAR(clipped.raw_norm, 3.0, 1e-12);
  Output wall;
  wall.infinite = true;
  wall.v = Vec2(0, -1);
  const Sum inf = combine({moveAhead(0, 1.0), wall}, 2.0);
  EXPECT_TRUE(inf.infinite);
  EXPECT_NEAR(inf.v.y(), -2.0, 1e-12) << "the infinite push alone, at the cap";
  const MotionCommand c = toCommand(combine({moveAhead(kPi / 2, 1.0)}), 0.0914, 0.1219);
  EXPECT_NEAR(c.heading, kPi / 2, 1e-12);
  EXPECT_NEAR(c.speed, 0.0914, 1e-12) << "v_unit per normal unit (0.3 ft/s)";
  EXPECT_NEAR(toCommand(clipped, 0.0914, 0.1219).speed, 0.1219, 1e-12) << "at most 0.4 ft/s";
  EXPECT_TRUE(toCommand(combine({}), 0.1, 0.1).stop);
}

TEST(Schemas, StallMonitorAndPathYield) {
  StallMonitor m(0.1, 3);
  EXPECT_FALSE(m.update(0.05));
  EXPECT_FALSE(m.update(0.05));
  EXPECT_TRUE(m.update(0.05));
  EXPECT_FALSE(m.update(0.5)) << "moving again";
  PathYield hall(false), sidewalk(true, 0.0);
  EXPECT_TRUE(hall.update(true, Vec2(-1, 0), Vec2(1, 0)).blocked) << "a hall never yields";
  const auto y = sidewalk.update(true, Vec2(-1, 0), Vec2(1, 0));
  EXPECT_TRUE(y.yielded);
  EXPECT_EQ(y.scale, 0.0);
  EXPECT_EQ(sidewalk.update(false, Vec2(-1, 0.2), Vec2(1, 0)).scale, 0.0) << "the obstacle still ahead";
  const auto r = sidewalk.update(false, Vec2(0.3, 1), Vec2(1, 0));
  EXPECT_TRUE(r.restored) << "the push points along the path: passed";
  EXPECT_EQ(r.scale, 1.0);
}

// AS-3 (Fig. 50): a head-on approach stalls at d* = S - (G_goal/G_obs)(S - R) = 3.25, x = 11.75;
// noise (gain 0.3, a new direction every 5 steps) breaks the stall on every seed.
TEST(Schemas, As3HeadOnStallBrokenByNoise) {
  const Vec2 goal(30, 0), obstacle(15, 0);
  auto run = [&](Noise* noise, double* closest) {
    Vec2 p(0, 0);
    *closest = 1e9;
    for (int step = 0; step < 400; ++step) {
      std::vector<Output> outs{moveToGoal(p, goal, 1.0, 0.5), avoidStaticObstacle(p, obstacle, 1.5, 5.0, 2.0)};
      if (outs[0].done) return step;
      if (noise) outs.push_back(noise->step());
      p += combine(outs, 2.0).v;
      *closest = std::min(*closest, (p - obstacle).norm());
    }
    return -1;
  };
  double closest;
  EXPECT_EQ(run(nullptr, &closest), -1) << "without noise the robot never arrives";
  // It sits at the equilibrium.
  {
    Vec2 p(0, 0);
    for (int step = 0; step < 400; ++step)
      p += combine({moveToGoal(p, goal, 1.0, 0.5), avoidStaticObstacle(p, obstacle, 1.5, 5.0, 2.0)}, 2.0).v;
    EXPECT_NEAR(p.x(), 11.75, 1e-6);
  }
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    Noise n(0.3, 5, 0.0, seed);
    const int steps = run(&n, &closest);
    std::cout << "AS-3 seed " << seed << ": goal in " << steps << " steps, closest " << closest << "\n";
    EXPECT_GT(steps, 0) << "seed " << seed << " stays stalled";
    EXPECT_LT(steps, 120) << "seed " << seed;
    EXPECT_GT(closest, 1.5) << "seed " << seed << " entered R";
  }
}

// AS-4 (Fig. 49): a sidewalk blocked across its width. Without yielding the robot is trapped;
// a yielding stay-on-path lowers its field when move-robot reports the stall, the robot goes
// round, the field comes back once the obstacle is behind, and the robot is back on the path;
// a hall's stay-on-path never yields and reports the blockage.
TEST(Schemas, As4BlockedSidewalkYield) {
  const Vec2 a(0, 0), b(200, 0), obstacle(20, 0.5);
  const double W = 10, G = 1, P = 2, R = 5.5, S = 9, Gobs = 2.0;
  auto run = [&](bool yields, int* yield_step, int* restore_step, bool* blocked, double* max_off, double* closest) {
    Vec2 p(0, 0);
    StallMonitor stall(0.1, 3);
    PathYield y(yields, 0.0);
    *yield_step = *restore_step = -1;
    *blocked = false;
    *max_off = 0;
    *closest = 1e9;
    for (int step = 0; step < 300; ++step) {
      const Output avoid = avoidStaticObstacle(p, obstacle, R, S, Gobs);
      const bool stalled = stall.count() >= 3;
      const auto ys = y.update(stalled, avoid.v, b - a);
      if (ys.yielded && *yield_step < 0) *yield_step = step;
      if (ys.restored && *restore_step < 0) *restore_step = step;
      if (ys.blocked) {
        *blocked = true;
        return p;
      }
      const Sum s = combine({moveAhead(0, 1.0), stayOnPath(p, a, b, W, G * ys.scale, P * ys.scale), avoid}, 2.0);
      stall.update(s.v.norm());
      p += s.v;
      *max_off = std::max(*max_off, std::fabs(p.y()));
      *closest = std::min(*closest, (p - obstacle).norm());
      if (p.x() > 80) break;  // well past it
    }
    return p;
  };
  int ys, rs;
  bool blocked;
  double off, closest;
  // Without the yield (and without a stall report), trapped in front of the obstacle.
  {
    Vec2 p(0, 0);
    for (int step = 0; step < 300; ++step)
      p += combine({moveAhead(0, 1.0), stayOnPath(p, a, b, W, G, P), avoidStaticObstacle(p, obstacle, R, S, Gobs)}, 2.0).v;
    EXPECT_LT(p.x(), 15.0) << "trapped";
  }
  const Vec2 end = run(true, &ys, &rs, &blocked, &off, &closest);
  std::cout << "AS-4: yield at step " << ys << ", restore at step " << rs << ", widest detour |y| " << off << ", closest "
            << closest << " (digest: yield 15, restore 40, |y| <= 8.4)\n";
  EXPECT_GT(ys, 0) << "yielded";
  EXPECT_GT(rs, ys) << "restored after yielding";
  EXPECT_FALSE(blocked);
  EXPECT_GT(end.x(), 60.0) << "went round and on";
  EXPECT_LT(std::fabs(end.y()), 0.25) << "back on the centreline";
  EXPECT_GT(closest, R) << "never inside the obstacle";
  EXPECT_GT(off, W / 2) << "it left the path to go round";
  const Vec2 hall_end = run(false, &ys, &rs, &blocked, &off, &closest);
  EXPECT_TRUE(blocked) << "a hall reports the blockage";
  EXPECT_LT(hall_end.x(), 15.0);
}

// AS-15: an avoid SI bound to find-obstacle produces nothing until its percept passes the
// threshold for action (Fig. 51: 0.7), a field afterwards; the sphere grows with certainty.
TEST(ObstacleBinding, GatedByCertainty) {
  BindingParams bp;
  bp.threshold = 0.7;
  bp.sphere = 1.0;
  ObstacleBinding b(bp);
  const Vec2 robot(0, 0);
  double last_sphere = 0;
  bool acted = false;
  for (double c : {0.4, 0.5, 0.6, 0.7, 0.75, 0.8}) {
    Percept q;
    q.id = 7;
    q.position = Vec2(0.8, 0);
    q.radius = 0.1;
    q.certainty = c;
    const auto st = b.update({q}, robot);
    ASSERT_EQ(st.children.size(), 1u);
    const auto& ch = st.children[0];
    if (c <= 0.7) {
      EXPECT_FALSE(ch.active) << c;
      EXPECT_EQ(ch.out.v.norm(), 0.0) << c;
    } else {
      EXPECT_TRUE(ch.active) << c;
      EXPECT_GT(ch.sphere, last_sphere);
      last_sphere = ch.sphere;
      acted = acted || ch.out.v.norm() > 0;
      EXPECT_LT(ch.out.v.x(), 0.0 + 1e-12);  // pushed away, toward -x
    }
    EXPECT_TRUE(st.removed.empty());
  }
  EXPECT_TRUE(acted);
  // It goes away after acting: removed, not a phantom.
  const auto st = b.update({}, robot);
  EXPECT_EQ(st.removed, std::vector<uint32_t>{7});
  EXPECT_TRUE(st.phantoms.empty());
}

// AS-15: a phantom (certainty falling to nothing before the threshold) removes both SIs with no
// motor output ever emitted.
TEST(ObstacleBinding, PhantomNeverActs) {
  ObstacleBinding b;
  for (double c : {0.3, 0.51, 0.4, 0.2}) {
    Percept q;
    q.id = 3;
    q.position = Vec2(0.6, 0.1);
    q.certainty = c;
    const auto st = b.update({q}, Vec2::Zero());
    ASSERT_EQ(st.children.size(), 1u);
    EXPECT_FALSE(st.children[0].active);
    EXPECT_EQ(st.children[0].out.v.norm(), 0.0);
  }
  const auto st = b.update({}, Vec2::Zero());
  EXPECT_EQ(st.removed, std::vector<uint32_t>{3});
  EXPECT_EQ(st.phantoms, std::vector<uint32_t>{3});
}

// avoid-moving-obstacle bound to find-obstacle: only moving percepts, pushed by the point of
// closest approach (a walker crossing ahead pushes the robot back before it is near).
TEST(ObstacleBinding, MovingBindingTakesOnlyMovingPercepts) {
  BindingParams bp;
  bp.moving = true;
  bp.grow_sphere = false;
  bp.sphere = 0.5;
  ObstacleBinding b(bp);
  Percept still, walker;
  still.id = 1;
  still.position = Vec2(1.0, 0.0);
  still.certainty = 0.9;
  walker.id = 2;
  walker.position = Vec2(1.0, -1.5);
  walker.velocity = Vec2(0, 0.5);
  walker.certainty = 0.9;
  const auto st = b.update({still, walker}, Vec2::Zero(), Vec2(0.1, 0));
  ASSERT_EQ(st.children.size(), 1u);
  EXPECT_EQ(st.children[0].percept, 2u);
  EXPECT_TRUE(st.children[0].active);
  // Static field of the walker where it is now: nothing (it is 1.8 m away, R + S = 0.96 m)...
  EXPECT_EQ(avoidStaticObstacle(Vec2::Zero(), walker.position, 0.4572, 0.4572 + 0.5, 1.0).v.norm(), 0.0);
  // ...but at closest approach it is in the way: a push.
  EXPECT_GT(st.children[0].out.v.norm(), 0.0);
}

TEST(TemporalDelay, HoldsForItsInterval) {
  EXPECT_TRUE(temporalDelayHolds(0.0, 5.0));
  EXPECT_TRUE(temporalDelayHolds(4.99, 5.0));
  EXPECT_FALSE(temporalDelayHolds(5.0, 5.0));
}

// The windowed stall test: a sum jittering round zero is a stall, a slow steady one is not.
TEST(StallMonitor, MeanOfTheWindow) {
  StallMonitor m(0.1, 25);
  bool stalled = false;
  for (int i = 0; i < 25; ++i) stalled = m.update(Vec2(i % 2 ? 0.3 : -0.3, (i % 3 - 1) * 0.2));
  EXPECT_TRUE(stalled) << "jitter of +-0.3 about nothing";
  EXPECT_TRUE(m.stalled());
  stalled = m.update(Vec2(5.0, 0));  // a real move pulls the mean up
  EXPECT_FALSE(stalled);
  StallMonitor slow(0.1, 25);
  for (int i = 0; i < 50; ++i) stalled = slow.update(Vec2(0.15, 0));
  EXPECT_FALSE(stalled) << "slow but going somewhere";
  StallMonitor fresh(0.1, 25);
  for (int i = 0; i < 24; ++i) EXPECT_FALSE(fresh.update(Vec2::Zero())) << "not before a full window";
  EXPECT_TRUE(fresh.update(Vec2::Zero()));
}

// Progress: a robot rocking in place (its summed vector's mean well above the floor, as at the
// blocked sidewalk's crate) is stalled by where it is; a slow robot that gets somewhere is not.
TEST(StallMonitor, ARobotRockingInPlaceIsStalled) {
  const double max_travel = 0.00914 * 2.5;  // the node's stall_speed x stall_time (m)
  StallMonitor rocking(0.1, 25);
  bool stalled = false;
  for (int i = 0; i < 120; ++i)
    stalled = rocking.update(Vec2(i % 2 ? 0.6 : -0.2, 0.0), Vec2(8.0 + (i % 2 ? 0.06 : -0.06) + (i % 3) * 0.03, 12.0 + i * 1e-4), max_travel);
  EXPECT_TRUE(stalled) << "a mean of 0.2 units, but it goes nowhere";
  StallMonitor by_sum(0.1, 25);
  for (int i = 0; i < 120; ++i) stalled = by_sum.update(Vec2(0.6, 0.0), Vec2(8.0 + i * 0.01, 12.0), max_travel);
  EXPECT_FALSE(stalled) << "1 cm a cycle is 0.25 m a window: going somewhere";
  StallMonitor fresh(0.1, 25);
  for (int i = 0; i < 99; ++i) EXPECT_FALSE(fresh.update(Vec2(1.0, 0.0), Vec2(1.0, 1.0), max_travel)) << "not before four windows";
  EXPECT_TRUE(fresh.update(Vec2(1.0, 0.0), Vec2(1.0, 1.0), max_travel)) << "a full window standing still";
  fresh.reset();
  EXPECT_FALSE(fresh.update(Vec2(1.0, 0.0), Vec2(1.0, 1.0), max_travel)) << "reset forgets where it was";
}
