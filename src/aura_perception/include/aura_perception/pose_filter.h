// The most likely pose between landmark fixes, estimated with an extended Kalman filter: beyond
// the text, which keeps only the set (the spatial uncertainty map) and moves its centre by the
// mean of each motion (L3160) and projects it onto each measurement (digest ch3 G8). The filter
// takes the same inputs, the encoder increments and the identifications, and the same error
// model, Table 3 (L3126-3151), read as the text reads it: the translational loss and the drift are
// properties of a move (the robot "pulls" left or right, L3140), so each move's loss and drift are
// states the filter learns from the fixes and forgets when a new move begins; the turn loss and
// the skitter are means plus noise per turn. The map keeps the guarantee; the filter gives the
// point inside it. ROS-free; metres, radians; map frame.
#pragma once

#include <aura_cartographer/terrain.h>

#include <Eigen/Core>

namespace aura {
namespace uncertainty {

struct PoseFilterParams {
  // Measurement tolerances are k-sigma bands (the 2-3 sigma of L3084): sigma = tolerance / k.
  double tolerance_sigmas = 3.0;
  // An identification farther than this many sigmas (Mahalanobis) from the prediction is refused.
  double gate_sigmas = 4.0;
  // Process noise floor per metre travelled (m^2/m) and per radian turned (rad^2/rad), for what
  // Table 3 leaves out (the encoders' 0.1 ft and 0.1 deg quanta, L2894).
  double position_noise = 1e-5;
  double heading_noise = 1e-5;
};

class PoseFilter {
 public:
  // State: x, y (m), heading (rad), drift (rad of heading per m, this move), loss (fraction of
  // the distance lost beyond Table 3's mean, this move).
  using State = Eigen::Matrix<double, 5, 1>;
  using Cov = Eigen::Matrix<double, 5, 5>;

  explicit PoseFilter(const PoseFilterParams& p = PoseFilterParams()) : p_(p) {}

  // A pose and its standard deviations; the move states start at their priors.
  void reset(double x, double y, double heading, double sigma_xy, double sigma_heading,
             const ltm::TerrainErrorStats& stats);
  // A new move begins (from rest, or on new terrain): its drift and loss are drawn afresh.
  void newMove(const ltm::TerrainErrorStats& stats);
  // Encoder increment: `distance` (m, signed) along the heading halfway through the piece and a
  // heading change `turn` (rad); `in_place` for a turn on the spot (skitter, L3145).
  void predict(double distance, double turn, bool in_place, const ltm::TerrainErrorStats& stats);

  // The sensor at `offset` (robot frame, m) sees `landmark` at `bearing` (rad, from the robot's
  // heading) within +-tol. Returns false when refused by the gate (the state is unchanged).
  bool updateBearing(const Eigen::Vector2d& landmark, const Eigen::Vector2d& offset, double bearing, double tol);
  // The sensor's range to `landmark` is in [lo, hi] (0 < lo < hi), weighed as 1 / range.
  bool updateRange(const Eigen::Vector2d& landmark, const Eigen::Vector2d& offset, double lo, double hi);
  // The sensor's signed distance from the line a->b (positive left) within +-dist_tol, and the
  // line's direction relative to the heading within +-angle_tol (modulo pi).
  bool updateLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& offset,
                  double distance, double dist_tol, double angle, double angle_tol);
  // Moves the estimate to (x, y, heading) without changing its covariance (a clamp into the map).
  void setMean(double x, double y, double heading);
  // The whole state as mean() and covariance() gave it (a respawned node taking up where it was).
  void restore(const State& x, const Cov& P) {
    x_ = x;
    P_ = P;
  }

  const State& mean() const { return x_; }
  const Cov& covariance() const { return P_; }
  double x() const { return x_(0); }
  double y() const { return x_(1); }
  double heading() const { return x_(2); }
  // The last update's squared Mahalanobis distance per degree of freedom (taken or refused).
  double lastSurprise() const { return last_surprise_; }

 private:
  template <int M>
  bool update(const Eigen::Matrix<double, M, 1>& innovation, const Eigen::Matrix<double, M, 5>& H,
              const Eigen::Matrix<double, M, M>& R);
  Eigen::Vector2d sensor(const Eigen::Vector2d& offset) const;

  PoseFilterParams p_;
  State x_ = State::Zero();
  Cov P_ = Cov::Identity();
  double last_surprise_ = 0.0;
};

}  // namespace uncertainty
}  // namespace aura
