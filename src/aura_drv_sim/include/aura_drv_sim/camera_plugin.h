// The camera-plugin interface of the simulated DRV: one instance per <aura_camera> of the URDF,
// loaded through pluginlib by the name the URDF gives, as the sonars are. ROS-free, so a camera
// model is unit-tested against plain geometry.
#pragma once

#include "aura_cartographer/map_file.h"
#include "aura_drv_sim/robot_model.h"
#include "aura_perception/camera_model.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace aura {
namespace drv {

// The camera's mount as the camera model takes it, from the URDF's <aura_camera>.
inline vision::CameraMount cameraMount(const SensorMount& m) {
  vision::CameraMount c;
  c.position = m.position;
  c.yaw = m.yaw;
  c.pitch = m.pitch;
  c.roll = m.roll;
  return c;
}

struct CameraFrame {
  cv::Mat image;  // CV_8UC1 at the published (processed) resolution
  cv::Mat depth;  // CV_32FC1, m along the optical axis, +inf where nothing is; same resolution
};

class CameraPlugin {
 public:
  virtual ~CameraPlugin() = default;
  // name: the camera's name; params: the <param> children of its <aura_camera>; world: what it
  // sees; seed: the run's seed, from which the plugin derives its own noise stream.
  virtual void initialize(const std::string& name, const std::map<std::string, std::string>& params,
                          const ltm::WorldFile& world, std::uint32_t seed) = 0;
  virtual double rate() const = 0;                         // Hz
  virtual const vision::Intrinsics& intrinsics() const = 0;  // of the published image
  // The frame taken from `pose` (map frame) with the moving obstacles at `moving` (world order);
  // `index` numbers the frames of the run (the noise of frame i is the same in every run).
  virtual CameraFrame capture(const vision::CameraPose& pose, const std::vector<Eigen::Vector2d>& moving,
                              std::uint64_t index) = 0;
};

}  // namespace drv
}  // namespace aura
