#include "aura_drv_sim/world_markers.h"

#include <aura_cartographer/geometry.h>
#include <aura_cartographer/markers.h>

#include <cmath>

namespace aura {
namespace drv {
namespace {

using viz::rgba;
geometry_msgs::Point pt(const Eigen::Vector2d& v, double z) { return viz::point(v, z); }
visualization_msgs::Marker base(const std::string& frame, const std::string& ns, int id, int type) {
  return viz::marker(frame, ns, id, type);
}

// The polygon's floor fill at height z (triangle list).
void addFill(visualization_msgs::Marker* m, const geom::Polygon& poly, double z) {
  for (const auto& t : geom::triangulate(poly))
    for (const auto& v : t) m->points.push_back(pt(v, z));
}

// Side walls of a polygon from z0 to z1 (triangle list).
void addSides(visualization_msgs::Marker* m, const geom::Polygon& poly, double z0, double z1) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    m->points.push_back(pt(a, z0));
    m->points.push_back(pt(b, z0));
    m->points.push_back(pt(b, z1));
    m->points.push_back(pt(a, z0));
    m->points.push_back(pt(b, z1));
    m->points.push_back(pt(a, z1));
  }
}

std_msgs::ColorRGBA terrainColour(const std::string& type) { return viz::terrainColour(type, 0.45); }

}  // namespace

visualization_msgs::MarkerArray worldMarkers(const ltm::WorldFile& world, const std::string& frame) {
  visualization_msgs::MarkerArray out;
  const ltm::MapFile& map = world.map;
  int id = 0;

  // Floor: the default terrain inside the border, the regions above it.
  auto floor = base(frame, "floor", id++, visualization_msgs::Marker::TRIANGLE_LIST);
  floor.color = terrainColour(map.default_terrain);
  addFill(&floor, map.border, -0.01);
  out.markers.push_back(floor);
  for (const auto& r : map.regions) {
    auto m = base(frame, "terrain", id++, visualization_msgs::Marker::TRIANGLE_LIST);
    m.color = terrainColour(r.type);
    addFill(&m, r.polygon, -0.005);
    out.markers.push_back(m);
  }

  // The border as a low wall outline (the world's edge), obstacles as prisms of their height.
  auto border = base(frame, "border", id++, visualization_msgs::Marker::LINE_STRIP);
  border.scale.x = 0.08;
  border.color = rgba(0.15, 0.15, 0.15, 1.0);
  for (const auto& v : map.border) border.points.push_back(pt(v, 0.02));
  if (!map.border.empty()) border.points.push_back(pt(map.border.front(), 0.02));
  out.markers.push_back(border);
  for (const auto& o : map.obstacles) {
    auto m = base(frame, "obstacles", id++, visualization_msgs::Marker::TRIANGLE_LIST);
    m.color = rgba(0.45, 0.35, 0.30, 0.9);
    addSides(&m, o.polygon, 0.0, o.height);
    addFill(&m, o.polygon, o.height);
    out.markers.push_back(m);
  }
  for (const auto& u : world.unmodeled_obstacles) {
    if (u.shape == ltm::UnmodeledObstacle::Shape::kCircle) {
      auto m = base(frame, "unmodeled", id++, visualization_msgs::Marker::CYLINDER);
      m.pose.position = pt(u.center, u.height / 2);
      m.scale.x = m.scale.y = 2 * u.radius;
      m.scale.z = std::max(u.height, 0.01);
      m.color = rgba(1.0, 0.55, 0.0, 0.9);
      out.markers.push_back(m);
    } else {
      auto m = base(frame, "unmodeled", id++, visualization_msgs::Marker::TRIANGLE_LIST);
      m.color = rgba(1.0, 0.55, 0.0, 0.9);
      addSides(&m, u.polygon, 0.0, u.height);
      addFill(&m, u.polygon, u.height);
      out.markers.push_back(m);
    }
  }
  if (world.has_goal) {
    auto m = base(frame, "goal", id++, visualization_msgs::Marker::CYLINDER);
    m.pose.position = pt(world.goal, 0.5);
    m.scale.x = m.scale.y = 0.3;
    m.scale.z = 1.0;
    m.color = rgba(0.1, 0.8, 0.1, 0.8);
    out.markers.push_back(m);
  }
  return out;
}

visualization_msgs::MarkerArray movingMarkers(const ltm::WorldFile& world, const std::vector<Eigen::Vector2d>& at,
                                              const std::string& frame) {
  visualization_msgs::MarkerArray out;
  for (size_t i = 0; i < world.moving_obstacles.size() && i < at.size(); ++i) {
    const auto& mo = world.moving_obstacles[i];
    auto m = base(frame, "moving", static_cast<int>(i), visualization_msgs::Marker::CYLINDER);
    m.pose.position = pt(at[i], mo.height / 2);
    m.scale.x = m.scale.y = 2 * mo.radius;
    m.scale.z = std::max(mo.height, 0.01);
    m.color = rgba(0.85, 0.1, 0.6, 0.9);
    out.markers.push_back(m);
  }
  return out;
}

}  // namespace drv
}  // namespace aura
