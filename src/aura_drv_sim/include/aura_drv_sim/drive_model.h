// The DRV's synchro-drive and shaft encoders, ROS-free.
//
// SynchroDrive: drive velocity and steering rate servoed toward their targets under acceleration
// limits (the text gives no limits, only the 0.3-0.4 ft/s of its runs, L3589; the defaults here
// allow faster). OdometryErrorModel: how far the body really goes for what the wheels turned,
// per terrain, from Table 3 (L3126-3151): the robot never goes further than commanded (a loss
// per foot, plus a fixed inertial loss per move), its heading drifts per foot travelled, turns
// fall short by a loss per degree and skitter sideways. EncoderIntegrator: what the DRV's second
// Z-80 reports, x and y in 0.1 ft and heading in 0.1 deg (L2894), integrated from the wheels.
#pragma once

#include "aura_cartographer/terrain.h"

#include <cstdint>
#include <random>
#include <string>

namespace aura {
namespace drv {

struct DriveLimits {
  double max_speed = 0.6;         // m/s (about 2 ft/s; the text's runs went 0.3-0.4 ft/s, L3589)
  double max_accel = 0.5;         // m/s^2
  double max_steer_rate = 1.57;   // rad/s (90 deg/s)
  double max_steer_accel = 3.0;   // rad/s^2
};

class SynchroDrive {
 public:
  explicit SynchroDrive(const DriveLimits& l = DriveLimits()) : limits_(l) {}
  // Targets, clamped to the top speeds; reached under the acceleration limits.
  void command(double v, double w);
  // killdrive + killsteer: both axes stop at once, targets zero.
  void kill();
  void step(double dt);
  double v() const { return v_; }
  double w() const { return w_; }
  double targetV() const { return target_v_; }
  double targetW() const { return target_w_; }
  const DriveLimits& limits() const { return limits_; }
  void setLimits(const DriveLimits& l) { limits_ = l; }

 private:
  DriveLimits limits_;
  double v_ = 0.0, w_ = 0.0, target_v_ = 0.0, target_w_ = 0.0;
};

// True body velocity for what the wheels did, in base_link.
struct BodyTwist {
  double forward = 0.0;  // m/s
  double lateral = 0.0;  // m/s, +y (left)
  double yaw_rate = 0.0; // rad/s
};

// The Table 3 error of the move in progress, in SI units. Sampled once per move (from rest, or on
// entering a new terrain) and per turn, because Table 3's deviations scale with the commanded
// distance and angle (ft/ft, deg/deg): the error of one move is one draw, not a random walk.
struct MoveError {
  double translational_loss = 0.0;  // fraction of the wheel distance lost
  double drift = 0.0;               // rad of heading per m travelled, signed (pulls left or right)
  double rotational_loss = 0.0;     // fraction of the wheel rotation lost
  double skitter = 0.0;             // m sideways per rad turned (left for counter-clockwise turns)
  double inertial_loss = 0.0;       // m lost per move (acceleration and braking)
};

class OdometryErrorModel {
 public:
  explicit OdometryErrorModel(std::uint32_t seed = 0) : rng_(seed) {}
  // Disable to make the body follow the wheels exactly (for tests of other parts).
  void setEnabled(bool on) { enabled_ = on; }
  // v_wheel, w_wheel: what the motors turned this step; dt: the step; stats: Table 3 of the
  // terrain under the robot (nullptr: a terrain the table lacks, then no error).
  BodyTwist apply(double v_wheel, double w_wheel, double dt, const ltm::TerrainErrorStats* stats,
                  const std::string& terrain);
  const MoveError& current() const { return err_; }

 private:
  void sampleMove(const ltm::TerrainErrorStats& s);
  void sampleTurn(const ltm::TerrainErrorStats& s);
  std::mt19937 rng_;
  bool enabled_ = true;
  bool moving_ = false, turning_ = false;
  std::string terrain_;
  double v_prev_ = 0.0;
  double pending_inertial_ = 0.0;
  double turned_ = 0.0;  // rad the body has turned since the current turn began  // m of inertial loss still to be spent in the current move
  MoveError err_;
};

struct EncoderReport {
  int x_tenths_ft = 0, y_tenths_ft = 0, heading_tenths_deg = 0;
  double x = 0.0, y = 0.0, heading = 0.0;  // m, rad: the quantized values in SI
};

class EncoderIntegrator {
 public:
  void step(double v_wheel, double w_wheel, double dt);
  void set(double x, double y, double heading);  // setxy / initxy
  EncoderReport report() const;
  double x() const { return x_; }
  double y() const { return y_; }
  double heading() const { return heading_; }
  double drivePosition() const { return drive_pos_; }
  double steerPosition() const { return steer_pos_; }

 private:
  double x_ = 0.0, y_ = 0.0, heading_ = 0.0, drive_pos_ = 0.0, steer_pos_ = 0.0;
};

}  // namespace drv
}  // namespace aura
