// The simulated camera's scene renderer: depths against the camera model's geometry, what hides
// what, the ground's terrain boundaries, the sky, near-plane clipping, moving obstacles,
// determinism and the visible true edges.
#include "aura_drv_sim/scene_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace aura;
using drv::Frame;
using drv::RenderParams;
using drv::SceneRenderer;
using drv::TrueEdge;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

ltm::WorldFile openWorld() {
  ltm::WorldFile w;
  w.map.border = {{-30, -30}, {30, -30}, {30, 30}, {-30, 30}};
  w.map.default_terrain = "concrete";
  w.border_walls = false;
  return w;
}

ltm::Obstacle box(const std::string& name, double x0, double y0, double x1, double y1, double h) {
  return ltm::Obstacle{name, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, h};
}

ltm::Landmark landmark(const std::string& name, const std::string& cls, Vector2d position, double height) {
  ltm::Landmark l;
  l.name = name;
  l.cls = cls;
  l.position = position;
  l.height = height;
  return l;
}

// No exposure change, no pixel noise: grey levels are the scene's own.
RenderParams quiet() {
  RenderParams p;
  p.exposure_noise = false;
  p.pixel_noise = false;
  return p;
}

// A camera on a robot at (x, y) heading yaw, `height` up, pitched down by `pitch`.
vision::PinholeCamera camera(double x, double y, double yaw, double height, double pitch, int w = 256, int h = 256) {
  vision::CameraMount m;
  m.position = Vector3d(0.0, 0.0, height);
  m.pitch = pitch;
  return vision::PinholeCamera(vision::Intrinsics::fromHorizontalFov(w, h, 48.0 * kDeg),
                               vision::CameraPose::fromRobot(x, y, yaw, m));
}

float depthAt(const Frame& f, double u, double v) {
  return f.depth.at<float>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u)));
}
int greyAt(const Frame& f, double u, double v) {
  return f.image.at<uint8_t>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u)));
}

// Mean grey of a small block around (u, v).
double meanGrey(const Frame& f, int u, int v, int r = 2) {
  double s = 0;
  int n = 0;
  for (int y = v - r; y <= v + r; ++y)
    for (int x = u - r; x <= u + r; ++x) s += f.image.at<uint8_t>(y, x), ++n;
  return s / n;
}

// Depth along the optical axis where the ray through (u, v) meets the plane n . X = d.
double rayPlaneDepth(const vision::PinholeCamera& cam, double u, double v, const Vector3d& n, double d) {
  const Vector3d r = cam.ray(u, v), c = cam.pose().position;
  const double t = (d - n.dot(c)) / n.dot(r);
  return cam.toOptical(c + t * r).z();
}

}  // namespace

TEST(SceneRenderer, GroundDepthIsTheCameraModelsGroundPoint) {
  const SceneRenderer r(openWorld(), quiet());
  const auto cam = camera(0.0, 0.0, 0.3, 1.2, 0.3);
  const Frame f = r.render(cam, {}, 1);
  ASSERT_EQ(f.image.type(), CV_8UC1);
  ASSERT_EQ(f.depth.type(), CV_32FC1);
  for (const Vector2d& px : {Vector2d(128, 200), Vector2d(10, 250), Vector2d(240, 140), Vector2d(77, 180)}) {
    const auto g = cam.groundPoint(px.x(), px.y());
    ASSERT_TRUE(g.has_value());
    const double expected = cam.toOptical(Vector3d(g->x(), g->y(), 0.0)).z();
    EXPECT_NEAR(depthAt(f, px.x(), px.y()), expected, 1e-5 * expected) << px.transpose();
  }
}

TEST(SceneRenderer, BoxFaceDepthIsItsDistanceAlongTheAxis) {
  ltm::WorldFile w = openWorld();
  w.map.obstacles.push_back(box("box", 5.0, -1.0, 6.0, 1.0, 2.0));
  const SceneRenderer r(w, quiet());
  const auto cam = camera(0.0, 0.0, 0.0, 1.0, 0.0);  // optical axis along map x
  const Frame f = r.render(cam, {}, 1);
  // The face x = 5 is square to the axis: the same depth at every pixel on it.
  for (const Vector2d& px : {Vector2d(127.5, 127.5), Vector2d(110, 100), Vector2d(150, 140)})
    EXPECT_NEAR(depthAt(f, px.x(), px.y()), 5.0, 1e-4) << px.transpose();
  // And a tilted camera sees it where the ray meets the plane.
  const auto tilted = camera(0.0, 0.3, 0.2, 1.0, 0.1);
  const Frame g = r.render(tilted, {}, 1);
  const auto p = tilted.project(Vector3d(5.0, 0.2, 1.0));
  ASSERT_TRUE(p.has_value());
  const int u = static_cast<int>(std::lround(p->u)), v = static_cast<int>(std::lround(p->v));
  EXPECT_NEAR(g.depth.at<float>(v, u), rayPlaneDepth(tilted, u, v, Vector3d::UnitX(), 5.0), 1e-4);
}

TEST(SceneRenderer, BoxCornerIsWhereTheCameraModelProjectsIt) {
  ltm::WorldFile w = openWorld();
  w.map.obstacles.push_back(box("box", 5.0, -1.0, 6.0, 1.0, 2.0));
  const SceneRenderer r(w, quiet());
  const auto cam = camera(0.0, 0.0, 0.0, 1.0, 0.0);
  const Frame f = r.render(cam, {}, 1);
  // Top right corner of the face toward the camera (-y is to the right).
  const auto c = cam.project(Vector3d(5.0, -1.0, 2.0));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(depthAt(f, c->u - 1.5, c->v + 1.5), 5.0, 1e-4);                  // inside
  EXPECT_GT(depthAt(f, c->u + 1.5, c->v + 1.5), 6.0);                          // right of it
  EXPECT_EQ(depthAt(f, c->u - 1.5, c->v - 1.5), std::numeric_limits<float>::infinity());  // above: sky
  // The box's image spans exactly the projected columns.
  const auto left = cam.project(Vector3d(5.0, 1.0, 1.0));
  int covered = 0;
  for (int u = 0; u < 256; ++u) covered += std::fabs(f.depth.at<float>(static_cast<int>(left->v), u) - 5.0f) < 1e-3f;
  EXPECT_NEAR(covered, c->u - left->u, 1.0);
}

TEST(SceneRenderer, NearBoxHidesFarBox) {
  ltm::WorldFile w = openWorld();
  w.map.obstacles.push_back(box("far", 12.0, -3.0, 13.0, 3.0, 4.0));
  w.map.obstacles.push_back(box("near", 5.0, -0.5, 5.5, 0.5, 1.5));
  const SceneRenderer r(w, quiet());
  const auto cam = camera(0.0, 0.0, 0.0, 1.0, 0.0);
  const Frame f = r.render(cam, {}, 1);
  EXPECT_NEAR(depthAt(f, 127.5, 127.5), 5.0, 1e-4);  // the near box, in front of the far one
  const auto beside = cam.project(Vector3d(12.0, 1.5, 1.0));
  EXPECT_NEAR(depthAt(f, beside->u, beside->v), 12.0, 1e-3);  // the far box beside the near one
  // Drawing order does not matter: the far box listed last gives the same frame.
  std::swap(w.map.obstacles[0], w.map.obstacles[1]);
  const Frame g = SceneRenderer(w, quiet()).render(cam, {}, 1);
  EXPECT_NEAR(depthAt(g, 127.5, 127.5), 5.0, 1e-4);
  EXPECT_EQ(cv::norm(f.image, g.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(f.depth, g.depth, cv::NORM_INF), 0.0);
}

TEST(SceneRenderer, TwoTerrainsDifferAcrossTheirBoundary) {
  ltm::WorldFile w = openWorld();
  w.map.regions.push_back(ltm::TerrainRegion{"lawn", "grass", {{5, -20}, {30, -20}, {30, 20}, {5, 20}}});
  const RenderParams p = quiet();
  const SceneRenderer r(w, p);
  const auto cam = camera(0.0, 0.0, 0.0, 1.2, 0.3);
  const Frame f = r.render(cam, {}, 1);
  const auto b = cam.project(Vector3d(5.0, 0.0, 0.0));  // the boundary x = 5 on the image's centre line
  ASSERT_TRUE(b.has_value());
  const int v = static_cast<int>(std::lround(b->v));
  const double concrete = meanGrey(f, 128, v + 6), grass = meanGrey(f, 128, v - 6);
  EXPECT_NEAR(concrete, p.terrain.at("concrete").grey, 8.0);
  EXPECT_NEAR(grass, p.terrain.at("grass").grey, 25.0);
  EXPECT_GT(concrete - grass, 40.0);
  // The step is sharp: one row each side of the boundary already differs.
  EXPECT_GT(std::abs(greyAt(f, 100, v + 1) - greyAt(f, 100, v - 2)), 30);
}

TEST(SceneRenderer, SkyAboveTheHorizon) {
  const RenderParams p = quiet();
  const SceneRenderer r(openWorld(), p);
  const auto cam = camera(0.0, 0.0, 0.0, 1.2, 0.0);  // level: the horizon is the middle row
  const Frame f = r.render(cam, {}, 1);
  for (int v : {0, 60, 120}) {
    EXPECT_EQ(f.depth.at<float>(v, 40), std::numeric_limits<float>::infinity());
    EXPECT_GE(greyAt(f, 40, v), p.sky_grey_horizon - 0.5);
    EXPECT_LE(greyAt(f, 40, v), p.sky_grey_zenith + 0.5);
  }
  EXPECT_GT(greyAt(f, 40, 0), greyAt(f, 40, 120));  // lighter higher up
  EXPECT_TRUE(std::isfinite(f.depth.at<float>(140, 40)));  // below it, ground
}

TEST(SceneRenderer, NearPlaneClippingFacingAWallAndAlongOne) {
  ltm::WorldFile w = openWorld();
  w.border_walls = true;  // a 60 m room, walls of border_wall_height
  const SceneRenderer r(w, quiet());
  // Facing the wall x = 30 from 0.3 m: every pixel is wall or floor, at the analytic depth.
  const auto facing = camera(29.7, 0.0, 0.0, 1.19, 0.0);
  const Frame f = r.render(facing, {}, 1);
  EXPECT_NEAR(depthAt(f, 127.5, 127.5), 0.3, 1e-5);
  for (int v = 0; v < 256; v += 15)
    for (int u = 0; u < 256; u += 15) {
      const double wall = rayPlaneDepth(facing, u, v, Vector3d::UnitX(), 30.0);
      ASSERT_NEAR(f.depth.at<float>(v, u), wall, 1e-4 * wall) << u << "," << v;
    }
  // Along the wall y = 30, 0.3 m from it: the wall's face reaches behind the camera and must be
  // clipped, not folded over the image.
  const auto along = camera(0.0, 29.7, 0.0, 1.19, 0.0);
  const Frame g = r.render(along, {}, 1);
  int wall_pixels = 0;
  for (int v = 0; v < 256; v += 5)
    for (int u = 0; u < 256; u += 5) {
      const Vector3d ray = along.ray(u, v);
      if (ray.y() <= 0.0) continue;
      const double t = (30.0 - along.pose().position.y()) / ray.y();
      const Vector3d hit = along.pose().position + t * ray;
      if (hit.z() > r.params().border_wall_height) {  // over the wall: the sky, nothing folded in
        EXPECT_EQ(g.depth.at<float>(v, u), std::numeric_limits<float>::infinity()) << u << "," << v;
        continue;
      }
      if (hit.z() < 0.0 || hit.x() > 30.0) continue;  // the floor, or the end wall in front
      ++wall_pixels;
      ASSERT_NEAR(g.depth.at<float>(v, u), along.toOptical(hit).z(), 1e-3 * along.toOptical(hit).z()) << u << "," << v;
    }
  EXPECT_GT(wall_pixels, 300);
}

TEST(SceneRenderer, MovingObstacleStandsWhereGiven) {
  ltm::WorldFile w = openWorld();
  ltm::MovingObstacle m;
  m.name = "walker";
  m.radius = 0.3;
  m.height = 1.7;
  w.moving_obstacles.push_back(m);
  const SceneRenderer r(w, quiet());
  const auto cam = camera(0.0, 0.0, 0.0, 1.2, 0.0);
  const auto at = cam.project(Vector3d(6.0, 1.0, 1.0));
  ASSERT_TRUE(at.has_value());
  const Frame there = r.render(cam, {Vector2d(6.0, 1.0)}, 1);
  EXPECT_NEAR(depthAt(there, at->u, at->v), 6.0 - 0.3, 0.02);  // its near side
  const Frame elsewhere = r.render(cam, {Vector2d(6.0, -1.0)}, 1);
  EXPECT_GT(depthAt(elsewhere, at->u, at->v), 20.0);
  const Frame none = r.render(cam, {}, 1);
  EXPECT_GT(depthAt(none, at->u, at->v), 20.0);
}

TEST(SceneRenderer, SameSeedSameBytesOtherSeedOtherBytes) {
  ltm::WorldFile w = openWorld();
  w.map.obstacles.push_back(box("box", 5.0, -1.0, 6.0, 1.0, 2.0));
  w.map.regions.push_back(ltm::TerrainRegion{"lawn", "grass", {{3, -20}, {30, -20}, {30, 20}, {3, 20}}});
  const auto cam = camera(0.0, 0.3, 0.1, 1.19, 0.17, 512, 480);
  const Frame a = SceneRenderer(w).render(cam, {}, 42);
  const Frame b = SceneRenderer(w).render(cam, {}, 42);
  const Frame c = SceneRenderer(w).render(cam, {}, 43);
  ASSERT_EQ(a.image.size(), cv::Size(512, 480));
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(std::memcmp(a.depth.data, b.depth.data, a.depth.total() * sizeof(float)), 0);
  EXPECT_GT(cv::countNonZero(a.image != c.image), 1000);
  // The noise is small: the same scene either way.
  EXPECT_LT(std::fabs(cv::mean(a.image)[0] - cv::mean(c.image)[0]), 12.0);
}

TEST(SceneRenderer, VisibleEdgesFindTheBoxCornersAndNotTheHiddenOnes) {
  ltm::WorldFile w = openWorld();
  w.map.obstacles.push_back(box("front", 5.0, -1.0, 6.0, 1.0, 3.0));
  w.map.obstacles.push_back(box("hidden", 10.5, -2.6, 11.5, -2.0, 1.0));  // wholly behind "front"
  const SceneRenderer r(w, quiet());
  // From beside the x axis two faces of "front" show: the corner between them is a crease.
  const auto cam = camera(0.0, 3.0, -0.45, 1.19, 0.17);
  const Frame f = r.render(cam, {}, 1);
  const std::vector<TrueEdge> edges = r.visibleEdges(cam, f, {}, 5.0);
  auto columnOf = [&](double x, double y) { return cam.project(Vector3d(x, y, 1.0))->u; };
  auto verticalAt = [&](const std::string& object, double u) {
    for (const TrueEdge& e : edges) {
      if (e.object != object || e.kind != "vertical_edge") continue;
      const double t = std::clamp((f.image.rows * 0.5 - e.a.y()) / (e.b.y() - e.a.y()), 0.0, 1.0);
      if (std::fabs(e.a.x() + t * (e.b.x() - e.a.x()) - u) < 2.0) return true;
    }
    return false;
  };
  // Is the corner (5, 1) of "front" in view and in front? It is the crease.
  EXPECT_TRUE(verticalAt("front", columnOf(5.0, 1.0)));
  EXPECT_TRUE(verticalAt("front", columnOf(5.0, -1.0)));  // silhouette against the sky
  EXPECT_TRUE(verticalAt("front", columnOf(6.0, 1.0)));   // silhouette
  EXPECT_FALSE(verticalAt("front", columnOf(6.0, -1.0)));  // the far corner, behind the box itself
  for (const TrueEdge& e : edges) EXPECT_NE(e.object, "hidden") << e.kind;
  // The same box alone shows its own corners.
  w.map.obstacles.erase(w.map.obstacles.begin());
  const SceneRenderer alone(w, quiet());
  const Frame g = alone.render(cam, {}, 1);
  bool seen = false;
  for (const TrueEdge& e : alone.visibleEdges(cam, g, {}, 5.0)) seen = seen || e.object == "hidden";
  EXPECT_TRUE(seen);
}

TEST(SceneRenderer, VisibleEdgesOfGroundAndCylinders) {
  ltm::WorldFile w = openWorld();
  w.map.regions.push_back(ltm::TerrainRegion{"lawn", "grass", {{6, -20}, {30, -20}, {30, 20}, {6, 20}}});
  w.map.landmarks.push_back(landmark("post", "lamppost", Vector2d(8.0, 1.0), 4.0));
  const SceneRenderer r(w, quiet());
  const auto cam = camera(0.0, 0.0, 0.0, 1.19, 0.17);
  const Frame f = r.render(cam, {}, 1);
  const std::vector<TrueEdge> edges = r.visibleEdges(cam, f, {}, 5.0);
  int boundary = 0, silhouettes = 0;
  const double v6 = cam.project(Vector3d(6.0, 0.0, 0.0))->v;
  for (const TrueEdge& e : edges) {
    if (e.kind == "terrain_boundary" && e.object == "lawn" && std::fabs(e.a.y() - v6) < 1.0 &&
        std::fabs(e.b.y() - v6) < 1.0) {
      ++boundary;
      EXPECT_GT(e.contrast, 30.0);
    }
    if (e.kind == "silhouette" && e.object == "post") ++silhouettes;
  }
  // The lawn's near edge x = 6, in front of the post.
  EXPECT_EQ(boundary, 1);
  EXPECT_EQ(silhouettes, 2);
}

TEST(SceneRenderer, PathEdgeOffABoundaryIsPaintedOnABoundaryIsNot) {
  ltm::WorldFile w = openWorld();
  ltm::Landmark stripe = landmark("stripe", "path_edge", Vector2d(6.0, 0.0), 0.0);
  stripe.segment = {Vector2d(6.0, -5.0), Vector2d(6.0, 5.0)};
  w.map.landmarks.push_back(stripe);
  const RenderParams p = quiet();
  const auto cam = camera(0.0, 0.0, 0.0, 1.19, 0.17);
  const double v = cam.project(Vector3d(6.0, 0.0, 0.0))->v;
  const Frame painted = SceneRenderer(w, p).render(cam, {}, 1);
  EXPECT_GT(greyAt(painted, 128, v) - meanGrey(painted, 128, static_cast<int>(v) + 8), 30);
  // Along a region's edge the boundary is the line: nothing is painted.
  w.map.regions.push_back(ltm::TerrainRegion{"lawn", "grass", {{6, -20}, {30, -20}, {30, 20}, {6, 20}}});
  const Frame plain = SceneRenderer(w, p).render(cam, {}, 1);
  EXPECT_LT(greyAt(plain, 128, v + 2), p.terrain.at("concrete").grey + 10);
  EXPECT_LT(greyAt(plain, 128, v - 2), p.terrain.at("grass").grey + 25);
}

TEST(SceneRenderer, DoorFrameIsADarkStripOnTheWall) {
  ltm::WorldFile w = openWorld();
  w.map.obstacles.push_back(box("wall", 5.0, -10.0, 5.15, 10.0, 2.7));
  w.map.landmarks.push_back(landmark("frame", "vertical_line", Vector2d(5.0, 0.5), 2.1));
  const RenderParams p = quiet();
  const SceneRenderer r(w, p);
  const auto cam = camera(0.0, 0.5, 0.0, 1.19, 0.0);
  const Frame f = r.render(cam, {}, 1);
  EXPECT_LT(greyAt(f, 127.5, 127.5), p.door_frame_albedo + 10);  // the strip
  EXPECT_GT(greyAt(f, 100, 127.5), p.door_frame_albedo + 40);    // the wall beside it
  EXPECT_NEAR(depthAt(f, 127.5, 127.5), 5.0 - 0.5 * p.door_frame_depth, 1e-4);
  int frame_edges = 0;
  for (const TrueEdge& e : r.visibleEdges(cam, f, {}, 5.0)) frame_edges += e.kind == "door_frame";
  EXPECT_EQ(frame_edges, 2);
}

TEST(SceneRenderer, AverageDownKeepsTheFieldOfView) {
  const SceneRenderer r(openWorld(), quiet());
  const auto big = camera(0.0, 0.0, 0.0, 1.19, 0.17, 512, 480);
  const Frame f = r.render(big, {}, 1);
  const cv::Mat small = drv::averageDown(f.image, 256, 256);
  const cv::Mat depth = drv::averageDownDepth(f.depth, 256, 256);
  ASSERT_EQ(small.size(), cv::Size(256, 256));
  ASSERT_EQ(depth.size(), cv::Size(256, 256));
  // Each target pixel takes the depth under its centre: compare with the scaled camera's ground.
  const vision::PinholeCamera scaled(big.intrinsics().scaled(256, 256), big.pose());
  const auto g = scaled.groundPoint(100, 200);
  ASSERT_TRUE(g.has_value());
  const double expected = scaled.toOptical(Vector3d(g->x(), g->y(), 0.0)).z();
  EXPECT_NEAR(depth.at<float>(200, 100), expected, 0.01 * expected);
}
