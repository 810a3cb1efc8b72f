// The cartographer's aura_msgs/MeadowMap back into long-term memory's plain types, for the nodes
// that read LTM from the cartographer (the navigator, the uncertainty manager, the landmark
// finder): long-term memory is read-only to them (F6, L1013-1020). The one conversion.
#pragma once

#include "aura_cartographer/map_file.h"
#include "aura_cartographer/meadow_builder.h"

#include <aura_msgs/MeadowMap.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace aura {
namespace ltm {

inline ltm::Landmark landmarkFromMsg(const aura_msgs::Landmark& m) {
  ltm::Landmark l;
  l.name = m.name;
  l.cls = m.landmark_class;
  l.position = geom::Vec2(m.position.x, m.position.y);
  l.height = m.height;
  l.radius = m.radius;
  for (const auto& p : m.segment) l.segment.emplace_back(p.x, p.y);
  l.obstacle = m.obstacle;
  l.min_range = m.min_recognition_distance;
  l.max_range = m.max_recognition_distance;
  l.has_view_heading = m.has_view_heading;
  l.view_heading_lo = m.view_heading_min;
  l.view_heading_hi = m.view_heading_max;
  return l;
}

inline std::pair<std::shared_ptr<ltm::MeadowMapData>, std::shared_ptr<ltm::MapFile>> fromMsg(const aura_msgs::MeadowMap& msg) {
  auto data = std::make_shared<ltm::MeadowMapData>();
  auto map = std::make_shared<ltm::MapFile>();
  data->name = map->name = msg.name;
  data->source_file = map->source_file = msg.source_file;
  map->frame_id = msg.header.frame_id.empty() ? "map" : msg.header.frame_id;
  data->robot_radius = msg.robot_radius;
  data->safety_margin = msg.safety_margin;
  for (const auto& m : msg.meadows) {
    ltm::BuiltMeadow b;
    b.id = m.id;
    for (const auto& p : m.polygon) b.polygon.emplace_back(p.x, p.y);
    for (const auto& e : m.edges) {
      ltm::BuiltEdge be;
      be.passable = e.passable;
      be.neighbor = e.neighbor;
      be.kind = e.passable ? "split" : "wall";
      b.edges.push_back(be);
      b.original_vertex.push_back(e.start_original_vertex);
    }
    b.terrain = m.terrain;
    b.traversability = m.impassable ? std::numeric_limits<double>::infinity() : m.traversability;
    b.transition_zone = m.transition_zone;
    b.visible_landmarks = m.visible_landmarks;
    b.unmodeled_obstacle_density = m.unmodeled_obstacle_density;
    data->meadows.push_back(std::move(b));
  }
  // Connected pieces of the meadow graph.
  const size_t n = data->meadows.size();
  std::vector<int> comp(n, -1);
  int next = 0;
  for (size_t s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<size_t> stack{s};
    comp[s] = next;
    while (!stack.empty()) {
      const size_t u = stack.back();
      stack.pop_back();
      for (const auto& e : data->meadows[u].edges)
        if (e.passable && e.neighbor >= 0 && static_cast<size_t>(e.neighbor) < n && comp[static_cast<size_t>(e.neighbor)] < 0) {
          comp[static_cast<size_t>(e.neighbor)] = next;
          stack.push_back(static_cast<size_t>(e.neighbor));
        }
    }
    ++next;
  }
  for (size_t i = 0; i < n; ++i) data->meadows[i].component = comp[i];
  data->stats.components = next;
  data->stats.meadows = static_cast<int>(n);
  for (const auto& z : msg.transition_zones) {
    ltm::BuiltTransitionZone t;
    t.meadow_id = z.meadow_id;
    t.terrain_a = z.terrain_a;
    t.terrain_b = z.terrain_b;
    t.meadow_a = z.meadow_a;
    t.meadow_b = z.meadow_b;
    t.shared_start = geom::Vec2(z.shared_edge_start.x, z.shared_edge_start.y);
    t.shared_end = geom::Vec2(z.shared_edge_end.x, z.shared_edge_end.y);
    t.width = z.width;
    for (const auto& f : z.forbidden_zones) {
      geom::Polygon p;
      for (const auto& q : f.points) p.emplace_back(q.x, q.y);
      t.forbidden_zones.push_back(p);
    }
    data->transition_zones.push_back(std::move(t));
  }
  for (const auto& q : msg.border.points) map->border.emplace_back(q.x, q.y);
  for (size_t i = 0; i < msg.obstacles.size(); ++i) {
    ltm::Obstacle o;
    o.name = i < msg.obstacle_names.size() ? msg.obstacle_names[i] : "obstacle_" + std::to_string(i);
    for (const auto& q : msg.obstacles[i].points) o.polygon.emplace_back(q.x, q.y);
    o.height = 0;
    map->obstacles.push_back(std::move(o));
  }
  for (size_t i = 0; i < msg.terrain_types.size() && i < msg.terrain_traversability.size(); ++i)
    map->traversability[msg.terrain_types[i]] = msg.terrain_traversability[i];
  for (const auto& p : msg.places) map->places.push_back({p.name, geom::Vec2(p.position.x, p.position.y)});
  for (const auto& l : msg.landmarks) map->landmarks.push_back(landmarkFromMsg(l));
  // What a re-decomposition needs to build the meadows as the cartographer did: the terrain
  // (without it a local path reorientation planned over one concrete plane), the robot and how
  // they were built. A publisher that leaves them empty gets the defaults.
  if (!msg.default_terrain.empty()) map->default_terrain = msg.default_terrain;
  for (const auto& r : msg.terrain_regions) {
    ltm::TerrainRegion t;
    t.name = r.name;
    t.type = r.type;
    for (const auto& q : r.polygon.points) t.polygon.emplace_back(q.x, q.y);
    map->regions.push_back(std::move(t));
  }
  if (msg.robot_radius > 0) {
    map->robot_radius = data->params.robot_radius = msg.robot_radius;
    map->safety_margin = data->params.safety_margin = msg.safety_margin;
    map->robot_given = true;
  }
  if (auto c = ltm::parseCornerMode(msg.corner)) data->params.corner = *c;
  if (msg.arc_tolerance > 0) data->params.arc_tolerance = msg.arc_tolerance;
  if (auto s = ltm::parseSplitMode(msg.split)) data->params.split = *s;
  if (auto v = ltm::parseVictimMode(msg.victim)) data->params.victim = *v;
  if (!msg.corner.empty()) data->params.multi_terrain = msg.multi_terrain;
  return {data, map};
}

}  // namespace ltm
}  // namespace aura
