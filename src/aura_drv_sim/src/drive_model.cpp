#include "aura_drv_sim/drive_model.h"

#include <algorithm>
#include <cmath>

namespace aura {
namespace drv {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = 0.3048;
constexpr double kDeg = kPi / 180.0;
constexpr double kMoving = 1e-6;  // m/s or rad/s below which an axis is at rest

double approach(double value, double target, double max_step) {
  if (target > value) return std::min(target, value + max_step);
  return std::max(target, value - max_step);
}
}  // namespace

void SynchroDrive::command(double v, double w) {
  target_v_ = std::clamp(v, -limits_.max_speed, limits_.max_speed);
  target_w_ = std::clamp(w, -limits_.max_steer_rate, limits_.max_steer_rate);
}

void SynchroDrive::kill() {
  target_v_ = target_w_ = 0.0;
  v_ = w_ = 0.0;
}

void SynchroDrive::step(double dt) {
  v_ = approach(v_, target_v_, limits_.max_accel * dt);
  w_ = approach(w_, target_w_, limits_.max_steer_accel * dt);
}

void OdometryErrorModel::sampleMove(const ltm::TerrainErrorStats& s) {
  std::normal_distribution<double> loss(s.mean_translational_error, s.translational_stddev);
  std::normal_distribution<double> drift(s.mean_drift, s.drift_stddev);
  std::bernoulli_distribution left(0.5);
  err_.translational_loss = std::clamp(loss(rng_), 0.0, 0.99);  // never further than commanded
  err_.drift = (left(rng_) ? 1.0 : -1.0) * std::max(0.0, drift(rng_)) * kDeg / kFoot;
  err_.inertial_loss = s.mean_inertial_error * kFoot;
}

void OdometryErrorModel::sampleTurn(const ltm::TerrainErrorStats& s) {
  std::normal_distribution<double> loss(s.mean_rotational_error, s.rotational_stddev);
  std::normal_distribution<double> skitter(s.skitter, s.skitter_stddev);
  err_.rotational_loss = std::clamp(loss(rng_), 0.0, 0.99);
  err_.skitter = std::max(0.0, skitter(rng_)) * kFoot / kDeg;
}

BodyTwist OdometryErrorModel::apply(double v_wheel, double w_wheel, double dt,
                                    const ltm::TerrainErrorStats* stats, const std::string& terrain) {
  BodyTwist t{v_wheel, 0.0, w_wheel};
  const bool moving = std::fabs(v_wheel) > kMoving, turning = std::fabs(w_wheel) > kMoving;
  if (!enabled_ || !stats) {
    moving_ = moving;
    turning_ = turning;
    v_prev_ = v_wheel;
    return t;
  }
  const bool was_moving = moving_;
  if (moving && (!moving_ || terrain != terrain_)) sampleMove(*stats);
  if (turning && !turning_) {
    sampleTurn(*stats);
    turned_ = 0.0;
  }
  moving_ = moving;
  turning_ = turning;
  terrain_ = terrain;

  if (moving && !was_moving) pending_inertial_ += err_.inertial_loss;
  double forward = v_wheel * (1.0 - err_.translational_loss);
  // Inertial loss: a fixed distance per move (slip while speeding up and braking, Table 3),
  // spent from the start of the move at no more than half the wheel speed, so that a move of any
  // length loses it once and the body never reverses.
  if (moving && pending_inertial_ > 0.0 && dt > 0.0) {
    const double spend = std::min(pending_inertial_, 0.5 * std::fabs(forward) * dt);
    pending_inertial_ -= spend;
    forward -= (forward > 0.0 ? 1.0 : -1.0) * spend / dt;
  }
  v_prev_ = v_wheel;

  const double turn = w_wheel * (1.0 - err_.rotational_loss);
  t.yaw_rate = turn + err_.drift * std::fabs(forward);
  // Skitter: a sideways shift of skitter per radian turned, to the left of the heading the turn
  // started from for counter-clockwise turns (right for clockwise), so that a turn of A moves
  // the robot skitter * A. In the body frame, turned_ radians later, that direction is
  // (sin turned_, cos turned_).
  const double shift = err_.skitter * turn;
  t.forward = forward + shift * std::sin(turned_);
  t.lateral = shift * std::cos(turned_);
  turned_ += t.yaw_rate * dt;
  return t;
}

void EncoderIntegrator::step(double v, double w, double dt) {
  // Midpoint integration of the unicycle the encoders believe in.
  const double mid = heading_ + 0.5 * w * dt;
  x_ += v * std::cos(mid) * dt;
  y_ += v * std::sin(mid) * dt;
  heading_ = std::remainder(heading_ + w * dt, 2.0 * kPi);
  drive_pos_ += v * dt;
  steer_pos_ += w * dt;
}

void EncoderIntegrator::set(double x, double y, double heading) {
  x_ = x;
  y_ = y;
  heading_ = std::remainder(heading, 2.0 * kPi);
}

EncoderReport EncoderIntegrator::report() const {
  EncoderReport r;
  r.x_tenths_ft = static_cast<int>(std::lround(x_ / (0.1 * kFoot)));
  r.y_tenths_ft = static_cast<int>(std::lround(y_ / (0.1 * kFoot)));
  r.heading_tenths_deg = static_cast<int>(std::lround(heading_ / (0.1 * kDeg)));
  r.x = r.x_tenths_ft * 0.1 * kFoot;
  r.y = r.y_tenths_ft * 0.1 * kFoot;
  r.heading = r.heading_tenths_deg * 0.1 * kDeg;
  return r;
}

}  // namespace drv
}  // namespace aura
