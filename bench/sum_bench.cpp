// The uncertainty manager's cost per update, on one core: what one odometry tick costs (the map
// grown by the encoders' report, the filter's prediction, the copy flushed for publication) and
// what one identification costs (a Class I bearing, a Class II bearing and range, a Class III
// line, each against the map and the filter), on a map kept small by fixes along a 30 m drive
// past posts, corners and an edge, as on the GRC sidewalk. Prints microseconds per call.
//   sum_bench [TICKS]
#include "aura_perception/pose_filter.h"
#include "aura_perception/spatial_uncertainty_map.h"

#include <aura_cartographer/terrain.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace aura::uncertainty;
using Clock = std::chrono::steady_clock;

namespace {

double us(Clock::time_point a, Clock::time_point b, int n) {
  return std::chrono::duration<double, std::micro>(b - a).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  const int ticks = argc > 1 ? std::atoi(argv[1]) : 3000;
  const auto s = *aura::ltm::table3Stats("concrete");
  SpatialUncertaintyMap sum;
  sum.reset(squareRegion(Vec2(0, 0), 0.3048, 0.0, 0.0349));
  PoseFilter filter;
  filter.reset(0, 0, 0, 0.1, 0.01, s);
  const Vec2 offset(0.37, 0.0);
  double grow_us = 0, flush_us = 0, bearing_us = 0, range_us = 0, line_us = 0;
  int bearings = 0, ranges = 0, lines = 0;
  double x = 0, y = 0, h = 0, ox = 0, oy = 0;  // the truth, and the encoders' pose
  int refused = 0;
  for (int i = 1; i <= ticks; ++i) {
    // 0.012 m per 0.1 s tick (0.4 ft/s, L3589), a gentle weave; the robot goes Table 3's mean
    // loss short of what the encoders say.
    const double turn = 0.002 * std::sin(i * 0.01);
    h += turn;
    x += 0.012 * (1.0 - s.mean_translational_error) * std::cos(h);
    y += 0.012 * (1.0 - s.mean_translational_error) * std::sin(h);
    ox += 0.012 * std::cos(h);
    oy += 0.012 * std::sin(h);
    auto t0 = Clock::now();
    sum.advance(ox, oy, h, true, s);
    filter.predict(0.012, turn, false, s);
    auto t1 = Clock::now();
    SpatialUncertaintyMap copy = sum;
    copy.flush(s);
    auto t2 = Clock::now();
    grow_us += us(t0, t1, 1);
    flush_us += us(t1, t2, 1);
    if (i % 5 == 0) {  // a frame every 0.5 s: one identification of each class
      const Vec2 post(x + 8.0, y + 3.0), corner(x + 12.0, y - 4.0);
      const Vec2 c(x + offset.x() * std::cos(h), y + offset.x() * std::sin(h));
      const double b = std::atan2(post.y() - c.y(), post.x() - c.x()) - h;
      const double bc = std::atan2(corner.y() - c.y(), corner.x() - c.x()) - h, rc = (corner - c).norm();
      sum.flush(s);
      auto a = Clock::now();
      SpatialUncertaintyMap trial = sum;
      refused += trial.reduceBearing(post, b, 0.012, offset) == SpatialUncertaintyMap::Outcome::kContradiction;
      PoseFilter f = filter;
      f.updateBearing(post, offset, b, 0.012);
      auto z = Clock::now();
      bearing_us += us(a, z, 1);
      ++bearings;
      sum = trial;
      filter = f;
      a = Clock::now();
      trial = sum;
      refused += trial.reduceRangeBearing(corner, bc, 0.012, rc - 0.3, rc + 0.3, offset) ==
                 SpatialUncertaintyMap::Outcome::kContradiction;
      f = filter;
      f.updateBearing(corner, offset, bc, 0.012);
      f.updateRange(corner, offset, rc - 0.3, rc + 0.3);
      z = Clock::now();
      range_us += us(a, z, 1);
      ++ranges;
      sum = trial;
      filter = f;
      const Vec2 ea(x - 20.0, -4.0), eb(x + 20.0, -4.0);
      a = Clock::now();
      trial = sum;
      refused += trial.reduceLine(ea, eb, c.y() + 4.0, 0.05, -h, 0.01, offset) ==
                 SpatialUncertaintyMap::Outcome::kContradiction;
      f = filter;
      f.updateLine(ea, eb, offset, c.y() + 4.0, 0.05, -h, 0.01);
      z = Clock::now();
      line_us += us(a, z, 1);
      ++lines;
      sum = trial;
      filter = f;
    }
  }
  std::printf("%d odometry ticks, %d frames (%d identifications refused): map %zu vertices, %.3f m^2 at the end\n",
              ticks, bearings, refused, sum.region().polygon.size(), sum.area());
  std::printf("per tick: growth + prediction %.2f us, the published copy flushed %.2f us\n", grow_us / ticks,
              flush_us / ticks);
  std::printf("per identification (map + filter): Class I %.1f us, Class II %.1f us, Class III %.1f us\n",
              bearing_us / bearings, range_us / ranges, line_us / lines);
  return 0;
}
