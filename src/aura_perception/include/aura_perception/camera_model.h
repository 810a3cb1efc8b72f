// The camera of the DRV as a pinhole (digest ch3 G15, ch6 §7.5: the 1987 calibration matrix is a
// free DLT fit, not a clean camera, so simulation and prediction share an explicit pinhole with
// known intrinsics). One model for everything that projects: the simulator renders through it,
// the Expecter predicts windows with it, and the reductions turn image lines into bearings,
// ranges and ground lines with it. ROS-free.
//
// Frames (REP 103/105): map x east, y north, z up; base_footprint on the floor under the robot's
// centre, x forward; camera_link x forward, y left, z up (pitch > 0 looks down); the optical
// frame x right, y down, z along the optical axis. Pixels: u right, v down, origin at the top
// left, pixel centres at integer coordinates (OpenCV and sensor_msgs/CameraInfo).
#pragma once

#include <Eigen/Core>

#include <optional>

namespace aura {
namespace vision {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Intrinsics {
  int width = 256, height = 256;  // pixels
  double fx = 0.0, fy = 0.0;      // pixels per unit of tangent
  double cx = 0.0, cy = 0.0;      // principal point, pixels

  // A camera of horizontal field of view `hfov` (rad) whose pixels are `aspect` (height over
  // width) times as tall as wide, principal point in the middle of the image.
  static Intrinsics fromHorizontalFov(int width, int height, double hfov, double aspect = 1.0);
  // The same field of view sampled at another resolution (the 512x480 digitized frame averaged
  // to the 256x256 processed one, L2888: the pixels are then not square).
  Intrinsics scaled(int new_width, int new_height) const;
  Mat3 K() const;
  double horizontalFov() const;
  double verticalFov() const;
  bool inside(double u, double v) const { return u >= -0.5 && v >= -0.5 && u <= width - 0.5 && v <= height - 0.5; }
};

// Where the camera sits on the robot: camera_link in base_footprint.
struct CameraMount {
  Vec3 position = Vec3::Zero();  // m, base_footprint frame
  double yaw = 0.0, pitch = 0.0, roll = 0.0;  // rad, URDF rpy (pitch > 0 looks down)
};

// The camera's pose in the map frame: the optical centre and the optical frame's axes.
struct CameraPose {
  Vec3 position = Vec3::Zero();                  // m, map frame
  Mat3 world_from_optical = Mat3::Identity();    // columns: the optical x, y, z axes in map

  // The camera of a robot standing at (x, y) with heading yaw (map frame, rad).
  static CameraPose fromRobot(double x, double y, double yaw, const CameraMount& mount);
  // yaw, pitch, roll (rad, REP 103) of camera_link in the map frame.
  Vec3 linkRpy() const;
};

struct Projection {
  double u = 0.0, v = 0.0;  // pixels
  double depth = 0.0;       // m along the optical axis
};

class PinholeCamera {
 public:
  PinholeCamera() = default;
  PinholeCamera(const Intrinsics& k, const CameraPose& pose) : k_(k), pose_(pose) {}

  const Intrinsics& intrinsics() const { return k_; }
  const CameraPose& pose() const { return pose_; }

  // Pixel and depth of a map point; nothing when it lies closer than `near` in front of the
  // optical centre (behind the camera). The pixel may be outside the image.
  std::optional<Projection> project(const Vec3& world, double near = 1e-3) const;
  // The map point in the optical frame.
  Vec3 toOptical(const Vec3& world) const;
  // Unit direction (map frame) of the ray through a pixel.
  Vec3 ray(double u, double v) const;
  // Where the ray through a pixel meets the ground plane z = 0 (map frame); nothing when the
  // ray does not go down.
  std::optional<Vec2> groundPoint(double u, double v) const;

  // The map bearing (rad, counter-clockwise from x) of a vertical world line whose image runs
  // through pixels a and b: the plane through the optical centre and the image line holds the
  // vertical line; its horizontal direction that faces forward is the bearing. Nothing when the
  // image line is (nearly) the image of a horizontal direction (no vertical line makes it).
  std::optional<double> verticalLineBearing(const Vec2& a, const Vec2& b) const;

 private:
  Intrinsics k_;
  CameraPose pose_;
};

}  // namespace vision
}  // namespace aura
