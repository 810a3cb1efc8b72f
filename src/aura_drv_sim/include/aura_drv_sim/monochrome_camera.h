// The DRV's Sony CCD camera (L1222, L2888): monochrome, digitized at 512 x 480 and averaged to
// 256 x 256 for processing (both parameters), a pinhole of a given horizontal field of view,
// rendered by the scene renderer. The plugin aura_drv_sim/MonochromeCamera.
//   params: digitized_width, digitized_height (px), width, height (px, published), hfov_deg,
//           rate (Hz), noise_sigma (grey levels), exposure_sigma (relative gain)
#pragma once

#include "aura_drv_sim/camera_plugin.h"
#include "aura_drv_sim/scene_renderer.h"

#include <memory>

namespace aura {
namespace drv {

class MonochromeCamera : public CameraPlugin {
 public:
  void initialize(const std::string& name, const std::map<std::string, std::string>& params,
                  const ltm::WorldFile& world, std::uint32_t seed) override;
  double rate() const override { return rate_; }
  const vision::Intrinsics& intrinsics() const override { return published_; }
  CameraFrame capture(const vision::CameraPose& pose, const std::vector<Eigen::Vector2d>& moving,
                      std::uint64_t index) override;

 private:
  std::unique_ptr<SceneRenderer> renderer_;
  vision::Intrinsics digitized_, published_;
  double rate_ = 2.0;
  std::uint64_t seed_ = 0;
};

}  // namespace drv
}  // namespace aura
