// cartographer: AuRA's long-term memory on ROS (Ch. IV §2, L1401-1537). Loads the map file
// given by ~map, builds the meadow map once, and serves it:
//   aura/meadow_map   aura_msgs/MeadowMap (latched)
//   aura/meadows      visualization_msgs/MarkerArray (latched): meadows coloured by terrain,
//                     passable and impassable edges, transition zones, landmarks and places
//   aura/get_meadow_map, aura/get_meadow_at, aura/get_meadows_along_route   services
//   aura/stm/meadows  aura_msgs/InstantiatedMeadows (latched): the STM base level, per leg, from
//                     aura/route (route deposited) and aura/leg_status (leg complete), L1996-1998
// A map that cannot be loaded or decomposed is refused whole: the node says why and exits 1.
#include "stm_manager.h"

#include <aura_cartographer/map_file.h>
#include <aura_cartographer/markers.h>
#include <aura_cartographer/meadow_builder.h>
#include <aura_msgs/GetMeadowAt.h>
#include <aura_msgs/GetMeadowMap.h>
#include <aura_msgs/GetMeadowsAlongRoute.h>
#include <aura_msgs/InstantiatedMeadows.h>
#include <aura_msgs/LegStatus.h>
#include <aura_msgs/Route.h>
#include <aura_msgs/MeadowMap.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace aura {
namespace carto {

using geom::Vec2;
using ltm::BuiltMeadow;
using ltm::MeadowMapData;

namespace {

geometry_msgs::Point pt(const Vec2& v, double z = 0.0) { return viz::point(v, z); }
geometry_msgs::Point32 pt32(const Vec2& v) {
  geometry_msgs::Point32 p;
  p.x = static_cast<float>(v.x());
  p.y = static_cast<float>(v.y());
  return p;
}
using viz::rgba;
std_msgs::ColorRGBA terrainColour(const std::string& t, bool tz) {
  return tz ? rgba(1.0, 0.75, 0.1, 0.6) : viz::terrainColour(t, 0.55);
}
visualization_msgs::Marker marker(const std::string& ns, int id, int type) { return viz::marker("map", ns, id, type); }

}  // namespace

class Cartographer {
 public:
  Cartographer(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    // ~map, or ~world's own map, or both when they agree (ltm::mapServedFor).
    std::string map, world;
    pnh.param("map", map, map);
    pnh.param("world", world, world);
    const std::string path = ltm::mapServedFor(map, world);
    ltm::BuildParams p;
    std::string corner = "arc", split = "most", victim = "opposite";
    pnh.param("corner", corner, corner);
    pnh.param("split", split, split);
    pnh.param("victim", victim, victim);
    auto c = ltm::parseCornerMode(corner);
    auto s = ltm::parseSplitMode(split);
    auto v = ltm::parseVictimMode(victim);
    if (!c || !s || !v)
      throw std::runtime_error("cartographer: ~corner is arc|extend|chop, ~split most|least|first, ~victim opposite|leftmost|rightmost");
    p.corner = *c;
    p.split = *s;
    p.victim = *v;
    pnh.param("robot_radius", p.robot_radius, -1.0);
    pnh.param("safety_margin", p.safety_margin, -1.0);
    pnh.param("arc_tolerance", p.arc_tolerance, p.arc_tolerance);
    pnh.param("multi_terrain", p.multi_terrain, true);
    pnh.param("nearby_distance", nearby_, 10.0 * ltm::kMetresPerFoot);  // A25: 10 ft
    path_ = path;
    params_ = p;
    map_ = ltm::loadMap(path);           // throws MapError naming every problem
    data_ = ltm::buildMeadowMap(map_, p);  // throws BuildError
    ROS_INFO("cartographer: %s: %d meadows (%d splits, %d merges), %zu transition zones, built in %.2f ms",
             path.c_str(), data_.stats.meadows, data_.stats.splits, data_.stats.merges, data_.transition_zones.size(),
             data_.stats.ms_total);
    toMessage();
    map_pub_ = nh.advertise<aura_msgs::MeadowMap>("aura/meadow_map", 1, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("aura/meadows", 1, true);
    map_pub_.publish(msg_);
    marker_pub_.publish(markers());
    srv_map_ = nh.advertiseService("aura/get_meadow_map", &Cartographer::onGetMap, this);
    srv_at_ = nh.advertiseService("aura/get_meadow_at", &Cartographer::onGetAt, this);
    srv_route_ = nh.advertiseService("aura/get_meadows_along_route", &Cartographer::onAlongRoute, this);
    srv_reload_ = nh.advertiseService("aura/reload_map", &Cartographer::onReload, this);
    stm_meadows_pub_ = nh.advertise<aura_msgs::InstantiatedMeadows>("aura/stm/meadows", 1, true);
    route_sub_ = nh.subscribe("aura/route", 5, &Cartographer::onRoute, this);
    leg_sub_ = nh.subscribe("aura/leg_status", 20, &Cartographer::onLegStatus, this);
  }

  // Within d (m) of the mapped border or of a mapped obstacle, inside an obstacle, or outside
  // the border: what long-term memory already holds there.
  bool knownAt(const Vec2& c, double d) const {
    if (geom::distanceToBoundary(c, map_.border) <= d || !geom::coveredBy(c, map_.border)) return true;
    for (const auto& o : map_.obstacles)
      if (geom::distanceToBoundary(c, o.polygon) <= d || geom::coveredBy(c, o.polygon)) return true;
    return false;
  }

 private:
  void toMessage() {
    msg_.header.frame_id = "map";
    msg_.header.stamp = ros::Time::now();
    msg_.name = data_.name;
    msg_.source_file = data_.source_file;
    msg_.robot_radius = data_.robot_radius;
    msg_.safety_margin = data_.safety_margin;
    for (const BuiltMeadow& md : data_.meadows) {
      aura_msgs::Meadow m;
      m.id = md.id;
      const size_t n = md.polygon.size();
      for (size_t i = 0; i < n; ++i) {
        m.polygon.push_back(pt(md.polygon[i]));
        aura_msgs::MeadowEdge e;
        e.start = pt(md.polygon[i]);
        e.end = pt(md.polygon[(i + 1) % n]);
        e.passable = md.edges[i].passable;
        e.neighbor = md.edges[i].neighbor;
        e.start_original_vertex = md.original_vertex[i];
        e.end_original_vertex = md.original_vertex[(i + 1) % n];
        m.edges.push_back(e);
      }
      m.terrain = md.terrain;
      m.traversability = md.traversability;
      m.impassable = !std::isfinite(md.traversability);
      if (md.stats) {
        const auto& st = *md.stats;
        m.terrain_stats.terrain = md.terrain;
        m.terrain_stats.mean_translational_error = st.mean_translational_error;
        m.terrain_stats.mean_inertial_error = st.mean_inertial_error;
        m.terrain_stats.translational_stddev = st.translational_stddev;
        m.terrain_stats.mean_drift = st.mean_drift;
        m.terrain_stats.drift_stddev = st.drift_stddev;
        m.terrain_stats.mean_rotational_error = st.mean_rotational_error;
        m.terrain_stats.rotational_stddev = st.rotational_stddev;
        m.terrain_stats.skitter = st.skitter;
        m.terrain_stats.skitter_stddev = st.skitter_stddev;
      }
      m.unmodeled_obstacle_density = md.unmodeled_obstacle_density;
      m.transition_zone = md.transition_zone;
      m.visible_landmarks = md.visible_landmarks;
      msg_.meadows.push_back(m);
    }
    for (const auto& t : data_.transition_zones) {
      aura_msgs::TransitionZone z;
      z.meadow_id = t.meadow_id;
      z.terrain_a = t.terrain_a;
      z.terrain_b = t.terrain_b;
      z.meadow_a = t.meadow_a;
      z.meadow_b = t.meadow_b;
      z.shared_edge_start = pt(t.shared_start);
      z.shared_edge_end = pt(t.shared_end);
      z.width = t.width;
      for (const auto& f : t.forbidden_zones) {
        geometry_msgs::Polygon poly;
        for (const Vec2& v : f) poly.points.push_back(pt32(v));
        z.forbidden_zones.push_back(poly);
      }
      msg_.transition_zones.push_back(z);
    }
    for (const auto& l : map_.landmarks) {
      aura_msgs::Landmark lm;
      lm.name = l.name;
      lm.landmark_class = l.cls;
      lm.uncertainty_class = static_cast<uint8_t>(l.uncertaintyClass());
      lm.position = pt(l.position);
      lm.height = l.height;
      lm.radius = l.radius;
      for (const Vec2& end : l.segment) lm.segment.push_back(pt(end));
      lm.obstacle = l.obstacle;
      lm.min_recognition_distance = l.min_range;
      lm.max_recognition_distance = l.max_range;
      lm.has_view_heading = l.has_view_heading;
      lm.view_heading_min = l.view_heading_lo;
      lm.view_heading_max = l.view_heading_hi;
      msg_.landmarks.push_back(lm);
    }
    for (const auto& p : map_.places) {
      aura_msgs::Place pl;
      pl.name = p.name;
      pl.position = pt(p.position);
      msg_.places.push_back(pl);
    }
    for (const Vec2& v : map_.border) msg_.border.points.push_back(pt32(v));
    for (const auto& o : map_.obstacles) {
      geometry_msgs::Polygon poly;
      for (const Vec2& v : o.polygon) poly.points.push_back(pt32(v));
      msg_.obstacles.push_back(poly);
      msg_.obstacle_names.push_back(o.name);
    }
    for (const auto& [type, tau] : map_.traversability) {
      msg_.terrain_types.push_back(type);
      msg_.terrain_traversability.push_back(tau);
    }
    msg_.default_terrain = map_.default_terrain;
    for (const auto& r : map_.regions) {
      aura_msgs::TerrainRegion t;
      t.name = r.name;
      t.type = r.type;
      for (const Vec2& v : r.polygon) t.polygon.points.push_back(pt32(v));
      msg_.terrain_regions.push_back(t);
    }
    msg_.corner = ltm::toString(params_.corner);
    msg_.arc_tolerance = params_.arc_tolerance;
    msg_.split = ltm::toString(params_.split);
    msg_.victim = ltm::toString(params_.victim);
    msg_.multi_terrain = params_.multi_terrain;
  }

  visualization_msgs::MarkerArray markers() const {
    visualization_msgs::MarkerArray out;
    // Filled meadows: one triangle list, coloured per meadow (a fan: meadows are convex).
    auto fill = marker("meadows", 0, visualization_msgs::Marker::TRIANGLE_LIST);
    for (const BuiltMeadow& md : data_.meadows) {
      const auto colour = terrainColour(md.terrain, md.transition_zone);
      for (size_t i = 1; i + 1 < md.polygon.size(); ++i)
        for (const Vec2* v : {&md.polygon[0], &md.polygon[i], &md.polygon[i + 1]}) {
          fill.points.push_back(pt(*v, 0.02));
          fill.colors.push_back(colour);
        }
    }
    out.markers.push_back(fill);
    auto passable = marker("passable_edges", 0, visualization_msgs::Marker::LINE_LIST);
    passable.scale.x = 0.03;
    passable.color = rgba(0.1, 0.8, 0.2, 0.9);
    auto walls = marker("impassable_edges", 0, visualization_msgs::Marker::LINE_LIST);
    walls.scale.x = 0.06;
    walls.color = rgba(0.05, 0.05, 0.05, 1.0);
    for (const BuiltMeadow& md : data_.meadows)
      for (size_t i = 0; i < md.polygon.size(); ++i) {
        auto& m = md.edges[i].passable ? passable : walls;
        m.points.push_back(pt(md.polygon[i], 0.04));
        m.points.push_back(pt(md.polygon[(i + 1) % md.polygon.size()], 0.04));
      }
    out.markers.push_back(passable);
    out.markers.push_back(walls);
    auto forbidden = marker("forbidden_zones", 0, visualization_msgs::Marker::TRIANGLE_LIST);
    forbidden.color = rgba(0.9, 0.1, 0.1, 0.7);
    for (const auto& t : data_.transition_zones)
      for (const auto& f : t.forbidden_zones)
        for (const auto& tri : geom::triangulate(f))
          for (const Vec2& v : tri) forbidden.points.push_back(pt(v, 0.03));
    if (!forbidden.points.empty()) out.markers.push_back(forbidden);
    int id = 0;
    for (const auto& l : map_.landmarks) {
      auto m = marker("landmarks", id, visualization_msgs::Marker::CYLINDER);
      const double h = l.height > 0 ? l.height : 1.0;
      m.pose.position = pt(l.position, h / 2);
      m.scale.x = m.scale.y = 0.25;
      m.scale.z = h;
      m.color = rgba(0.95, 0.85, 0.2, 1.0);
      out.markers.push_back(m);
      auto label = marker("landmark_labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING);
      label.pose.position = pt(l.position, h + 0.6);
      label.scale.z = 0.6;
      label.text = l.name;
      out.markers.push_back(label);
    }
    id = 0;
    for (const auto& p : map_.places) {
      auto m = marker("places", id, visualization_msgs::Marker::SPHERE);
      m.pose.position = pt(p.position, 0.2);
      m.scale.x = m.scale.y = m.scale.z = 0.4;
      m.color = rgba(0.2, 0.4, 1.0, 1.0);
      out.markers.push_back(m);
      auto label = marker("place_labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING);
      label.pose.position = pt(p.position, 1.0);
      label.scale.z = 0.7;
      label.color = rgba(0.7, 0.8, 1.0, 1.0);
      label.text = p.name;
      out.markers.push_back(label);
    }
    // rviz flags a list marker without points as an error (a map with no obstacles, no zones).
    out.markers.erase(std::remove_if(out.markers.begin(), out.markers.end(),
                                     [](const visualization_msgs::Marker& m) {
                                       const bool list = m.type == visualization_msgs::Marker::LINE_LIST ||
                                                         m.type == visualization_msgs::Marker::TRIANGLE_LIST ||
                                                         m.type == visualization_msgs::Marker::SPHERE_LIST ||
                                                         m.type == visualization_msgs::Marker::LINE_STRIP;
                                       return list && m.points.empty();
                                     }),
                      out.markers.end());
    return out;
  }

  // Reads the map file again (after the feature editor changed it) and rebuilds; a file that is
  // now refused leaves the current meadow map in service.
  bool onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    try {
      ltm::MapFile m = ltm::loadMap(path_);
      ltm::MeadowMapData d = ltm::buildMeadowMap(m, params_);
      map_ = std::move(m);
      data_ = std::move(d);
    } catch (const std::exception& e) {
      res.success = false;
      res.message = std::string("kept the current meadow map: ") + e.what();
      ROS_WARN("cartographer: reload refused: %s", e.what());
      return true;
    }
    msg_ = aura_msgs::MeadowMap();
    toMessage();
    map_pub_.publish(msg_);
    marker_pub_.publish(markers());
    res.success = true;
    res.message = std::to_string(data_.stats.meadows) + " meadows, " + std::to_string(data_.transition_zones.size()) +
                  " transition zones";
    ROS_INFO("cartographer: reloaded %s: %s", path_.c_str(), res.message.c_str());
    return true;
  }

  bool onGetMap(aura_msgs::GetMeadowMap::Request&, aura_msgs::GetMeadowMap::Response& res) {
    res.map = msg_;
    return true;
  }

  bool onGetAt(aura_msgs::GetMeadowAt::Request& req, aura_msgs::GetMeadowAt::Response& res) {
    if (!req.point.header.frame_id.empty() && req.point.header.frame_id != "map") {
      res.found = false;
      res.meadow_id = -1;
      res.reason = "the point must be in frame 'map', not '" + req.point.header.frame_id + "'";
      return true;
    }
    const Vec2 q(req.point.point.x, req.point.point.y);
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      res.found = false;
      res.meadow_id = -1;
      res.reason = "the point is not a finite number";
      return true;
    }
    const int id = ltm::meadowAt(data_, q);
    res.found = id >= 0;
    res.meadow_id = id;
    if (id >= 0) {
      res.meadow = msg_.meadows[static_cast<size_t>(id)];
    } else {
      res.reason = whyNotFree(q);
    }
    return true;
  }

  std::string whyNotFree(const Vec2& q) const {
    if (!geom::coveredBy(q, map_.border)) return "outside the map's border";
    for (const auto& o : map_.obstacles)
      if (geom::coveredBy(q, o.polygon)) return "inside obstacle '" + o.name + "'";
    return "within the robot radius plus safety margin (" + std::to_string(data_.robot_radius + data_.safety_margin) +
           " m) of a wall or obstacle, or in a forbidden zone";
  }

  // The STM instantiator's query (A25): per leg, the meadows it crosses (start, on path, end),
  // those sharing an edge or a vertex with them (adjacent), and those within nearby_distance
  // of the leg (other).
  bool onAlongRoute(aura_msgs::GetMeadowsAlongRoute::Request& req, aura_msgs::GetMeadowsAlongRoute::Response& res) {
    res.meadows = instantiate(req.route, req.leg_index);
    return true;
  }

  // The meadow instantiator (M6c, L1996-1998), driven by events: a deposited route instantiates
  // its first leg's meadows; the pilot's leg-complete deactivates them (kept, cached, inactive)
  // and instantiates the next leg's. Published latched on aura/stm/meadows.
  void onRoute(const aura_msgs::Route::ConstPtr& r) {
    route_ = *r;
    cached_.clear();
    if (r->legs.empty()) {
      aura_msgs::InstantiatedMeadows none;
      none.header.frame_id = "map";
      none.header.stamp = ros::Time::now();
      none.route_id = r->id;
      stm_meadows_pub_.publish(none);
      return;
    }
    instantiateLeg(0);
  }
  void onLegStatus(const aura_msgs::LegStatus::ConstPtr& s) {
    if (s->route_id != route_.id || s->status != aura_msgs::LegStatus::COMPLETE) return;
    if (s->leg_index + 1 < route_.legs.size()) instantiateLeg(static_cast<int>(s->leg_index) + 1);
    else {
      for (auto& m : cached_) m.active = false;  // route complete: everything inactive
      publishStm(static_cast<int>(s->leg_index));
    }
  }
  void instantiateLeg(int i) {
    const auto now = instantiate(route_, i);
    std::set<int> fresh;
    for (const auto& m : now.meadows) fresh.insert(m.ltm_meadow);
    std::vector<aura_msgs::InstantiatedMeadow> keep;
    for (auto m : cached_)
      if (!fresh.count(m.ltm_meadow)) {
        m.active = false;
        keep.push_back(m);
      }
    cached_ = now.meadows;
    cached_.insert(cached_.end(), keep.begin(), keep.end());
    publishStm(i);
    ROS_INFO("cartographer: STM: leg %d of route %u: %zu meadows instantiated, %zu cached inactive", i, route_.id,
             now.meadows.size(), keep.size());
  }
  void publishStm(int leg) {
    aura_msgs::InstantiatedMeadows out;
    out.header.frame_id = "map";
    out.header.stamp = ros::Time::now();
    out.route_id = route_.id;
    out.leg_index = static_cast<uint32_t>(std::max(0, leg));
    out.meadows = cached_;
    stm_meadows_pub_.publish(out);
  }

  aura_msgs::InstantiatedMeadows instantiate(const aura_msgs::Route& route, int leg_index) {
    aura_msgs::InstantiatedMeadows out;
    out.header.frame_id = "map";
    out.header.stamp = ros::Time::now();
    out.route_id = route.id;
    out.leg_index = leg_index < 0 ? 0 : static_cast<uint32_t>(leg_index);
    std::map<int, uint8_t> tags;
    for (const auto& leg : route.legs) {
      if (leg_index >= 0 && static_cast<int>(leg.index) != leg_index) continue;
      const Vec2 a(leg.start.x, leg.start.y), b(leg.end.x, leg.end.y);
      const int s = ltm::meadowAt(data_, a), e = ltm::meadowAt(data_, b);
      for (const BuiltMeadow& md : data_.meadows) {
        const double dist = segmentToPolygon(a, b, md.polygon);
        if (dist <= 1e-9) tags.emplace(md.id, aura_msgs::InstantiatedMeadow::TAG_ON_PATH);
      }
      for (int m : leg.meadows)
        if (m >= 0 && m < static_cast<int>(data_.meadows.size())) tags.emplace(m, aura_msgs::InstantiatedMeadow::TAG_ON_PATH);
      if (s >= 0) tags[s] = aura_msgs::InstantiatedMeadow::TAG_START;
      if (e >= 0) tags[e] = aura_msgs::InstantiatedMeadow::TAG_END;
    }
    std::set<int> on_path;
    for (const auto& [id, tag] : tags) on_path.insert(id);
    for (int id : on_path) {
      const BuiltMeadow& md = data_.meadows[static_cast<size_t>(id)];
      for (const BuiltMeadow& other : data_.meadows) {
        if (tags.count(other.id)) continue;
        if (sharesVertexOrEdge(md, other)) tags.emplace(other.id, aura_msgs::InstantiatedMeadow::TAG_ADJACENT);
      }
    }
    for (const auto& leg : route.legs) {
      if (leg_index >= 0 && static_cast<int>(leg.index) != leg_index) continue;
      const Vec2 a(leg.start.x, leg.start.y), b(leg.end.x, leg.end.y);
      for (const BuiltMeadow& md : data_.meadows)
        if (!tags.count(md.id) && segmentToPolygon(a, b, md.polygon) <= nearby_)
          tags.emplace(md.id, aura_msgs::InstantiatedMeadow::TAG_OTHER);
    }
    for (const auto& [id, tag] : tags) {
      aura_msgs::InstantiatedMeadow im;
      im.tag = tag;
      im.ltm_meadow = id;
      im.active = true;
      im.meadow = msg_.meadows[static_cast<size_t>(id)];
      out.meadows.push_back(im);
    }
    return out;
  }

  static bool sharesVertexOrEdge(const BuiltMeadow& a, const BuiltMeadow& b) {
    for (const Vec2& p : a.polygon)
      for (size_t i = 0; i < b.polygon.size(); ++i) {
        const Vec2 &u = b.polygon[i], &v = b.polygon[(i + 1) % b.polygon.size()];
        if (pointToSegment(p, u, v) < 1e-7) return true;
      }
    return false;
  }
  static double pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 d = b - a;
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
  }
  // Distance from segment ab to a convex polygon (0 when they meet).
  static double segmentToPolygon(const Vec2& a, const Vec2& b, const geom::Polygon& poly) {
    if (geom::coveredBy(a, poly) || geom::coveredBy(b, poly)) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &u = poly[i], &v = poly[(i + 1) % n];
      auto cr = [](const Vec2& o, const Vec2& p, const Vec2& q) {
        return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x());
      };
      const double d1 = cr(a, b, u), d2 = cr(a, b, v), d3 = cr(u, v, a), d4 = cr(u, v, b);
      if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;
      best = std::min({best, pointToSegment(u, a, b), pointToSegment(v, a, b), pointToSegment(a, u, v),
                       pointToSegment(b, u, v)});
    }
    return best;
  }

  std::string path_;
  ltm::BuildParams params_;
  ltm::MapFile map_;
  MeadowMapData data_;
  aura_msgs::MeadowMap msg_;
  double nearby_ = 3.048;
  ros::Publisher map_pub_, marker_pub_;
  ros::ServiceServer srv_map_, srv_at_, srv_route_, srv_reload_;
  ros::Publisher stm_meadows_pub_;
  ros::Subscriber route_sub_, leg_sub_;
  aura_msgs::Route route_;
  std::vector<aura_msgs::InstantiatedMeadow> cached_;
};

}  // namespace carto
}  // namespace aura

int main(int argc, char** argv) {
  ros::init(argc, argv, "cartographer");
  ros::NodeHandle nh, pnh("~");
  try {
    aura::carto::Cartographer node(nh, pnh);
    aura::carto::StmManager stm(nh, pnh);  // short-term memory's sonar grid
    stm.setKnown([&node](const Eigen::Vector2d& c, double d) { return node.knownAt(c, d); });
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("cartographer: %s", e.what());
    return 1;
  }
  return 0;
}
