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

TEST(Geometry, TriangulationCoversConcavePolygonsExactly) {
  // An L, a comb with collinear vertices, and a clockwise star: the triangles' areas add up to
  // the polygon's and every triangle lies inside it.
  const std::vector<Polygon> polys = {
      {Vec2(0, 0), Vec2(4, 0), Vec2(4, 1), Vec2(1, 1), Vec2(1, 3), Vec2(0, 3)},
      {Vec2(0, 0), Vec2(2, 0), Vec2(4, 0), Vec2(4, 3), Vec2(3, 3), Vec2(3, 1), Vec2(2, 1), Vec2(2, 3), Vec2(1, 3),
       Vec2(1, 1), Vec2(0, 1)},
      {Vec2(0, 3), Vec2(1, 1), Vec2(3, 1), Vec2(1.5, 0), Vec2(2, -2), Vec2(0, -1), Vec2(-2, -2), Vec2(-1.5, 0),
       Vec2(-3, 1), Vec2(-1, 1)},
  };
  for (const Polygon& p : polys) {
    const auto tris = triangulate(p);
    double sum = 0.0;
    for (const auto& t : tris) {
      const Polygon tp{t[0], t[1], t[2]};
      EXPECT_GT(signedArea(tp), 0.0);
      sum += area(tp);
      EXPECT_TRUE(coveredBy((t[0] + t[1] + t[2]) / 3.0, p));
    }
    EXPECT_NEAR(sum, area(p), 1e-9);
  }
}
