// The Polaroid laboratory-grade transducer of the DRV's ring (L2826, L2892; digest ch6 sec. 6.1):
// readings 0.9-25.5 ft in 0.1 ft steps, 0.9 ft meaning imminent collision, no echo reported as
// the maximum. Beam: a cone sampled by several rays, the nearest valid echo reported; a ray that
// meets a surface beyond the critical incidence angle is reflected away (specular "bank shot",
// L2862) and returns nothing. Seeded Gaussian range noise.
#pragma once

#include "aura_drv_sim/sonar_plugin.h"

#include <random>

namespace aura {
namespace drv {

struct PolaroidConfig {
  double field_of_view = 30.0 * 3.14159265358979323846 / 180.0;  // rad; not in the text (REC 30 deg)
  int rays = 7;                                 // rays sampling the cone
  double min_range = 0.9 * 0.3048;              // m, L3551
  double max_range = 25.5 * 0.3048;             // m, L2826
  double resolution = 0.1 * 0.3048;             // m, L2826
  double max_incidence = 60.0 * 3.14159265358979323846 / 180.0;  // rad; critical angle, not in the text
  double noise_stddev = 0.05 * 0.3048;          // m; not in the text
  double speed_of_sound = 343.0;                // m/s at 20 C (no temperature compensation, L2826)
  int bank = 0;                                 // 0..2: three interleaved banks of 8 (L2892)
};

class PolaroidSonar : public SonarPlugin {
 public:
  PolaroidSonar() = default;
  explicit PolaroidSonar(const PolaroidConfig& c, std::uint32_t seed = 0) : config_(c), rng_(seed) {}

  void initialize(const std::string& name, const std::map<std::string, std::string>& params,
                  std::uint32_t seed) override;
  SonarReading measure(const RayCaster& world, const Eigen::Vector3d& origin, double yaw) override;
  double minRange() const override { return config_.min_range; }
  double maxRange() const override { return config_.max_range; }
  double fieldOfView() const override { return config_.field_of_view; }
  double pingDuration() const override { return 2.0 * config_.max_range / config_.speed_of_sound; }
  int bank() const override { return config_.bank; }
  const PolaroidConfig& config() const { return config_; }

  // What the sensor reports for a true echo distance (noise-free): quantized, clamped.
  double quantize(double range) const;

 private:
  PolaroidConfig config_;
  std::mt19937 rng_;
};

}  // namespace drv
}  // namespace aura
