// The cartographer's STM manager (L2002-2004): the sonar occupancy grid of short-term memory,
// fed by every ring scan, anchored to the current leg (re-anchored when the pilot starts a leg,
// L1977), sliding with the robot along a leg longer than itself (beyond the text), published for
// rviz and for the pilot's local replanning.
//   subscribes sonar/scan, aura/route, aura/leg_status
//   publishes  aura/stm/occupancy  nav_msgs/OccupancyGrid (latched, ~publish_rate)
//              aura/stm/obstacles  aura_msgs/PerceivedObstacles (the cells at or above +0.5, A26,
//                                  in parts of at most ~stm_piece_cells squared cells, without
//                                  the parts the map already holds: walls and mapped obstacles)
//              drv_sim/lockstep_hold  std_msgs/Header (~lockstep only)
//              aura/stm/leg_status_ack  std_msgs/Header (~lockstep only: each leg status as it is
//                                  taken in, a STARTED once its route is here too: seq, stamp, sender)
// With ~lockstep (drv_sim's lockstep), STM is published from the scans, not a timer: after every
// scan, stamped with the instant that scan went out (its stamp + its largest time offset), and
// the node holds the
// simulation ~lockstep_hold_ahead (0.3 s) past the last scan it has taken in, so that what it
// publishes is the same, at the same instants, however loaded the machine is: a consumer that
// decides at t on STM stamped at most t - hold_ahead has all of it. A leg's STARTED (stamped t
// by the pilot, which holds the simulation at t until it is acknowledged) re-anchors the grid
// just before the first scan that went out after t, never before a scan that went out at or
// before it, whichever of the two came first over their two connections.
#pragma once

#include "aura_cartographer/stm_grid.h"

#include <aura_msgs/LegStatus.h>
#include <aura_msgs/PerceivedObstacles.h>
#include <aura_msgs/Route.h>
#include <aura_cartographer/sonar_health.h>
#include <aura_msgs/SonarScan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <vector>
#include <deque>
#include <functional>

namespace aura {
namespace carto {

class StmManager {
 public:
  StmManager(ros::NodeHandle& nh, ros::NodeHandle& pnh) : tf_listener_(tf_) {
    ltm::StmGridParams p;
    pnh.param("stm_width", p.width, p.width);
    pnh.param("stm_height", p.height, p.height);
    pnh.param("stm_resolution", p.resolution, p.resolution);
    pnh.param("stm_threshold", threshold_, threshold_);
    pnh.param("stm_piece_cells", piece_cells_, piece_cells_);
    pnh.param("stm_known_tolerance", known_tolerance_, known_tolerance_);
    pnh.param("stm_known_radius_fraction", known_radius_fraction_, known_radius_fraction_);
    double gate_distance = 0.05, gate_angle = 0.035, gate_range = 0.05;
    pnh.param("stm_viewpoint_gate", gate_distance, gate_distance);
    pnh.param("stm_viewpoint_gate_angle", gate_angle, gate_angle);
    pnh.param("stm_viewpoint_gate_range", gate_range, gate_range);
    gate_ = ltm::ViewpointGate(gate_distance, gate_angle, gate_range);
    pnh.param("sonar_ring_radius", ring_radius_, ring_radius_);
    pnh.param("map_frame", map_frame_, map_frame_);
    double rate = 1.0;
    pnh.param("stm_publish_rate", rate, rate);
    pnh.param("lockstep", lockstep_, lockstep_);
    pnh.param("lockstep_hold_ahead", hold_ahead_, hold_ahead_);
    period_ = 1.0 / std::max(0.1, rate);
    grid_ = ltm::StmGrid(p);
    grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("aura/stm/occupancy", 1, true);
    obstacles_pub_ = nh.advertise<aura_msgs::PerceivedObstacles>("aura/stm/obstacles", 1, true);
    const auto hints = ros::TransportHints().tcpNoDelay();
    scan_sub_ = nh.subscribe("sonar/scan", lockstep_ ? 50 : 5, &StmManager::onScan, this, hints);
    route_sub_ = nh.subscribe("aura/route", 2, &StmManager::onRoute, this, hints);
    leg_sub_ = nh.subscribe("aura/leg_status", 10, &StmManager::onLegEvent, this, hints);
    if (lockstep_) {
      leg_ack_pub_ = nh.advertise<std_msgs::Header>("aura/stm/leg_status_ack", 20);
      hold_pub_ = nh.advertise<std_msgs::Header>("drv_sim/lockstep_hold", 10);
      pnh.param<std::string>("lockstep_client", hold_name_, "cartographer_stm");
      // The hold again every half second of wall time (one sent before drv_sim connected is
      // lost); from the start, when the scan subscription is connected: the simulation, told
      // to wait for this client at t = 0, does not start before this node gets every scan.
      hold_timer_ = nh.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) {
        if (scan_sub_.getNumPublishers() == 0) return;
        // A node that has taken nothing yet (one respawned mid-run) holds from the instant it
        // is connected: every scan from then on reaches it.
        if (!took_scan_) last_out_ = std::max(last_out_, ros::Time::now().toSec());
        publishHold();
      });
    } else {
      timer_ = nh.createTimer(ros::Duration(period_), &StmManager::publish, this);
    }
  }

  // What long-term memory holds (the cartographer's map): a part of an STM obstacle within
  // ~stm_known_tolerance of it is that wall or obstacle seen again, and is not reported on
  // aura/stm/obstacles (the grid keeps it). Without it every part is reported.
  void setKnown(std::function<bool(const Eigen::Vector2d&, double)> known) { known_ = std::move(known); }

 private:
  aura::SonarHealth health_;  // stuck transducers silenced (sonar_health.h)
  void onRoute(const aura_msgs::Route::ConstPtr& r) {
    route_ = r;
    // The pilot's STARTED for this route's leg may have come first (it comes from the pilot, the
    // route from the navigator): take it up now.
    if (pending_start_ && pending_start_->route_id == r->id) {
      if (lockstep_) {
        starts_.push_back(pending_start_);
        ack(pending_start_, pending_sender_);
      } else {
        reanchorTo(*pending_start_);
      }
    }
    pending_start_.reset();
  }

  void onLegEvent(const ros::MessageEvent<aura_msgs::LegStatus const>& ev) {
    const auto& s = ev.getConstMessage();
    if (s->status != aura_msgs::LegStatus::STARTED) {
      if (lockstep_) ack(s, ev.getPublisherName());
      return;
    }
    if (!route_ || s->route_id != route_->id) {
      // Acknowledged (and, in lockstep, queued) when its route comes.
      pending_start_ = s;
      pending_sender_ = ev.getPublisherName();
      return;
    }
    if (!lockstep_) {
      reanchorTo(*s);
      return;
    }
    starts_.push_back(s);
    ack(s, ev.getPublisherName());
  }

  void ack(const aura_msgs::LegStatus::ConstPtr& s, const std::string& sender) {
    std_msgs::Header a;
    a.seq = s->header.seq;
    a.stamp = s->header.stamp;
    a.frame_id = sender;
    leg_ack_pub_.publish(a);
  }

  // In lockstep: the leg starts stamped before `out` (a scan's going-out instant; 1 us of slack,
  // the simulator's clock is a sum of 2 ms steps), in the order they came.
  void takeStarts(double out) {
    while (!starts_.empty() && starts_.front()->header.stamp.toSec() < out - 1e-6) {
      reanchorTo(*starts_.front());
      starts_.pop_front();
    }
  }

  void reanchorTo(const aura_msgs::LegStatus& s) {
    if (!route_ || s.route_id != route_->id || s.leg_index >= route_->legs.size()) return;
    // The grid moves with each new leg: along it, the leg's start a little inside its back edge.
    const auto& leg = route_->legs[s.leg_index];
    const Eigen::Vector2d a(leg.start.x, leg.start.y), b(leg.end.x, leg.end.y);
    const Eigen::Vector2d d = b - a;
    const double len = d.norm(), yaw = len > 1e-9 ? std::atan2(d.y(), d.x()) : 0.0;
    const double half = 0.5 * grid_.params().width * grid_.params().resolution;
    const double ahead = std::min(0.5 * len, std::max(0.0, half - 2 * grid_.params().resolution));
    grid_.reanchor(a + (len > 1e-9 ? Eigen::Vector2d(d / len * ahead) : Eigen::Vector2d::Zero()), yaw);
    gate_.reset();
    anchored_ = true;
    ROS_INFO("cartographer: STM grid re-anchored to leg %u of route %u", s.leg_index, s.route_id);
  }

  void onScan(const aura_msgs::SonarScan::ConstPtr& raw) {
    std::vector<int> stuck;
    const aura_msgs::SonarScan::ConstPtr s = health_.check(raw, &stuck);
    for (int i : stuck) ROS_WARN("cartographer: STM: %s", SonarHealth::describe(*raw, i).c_str());
    // The robot's pose at the scan, in the map frame (the scan carries it in odom).
    double x = s->pose.pose.position.x, y = s->pose.pose.position.y;
    tf2::Quaternion q(s->pose.pose.orientation.x, s->pose.pose.orientation.y, s->pose.pose.orientation.z, s->pose.pose.orientation.w);
    double roll, pitch, yaw;
    tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
    const std::string& from = s->pose.header.frame_id;
    if (!from.empty() && from != map_frame_) {
      try {
        // At the scan's own instant (ground-truth localization moves map -> odom): in lockstep
        // waited for (at most 0.5 s of wall time), so every run puts the scan at the same place.
        ros::Time at(0);
        if (lockstep_) {
          const ros::Time want = s->pose.header.stamp;
          const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(0.5);
          while (!tf_.canTransform(map_frame_, from, want) && ros::WallTime::now() < until && ros::ok())
            ros::WallDuration(0.001).sleep();
          if (tf_.canTransform(map_frame_, from, want)) at = want;
        }
        const auto t = tf_.lookupTransform(map_frame_, from, at);
        tf2::Transform tr;
        tr.setOrigin({t.transform.translation.x, t.transform.translation.y, t.transform.translation.z});
        tr.setRotation({t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w});
        const tf2::Vector3 p = tr * tf2::Vector3(x, y, 0);
        double r2, p2, y2;
        tf2::Matrix3x3(tr.getRotation()).getRPY(r2, p2, y2);
        x = p.x();
        y = p.y();
        yaw += y2;
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(10, "cartographer: STM: no %s -> %s transform: %s", map_frame_.c_str(), from.c_str(), e.what());
        return;
      }
    }
    double out = s->header.stamp.toSec();
    for (float o : s->time_offsets) out = std::max(out, s->header.stamp.toSec() + o);
    if (lockstep_) takeStarts(out);
    if (!anchored_) {
      grid_.reanchor(Eigen::Vector2d(x, y), yaw);
      gate_.reset();
      anchored_ = true;
    }
    // A leg longer than the grid: once the robot is within a quarter of the grid of its front
    // or side edges (or behind it), the grid slides (whole cells, keeping what it holds) to put
    // the robot a quarter in from the back edge, on the centre line.
    const int w = grid_.params().width, h = grid_.params().height;
    if (grid_.follow(Eigen::Vector2d(x, y), 0, w - w / 4, h / 4, h - h / 4, w / 4, h / 2))
      ROS_DEBUG("cartographer: STM grid slid with the robot to (%.2f, %.2f)", x, y);
    for (size_t i = 0; i < s->ranges.size() && i < s->angles.size(); ++i) {
      const double bearing = yaw + s->angles[i];
      const Eigen::Vector2d origin(x + ring_radius_ * std::cos(bearing), y + ring_radius_ * std::sin(bearing));
      const double r = s->ranges[i];
      if (!gate_.admit(i, origin, bearing, r)) continue;  // the same reading from the same place
      grid_.addReading(origin, bearing, r);
    }
    if (grid_.dropped() > dropped_reported_) {
      ROS_WARN_THROTTLE(10, "cartographer: STM: %ld invalid sonar readings dropped so far", grid_.dropped());
      dropped_reported_ = grid_.dropped();
    }
    dirty_ = true;
    if (lockstep_) {
      // Every scan: a lockstep consumer (the pilot) knows it has all STM up to an instant once
      // one stamped after it has come (one connection keeps their order).
      publishAt(ros::Time(out));
      last_out_ = out;
      took_scan_ = true;
      publishHold();
    }
  }

  void publishHold() {
    std_msgs::Header h;
    h.stamp = ros::Time(last_out_ + hold_ahead_);
    h.frame_id = hold_name_;
    hold_pub_.publish(h);
  }

  void publish(const ros::TimerEvent&) { publishAt(ros::Time::now()); }

  void publishAt(const ros::Time& stamp) {
    if (!anchored_ || !dirty_) return;
    dirty_ = false;
    nav_msgs::OccupancyGrid g;
    g.header.stamp = stamp;
    g.header.frame_id = map_frame_;
    g.info.map_load_time = g.header.stamp;
    g.info.resolution = static_cast<float>(grid_.params().resolution);
    g.info.width = static_cast<uint32_t>(grid_.params().width);
    g.info.height = static_cast<uint32_t>(grid_.params().height);
    const Eigen::Vector2d o = grid_.originCorner();
    g.info.origin.position.x = o.x();
    g.info.origin.position.y = o.y();
    tf2::Quaternion q;
    q.setRPY(0, 0, grid_.yaw());
    g.info.origin.orientation.x = q.x();
    g.info.origin.orientation.y = q.y();
    g.info.origin.orientation.z = q.z();
    g.info.origin.orientation.w = q.w();
    g.data = grid_.occupancyView();
    grid_pub_.publish(g);
    aura_msgs::PerceivedObstacles obs;
    obs.header = g.header;
    uint32_t id = 0;
    for (const auto& ob : grid_.obstacles(threshold_, piece_cells_)) {
      if (known_ && known_(ob.centre, known_radius_fraction_ * ob.radius + known_tolerance_)) continue;
      aura_msgs::PerceivedObstacle p;
      p.header = g.header;
      p.id = id++;
      p.position.x = ob.centre.x();
      p.position.y = ob.centre.y();
      p.radius = ob.radius;
      p.certainty = ob.certainty;
      p.observations = static_cast<uint32_t>(ob.cells);
      obs.obstacles.push_back(p);
    }
    obstacles_pub_.publish(obs);
  }

  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  ltm::StmGrid grid_;
  aura_msgs::Route::ConstPtr route_;
  aura_msgs::LegStatus::ConstPtr pending_start_;
  std::string pending_sender_;
  std::deque<aura_msgs::LegStatus::ConstPtr> starts_;  // lockstep: acknowledged, not yet applied
  bool anchored_ = false, dirty_ = false;
  long dropped_reported_ = 0;
  double threshold_ = 0.5;       // A26: cells at or above +0.5 are obstacles
  int piece_cells_ = 3;          // obstacles reported in parts of at most 3 x 3 cells (0: whole groups)
  // m: a part this close to what the map holds is the map's (the arc a reading marks spreads
  // 0.22 m per metre of range either side of the wall it came from: 12.5 deg half-cone)
  double known_tolerance_ = 0.45;
  // A part is the map's when its centre is within the tolerance plus this fraction of its own
  // radius of it. With the whole radius (1.0) every part of an obstacle across a 7 ft hall touched
  // a wall, and a cart that blocked the hall wall to wall was never reported (the hall then looked
  // free to the navigator, replan after replan).
  double known_radius_fraction_ = 0.5;
  std::function<bool(const Eigen::Vector2d&, double)> known_;
  ltm::ViewpointGate gate_;  // ~stm_viewpoint_gate (m), ~stm_viewpoint_gate_angle (rad), ~stm_viewpoint_gate_range (m)
  double ring_radius_ = 0.4572;  // m: the transducers on the 1.5 ft body (L4359)
  std::string map_frame_ = "map";
  ros::Publisher grid_pub_, obstacles_pub_, hold_pub_, leg_ack_pub_;
  bool lockstep_ = false;
  double hold_ahead_ = 0.3;  // s: more than a ring's period, or the simulation would wait for a scan it holds back
  double period_ = 1.0, last_out_ = 0.0;
  bool took_scan_ = false;
  std::string hold_name_;
  ros::WallTimer hold_timer_;
  ros::Subscriber scan_sub_, route_sub_, leg_sub_;
  ros::Timer timer_;
};

}  // namespace carto
}  // namespace aura
