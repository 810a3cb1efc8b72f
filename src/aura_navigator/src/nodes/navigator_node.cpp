// navigator: AuRA's navigator (Ch. IV §4-5, Fig. 23), a thin wrapper round aura_nav.
//   subscribes aura/meadow_map   aura_msgs/MeadowMap (latched, from the cartographer: F6)
//              aura/leg_status   aura_msgs/LegStatus (from the pilot: F9)
//   publishes  aura/route        aura_msgs/Route (latched; its publication is the route-deposited flag, L1994: F7/F8)
//              aura/global_path  nav_msgs/Path (latched, for rviz)
//              aura/route_markers visualization_msgs/MarkerArray (latched: raw path, legs, crossings, cost)
//              aura/navigator_status aura_msgs/NavigatorStatus (to the mission planner: F5)
//   services   aura/plan_path    aura_msgs/PlanPath
//              aura/clear_route  std_srvs/Trigger (withdraws the current route)
// Respawned, it takes up the mission in force (its route latched again under the same id,
// param_memory.h). When the pilot reports a failed leg the navigator replans on its own, from
// the robot's pose (tf map -> ~robot_frame) with the obstacles that blocked the leg added ("Upon
// pilot failure, the navigator may initiate replanning without reinvoking the mission planner",
// L1028; L2043).
#include "aura_navigator/navigator.h"
#include <aura_cartographer/param_memory.h>
#include <aura_cartographer/meadow_map_msg.h>

#include "aura_cartographer/markers.h"

#include <aura_msgs/LegStatus.h>
#include <aura_msgs/MeadowMap.h>
#include <aura_msgs/NavigatorStatus.h>
#include <aura_msgs/PlanPath.h>
#include <aura_msgs/Route.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>

using namespace aura;
using geom::Vec2;

namespace {

class NavigatorNode {
 public:
  NavigatorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : tf_listener_(tf_) {
    std::string search = "a1";
    pnh.param("search", search, search);
    if (auto s = nav::parseSearch(search)) defaults_.search = *s;
    else ROS_ERROR("navigator: ~search '%s' is neither a1 nor a3; using a1", search.c_str());
    pnh.param("improve", defaults_.improve, defaults_.improve);
    pnh.param("funnel", defaults_.funnel, defaults_.funnel);
    pnh.param("slide_margin", defaults_.slide_margin, defaults_.slide_margin);
    pnh.param("triad_margin", defaults_.triad_margin, defaults_.triad_margin);
    pnh.param("relax", defaults_.relax, defaults_.relax);
    pnh.param("relax_step", defaults_.relax_step, defaults_.relax_step);
    pnh.param("planner", defaults_.planner, defaults_.planner);
    pnh.param("ompl_time", defaults_.ompl_time, defaults_.ompl_time);
    pnh.param("max_replans", max_replans_, max_replans_);
    pnh.param("replan_start_snap", replan_start_snap_, replan_start_snap_);
    pnh.param("blocker_known_tolerance", defaults_.known_tolerance, 0.3);
    // Each global replan of a mission gives the obstacles STM reported this much more room (m).
    pnh.param("blocker_margin_step", blocker_margin_step_, 0.3);
    pnh.param("blocker_margin_max", blocker_margin_max_, 0.9);
    pnh.param("robot_frame", robot_frame_, robot_frame_);
    pnh.param("tf_timeout", tf_timeout_, tf_timeout_);
    route_pub_ = nh.advertise<aura_msgs::Route>("aura/route", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("aura/global_path", 1, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("aura/route_markers", 1, true);
    status_pub_ = nh.advertise<aura_msgs::NavigatorStatus>("aura/navigator_status", 10, true);
    map_sub_ = nh.subscribe("aura/meadow_map", 1, &NavigatorNode::onMap, this);
    leg_sub_ = nh.subscribe("aura/leg_status", 20, &NavigatorNode::onLegStatus, this);
    plan_srv_ = nh.advertiseService("aura/plan_path", &NavigatorNode::onPlan, this);
    clear_srv_ = nh.advertiseService("aura/clear_route", &NavigatorNode::onClear, this);
    // Route ids keep increasing across restarts of this node (100 per second of wall time since
    // 2023), so that a pilot never takes a new route for an old one.
    next_route_id_ = static_cast<uint32_t>(std::max(1.0, (ros::WallTime::now().toSec() - 1.7e9) * 100.0));
    std::lock_guard<std::mutex> lock(mu_);
    if (resumeMission())
      publishStatus(aura_msgs::NavigatorStatus::ROUTE_DEPOSITED, "route taken up again after a restart");
    else
      publishStatus(aura_msgs::NavigatorStatus::IDLE, "waiting for a mission");
  }

 private:
  void onMap(const aura_msgs::MeadowMap::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mu_);
    try {
      auto [data, map] = ltm::fromMsg(*msg);
      auto n = std::make_unique<nav::Navigator>(data, map);
      // The cartographer's map is in metres; reasons say so.
      nav_ = std::move(n);
      map_msg_ = msg;
      frame_ = map->frame_id;
      ROS_INFO("navigator: meadow map '%s' (%zu meadows, %zu passable links, %zu transition zones)", msg->name.c_str(),
               data->meadows.size(), nav_->portals().size(), data->transition_zones.size());
    } catch (const std::exception& e) {
      ROS_ERROR("navigator: refused the meadow map '%s': %s", msg->name.c_str(), e.what());
    }
  }

  // Up to ~tf_timeout s of wall time for a transform: simulated time may stand still (a lockstep
  // simulation held while the pilot waits for a route), and tf's own timeout, in simulated time,
  // would then never end.
  void awaitTransform(const std::string& target, const std::string& source, const ros::Time& stamp) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(std::max(0.0, tf_timeout_));
    while (!tf_.canTransform(target, source, stamp) && ros::WallTime::now() < until && ros::ok()) ros::WallDuration(0.005).sleep();
  }

  bool toMap(const std::string& frame, const ros::Time& stamp, const Vec2& p, Vec2* out, std::string* why) {
    if (frame.empty() || frame == frame_) {
      *out = p;
      return true;
    }
    try {
      awaitTransform(frame_, frame, stamp);
      const auto t = tf_.lookupTransform(frame_, frame, stamp);
      tf2::Transform tr;
      tr.setOrigin({t.transform.translation.x, t.transform.translation.y, t.transform.translation.z});
      tr.setRotation({t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w});
      const tf2::Vector3 q = tr * tf2::Vector3(p.x(), p.y(), 0);
      *out = Vec2(q.x(), q.y());
      return true;
    } catch (const tf2::TransformException& e) {
      *why = "cannot express frame '" + frame + "' in '" + frame_ + "': " + e.what();
      return false;
    }
  }

  // At `at` when it is given and tf has it within ~tf_timeout (a replan: the pose of the instant
  // the pilot failed the leg, the same in every run of a lockstep simulation), else the latest.
  bool robotPosition(Vec2* out, const ros::Time& at = ros::Time(0)) {
    try {
      ros::Time when = at;
      if (!at.isZero()) {
        awaitTransform(frame_, robot_frame_, at);
        if (!tf_.canTransform(frame_, robot_frame_, at)) when = ros::Time(0);
      }
      if (when.isZero()) awaitTransform(frame_, robot_frame_, ros::Time(0));
      const auto t = tf_.lookupTransform(frame_, robot_frame_, when);
      *out = Vec2(t.transform.translation.x, t.transform.translation.y);
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5, "navigator: no robot pose (%s -> %s): %s", frame_.c_str(), robot_frame_.c_str(), e.what());
      return false;
    }
  }

  bool onPlan(aura_msgs::PlanPath::Request& req, aura_msgs::PlanPath::Response& res) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!nav_) {
      res.status = aura_msgs::PlanPath::Response::INVALID_MAP;
      res.reason = "no meadow map yet (is the cartographer running?)";
      return true;
    }
    nav::PlanOptions o;
    if (!optionsFor(req, &o, &res.reason)) {
      res.status = aura_msgs::PlanPath::Response::INVALID_MAP;
      return true;
    }
    std::string why;
    Vec2 start, goal;
    if (!toMap(req.start.header.frame_id, req.start.header.stamp, {req.start.pose.position.x, req.start.pose.position.y}, &start, &why)) {
      res.status = aura_msgs::PlanPath::Response::INVALID_START;
      res.reason = why;
      return true;
    }
    if (!toMap(req.goal.header.frame_id, req.goal.header.stamp, {req.goal.pose.position.x, req.goal.pose.position.y}, &goal, &why)) {
      res.status = aura_msgs::PlanPath::Response::INVALID_GOAL;
      res.reason = why;
      return true;
    }
    aura_msgs::PlanPath::Request kept = req;  // the mission's request, its blockers in the map frame
    kept.blocking_obstacles.clear();
    for (const auto& b : req.blocking_obstacles) {
      Vec2 c;
      if (toMap(b.header.frame_id, b.header.stamp, {b.position.x, b.position.y}, &c, &why)) {
        o.blockers.push_back({c, b.radius});
        kept.blocking_obstacles.push_back(inMap(b, c));
      } else {
        ROS_WARN("navigator: dropped a blocking obstacle: %s", why.c_str());
      }
    }
    const nav::PathResult r = nav_->plan(start, goal, o);
    res.status = statusCode(r.status);
    res.reason = r.reason;
    if (r.status != nav::Status::kOk) {
      ROS_WARN("navigator: no path: %s", r.reason.c_str());
      return true;
    }
    res.route = routeMsg(r, o, req.deposit ? next_route_id_ : 0);
    res.path = pathMsg(r);
    ROS_INFO("navigator: %s path, %zu legs, %.2f m, cost %.2f (raw %.2f), %d transition-zone crossings, search %.3f ms, improvement %.3f ms",
             nav::toString(o.search).c_str(), res.route.legs.size(), r.length, r.cost, r.raw_cost, r.tz_crossings, r.ms_search,
             r.ms_improve);
    if (req.deposit) {
      mission_ = Mission();
      mission_.active = true;
      mission_.goal = goal;
      mission_.options = o;
      mission_.request = kept;
      ++next_route_id_;
      deposit(res.route, res.path, r);
      publishStatus(aura_msgs::NavigatorStatus::ROUTE_DEPOSITED, "");
    }
    return true;
  }

  void onLegStatus(const aura_msgs::LegStatus::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!mission_.active || msg->route_id != mission_.route.id) return;  // stale or foreign
    if (msg->status == aura_msgs::LegStatus::COMPLETE) {
      ++mission_.legs_completed;
      if (msg->leg_index + 1 >= mission_.route.legs.size()) {
        mission_.active = false;
        publishStatus(aura_msgs::NavigatorStatus::COMPLETE, "the last leg is complete");
      }
      keepMission();
      return;
    }
    if (msg->status != aura_msgs::LegStatus::FAILED) return;
    if (!nav_) {  // taken up again after a restart, before the cartographer's map came
      mission_.active = false;
      publishStatus(aura_msgs::NavigatorStatus::FAILED, "leg " + std::to_string(msg->leg_index) + " failed (" + msg->reason +
                                                            ") and there is no meadow map yet to replan on");
      keepMission();
      return;
    }
    // Global replanning in light of the newly discovered blockage (L2043).
    ++mission_.replans;
    if (mission_.replans > static_cast<uint32_t>(max_replans_)) {
      mission_.active = false;
      std::ostringstream os;
      os << "gave up after " << max_replans_ << " global replans; last failure: " << msg->reason;
      publishStatus(aura_msgs::NavigatorStatus::FAILED, os.str());
      keepMission();
      return;
    }
    const size_t blockers_before = mission_.options.blockers.size();
    const size_t reported_before = mission_.request.blocking_obstacles.size();
    std::vector<std::pair<Vec2, double>> reported;  // what this leg reported, in the map frame
    for (const auto& b : msg->blocking_obstacles) {
      Vec2 c;
      std::string why;
      if (toMap(b.header.frame_id, b.header.stamp, {b.position.x, b.position.y}, &c, &why)) {
        reported.push_back({c, b.radius});
        mission_.request.blocking_obstacles.push_back(inMap(b, c));
      }
    }
    mission_.options.blockers.insert(mission_.options.blockers.end(), reported.begin(), reported.end());
    Vec2 start;
    if (!robotPosition(&start, msg->header.stamp)) {
      // Without a pose, the failed leg's start (the pilot fell back to it) is the best guess.
      const auto& leg = mission_.route.legs.at(std::min<size_t>(msg->leg_index, mission_.route.legs.size() - 1));
      start = Vec2(leg.start.x, leg.start.y);
    }
    nav::PlanOptions o = mission_.options;
    o.start_snap = replan_start_snap_;
    // More room for what was reported with every replan, if the map has room for it: with the
    // extra room there may be no way left (cones closer than that to each other), then less.
    nav::PathResult r;
    for (double margin = std::min(blocker_margin_max_, blocker_margin_step_ * mission_.replans);; margin -= blocker_margin_step_) {
      o.blocker_margin = std::max(0.0, margin);
      r = nav_->plan(start, mission_.goal, o);
      if (r.status == nav::Status::kOk || o.blocker_margin <= 0.0 || blocker_margin_step_ <= 0.0) break;
    }
    bool only_way = false;
    if (r.status != nav::Status::kOk && !reported.empty()) {
      // What this leg reported closes every way to the goal. Something standing in the only
      // way may yet move off (a person, a cart wheeled away): that way is tried again, as it was
      // before the report, within the mission's replans (beyond the text).
      nav::PlanOptions before = o;
      before.blockers.resize(blockers_before);
      const nav::PathResult again = nav_->plan(start, mission_.goal, before);
      if (again.status == nav::Status::kOk) {
        ROS_WARN("navigator: what leg %u reported closes every way to the goal (%s); the way is tried again, its legs "
                 "waiting on the blockage (replan %u of %d)", msg->leg_index, r.reason.c_str(), mission_.replans, max_replans_);
        mission_.options.blockers.resize(blockers_before);
        mission_.request.blocking_obstacles.resize(reported_before);
        r = again;
        only_way = true;
      }
    }
    if (!r.start_note.empty()) ROS_WARN("navigator: replan: %s", r.start_note.c_str());
    if (r.status != nav::Status::kOk) {
      mission_.active = false;
      publishStatus(aura_msgs::NavigatorStatus::FAILED, "no new route after the failure of leg " +
                                                            std::to_string(msg->leg_index) + " (" + msg->reason + "): " + r.reason);
      keepMission();
      return;
    }
    auto route = routeMsg(r, mission_.options, next_route_id_++);
    // The new route's legs wait on a blockage when it is the only way, or when it runs within
    // kBlockedNear of what blocked the leg (a way squeezed past someone standing there; a route
    // that starts beside the blockage runs by it too).
    route.wait_on_blockage = only_way || runsBy(r.waypoints, reported, kBlockedNear);
    deposit(route, pathMsg(r), r);
    ROS_INFO("navigator: replanned (%u) after leg %u failed: %zu legs, %.2f m (reported obstacles %.2f m wider)", mission_.replans, msg->leg_index,
             route.legs.size(), r.length, o.blocker_margin);
    publishStatus(aura_msgs::NavigatorStatus::REPLANNED, "leg " + std::to_string(msg->leg_index) + " failed: " + msg->reason);
  }

  // Whether the polyline `path` passes within `near` (m) of the edge of any of `blockers`.
  static bool runsBy(const std::vector<Vec2>& path, const std::vector<std::pair<Vec2, double>>& blockers, double near) {
    for (const auto& [c, radius] : blockers)
      for (size_t i = 0; i + 1 < path.size(); ++i) {
        const Vec2 d = path[i + 1] - path[i];
        const double t = d.squaredNorm() > 0 ? std::clamp((c - path[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        if ((path[i] + t * d - c).norm() < radius + near) return true;
      }
    return false;
  }
  static constexpr double kBlockedNear = 1.0;  // m: the robot's diameter and a margin

  bool onClear(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mu_);
    memory_.forget("mission");
    aura_msgs::Route empty;
    empty.header.frame_id = frame_;
    empty.header.stamp = ros::Time::now();
    empty.id = next_route_id_++;
    nav_msgs::Path path;
    path.header = empty.header;
    route_pub_.publish(empty);
    path_pub_.publish(path);
    visualization_msgs::MarkerArray ma;
    visualization_msgs::Marker del;
    del.action = visualization_msgs::Marker::DELETEALL;
    ma.markers.push_back(del);
    marker_pub_.publish(ma);
    const bool was = mission_.active;
    mission_.active = false;
    mission_.route = empty;
    publishStatus(aura_msgs::NavigatorStatus::CANCELLED, "the route was withdrawn");
    res.success = true;
    res.message = was ? "route withdrawn" : "no route was active";
    return true;
  }

  static uint8_t statusCode(nav::Status s) {
    switch (s) {
      case nav::Status::kOk: return aura_msgs::PlanPath::Response::OK;
      case nav::Status::kNoPath: return aura_msgs::PlanPath::Response::NO_PATH;
      case nav::Status::kInvalidStart: return aura_msgs::PlanPath::Response::INVALID_START;
      case nav::Status::kInvalidGoal: return aura_msgs::PlanPath::Response::INVALID_GOAL;
      default: return aura_msgs::PlanPath::Response::INVALID_MAP;
    }
  }

  aura_msgs::Route routeMsg(const nav::PathResult& r, const nav::PlanOptions& o, uint32_t id) const {
    aura_msgs::Route route;
    route.header.frame_id = frame_;
    route.header.stamp = ros::Time::now();
    route.id = id;
    route.search = nav::toString(o.search);
    route.improved = o.improve || o.funnel;
    route.length = r.length;
    route.cost = r.cost;
    const auto& ms = nav_->meadows().meadows;
    for (size_t i = 0; i + 1 < r.waypoints.size(); ++i) {
      aura_msgs::Leg leg;
      leg.index = static_cast<uint32_t>(i);
      leg.start = viz::point(r.waypoints[i]);
      leg.end = viz::point(r.waypoints[i + 1]);
      const Vec2 d = r.waypoints[i + 1] - r.waypoints[i];
      leg.length = d.norm();
      leg.cost = i < r.leg_cost.size() ? r.leg_cost[i] : leg.length;
      leg.width = nav_->wayWidth(r.waypoints[i], r.waypoints[i + 1]);
      for (int m : r.leg_meadows[i]) {
        leg.meadows.push_back(m);
        if (ms[static_cast<size_t>(m)].transition_zone) leg.crosses_transition_zone = true;
      }
      if (!r.leg_meadows[i].empty()) leg.terrain = ms[static_cast<size_t>(r.leg_meadows[i].front())].terrain;
      for (int m : r.leg_meadows[i])
        if (ms[static_cast<size_t>(m)].transition_zone) leg.terrain = ms[static_cast<size_t>(m)].terrain;
      route.legs.push_back(leg);
    }
    return route;
  }

  nav_msgs::Path pathMsg(const nav::PathResult& r) const {
    nav_msgs::Path path;
    path.header.frame_id = frame_;
    path.header.stamp = ros::Time::now();
    for (size_t i = 0; i < r.waypoints.size(); ++i) {
      geometry_msgs::PoseStamped p;
      p.header = path.header;
      p.pose.position = viz::point(r.waypoints[i]);
      const size_t j = std::min(i, r.waypoints.size() >= 2 ? r.waypoints.size() - 2 : 0);
      const Vec2 d = r.waypoints.size() >= 2 ? Vec2(r.waypoints[j + 1] - r.waypoints[j]) : Vec2(1, 0);
      tf2::Quaternion q;
      q.setRPY(0, 0, std::atan2(d.y(), d.x()));
      p.pose.orientation.x = q.x();
      p.pose.orientation.y = q.y();
      p.pose.orientation.z = q.z();
      p.pose.orientation.w = q.w();
      path.poses.push_back(p);
    }
    return path;
  }

  void deposit(const aura_msgs::Route& route, const nav_msgs::Path& path, const nav::PathResult& r) {
    mission_.route = route;
    keepMission();
    route_pub_.publish(route);
    path_pub_.publish(path);
    // Markers: the raw A* path (thin grey), the legs (blue; orange across a transition zone),
    // the waypoints, and the route's length and cost at the goal.
    visualization_msgs::MarkerArray ma;
    visualization_msgs::Marker del;
    del.action = visualization_msgs::Marker::DELETEALL;
    ma.markers.push_back(del);
    auto raw = viz::marker(frame_, "raw_path", 0, visualization_msgs::Marker::LINE_STRIP);
    raw.scale.x = 0.08;
    raw.color = viz::rgba(0.35, 0.35, 0.35, 0.8);
    for (const Vec2& p : r.raw_waypoints) raw.points.push_back(viz::point(p, 0.04));
    ma.markers.push_back(raw);
    auto legs = viz::marker(frame_, "legs", 0, visualization_msgs::Marker::LINE_LIST);
    legs.scale.x = 0.25;
    for (const auto& leg : route.legs) {
      const auto c = leg.crosses_transition_zone ? viz::rgba(1.0, 0.5, 0.0, 1.0) : viz::rgba(0.1, 0.2, 0.9, 1.0);
      legs.points.push_back(leg.start);
      legs.points.push_back(leg.end);
      legs.points.back().z = legs.points[legs.points.size() - 2].z = 0.08;
      legs.colors.push_back(c);
      legs.colors.push_back(c);
    }
    ma.markers.push_back(legs);
    auto wp = viz::marker(frame_, "waypoints", 0, visualization_msgs::Marker::SPHERE_LIST);
    wp.scale.x = wp.scale.y = wp.scale.z = 0.45;
    wp.color = viz::rgba(0.1, 0.2, 0.9, 1.0);
    for (const Vec2& p : r.waypoints) wp.points.push_back(viz::point(p, 0.1));
    ma.markers.push_back(wp);
    if (!r.waypoints.empty()) {
      auto text = viz::marker(frame_, "route_label", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
      text.pose.position = viz::point(r.waypoints.back(), 1.5);
      text.scale.z = 1.2;
      text.color = viz::rgba(0.05, 0.05, 0.3, 1.0);
      std::ostringstream os;
      os.precision(1);
      os << std::fixed << "route " << route.id << ": " << route.legs.size() << " legs, " << r.length << " m, cost " << r.cost
         << ", " << r.tz_crossings << " zone crossings";
      text.text = os.str();
      ma.markers.push_back(text);
    }
    marker_pub_.publish(ma);
  }

  // The options of a planning request over the node's defaults; false (and why) if refused.
  bool optionsFor(const aura_msgs::PlanPath::Request& req, nav::PlanOptions* o, std::string* why) const {
    *o = defaults_;
    if (!req.search.empty()) {
      const auto s = nav::parseSearch(req.search);
      if (!s) {
        *why = "search '" + req.search + "' is neither a1 nor a3";
        return false;
      }
      o->search = *s;
    }
    if (req.no_improve) o->improve = false;
    if (req.funnel) o->funnel = true;
    if (req.safety_margin > 0) o->slide_margin = req.safety_margin;
    for (const auto& t : req.impassable_terrain) o->impassable_terrain.insert(t);
    return true;
  }

  aura_msgs::PerceivedObstacle inMap(aura_msgs::PerceivedObstacle b, const Vec2& c) const {
    b.header.frame_id = frame_;
    b.position.x = c.x();
    b.position.y = c.y();
    return b;
  }

  // The mission as far as it has gone (its request, route, goal and counts), for a successor
  // respawned in this launch (param_memory.h): a live mission is taken up again, route and all.
  void keepMission() {
    if (!mission_.active) {
      memory_.forget("mission");
      return;
    }
    memory_.keep("mission", mission_.request, {{"goal_x", mission_.goal.x()}, {"goal_y", mission_.goal.y()},
                                               {"replans", mission_.replans}, {"legs_completed", mission_.legs_completed}});
    memory_.keep("mission_route", mission_.route);
  }

  // At start: the mission a predecessor was on, its route latched again under the same id (the
  // pilot goes on with it as it was). Returns whether there was one.
  bool resumeMission() {
    std::vector<std::pair<std::string, double>> n = {{"goal_x", 0}, {"goal_y", 0}, {"replans", 0}, {"legs_completed", 0}};
    const auto req = memory_.kept<aura_msgs::PlanPath::Request>("mission", &n);
    const auto route = memory_.kept<aura_msgs::Route>("mission_route");
    std::string why;
    if (!req || !route || !optionsFor(*req, &mission_.options, &why)) return false;
    for (const auto& b : req->blocking_obstacles) mission_.options.blockers.push_back({Vec2(b.position.x, b.position.y), b.radius});
    mission_.active = true;
    mission_.request = *req;
    mission_.route = *route;
    mission_.goal = Vec2(n[0].second, n[1].second);
    mission_.replans = static_cast<uint32_t>(n[2].second);
    mission_.legs_completed = static_cast<uint32_t>(n[3].second);
    next_route_id_ = std::max(next_route_id_, route->id + 1);
    route_pub_.publish(*route);
    ROS_WARN("navigator: taking up route %u again (%u legs done, %u replans), which was in force when this node stopped",
             route->id, mission_.legs_completed, mission_.replans);
    return true;
  }

  void publishStatus(uint8_t state, const std::string& reason) {
    aura_msgs::NavigatorStatus s;
    s.header.stamp = ros::Time::now();
    s.header.frame_id = frame_;
    s.route_id = mission_.route.id;
    s.state = state;
    s.reason = reason;
    s.replans = mission_.replans;
    s.legs_completed = mission_.legs_completed;
    status_pub_.publish(s);
  }

  struct Mission {
    bool active = false;
    Vec2 goal{0, 0};
    nav::PlanOptions options;
    aura_msgs::PlanPath::Request request;  // what options come from; its blockers in the map frame
    aura_msgs::Route route;
    uint32_t replans = 0;
    uint32_t legs_completed = 0;
  };

  std::mutex mu_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher route_pub_, path_pub_, marker_pub_, status_pub_;
  ros::Subscriber map_sub_, leg_sub_;
  ros::ServiceServer plan_srv_, clear_srv_;
  std::unique_ptr<nav::Navigator> nav_;
  aura_msgs::MeadowMap::ConstPtr map_msg_;
  std::string frame_ = "map";
  std::string robot_frame_ = "base_footprint";
  double tf_timeout_ = 0.2;
  int max_replans_ = 5;
  double replan_start_snap_ = 1.0;  // m: a replan from a drifted believed pose starts at the nearest free point
  double blocker_margin_step_ = 0.3, blocker_margin_max_ = 0.9;  // m: more room for reported obstacles per global replan
  nav::PlanOptions defaults_;
  Mission mission_;
  uint32_t next_route_id_ = 1;
  ParamMemory memory_{ros::NodeHandle("~")};
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "navigator");
  ros::NodeHandle nh, pnh("~");
  NavigatorNode node(nh, pnh);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
