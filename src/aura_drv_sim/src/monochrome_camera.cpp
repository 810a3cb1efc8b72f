#include "aura_drv_sim/monochrome_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aura {
namespace drv {

namespace {

double number(const std::map<std::string, std::string>& p, const std::string& name, const std::string& key,
              double fallback) {
  auto it = p.find(key);
  if (it == p.end()) return fallback;
  try {
    size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size() || !std::isfinite(v)) throw std::invalid_argument(it->second);
    return v;
  } catch (const std::exception&) {
    throw std::runtime_error("camera " + name + ": param " + key + " must be a number, not '" + it->second + "'");
  }
}

}  // namespace

void MonochromeCamera::initialize(const std::string& name, const std::map<std::string, std::string>& params,
                                  const ltm::WorldFile& world, std::uint32_t seed) {
  const int dw = static_cast<int>(number(params, name, "digitized_width", 512));
  const int dh = static_cast<int>(number(params, name, "digitized_height", 480));
  const int w = static_cast<int>(number(params, name, "width", 256));
  const int h = static_cast<int>(number(params, name, "height", 256));
  const double hfov = number(params, name, "hfov_deg", 48.0) * M_PI / 180.0;
  rate_ = number(params, name, "rate", 2.0);
  if (dw < 8 || dh < 8 || w < 8 || h < 8 || w > dw || h > dh || !(hfov > 0.01 && hfov < 3.0) || !(rate_ > 0))
    throw std::runtime_error("camera " + name + ": need 8 <= width <= digitized_width, 8 <= height <= "
                             "digitized_height, 0.01 < hfov < 3 rad and rate > 0");
  RenderParams rp;
  rp.pixel_noise_sigma = number(params, name, "noise_sigma", rp.pixel_noise_sigma);
  rp.gain_sigma = number(params, name, "exposure_sigma", rp.gain_sigma);
  rp.pixel_noise = rp.pixel_noise_sigma > 0;
  rp.exposure_noise = rp.gain_sigma > 0;
  // Indoors (a world walled in by its border) the border's walls stand as high as the map's
  // tallest wall, at least 8 ft (the hall of Table 2), and a ceiling closes them; outdoors the sky.
  // A ceiling_height param (m, 0: none) overrides the ceiling.
  if (world.border_walls)
    for (const auto& o : world.map.obstacles) rp.border_wall_height = std::max(rp.border_wall_height, o.height);
  rp.ceiling_height = number(params, name, "ceiling_height", world.border_walls ? rp.border_wall_height : 0.0);
  digitized_ = vision::Intrinsics::fromHorizontalFov(dw, dh, hfov);
  published_ = digitized_.scaled(w, h);
  renderer_ = std::make_unique<SceneRenderer>(world, rp);
  seed_ = static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull + 0x5851F42D4C957F2Dull;
}

CameraFrame MonochromeCamera::capture(const vision::CameraPose& pose, const std::vector<Eigen::Vector2d>& moving,
                                      std::uint64_t index) {
  const Frame f = renderer_->render(vision::PinholeCamera(digitized_, pose), moving, seed_ ^ (index * 0xBF58476D1CE4E5B9ull));
  CameraFrame out;
  if (published_.width == digitized_.width && published_.height == digitized_.height) {
    out.image = f.image;
    out.depth = f.depth;
  } else {
    out.image = averageDown(f.image, published_.width, published_.height);
    out.depth = averageDownDepth(f.depth, published_.width, published_.height);
  }
  return out;
}

}  // namespace drv
}  // namespace aura
