#include "aura_perception/camera_model.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace aura {
namespace vision {

namespace {

// camera_link (x forward, y left, z up) from the optical frame (x right, y down, z forward).
Mat3 linkFromOptical() {
  Mat3 r;
  r << 0, 0, 1,
      -1, 0, 0,
       0, -1, 0;
  return r;
}

Mat3 rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Intrinsics Intrinsics::fromHorizontalFov(int width, int height, double hfov, double aspect) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov);
  k.fy = k.fx / aspect;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Intrinsics Intrinsics::scaled(int new_width, int new_height) const {
  const double sx = static_cast<double>(new_width) / width, sy = static_cast<double>(new_height) / height;
  Intrinsics k;
  k.width = new_width;
  k.height = new_height;
  k.fx = fx * sx;
  k.fy = fy * sy;
  // Pixel centres sit at integers: the image spans [-0.5, width - 0.5] at either resolution.
  k.cx = (cx + 0.5) * sx - 0.5;
  k.cy = (cy + 0.5) * sy - 0.5;
  return k;
}

Mat3 Intrinsics::K() const {
  Mat3 k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

double Intrinsics::horizontalFov() const { return 2.0 * std::atan(0.5 * width / fx); }
double Intrinsics::verticalFov() const { return 2.0 * std::atan(0.5 * height / fy); }

CameraPose CameraPose::fromRobot(double x, double y, double yaw, const CameraMount& m) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  CameraPose p;
  p.position = Vec3(x + c * m.position.x() - s * m.position.y(), y + s * m.position.x() + c * m.position.y(),
                    m.position.z());
  p.world_from_optical = rpy(m.roll, m.pitch, yaw + m.yaw) * linkFromOptical();
  return p;
}

Vec3 CameraPose::linkRpy() const {
  const Mat3 link = world_from_optical * linkFromOptical().transpose();
  const double yaw = std::atan2(link(1, 0), link(0, 0));
  const double pitch = std::asin(std::clamp(-link(2, 0), -1.0, 1.0));
  const double roll = std::atan2(link(2, 1), link(2, 2));
  return Vec3(yaw, pitch, roll);
}

Vec3 PinholeCamera::toOptical(const Vec3& world) const {
  return pose_.world_from_optical.transpose() * (world - pose_.position);
}

std::optional<Projection> PinholeCamera::project(const Vec3& world, double near) const {
  const Vec3 p = toOptical(world);
  if (p.z() < near) return std::nullopt;
  return Projection{k_.fx * p.x() / p.z() + k_.cx, k_.fy * p.y() / p.z() + k_.cy, p.z()};
}

Vec3 PinholeCamera::ray(double u, double v) const {
  const Vec3 d((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy, 1.0);
  return (pose_.world_from_optical * d).normalized();
}

std::optional<Vec2> PinholeCamera::groundPoint(double u, double v) const {
  const Vec3 d = ray(u, v);
  if (d.z() > -1e-9) return std::nullopt;
  const double t = -pose_.position.z() / d.z();
  return Vec2(pose_.position.x() + t * d.x(), pose_.position.y() + t * d.y());
}

std::optional<double> PinholeCamera::verticalLineBearing(const Vec2& a, const Vec2& b) const {
  const Vec3 ra = ray(a.x(), a.y()), rb = ray(b.x(), b.y());
  const Vec3 n = ra.cross(rb);
  Vec3 d = n.cross(Vec3::UnitZ());
  // The plane is nearly horizontal: the image line is the image of a horizontal direction.
  if (d.norm() < 1e-6 * n.norm() || n.norm() < 1e-12) return std::nullopt;
  const Vec3 mid = (ra + rb).normalized();
  if (d.x() * mid.x() + d.y() * mid.y() < 0) d = -d;
  return std::atan2(d.y(), d.x());
}

}  // namespace vision
}  // namespace aura
