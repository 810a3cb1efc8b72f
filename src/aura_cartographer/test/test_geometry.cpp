#include "aura_cartographer/geometry.h"

#include <gtest/gtest.h>

using namespace aura::geom;

namespace {
Polygon square(double x0, double y0, double s) { return {{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}}; }
}  // namespace

TEST(Geometry, AreaAndOrientation) {
  Polygon p = square(0, 0, 2);
  EXPECT_DOUBLE_EQ(signedArea(p), 4.0);
  std::reverse(p.begin(), p.end());
  EXPECT_DOUBLE_EQ(signedArea(p), -4.0);
  EXPECT_TRUE(isCounterClockwise(counterClockwise(p)));
  EXPECT_DOUBLE_EQ(area(p), 4.0);
}

TEST(Geometry, SimplePolygons) {
  EXPECT_EQ(simplePolygonProblem(square(0, 0, 1), 1e-9), "");
  // Collinear vertices are fine.
  EXPECT_EQ(simplePolygonProblem({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}, 1e-9), "");
  // Bow tie.
  EXPECT_NE(simplePolygonProblem({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, 1e-9).find("not simple"), std::string::npos);
  // Too few vertices, repeated vertex, zero area, spike.
  EXPECT_NE(simplePolygonProblem({{0, 0}, {1, 1}}, 1e-9).find("at least 3"), std::string::npos);
  EXPECT_NE(simplePolygonProblem({{0, 0}, {1, 0}, {1, 0}, {0, 1}}, 1e-9).find("same point"), std::string::npos);
  EXPECT_NE(simplePolygonProblem({{0, 0}, {1, 0}, {2, 0}}, 1e-9).find("degenerate"), std::string::npos);
  EXPECT_NE(simplePolygonProblem({{0, 0}, {2, 0}, {1, 0}, {1, 1}}, 1e-9).find("degenerate"), std::string::npos);
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(simplePolygonProblem({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}, 1e-9).find("not simple"), std::string::npos);
}

TEST(Geometry, ContainmentAndOverlap) {
  const Polygon a = square(0, 0, 10), b = square(2, 2, 2), c = square(10, 0, 5), d = square(8, 8, 4);
  EXPECT_TRUE(strictlyInside(Vec2(1, 1), a));
  EXPECT_FALSE(strictlyInside(Vec2(0, 5), a));
  EXPECT_TRUE(coveredBy(Vec2(0, 5), a));
  EXPECT_TRUE(coveredBy(b, a));
  EXPECT_FALSE(coveredBy(d, a));
  EXPECT_NEAR(intersectionArea(a, c), 0.0, 1e-12);  // touching along an edge
  EXPECT_NEAR(intersectionArea(a, d), 4.0, 1e-12);
  EXPECT_NEAR(distanceToBoundary(Vec2(5, 3), a), 3.0, 1e-12);
  EXPECT_NEAR(distanceToBoundary(Vec2(13, 5), a), 3.0, 1e-12);
  EXPECT_TRUE(boundingBox(a).overlaps(boundingBox(c)));
  EXPECT_FALSE(boundingBox(b).overlaps(boundingBox(c)));
}
