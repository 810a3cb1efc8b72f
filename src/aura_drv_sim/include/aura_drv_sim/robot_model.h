// What the simulator takes from the robot's URDF (parsed with urdfdom): the body it collides
// with, its mass, the wheels and lower body it animates, and every sensor mount with the name of
// the plugin that simulates it. Nothing of the robot's shape lives in the simulator's code.
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace aura {
namespace drv {

struct SensorMount {
  std::string name;    // <aura_sensor name> or <aura_camera name>
  std::string link;    // the URDF link it sits on (its frame)
  std::string plugin;  // pluginlib class name, e.g. aura_drv_sim/PolaroidSonar
  std::string frame;   // the frame its data are in: the link, or a camera's optical_frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, in base_link
  double yaw = 0.0;                                     // rad, in base_link
  double pitch = 0.0, roll = 0.0;                       // rad, in base_link (URDF rpy)
  std::map<std::string, std::string> params;
};

struct RobotModel {
  std::string name;
  double body_radius = 0.0;  // m, base_link's collision cylinder
  double body_height = 0.0;  // m
  double mass = 0.0;         // kg
  double inertia_z = 0.0;    // kg m^2
  std::vector<std::string> wheel_joints;  // continuous joints rolling with the drive
  double wheel_radius = 0.0;              // m
  std::string lower_body_joint;           // continuous joint held against the steering ('' if none)
  std::vector<SensorMount> sensors;       // <aura_sensor>s (the sonar ring), in URDF order
  std::vector<SensorMount> cameras;       // <aura_camera>s, in URDF order
};

// Throws std::runtime_error naming what is missing or wrong.
RobotModel parseRobotModel(const std::string& urdf_xml);
// The same from a URDF file; a file that cannot be read is an error naming it.
RobotModel loadRobotModel(const std::string& urdf_path);

}  // namespace drv
}  // namespace aura
