// The sensor-plugin interface of the simulated DRV: one instance per sonar link of the URDF,
// loaded through pluginlib by the name the URDF gives (<aura_sensor plugin="...">). ROS-free, so
// a sensor model is unit-tested against plain geometry.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>

namespace aura {
namespace drv {

struct RayHit {
  bool hit = false;
  double range = 0.0;                        // m from the ray origin
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit surface normal in the plane (any sign)
  std::string object;                        // what was hit
};

// Casts one horizontal ray through the world.
class RayCaster {
 public:
  virtual ~RayCaster() = default;
  // origin: m, world frame (z = height above the floor); direction: unit, in the horizontal plane.
  virtual RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector2d& direction, double max_range) const = 0;
};

struct SonarReading {
  double range = 0.0;   // m, quantized and clamped as the sensor reports it
  bool echo = false;    // false when nothing came back (range is then the maximum)
  std::string object;   // what the reported echo came from ('' without echo)
};

class SonarPlugin {
 public:
  virtual ~SonarPlugin() = default;
  // name: the sensor's name (its link); params: the <param> children of its <aura_sensor>;
  // seed: the run's seed, from which the plugin derives its own noise stream.
  virtual void initialize(const std::string& name, const std::map<std::string, std::string>& params,
                          std::uint32_t seed) = 0;
  // One ping from a transducer at `origin` (world frame) facing `yaw` (rad, world frame).
  virtual SonarReading measure(const RayCaster& world, const Eigen::Vector3d& origin, double yaw) = 0;
  virtual double minRange() const = 0;      // m
  virtual double maxRange() const = 0;      // m
  virtual double fieldOfView() const = 0;   // rad, full cone width
  virtual double pingDuration() const = 0;  // s: round trip of sound to the maximum range
  virtual int bank() const = 0;             // firing bank of this transducer
};

}  // namespace drv
}  // namespace aura
