// Header-only helpers for the rviz markers of AuRA's nodes (the cartographer's meadow map, the
// simulator's world): one terrain palette, so a terrain looks the same in both.
#pragma once

#include <Eigen/Core>
#include <geometry_msgs/Point.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/Marker.h>

#include <string>

namespace aura {
namespace viz {

inline std_msgs::ColorRGBA rgba(double r, double g, double b, double a) {
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(r);
  c.g = static_cast<float>(g);
  c.b = static_cast<float>(b);
  c.a = static_cast<float>(a);
  return c;
}

inline geometry_msgs::Point point(const Eigen::Vector2d& v, double z = 0.0) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = z;
  return p;
}

// An ADD marker with identity pose, unit scale and white colour.
inline visualization_msgs::Marker marker(const std::string& frame, const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color = rgba(1, 1, 1, 1);
  return m;
}

// Terrain colours (alpha given by the caller).
inline std_msgs::ColorRGBA terrainColour(const std::string& t, double alpha) {
  if (t == "grass") return rgba(0.30, 0.70, 0.25, alpha);
  if (t == "gravel") return rgba(0.65, 0.55, 0.40, alpha);
  if (t == "parking") return rgba(0.35, 0.35, 0.45, alpha);
  if (t == "tile") return rgba(0.75, 0.75, 0.60, alpha);
  if (t == "concrete" || t == "sidewalk") return rgba(0.55, 0.65, 0.80, alpha);
  return rgba(0.6, 0.4, 0.7, alpha);
}

}  // namespace viz
}  // namespace aura
