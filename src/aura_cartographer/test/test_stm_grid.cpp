// The STM occupancy grid (digest ch4_planning.md §6, scenario 15): a sweep at an empty corridor
// pushes the cells along the beam toward -1 and those at the range arc toward +1; confirming
// readings grow a cell's magnitude, contradicting ones shrink it; no echo means emptiness only;
// invalid readings are dropped and counted; the grid moves with each leg; the OccupancyGrid view
// and the obstacles it reports.
#include "aura_cartographer/stm_grid.h"

#include <gtest/gtest.h>

#include <cmath>

using aura::ltm::StmGrid;
using aura::ltm::StmGridParams;
using Eigen::Vector2d;

namespace {
constexpr double kFt = 0.3048;
}

TEST(StmGrid, DefaultsAre64By64CellsOf1Foot) {
  StmGrid g;
  EXPECT_EQ(g.params().width, 64);
  EXPECT_EQ(g.params().height, 64);
  EXPECT_NEAR(g.params().resolution, kFt, 1e-12);
  for (int y = 0; y < 64; y += 9)
    for (int x = 0; x < 64; x += 9) {
      EXPECT_EQ(g.value(x, y), 0.0) << "unknown is 0";
      EXPECT_FALSE(g.known(x, y));
    }
}

TEST(StmGrid, CorridorSweepEmptiesTheBeamAndFillsTheArc) {
  StmGrid g;
  g.reanchor(Vector2d(0, 0), 0.0);
  // A wall 12 ft ahead of a robot at the grid's centre, read along the axis, five times.
  const Vector2d robot(0, 0);
  for (int k = 0; k < 5; ++k) g.addReading(robot, 0.0, 12 * kFt);
  int ix, iy;
  ASSERT_TRUE(g.cellOf(robot + Vector2d(6 * kFt, 0.1), &ix, &iy));
  const double mid = g.value(ix, iy);
  ASSERT_TRUE(g.cellOf(robot + Vector2d(12 * kFt, 0.05), &ix, &iy));
  const double arc = g.value(ix, iy);
  EXPECT_LT(mid, -0.5) << "along the beam: toward -1";
  EXPECT_GT(arc, 0.5) << "on the arc: toward +1";
  ASSERT_TRUE(g.cellOf(robot + Vector2d(20 * kFt, 0.05), &ix, &iy));
  EXPECT_FALSE(g.known(ix, iy)) << "beyond the arc: nothing learnt";
  ASSERT_TRUE(g.cellOf(robot + Vector2d(6 * kFt, 6 * kFt), &ix, &iy));
  EXPECT_FALSE(g.known(ix, iy)) << "outside the cone: nothing learnt";
}

TEST(StmGrid, ConfirmingReadingsGrowAndContradictingOnesShrink) {
  StmGrid g;
  g.reanchor(Vector2d(0, 0), 0.0);
  int ix, iy;
  ASSERT_TRUE(g.cellOf(Vector2d(10 * kFt, 0.05), &ix, &iy));
  g.addReading(Vector2d(0, 0), 0.0, 10 * kFt);
  const double once = g.value(ix, iy);
  g.addReading(Vector2d(0, 0), 0.0, 10 * kFt);
  const double twice = g.value(ix, iy);
  EXPECT_GT(once, 0);
  EXPECT_GT(twice, once) << "confirmed: more certain";
  // The thing moves away: readings now pass through the cell to 20 ft.
  for (int k = 0; k < 2; ++k) g.addReading(Vector2d(0, 0), 0.0, 20 * kFt);
  EXPECT_LT(g.value(ix, iy), twice) << "contradicted: less certain";
  for (int k = 0; k < 10; ++k) g.addReading(Vector2d(0, 0), 0.0, 20 * kFt);
  EXPECT_LT(g.value(ix, iy), 0) << "and in the end believed empty";
  EXPECT_GE(g.value(ix, iy), -1.0);
}

TEST(StmGrid, NoEchoMeansEmptinessOnlyAndBadReadingsAreDropped) {
  StmGridParams p;
  p.width = p.height = 100;
  StmGrid g(p);
  g.reanchor(Vector2d(0, 0), 0.0);
  g.addReading(Vector2d(0, 0), 0.0, p.max_range);
  int ix, iy;
  ASSERT_TRUE(g.cellOf(Vector2d(p.max_range - 0.05, 0.0), &ix, &iy));
  EXPECT_LE(g.value(ix, iy), 0.0) << "a reading at max range is no echo: no occupied arc";
  EXPECT_TRUE(g.obstacles().empty());
  EXPECT_FALSE(g.addReading(Vector2d(0, 0), 0.0, NAN));
  EXPECT_FALSE(g.addReading(Vector2d(0, 0), 0.0, -1.0));
  EXPECT_FALSE(g.addReading(Vector2d(NAN, 0), 0.0, 1.0));
  EXPECT_EQ(g.dropped(), 3);
}

TEST(StmGrid, MovesWithEachLegAndReportsItsObstacles) {
  StmGrid g;
  g.reanchor(Vector2d(10, 5), M_PI / 2);  // a leg heading north
  int ix, iy;
  ASSERT_TRUE(g.cellOf(Vector2d(10, 5), &ix, &iy));
  EXPECT_TRUE(ix == 31 || ix == 32);
  EXPECT_FALSE(g.cellOf(Vector2d(0, 5), &ix, &iy)) << "10 m west is off a 19.5 m grid centred at x = 10";
  // A cone seen from three places.
  const Vector2d cone(10, 8);
  for (const Vector2d& from : {Vector2d(10, 5), Vector2d(9, 5.5), Vector2d(11, 5.5)})
    for (int k = 0; k < 4; ++k) {
      const Vector2d d = cone - from;
      g.addReading(from, std::atan2(d.y(), d.x()), d.norm() - 0.1);
    }
  const auto obs = g.obstacles(0.5);
  ASSERT_FALSE(obs.empty());
  double best = 1e9;
  for (const auto& o : obs) best = std::min(best, (o.centre - cone).norm());
  EXPECT_LT(best, 0.5) << "an obstacle where the cone is";
  // The OccupancyGrid view: 0..100 where known, -1 elsewhere.
  const auto view = g.occupancyView();
  ASSERT_EQ(view.size(), 64u * 64u);
  int known = 0, unknown = 0;
  for (int8_t v : view) {
    if (v == -1) ++unknown;
    else {
      ++known;
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 100);
    }
  }
  EXPECT_GT(known, 10);
  EXPECT_GT(unknown, 1000);
  // A new leg: the grid moves and forgets.
  g.reanchor(Vector2d(30, 5), 0.0);
  EXPECT_TRUE(g.obstacles().empty());
}

// A leg longer than the grid: the grid slides by whole cells with the robot and keeps what it
// saw where old and new overlap (the GRC mission's 31.5 m first leg ran off the 64 ft grid, so
// STM never held the bench that blocked its end).
TEST(StmGrid, SlidesWithTheRobotAndKeepsWhatItHolds) {
  StmGrid g;
  g.reanchor(Vector2d(0, 0), 0.0);
  const Vector2d wall(8.5 * kFt, 0.05);
  for (int k = 0; k < 5; ++k) g.addReading(Vector2d(0, 0), 0.0, 8.5 * kFt);
  int ix, iy;
  ASSERT_TRUE(g.cellOf(wall, &ix, &iy));
  const double before = g.value(ix, iy);
  EXPECT_GT(before, 0.5);
  const Vector2d far(40 * kFt, 0);  // beyond the grid's front edge (32 ft from its centre)
  EXPECT_FALSE(g.cellOf(far, &ix, &iy));
  // In the middle band: no slide.
  EXPECT_FALSE(g.follow(Vector2d(5 * kFt, 0), 0, 48, 16, 48, 16, 32));
  // Past three quarters: it slides so that the robot is 16 cells from the back edge.
  EXPECT_TRUE(g.follow(Vector2d(20.5 * kFt, 0.01), 0, 48, 16, 48, 16, 32));
  ASSERT_TRUE(g.cellOf(Vector2d(20.5 * kFt, 0.01), &ix, &iy));
  EXPECT_EQ(ix, 16);
  EXPECT_EQ(iy, 32);
  ASSERT_TRUE(g.cellOf(wall, &ix, &iy)) << "the wall is still on the grid";
  EXPECT_FLOAT_EQ(g.value(ix, iy), before) << "and still holds what it held";
  EXPECT_TRUE(g.cellOf(far, &ix, &iy)) << "what lies ahead is on it now";
  EXPECT_FALSE(g.known(ix, iy));
  ASSERT_TRUE(g.cellOf(Vector2d(-20 * kFt, 0), &ix, &iy) == false) << "what lay behind is gone";
  // A rotated grid slides along its own axes.
  StmGrid r;
  r.reanchor(Vector2d(10, 5), M_PI / 2);
  for (int k = 0; k < 5; ++k) r.addReading(Vector2d(10, 5), M_PI / 2, 8.5 * kFt);
  ASSERT_TRUE(r.cellOf(Vector2d(10.01, 5 + 8.5 * kFt + 0.05), &ix, &iy));
  const double rv = r.value(ix, iy);
  EXPECT_TRUE(r.follow(Vector2d(10, 5 + 20.5 * kFt), 0, 48, 16, 48, 16, 32));
  ASSERT_TRUE(r.cellOf(Vector2d(10.01, 5 + 8.5 * kFt + 0.05), &ix, &iy));
  EXPECT_FLOAT_EQ(r.value(ix, iy), rv);
}

// Obstacles in parts: a wall read along its length is a row of small discs, each within its
// 3 x 3 cell square, together covering every occupied cell; whole groups without a tile.
TEST(StmGrid, AWallIsReportedAsARowOfSmallParts) {
  StmGrid g;
  g.reanchor(Vector2d(0, 0), 0.0);
  // A wall 6 ft north of the robot, x from -12 to 12 ft, read straight up from points under it.
  for (double x = -12; x <= 12; x += 0.5)
    for (int k = 0; k < 4; ++k) g.addReading(Vector2d(x * kFt, 0), M_PI / 2, 6.2 * kFt);
  const auto whole = g.obstacles(0.5);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_GT(whole[0].radius, 10 * kFt) << "one disc as wide as the wall is long";
  const auto parts = g.obstacles(0.5, 3);
  ASSERT_GE(parts.size(), 8u);
  int cells = 0;
  for (const auto& o : parts) {
    // cell centres at most two diagonals from the centroid, plus half a cell's diagonal
    EXPECT_LE(o.radius, 2.5 * std::sqrt(2.0) * kFt + 1e-9);
    EXPECT_NEAR(o.centre.y(), 6.2 * kFt, 1.0 * kFt) << "on the wall";
    cells += o.cells;
  }
  EXPECT_EQ(cells, whole[0].cells) << "every occupied cell in some part";
}

// Once per viewpoint: the same reading from the same place is refused; moving 5 cm, turning
// 2 degrees or reading 5 cm otherwise is new evidence; each sensor keeps its own last reading;
// a reset (the grid re-anchored and forgot) admits everything again; distance 0 admits all.
TEST(ViewpointGate, TheSameReadingFromTheSamePlaceIsTakenInOnce) {
  aura::ltm::ViewpointGate g(0.05, 0.035, 0.05);
  const Vector2d at(1.0, 2.0);
  EXPECT_TRUE(g.admit(0, at, 0.3, 2.0));
  EXPECT_FALSE(g.admit(0, at + Vector2d(0.01, 0), 0.31, 2.02)) << "the same, near enough";
  EXPECT_TRUE(g.admit(1, at, 0.3, 2.0)) << "another sensor";
  EXPECT_TRUE(g.admit(0, at + Vector2d(0.06, 0), 0.3, 2.0)) << "moved 6 cm";
  EXPECT_TRUE(g.admit(0, at + Vector2d(0.06, 0), 0.34, 2.0)) << "turned 2.3 degrees";
  EXPECT_TRUE(g.admit(0, at + Vector2d(0.06, 0), 0.34, 2.1)) << "reads 10 cm farther: something moved";
  EXPECT_FALSE(g.admit(0, at + Vector2d(0.06, 0), 0.34 + 2 * M_PI, 2.1)) << "bearings compared round the circle";
  EXPECT_TRUE(g.admit(0, at, 0.3, std::nan(""))) << "not finite: for the grid to drop and count";
  EXPECT_EQ(g.refused(), 2);
  g.reset();
  EXPECT_TRUE(g.admit(0, at + Vector2d(0.06, 0), 0.34, 2.1)) << "after a reset every viewpoint is new";
  aura::ltm::ViewpointGate off(0.0);
  EXPECT_TRUE(off.admit(0, at, 0.3, 2.0));
  EXPECT_TRUE(off.admit(0, at, 0.3, 2.0));
}

// A robot standing before a cone 8 m off: every scan's reading taken in pushes the edges of the
// 3.5 m arc over the threshold; taken in once, only the arc's middle may be an obstacle.
TEST(ViewpointGate, StandingStillBeforeAFarConeDoesNotGrowAWall) {
  const Vector2d from(0, 0);
  const double range = 7.0;  // m: the cone 7 m east
  auto width = [&](bool gated) {
    StmGrid g;
    g.reanchor(Vector2d(4, 0), 0.0);
    aura::ltm::ViewpointGate gate(gated ? 0.05 : 0.0);
    for (int scan = 0; scan < 100; ++scan)
      if (gate.admit(0, from, 0.0, range)) g.addReading(from, 0.0, range);
    double lo = 1e9, hi = -1e9;
    for (const auto& o : g.obstacles(0.5)) {
      lo = std::min(lo, o.centre.y() - o.radius);
      hi = std::max(hi, o.centre.y() + o.radius);
    }
    return hi > lo ? hi - lo : 0.0;
  };
  const double every = width(false), once = width(true);
  EXPECT_GT(every, 2.0) << "every reading: the arc's full width is an obstacle";
  EXPECT_LT(once, 1.0) << "once: at most the arc's middle";
}
