#include "aura_perception/pose_filter.h"

#include "aura_cartographer/map_file.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace aura {
namespace uncertainty {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = ltm::kMetresPerFoot;
constexpr double kDeg = kPi / 180.0;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }
// Modulo pi, into [-pi/2, pi/2): a line has no direction.
double wrapHalf(double a) { return std::remainder(a, kPi); }

// Table 3 in SI: drift rad per m, skitter m per rad.
double driftRate(double deg_per_ft) { return deg_per_ft * kDeg / kFoot; }
double skitterRate(double ft_per_deg) { return ft_per_deg * kFoot / kDeg; }

}  // namespace

void PoseFilter::reset(double x, double y, double heading, double sigma_xy, double sigma_heading,
                       const ltm::TerrainErrorStats& stats) {
  x_.setZero();
  x_ << x, y, wrap(heading), 0.0, 0.0;
  P_.setZero();
  P_(0, 0) = P_(1, 1) = sigma_xy * sigma_xy;
  P_(2, 2) = sigma_heading * sigma_heading;
  newMove(stats);
}

void PoseFilter::newMove(const ltm::TerrainErrorStats& s) {
  // The drift's sign is the move's (left or right, L3140): a prior of zero mean whose spread
  // covers both signs of the mean drift and its deviation.
  const double mu = driftRate(s.mean_drift), sd = driftRate(s.drift_stddev);
  x_(3) = 0.0;
  x_(4) = 0.0;
  P_.row(3).setZero();
  P_.col(3).setZero();
  P_.row(4).setZero();
  P_.col(4).setZero();
  P_(3, 3) = mu * mu + sd * sd;
  P_(4, 4) = s.translational_stddev * s.translational_stddev;
}

void PoseFilter::predict(double d, double turn, bool in_place, const ltm::TerrainErrorStats& s) {
  const double ad = std::fabs(d);
  // Table 3's means: the robot goes short by the loss and turns short by the turn loss; the
  // drift state bends the run.
  const double d_eff = d * (1.0 - s.mean_translational_error - x_(4));
  const double turn_eff = turn * (1.0 - s.mean_rotational_error) + x_(3) * ad;
  const double phi = x_(2) + 0.5 * turn_eff;
  const double c = std::cos(phi), sn = std::sin(phi);
  Cov F = Cov::Identity();
  F(0, 2) = -d_eff * sn;
  F(0, 3) = -d_eff * sn * 0.5 * ad;
  F(0, 4) = -d * c;
  F(1, 2) = d_eff * c;
  F(1, 3) = d_eff * c * 0.5 * ad;
  F(1, 4) = -d * sn;
  F(2, 3) = ad;
  x_(0) += d_eff * c;
  x_(1) += d_eff * sn;
  Cov Q = Cov::Zero();
  if (in_place && turn != 0.0) {
    // Skitter: sideways, to the left of a counter-clockwise turn (L3145); its mean is applied,
    // its deviation is noise.
    const double shift = skitterRate(s.skitter) * turn;
    x_(0) += -shift * std::sin(x_(2));  // left of the heading the turn starts from
    x_(1) += shift * std::cos(x_(2));
    const double sk = skitterRate(s.skitter_stddev) * std::fabs(turn);
    Q(0, 0) += sk * sk;
    Q(1, 1) += sk * sk;
  }
  x_(2) = wrap(x_(2) + turn_eff);
  const double rot = s.rotational_stddev * std::fabs(turn);
  Q(2, 2) += rot * rot + p_.heading_noise * (std::fabs(turn) + ad);
  Q(0, 0) += p_.position_noise * ad;
  Q(1, 1) += p_.position_noise * ad;
  P_ = F * P_ * F.transpose() + Q;
}

Eigen::Vector2d PoseFilter::sensor(const Eigen::Vector2d& o) const {
  const double c = std::cos(x_(2)), s = std::sin(x_(2));
  return Eigen::Vector2d(x_(0) + c * o.x() - s * o.y(), x_(1) + s * o.x() + c * o.y());
}

template <int M>
bool PoseFilter::update(const Eigen::Matrix<double, M, 1>& nu, const Eigen::Matrix<double, M, 5>& H,
                        const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::Matrix<double, M, M> Si = S.inverse();
  const double d2 = nu.dot(Si * nu);
  last_surprise_ = std::isfinite(d2) ? d2 / M : std::numeric_limits<double>::infinity();
  if (!std::isfinite(d2) || d2 > p_.gate_sigmas * p_.gate_sigmas * M) return false;
  const Eigen::Matrix<double, 5, M> K = P_ * H.transpose() * Si;
  x_ += K * nu;
  x_(2) = wrap(x_(2));
  // Joseph form: the covariance stays symmetric and positive.
  const Cov IKH = Cov::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  return true;
}

bool PoseFilter::updateBearing(const Eigen::Vector2d& L, const Eigen::Vector2d& o, double bearing, double tol) {
  const Eigen::Vector2d r = L - sensor(o);
  const double q = r.squaredNorm();
  if (q < 1e-6) {
    last_surprise_ = std::numeric_limits<double>::infinity();
    return false;
  }
  const double c = std::cos(x_(2)), s = std::sin(x_(2));
  const Eigen::Vector2d dc(-s * o.x() - c * o.y(), c * o.x() - s * o.y());  // d(sensor)/d(heading)
  Eigen::Matrix<double, 1, 5> H = Eigen::Matrix<double, 1, 5>::Zero();
  H(0, 0) = r.y() / q;
  H(0, 1) = -r.x() / q;
  H(0, 2) = H(0, 0) * dc.x() + H(0, 1) * dc.y() - 1.0;
  Eigen::Matrix<double, 1, 1> nu, R;
  nu(0) = wrap(bearing - (std::atan2(r.y(), r.x()) - x_(2)));
  const double sigma = tol / p_.tolerance_sigmas;
  R(0) = sigma * sigma;
  return update<1>(nu, H, R);
}

// In inverse range: a band read off a pixel row is [h / tan(e + d), h / tan(e - d)], nearly
// symmetric about the truth in 1 / range and far from it in range, whose band's middle lies past
// the truth (the filter fed that middle frame after frame drifts away from the landmark).
bool PoseFilter::updateRange(const Eigen::Vector2d& L, const Eigen::Vector2d& o, double lo, double hi) {
  const Eigen::Vector2d r = L - sensor(o);
  const double rho = r.norm();
  if (rho < 1e-3 || hi <= lo || lo <= 0.0) {
    last_surprise_ = std::numeric_limits<double>::infinity();
    return false;
  }
  const double c = std::cos(x_(2)), s = std::sin(x_(2));
  const Eigen::Vector2d dc(-s * o.x() - c * o.y(), c * o.x() - s * o.y());
  const double k = 1.0 / (rho * rho * rho);  // d(1/rho)/d(sensor) = (L - sensor) / rho^3
  Eigen::Matrix<double, 1, 5> H = Eigen::Matrix<double, 1, 5>::Zero();
  H(0, 0) = r.x() * k;
  H(0, 1) = r.y() * k;
  H(0, 2) = H(0, 0) * dc.x() + H(0, 1) * dc.y();
  Eigen::Matrix<double, 1, 1> nu, R;
  nu(0) = 0.5 * (1.0 / lo + 1.0 / hi) - 1.0 / rho;
  const double sigma = 0.5 * (1.0 / lo - 1.0 / hi) / p_.tolerance_sigmas;
  R(0) = sigma * sigma;
  return update<1>(nu, H, R);
}

bool PoseFilter::updateLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& o,
                            double distance, double dist_tol, double angle, double angle_tol) {
  const Eigen::Vector2d t = b - a;
  if (t.norm() < 1e-6) {
    last_surprise_ = std::numeric_limits<double>::infinity();
    return false;
  }
  const Eigen::Vector2d n = Eigen::Vector2d(-t.y(), t.x()).normalized();
  const double c = std::cos(x_(2)), s = std::sin(x_(2));
  const Eigen::Vector2d dc(-s * o.x() - c * o.y(), c * o.x() - s * o.y());
  Eigen::Matrix<double, 2, 5> H = Eigen::Matrix<double, 2, 5>::Zero();
  H(0, 0) = n.x();
  H(0, 1) = n.y();
  H(0, 2) = n.dot(dc);
  H(1, 2) = -1.0;
  Eigen::Matrix<double, 2, 1> nu;
  nu(0) = distance - n.dot(sensor(o) - a);
  nu(1) = wrapHalf(angle - (std::atan2(t.y(), t.x()) - x_(2)));
  const double sd = dist_tol / p_.tolerance_sigmas, sa = angle_tol / p_.tolerance_sigmas;
  Eigen::Matrix<double, 2, 2> R = Eigen::Matrix<double, 2, 2>::Zero();
  R(0, 0) = sd * sd;
  R(1, 1) = sa * sa;
  return update<2>(nu, H, R);
}

void PoseFilter::setMean(double x, double y, double heading) {
  x_(0) = x;
  x_(1) = y;
  x_(2) = wrap(heading);
}

}  // namespace uncertainty
}  // namespace aura
