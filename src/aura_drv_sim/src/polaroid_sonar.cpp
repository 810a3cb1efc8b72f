#include "aura_drv_sim/polaroid_sonar.h"

#include <cmath>
#include <functional>
#include <stdexcept>

namespace aura {
namespace drv {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = 0.3048;

double param(const std::map<std::string, std::string>& p, const std::string& key, double fallback,
             const std::string& sensor) {
  auto it = p.find(key);
  if (it == p.end()) return fallback;
  try {
    size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size() || !std::isfinite(v)) throw std::invalid_argument("trailing");
    return v;
  } catch (const std::exception&) {
    throw std::invalid_argument("sensor " + sensor + ": parameter " + key + " must be a number, not '" +
                                it->second + "'");
  }
}
}  // namespace

void PolaroidSonar::initialize(const std::string& name, const std::map<std::string, std::string>& p,
                               std::uint32_t seed) {
  PolaroidConfig c;
  c.field_of_view = param(p, "field_of_view_deg", 30.0, name) * kPi / 180.0;
  c.rays = static_cast<int>(param(p, "rays", 7, name));
  c.min_range = param(p, "min_range_ft", 0.9, name) * kFoot;
  c.max_range = param(p, "max_range_ft", 25.5, name) * kFoot;
  c.resolution = param(p, "resolution_ft", 0.1, name) * kFoot;
  c.max_incidence = param(p, "max_incidence_deg", 60.0, name) * kPi / 180.0;
  c.noise_stddev = param(p, "noise_stddev_ft", 0.05, name) * kFoot;
  c.speed_of_sound = param(p, "speed_of_sound", 343.0, name);
  c.bank = static_cast<int>(param(p, "bank", 0, name));
  if (c.rays < 1 || c.min_range <= 0 || c.max_range <= c.min_range || c.resolution <= 0 ||
      c.field_of_view < 0 || c.speed_of_sound <= 0 || c.noise_stddev < 0 || c.bank < 0)
    throw std::invalid_argument("sensor " + name + ": inconsistent Polaroid parameters");
  config_ = c;
  // Each sensor its own stream: readings do not depend on the order sensors are polled in.
  rng_.seed(seed ^ static_cast<std::uint32_t>(std::hash<std::string>()(name)));
}

double PolaroidSonar::quantize(double range) const {
  double r = std::round(range / config_.resolution) * config_.resolution;
  if (r < config_.min_range) r = config_.min_range;
  if (r > config_.max_range) r = config_.max_range;
  return r;
}

SonarReading PolaroidSonar::measure(const RayCaster& world, const Eigen::Vector3d& origin, double yaw) {
  const PolaroidConfig& c = config_;
  SonarReading best;
  double nearest = INFINITY;
  for (int i = 0; i < c.rays; ++i) {
    const double off = c.rays == 1 ? 0.0 : -0.5 * c.field_of_view + c.field_of_view * i / (c.rays - 1);
    const Eigen::Vector2d dir(std::cos(yaw + off), std::sin(yaw + off));
    const RayHit h = world.cast(origin, dir, c.max_range);
    if (!h.hit || h.range > c.max_range) continue;
    // Beyond the critical angle the pulse glances off and never returns (specular reflection).
    const double cos_inc = std::fabs(dir.dot(h.normal.normalized()));
    if (std::acos(std::min(1.0, cos_inc)) > c.max_incidence) continue;
    if (h.range < nearest) {
      nearest = h.range;
      best.object = h.object;
    }
  }
  std::normal_distribution<double> noise(0.0, c.noise_stddev);
  const double n = noise(rng_);  // drawn every ping, echo or not, so the stream stays aligned
  if (!std::isfinite(nearest)) {
    best.range = c.max_range;
    best.echo = false;
    best.object.clear();
    return best;
  }
  best.echo = true;
  best.range = quantize(nearest + n);
  return best;
}

}  // namespace drv
}  // namespace aura
