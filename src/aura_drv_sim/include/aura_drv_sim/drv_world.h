// The simulated world of the DRV in ODE, ROS-free: the map's border and obstacles and the
// world's unmodeled obstacles as static walls of their height, moving obstacles as kinematic
// bodies following their waypoints, and the robot as a dynamic body held to the floor plane
// whose drive motors have a finite force, so that a wall really stops it. It is also the
// RayCaster the sonar plugins ping through (ODE ray geoms against the same shapes).
#pragma once

#include "aura_cartographer/map_file.h"
#include "aura_drv_sim/robot_model.h"
#include "aura_drv_sim/sonar_plugin.h"

#include <Eigen/Core>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace aura {
namespace drv {

struct WorldParams {
  double wall_thickness = 0.1;        // m, the boxes that make each polygon edge
  double traction = 0.5;              // tyre friction coefficient: drive force limit = traction m g
  double emergency_force = 1.0e5;     // N: killdrive stops the body within one step
  double contact_friction = 0.3;      // robot against walls
  double contact_release_time = 0.25; // s apart before touching the same thing counts again
  // m/s: the fastest ODE may push two bodies apart to undo a penetration. Without a bound a robot
  // squeezed between a walking (kinematic, infinitely heavy) pedestrian and a cone was thrown
  // out at 35 m/s and, outdoors where no wall stops it, 250 m off the map.
  double max_correcting_velocity = 0.5;
};

struct ContactEvent {
  std::string other;       // name of what was hit
  std::string kind;        // border | obstacle | unmodeled | moving
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   // m, map frame
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit, from the obstacle toward the robot
  double depth = 0.0;      // m
  double speed = 0.0;      // m/s of the robot at contact
};

struct Pose2D {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

class DrvWorld : public RayCaster {
 public:
  DrvWorld(const ltm::WorldFile& world, const RobotModel& robot, const WorldParams& params = WorldParams());
  ~DrvWorld() override;
  DrvWorld(const DrvWorld&) = delete;
  DrvWorld& operator=(const DrvWorld&) = delete;

  // The body velocity the motors drive toward, in base_link (forward, lateral m/s; yaw rate
  // rad/s). emergency: the stop is forced within this step (killdrive / panic).
  void setBodyVelocity(double forward, double lateral, double yaw_rate, bool emergency);
  // Advance by dt: kinematic obstacles move, contacts are found and the body is integrated.
  void step(double dt);

  Pose2D robotPose() const;                  // map frame
  Eigen::Vector3d robotVelocity() const;     // vx, vy (m/s, map frame), yaw rate (rad/s)
  double time() const { return time_; }
  // Contacts that began during the last step (one per obstacle).
  const std::vector<ContactEvent>& newContacts() const { return new_contacts_; }
  // Names of everything touching the robot now.
  const std::set<std::string>& touching() const { return touching_; }
  // Where the moving obstacles are now (m, map frame), in world-file order.
  std::vector<Eigen::Vector2d> movingObstaclePositions() const;

  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector2d& direction, double max_range) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double time_ = 0.0;
  double time_base_ = 0.0, step_dt_ = 0.0;  // time_ = time_base_ + steps_ * step_dt_
  long steps_ = 0;
  std::vector<ContactEvent> new_contacts_;
  std::set<std::string> touching_;
};

}  // namespace drv
}  // namespace aura
