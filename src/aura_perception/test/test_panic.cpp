// The panic processes (L2896-2906, L3967): freeze and release, the direction of motion, the
// blockage notice, flight on a confirmed head-on approach, and invalid readings never a trigger.
#include "aura_perception/panic.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace aura::perception;

namespace {
Scan ring(double all, double stamp = 0) {
  Scan s;
  s.stamp = stamp;
  for (int i = 0; i < 24; ++i) {
    s.ranges.push_back(all);
    s.angles.push_back(i * M_PI / 12);  // 0 ahead, counter-clockwise, 15 degrees apart
  }
  return s;
}
}  // namespace

TEST(Panic, LeadingSonarsAreTheThreeRoundTheDirection) {
  const Scan s = ring(5);
  EXPECT_EQ(leadingSonars(s, 0.0, 0.2618), (std::vector<int>{0, 1, 23}));
  EXPECT_EQ(leadingSonars(s, M_PI, 0.2618), (std::vector<int>{11, 12, 13}));
}

TEST(Panic, StopFreezesAndReleasesInTheDirectionOfMotion) {
  PanicStop p;
  Scan s = ring(5.0);
  EXPECT_EQ(p.update(s, 0.0).kind, PanicStop::Decision::kNone);
  s.ranges[12] = 0.3;  // something close behind: not in the direction of motion
  EXPECT_EQ(p.update(s, 0.0).kind, PanicStop::Decision::kNone);
  s.ranges[1] = 0.5;  // under 2 ft ahead-left
  const auto d = p.update(s, 0.0);
  EXPECT_EQ(d.kind, PanicStop::Decision::kStop);
  EXPECT_EQ(d.sonar, 1);
  EXPECT_TRUE(p.frozen());
  // Standing (no direction now): the stream of stops goes on while it is there.
  EXPECT_EQ(p.update(s, std::nullopt).kind, PanicStop::Decision::kStop);
  EXPECT_EQ(p.update(s, std::nullopt).kind, PanicStop::Decision::kStop);
  // Commanded the other way (away from it, toward the thing behind at 0.3 m): still stop.
  EXPECT_EQ(p.update(s, M_PI).kind, PanicStop::Decision::kStop);
  // Commanded sideways, where it is clear: released.
  EXPECT_EQ(p.update(s, M_PI / 2).kind, PanicStop::Decision::kRelease);
  EXPECT_FALSE(p.frozen());
  // Not moving and not frozen: nothing, whatever is close.
  EXPECT_EQ(p.update(ring(0.2), std::nullopt).kind, PanicStop::Decision::kNone);
}

TEST(Panic, ReleaseNeedsAMargin) {
  PanicParams pp;
  PanicStop p(pp);
  Scan s = ring(5.0);
  s.ranges[0] = 0.6;
  EXPECT_EQ(p.update(s, 0.0).kind, PanicStop::Decision::kStop);
  s.ranges[0] = pp.stop_range + 0.01;  // just over 2 ft: not yet
  EXPECT_EQ(p.update(s, 0.0).kind, PanicStop::Decision::kStop);
  s.ranges[0] = pp.stop_range + 0.2;
  EXPECT_EQ(p.update(s, 0.0).kind, PanicStop::Decision::kRelease);
}

TEST(Panic, InvalidReadingsAreNeverATrigger) {
  PanicStop p;
  Scan s = ring(5.0);
  s.ranges[0] = NAN;
  s.ranges[1] = -1;
  s.ranges[23] = INFINITY;
  EXPECT_EQ(p.update(s, 0.0).kind, PanicStop::Decision::kNone);
  EXPECT_FALSE(blockage(s, 0.0).has_value());
}

TEST(Panic, BlockageOnTheLeadingSonarsUnder3Point5Feet) {
  Scan s = ring(5.0);
  EXPECT_FALSE(blockage(s, 0.0).has_value());
  s.ranges[23] = 1.0;  // 3.3 ft ahead-right
  const auto b = blockage(s, 0.0);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->sonars, std::vector<int>{23});
  EXPECT_NEAR(b->min_range, 1.0, 1e-12);
  s.ranges[23] = 1.1;  // 3.6 ft: no
  EXPECT_FALSE(blockage(s, 0.0).has_value());
}

TEST(Panic, AvoidOnAConfirmedHeadOnApproach) {
  PanicAvoid a;
  // The robot stands; something comes at it from ahead at 0.5 m/s, seen every 0.14 s.
  Scan s = ring(7.0);
  s.ranges[6] = 1.0;  // a wall close on the left: flee to the right
  int fired = -1;
  for (int k = 0; k < 20; ++k) {
    s.stamp = 0.14 * k;
    s.ranges[0] = std::round((3.5 - 0.5 * s.stamp) / 0.03048) * 0.03048;  // in 0.1 ft steps
    const auto d = a.update(s, 0.0, 0.0);
    if (d.avoid) {
      fired = k;
      EXPECT_EQ(d.sonar, 0);
      EXPECT_NEAR(d.heading, -M_PI / 2, 1e-9) << "toward the clearer side";
      EXPECT_GT(d.distance, 0);
      break;
    }
  }
  EXPECT_GE(fired, 10) << "not before a full rate window (8 scans), time to contact under 5 s, 3 confirming scans";
  EXPECT_LE(fired, 19) << "it comes at 0.5 m/s from 3 m";
  // Turning: range rates mean nothing, no flight.
  PanicAvoid t;
  Scan r = ring(3.0);
  for (int k = 0; k < 20; ++k) {
    r.stamp = 0.14 * k;
    r.ranges[0] = 3.0 - 0.5 * r.stamp;
    EXPECT_FALSE(t.update(r, 0.0, 0.0, 0.5).avoid);
  }
  // The robot's own approach to a standing wall is no threat for flight (panic-stop handles
  // it), whatever the 0.1 ft quantization does to the readings.
  for (double v : {0.12, 0.3}) {
    PanicAvoid b;
    Scan w = ring(7.0);
    for (int k = 0; k < 60; ++k) {
      w.stamp = 0.138 * k;
      w.ranges[0] = std::round((8.0 - v * w.stamp) / 0.03048) * 0.03048;
      w.ranges[1] = std::round((8.0 - v * w.stamp) / 0.03048 / std::cos(M_PI / 12)) * 0.03048;
      w.ranges[4] = std::round((8.0 - v * w.stamp) / 0.03048 / std::cos(M_PI / 3)) * 0.03048;  // the wall at 60 degrees
      EXPECT_FALSE(b.update(w, v, 0.0).avoid) << "speed " << v << " scan " << k;
    }
  }
}

// A range "closing" faster than anything walks or rolls (the beam swinging from a far surface
// to a near one as the ring turns) is no approach: no flight.
TEST(Panic, ImplausiblyFastClosingIsNoApproach) {
  PanicAvoid a;
  Scan s = ring(7.0);
  for (int k = 0; k < 20; ++k) {
    s.stamp = 0.14 * k;
    s.ranges[0] = std::max(0.5, 7.0 - 4.0 * s.stamp);  // 4 m/s
    EXPECT_FALSE(a.update(s, 0.0, 0.0).avoid) << "scan " << k;
  }
}
