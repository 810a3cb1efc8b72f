// The find-landmark SI on synthetic frames drawn through the camera model: a dark post on a sky
// and ground, a building corner, a grass edge along a sidewalk. It must hibernate out of range,
// confirm a discovery over frames before identifying, and read the bearing, the range and the
// ground line back within the tolerances it states.
#include "aura_perception/landmark_finder.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <utility>

using namespace aura::vision;
using aura::uncertainty::PoseRegion;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

CameraMount drvMount() {
  CameraMount m;
  m.position = Vec3(0.36576, 0.0, 1.18872);
  m.pitch = 10.0 * kDeg;
  return m;
}

Intrinsics drvIntrinsics() { return Intrinsics::fromHorizontalFov(512, 480, 48.0 * kDeg).scaled(256, 256); }

// Sky above the horizon, concrete below; `grass_left_of` paints the ground left of the line y =
// that value (map frame) darker. Ground by back-projecting each pixel.
cv::Mat background(const PinholeCamera& cam, double grass_above_y = 1e9) {
  const Intrinsics& k = cam.intrinsics();
  cv::Mat img(k.height, k.width, CV_8UC1);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      auto g = cam.groundPoint(u, v);
      img.at<uint8_t>(v, u) = !g ? 200 : (g->y() > grass_above_y ? 80 : 150);
    }
  return img;
}

// A vertical post of radius r at (x, y) from z0 to z1, filled dark.
void drawPost(cv::Mat& img, const PinholeCamera& cam, const Vec2& at, double r, double z0, double z1, uint8_t grey) {
  const Vec3 c = cam.pose().position;
  const Vec2 to = (at - Vec2(c.x(), c.y())).normalized(), side(-to.y(), to.x());
  std::vector<cv::Point> poly;
  for (const Vec3& p : {Vec3(at.x() + r * side.x(), at.y() + r * side.y(), z0), Vec3(at.x() + r * side.x(), at.y() + r * side.y(), z1),
                        Vec3(at.x() - r * side.x(), at.y() - r * side.y(), z1), Vec3(at.x() - r * side.x(), at.y() - r * side.y(), z0)}) {
    auto q = cam.project(p);
    ASSERT_TRUE(q.has_value());
    poly.emplace_back(static_cast<int>(std::lround(q->u * 16)), static_cast<int>(std::lround(q->v * 16)));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(grey), cv::LINE_AA, 4);
}

PoseRegion box(const Vec2& c, double half, double heading, double dh) {
  PoseRegion r;
  r.polygon = {c + Vec2(-half, -half), c + Vec2(half, -half), c + Vec2(half, half), c + Vec2(-half, half)};
  r.center = c;
  r.heading = heading;
  r.cw = r.ccw = dh;
  return r;
}

auto noOcclusion = [](const Vec2&, const Vec2&) { return false; };

FrameContext ctx(const cv::Mat& img, const PoseRegion& sum) {
  FrameContext f;
  f.image = img;
  f.sum = sum;
  f.intrinsics = drvIntrinsics();
  f.mount = drvMount();
  return f;
}

aura::ltm::Landmark lamppost(const Vec2& at) {
  aura::ltm::Landmark l;
  l.name = "LAMPPOST";
  l.cls = "lamppost";
  l.position = at;
  l.height = 3.66;
  l.radius = 0.15;
  return l;
}

}  // namespace

TEST(FindLandmark, APostIsConfirmedThenIdentifiedWithItsBearing) {
  const Vec2 truth(0.0, 0.0);
  const double heading = 0.0;
  const PinholeCamera cam(drvIntrinsics(), CameraPose::fromRobot(truth.x(), truth.y(), heading, drvMount()));
  cv::Mat img = background(cam);
  const Vec2 post(10.0, 2.0);
  drawPost(img, cam, post, 0.15, 0.0, 3.66, 50);
  FindLandmarkSI si("lp", lamppost(post), 0.7);
  FinderParams p;
  FastLineFinder flf;
  // The map believes the robot 0.2 m off and 2 deg off; the window must still hold the post.
  const PoseRegion sum = box(Vec2(0.2, -0.1), 0.5, 2.0 * kDeg, 4.0 * kDeg);
  Sighting s1 = si.look(ctx(img, sum), p, flf, noOcclusion);
  EXPECT_TRUE(s1.searched);
  EXPECT_TRUE(s1.found);
  EXPECT_FALSE(s1.identified) << "one frame is not enough to confirm a discovery (activation 0.5 < 0.7)";
  Sighting s2 = si.look(ctx(img, sum), p, flf, noOcclusion);
  ASSERT_TRUE(s2.identified);
  EXPECT_TRUE(si.tracking());
  EXPECT_EQ(s2.uncertainty_class, 1);
  EXPECT_EQ(s2.lines.size(), 2u) << "a post is a pair of opposite edges";
  const Vec2 sensor = truth + s2.sensor;
  const double true_bearing = std::atan2(post.y() - sensor.y(), post.x() - sensor.x()) - heading;
  EXPECT_LT(std::fabs(s2.bearing - true_bearing), s2.bearing_tolerance);
  EXPECT_LT(std::fabs(s2.bearing - true_bearing), 0.5 * kDeg);
}

TEST(FindLandmark, HibernatesOutOfRangeAndMissesWhatIsNotThere) {
  const PinholeCamera cam(drvIntrinsics(), CameraPose::fromRobot(0, 0, 0, drvMount()));
  const cv::Mat img = background(cam);  // no post drawn
  FinderParams p;
  FastLineFinder flf;
  FindLandmarkSI far("far", lamppost(Vec2(60.0, 0.0)), 0.7);
  Sighting s = far.look(ctx(img, box(Vec2(0, 0), 0.3, 0, 0.02)), p, flf, noOcclusion);
  EXPECT_FALSE(s.active) << "60 m is beyond the default 25 m activation range";
  FindLandmarkSI near("near", lamppost(Vec2(8.0, 1.0)), 0.7);
  s = near.look(ctx(img, box(Vec2(0, 0), 0.3, 0, 0.02)), p, flf, noOcclusion);
  EXPECT_TRUE(s.searched);
  EXPECT_FALSE(s.found);
  EXPECT_TRUE(s.missed);
  // Occluded by a building in LTM: searched, not counted as missed.
  s = near.look(ctx(img, box(Vec2(0, 0), 0.3, 0, 0.02)), p, flf, [](const Vec2&, const Vec2&) { return true; });
  EXPECT_TRUE(s.searched);
  EXPECT_FALSE(s.missed);
}

TEST(FindLandmark, ABuildingCornerGivesABearingAndARange) {
  const PinholeCamera cam(drvIntrinsics(), CameraPose::fromRobot(0, 0, 0, drvMount()));
  cv::Mat img = background(cam);
  // A building face seen corner-on: its corner at (12, 3), 9 m tall, the face running away to +y.
  const Vec2 corner(12.0, 3.0);
  std::vector<cv::Point> poly;
  for (const Vec3& p : {Vec3(12, 3, 0), Vec3(12, 3, 9), Vec3(12, 30, 9), Vec3(12, 30, 0)}) {
    auto q = cam.project(p);
    ASSERT_TRUE(q.has_value());
    poly.emplace_back(static_cast<int>(std::lround(q->u * 16)), static_cast<int>(std::lround(q->v * 16)));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(110), cv::LINE_AA, 4);
  aura::ltm::Landmark l;
  l.name = "CORNER";
  l.cls = "building_corner";
  l.position = corner;
  l.height = 9.0;
  FindLandmarkSI si("c", l, 0.4);
  FinderParams p;
  FastLineFinder flf;
  const Sighting s = si.look(ctx(img, box(Vec2(0, 0), 0.3, 0, 2 * kDeg)), p, flf, noOcclusion);
  ASSERT_TRUE(s.identified);
  EXPECT_EQ(s.uncertainty_class, 2);
  const Vec2 to = corner - s.sensor;
  EXPECT_LT(std::fabs(s.bearing - std::atan2(to.y(), to.x())), s.bearing_tolerance);
  ASSERT_GT(s.range_max, 0.0) << "the corner's base is in view: a range";
  EXPECT_LE(s.range_min, to.norm());
  EXPECT_GE(s.range_max, to.norm());
  // The base's row within 3 px above and 6 px below (a line stops short of a junction): 9 rows
  // of the ground 12 m off span about 3.5 m of range.
  EXPECT_LT(s.range_max - s.range_min, 4.0);
}

// Two building corners the heading's uncertainty cannot tell apart one by one: each is matched as
// part of the pair (the one shift that puts both predictions on lines), a line off by the
// heading's error included; alone in the image, neither is taken for the other.
TEST(FindLandmark, CrowdedCornersAreMatchedTogetherOrNotAtAll) {
  const double heading = 2.0 * kDeg;  // the true heading; the map believes 0
  const PinholeCamera cam(drvIntrinsics(), CameraPose::fromRobot(0, 0, heading, drvMount()));
  auto face = [&](cv::Mat& img, const Vec3& a, const Vec3& b, uint8_t grey) {
    std::vector<cv::Point> poly;
    for (const Vec3& p : {a, Vec3(a.x(), a.y(), 9), Vec3(b.x(), b.y(), 9), b}) {
      auto q = cam.project(p);
      ASSERT_TRUE(q.has_value());
      poly.emplace_back(static_cast<int>(std::lround(q->u * 16)), static_cast<int>(std::lround(q->v * 16)));
    }
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(grey), cv::LINE_AA, 4);
  };
  const Vec2 left(12.0, 1.2), right(14.0, 0.2);
  cv::Mat both = background(cam);
  face(both, Vec3(12, 1.2, 0), Vec3(12, 30, 0), 110);
  face(both, Vec3(14, 0.2, 0), Vec3(14, -30, 0), 90);
  cv::Mat alone = background(cam);
  face(alone, Vec3(12, 1.2, 0), Vec3(12, 30, 0), 110);
  aura::ltm::Landmark l;
  l.cls = "building_corner";
  l.height = 9.0;
  FinderParams p;
  FastLineFinder flf;
  auto look = [&](const cv::Mat& img, const Vec2& at, const Vec2& other) {
    l.position = at;
    FindLandmarkSI si("c", l, 0.4);
    FrameContext f = ctx(img, box(Vec2(0, 0), 0.2, 0, 6 * kDeg));
    f.covariance = Eigen::Vector3d(0.01, 0.01, std::pow(1.5 * kDeg, 2)).asDiagonal();
    f.verticals = {at, other};
    return si.look(f, p, flf, noOcclusion);
  };
  for (const auto& [at, other] : {std::pair<Vec2, Vec2>{left, right}, std::pair<Vec2, Vec2>{right, left}}) {
    const Sighting s = look(both, at, other);
    ASSERT_TRUE(s.identified) << at.transpose();
    const Vec2 to = at - s.sensor;
    EXPECT_LT(std::fabs(s.bearing - (std::atan2(to.y(), to.x()) - heading)), 0.5 * kDeg) << at.transpose();
  }
  const Sighting s = look(alone, left, right);
  EXPECT_FALSE(s.found) << "one line, two corners it could be";
  EXPECT_FALSE(s.missed);
}

TEST(FindLandmark, AGrassEdgeGivesTheRobotsDistanceAndHeadingFromIt) {
  // The robot 2 m right of the edge y = 2 (grass beyond), heading 5 deg toward it.
  const double heading = 5.0 * kDeg;
  const PinholeCamera cam(drvIntrinsics(), CameraPose::fromRobot(0, 0, heading, drvMount()));
  const cv::Mat img = background(cam, 2.0);
  aura::ltm::Landmark l;
  l.name = "EDGE";
  l.cls = "path_edge";
  l.segment = {Vec2(-10, 2), Vec2(40, 2)};
  l.position = 0.5 * (l.segment[0] + l.segment[1]);
  FindLandmarkSI si("e", l, 0.4);
  FinderParams p;
  FastLineFinder flf;
  const Sighting s = si.look(ctx(img, box(Vec2(0.1, -0.1), 0.3, 3 * kDeg, 4 * kDeg)), p, flf, noOcclusion);
  ASSERT_TRUE(s.identified);
  EXPECT_EQ(s.uncertainty_class, 3);
  // The sensor (0.37 m ahead, rotated by the heading) is 2 - 0.37 sin(5 deg) m to the right of
  // the line running +x: its signed distance (left positive) is negative.
  const Vec2 sensor_map(0.36576 * std::cos(heading), 0.36576 * std::sin(heading));
  const double true_distance = -(2.0 - sensor_map.y());
  EXPECT_LT(std::fabs(s.line_distance - true_distance), s.line_distance_tolerance);
  EXPECT_LT(std::fabs(s.line_distance - true_distance), 0.1);
  EXPECT_LT(std::fabs(s.line_angle - (-heading)), s.line_angle_tolerance);
  EXPECT_LT(std::fabs(s.line_angle - (-heading)), 1.0 * kDeg);
}
