#include "aura_cartographer/stm_grid.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace aura {
namespace ltm {

using Eigen::Vector2d;

StmGrid::StmGrid(const StmGridParams& p) : p_(p) {
  p_.width = std::max(1, p_.width);
  p_.height = std::max(1, p_.height);
  logodds_.assign(static_cast<size_t>(p_.width * p_.height), 0.0f);
  known_.assign(logodds_.size(), 0);
}

void StmGrid::reanchor(const Vector2d& centre, double yaw) {
  centre_ = centre;
  yaw_ = yaw;
  std::fill(logodds_.begin(), logodds_.end(), 0.0f);
  std::fill(known_.begin(), known_.end(), 0);
}

void StmGrid::shift(int dx, int dy) {
  if (dx == 0 && dy == 0) return;
  const int w = p_.width, h = p_.height;
  std::vector<float> lo(logodds_.size(), 0.0f);
  std::vector<uint8_t> kn(known_.size(), 0);
  for (int y = 0; y < h; ++y) {
    const int oy = y + dy;  // the old cell now at (x, y)
    if (oy < 0 || oy >= h) continue;
    for (int x = 0; x < w; ++x) {
      const int ox = x + dx;
      if (ox < 0 || ox >= w) continue;
      lo[static_cast<size_t>(y * w + x)] = logodds_[static_cast<size_t>(oy * w + ox)];
      kn[static_cast<size_t>(y * w + x)] = known_[static_cast<size_t>(oy * w + ox)];
    }
  }
  logodds_.swap(lo);
  known_.swap(kn);
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  centre_ += Vector2d(c * dx - s * dy, s * dx + c * dy) * p_.resolution;
}

bool StmGrid::follow(const Vector2d& p, int lo_x, int hi_x, int lo_y, int hi_y, int keep_x, int keep_y) {
  const Vector2d d = p - originCorner();
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  const int x = static_cast<int>(std::floor((c * d.x() + s * d.y()) / p_.resolution));
  const int y = static_cast<int>(std::floor((-s * d.x() + c * d.y()) / p_.resolution));
  if (x >= lo_x && x < hi_x && y >= lo_y && y < hi_y) return false;
  shift(x - keep_x, y - keep_y);
  return true;
}

Vector2d StmGrid::originCorner() const {
  const Vector2d half(0.5 * p_.width * p_.resolution, 0.5 * p_.height * p_.resolution);
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  return centre_ - Vector2d(c * half.x() - s * half.y(), s * half.x() + c * half.y());
}

bool StmGrid::cellOf(const Vector2d& p, int* ix, int* iy) const {
  const Vector2d d = p - originCorner();
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  const int x = static_cast<int>(std::floor(u / p_.resolution)), y = static_cast<int>(std::floor(v / p_.resolution));
  if (x < 0 || y < 0 || x >= p_.width || y >= p_.height) return false;
  *ix = x;
  *iy = y;
  return true;
}

Vector2d StmGrid::cellCentre(int ix, int iy) const {
  const double u = (ix + 0.5) * p_.resolution, v = (iy + 0.5) * p_.resolution;
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  return originCorner() + Vector2d(c * u - s * v, s * u + c * v);
}

double StmGrid::value(int ix, int iy) const {
  return std::tanh(0.5 * logodds_[static_cast<size_t>(iy * p_.width + ix)]);
}

bool StmGrid::known(int ix, int iy) const { return known_[static_cast<size_t>(iy * p_.width + ix)] != 0; }

bool StmGrid::addReading(const Vector2d& origin, double bearing, double range) {
  if (!std::isfinite(range) || range < 0 || !std::isfinite(bearing) || !std::isfinite(origin.x()) || !std::isfinite(origin.y())) {
    ++dropped_;
    return false;
  }
  const bool echo = range < p_.max_range - 1e-6;
  const double r = std::clamp(range, p_.min_range, p_.max_range);
  const double depth = std::max(p_.arc_depth, 0.6 * p_.resolution);
  const double reach = echo ? r + depth : r;
  // The cells of the wedge: scan the box round it.
  const double beta = p_.half_angle;
  const Vector2d dir(std::cos(bearing), std::sin(bearing));
  Vector2d lo = origin, hi = origin;
  for (double a : {-beta, 0.0, beta}) {
    const Vector2d e = origin + reach * Vector2d(std::cos(bearing + a), std::sin(bearing + a));
    lo = lo.cwiseMin(e);
    hi = hi.cwiseMax(e);
  }
  // Grid-aligned scan over the cells whose centres may fall in that box (in grid coordinates).
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  auto toGrid = [&](const Vector2d& p) {
    const Vector2d d = p - originCorner();
    return Vector2d((c * d.x() + s * d.y()) / p_.resolution, (-s * d.x() + c * d.y()) / p_.resolution);
  };
  Vector2d glo(1e300, 1e300), ghi(-1e300, -1e300);
  for (const Vector2d& corner : {lo, hi, Vector2d(lo.x(), hi.y()), Vector2d(hi.x(), lo.y())}) {
    const Vector2d g = toGrid(corner);
    glo = glo.cwiseMin(g);
    ghi = ghi.cwiseMax(g);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(glo.x()))), x1 = std::min(p_.width - 1, static_cast<int>(std::ceil(ghi.x())));
  const int y0 = std::max(0, static_cast<int>(std::floor(glo.y()))), y1 = std::min(p_.height - 1, static_cast<int>(std::ceil(ghi.y())));
  const double empty_end = echo ? r - depth : r;
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const Vector2d q = cellCentre(ix, iy) - origin;
      const double rho = q.norm();
      if (rho > reach || rho < 1e-9) continue;
      const double phi = std::atan2(dir.x() * q.y() - dir.y() * q.x(), dir.dot(q));
      if (std::fabs(phi) > beta) continue;
      const double angular = 1.0 - (phi / beta) * (phi / beta);  // strongest on the axis (Elfes)
      double delta = 0;
      if (rho < empty_end) {
        // Emptiness, strongest near the sensor, weakening toward the arc.
        const double span = std::max(1e-6, empty_end - p_.min_range);
        const double radial = rho <= p_.min_range ? 1.0 : 1.0 - std::pow((rho - p_.min_range) / span, 2);
        delta = -p_.empty_gain * radial * angular;
      } else if (echo && std::fabs(rho - r) <= depth) {
        // Occupancy on the arc: somewhere on it is the surface that echoed.
        const double radial = 1.0 - std::pow((rho - r) / depth, 2);
        delta = p_.occupied_gain * radial * angular;
      }
      if (delta == 0) continue;
      float& l = logodds_[static_cast<size_t>(iy * p_.width + ix)];
      l = static_cast<float>(std::clamp(static_cast<double>(l) + delta, -p_.clamp, p_.clamp));
      known_[static_cast<size_t>(iy * p_.width + ix)] = 1;
    }
  return true;
}

std::vector<int8_t> StmGrid::occupancyView() const {
  std::vector<int8_t> out(logodds_.size(), -1);
  for (size_t i = 0; i < logodds_.size(); ++i)
    if (known_[i]) out[i] = static_cast<int8_t>(std::lround(50.0 * (std::tanh(0.5 * logodds_[i]) + 1.0)));
  return out;
}

std::vector<StmObstacle> StmGrid::obstacles(double threshold, int tile) const {
  std::vector<StmObstacle> out;
  std::vector<uint8_t> seen(logodds_.size(), 0);
  for (int y = 0; y < p_.height; ++y)
    for (int x = 0; x < p_.width; ++x) {
      const size_t i = static_cast<size_t>(y * p_.width + x);
      if (seen[i] || !known_[i] || value(x, y) < threshold) continue;
      std::vector<std::pair<int, int>> stack{{x, y}}, cells;
      seen[i] = 1;
      while (!stack.empty()) {
        const auto [cx, cy] = stack.back();
        stack.pop_back();
        cells.push_back({cx, cy});
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= p_.width || ny >= p_.height) continue;
            const size_t j = static_cast<size_t>(ny * p_.width + nx);
            if (seen[j] || !known_[j] || value(nx, ny) < threshold) continue;
            seen[j] = 1;
            stack.push_back({nx, ny});
          }
      }
      std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> parts;
      if (tile > 0) {
        for (const auto& c : cells) parts[{c.first / tile, c.second / tile}].push_back(c);
      } else {
        parts[{0, 0}] = cells;
      }
      for (const auto& [key, part] : parts) {
        StmObstacle o;
        o.cells = static_cast<int>(part.size());
        Vector2d sum(0, 0);
        double vsum = 0;
        for (const auto& [cx, cy] : part) {
          sum += cellCentre(cx, cy);
          vsum += value(cx, cy);
        }
        o.centre = sum / static_cast<double>(part.size());
        for (const auto& [cx, cy] : part) o.radius = std::max(o.radius, (cellCentre(cx, cy) - o.centre).norm());
        o.radius += 0.5 * std::sqrt(2.0) * p_.resolution;
        o.certainty = vsum / static_cast<double>(part.size());
        out.push_back(o);
      }
    }
  return out;
}

bool ViewpointGate::admit(size_t i, const Vector2d& origin, double bearing, double range) {
  if (distance_ <= 0 || !std::isfinite(range) || !std::isfinite(bearing) || !std::isfinite(origin.x()) || !std::isfinite(origin.y()))
    return true;
  if (last_.size() <= i) last_.resize(i + 1);
  Last& l = last_[i];
  if (l.set && (origin - l.origin).norm() < distance_ && std::fabs(std::remainder(bearing - l.bearing, 2 * M_PI)) < angle_ &&
      std::fabs(range - l.range) < range_) {
    ++refused_;
    return false;
  }
  l.origin = origin;
  l.bearing = bearing;
  l.range = range;
  l.set = true;
  return true;
}

}  // namespace ltm
}  // namespace aura
