// sonar_processor: AuRA's sonar processing (Ch. VI §3, L2836-2848): the find-obstacle perceptual
// schema on the ultrasonic ring, and the sonar door finder.
//   subscribes sonar/scan                aura_msgs/SonarScan (raw ring, with the odometric pose of the scan)
//   publishes  aura/perceived_obstacles  aura_msgs/PerceivedObstacles (every track with its certainty,
//                                        velocity and the pose of the scan that last saw it; odom frame)
//              aura/doors                aura_msgs/Doors (latched: every door found so far)
//              aura/perception_markers   visualization_msgs/MarkerArray (tracks shaded by certainty, doors)
// Invalid readings (NaN, negative) are dropped and counted, never obstacles.
#include "aura_perception/lockstep_hold.h"
#include "aura_perception/sonar.h"

#include <aura_msgs/Doors.h>
#include <aura_msgs/PerceivedObstacles.h>
#include <aura_cartographer/sonar_health.h>
#include <aura_msgs/SonarScan.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

using namespace aura::perception;

namespace {

class SonarProcessor {
 public:
  SonarProcessor(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    TrackerParams tp;
    pnh.param("ring_radius", tp.ring_radius, tp.ring_radius);
    pnh.param("cluster_gap", tp.cluster_gap, tp.cluster_gap);
    pnh.param("max_span", tp.max_span, tp.max_span);
    pnh.param("point_radius", tp.point_radius, tp.point_radius);
    pnh.param("match_distance", tp.match_distance, tp.match_distance);
    pnh.param("rise", tp.rise, tp.rise);
    pnh.param("decay_seen_through", tp.decay_seen_through, tp.decay_seen_through);
    pnh.param("decay_unseen", tp.decay_unseen, tp.decay_unseen);
    pnh.param("drop", tp.drop, tp.drop);
    pnh.param("max_track_range", tp.max_track_range, tp.max_track_range);
    pnh.param("velocity_window", tp.velocity_window, tp.velocity_window);
    pnh.param("max_speed", tp.max_speed, tp.max_speed);
    DoorParams dp;
    dp.ring_radius = tp.ring_radius;
    pnh.param("door_wall_max", dp.wall_max, dp.wall_max);
    pnh.param("door_jump", dp.jump, dp.jump);
    pnh.param("door_min_width", dp.min_width, dp.min_width);
    pnh.param("door_max_width", dp.max_width, dp.max_width);
    pnh.param("door_merge_distance", door_merge_, door_merge_);
    tracker_ = ObstacleTracker(tp);
    doors_ = DoorFinder(dp);
    obstacles_pub_ = nh.advertise<aura_msgs::PerceivedObstacles>("aura/perceived_obstacles", 10);
    doors_pub_ = nh.advertise<aura_msgs::Doors>("aura/doors", 1, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("aura/perception_markers", 2);
    // With ~lockstep (drv_sim's lockstep): a lockstep client that holds the simulation
    // ~lockstep_hold_ahead (0.3 s, more than a ring's period) past the last scan it has taken in,
    // and from t = 0 until its scan subscription is connected, so that it takes in every scan
    // and its tracks are the same in every run however loaded the machine is.
    pnh.param("lockstep", lockstep_, false);
    pnh.param("lockstep_hold_ahead", hold_ahead_, 0.3);
    pnh.param<std::string>("lockstep_client", hold_name_, "sonar_processor");
    scan_sub_ = nh.subscribe("sonar/scan", lockstep_ ? 50 : 5, &SonarProcessor::onScan, this, ros::TransportHints().tcpNoDelay());
    if (lockstep_) hold_.start(nh, &scan_sub_, hold_name_, hold_ahead_);
  }

 private:
  aura::SonarHealth health_;  // stuck transducers silenced (sonar_health.h)
  void onScan(const aura_msgs::SonarScan::ConstPtr& raw) {
    std::vector<int> stuck;
    const aura_msgs::SonarScan::ConstPtr m = health_.check(raw, &stuck);
    for (int i : stuck) ROS_WARN("sonar_processor: %s", aura::SonarHealth::describe(*raw, i).c_str());
    RingScan s;
    s.stamp = m->header.stamp.toSec();
    s.ranges.assign(m->ranges.begin(), m->ranges.end());
    s.angles.assign(m->angles.begin(), m->angles.end());
    if (m->min_range > 0) s.min_range = m->min_range;
    if (m->max_range > 0) s.max_range = m->max_range;
    if (m->resolution > 0) s.resolution = m->resolution;
    if (m->field_of_view > 0) s.field_of_view = m->field_of_view;
    s.pose.x = m->pose.pose.position.x;
    s.pose.y = m->pose.pose.position.y;
    const auto& q = m->pose.pose.orientation;
    double r, p;
    tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(r, p, s.pose.yaw);
    if (s.ranges.size() != s.angles.size()) {
      ROS_WARN_THROTTLE(10, "sonar_processor: scan with %zu ranges but %zu angles; refused", s.ranges.size(), s.angles.size());
      return;
    }
    const long dropped_before = tracker_.stats().dropped_readings;
    tracker_.update(s);
    if (tracker_.stats().dropped_readings > dropped_before)
      ROS_WARN_THROTTLE(10, "sonar_processor: %ld invalid sonar readings dropped so far", tracker_.stats().dropped_readings);
    const std::string frame = m->pose.header.frame_id.empty() ? "odom" : m->pose.header.frame_id;
    aura_msgs::PerceivedObstacles out;
    out.header.stamp = m->header.stamp;
    out.header.frame_id = frame;
    for (const Track& t : tracker_.tracks()) {
      aura_msgs::PerceivedObstacle o;
      o.header = out.header;
      o.id = t.id;
      o.position.x = t.position.x();
      o.position.y = t.position.y();
      o.radius = t.radius;
      o.certainty = t.certainty;
      o.observations = t.observations;
      o.velocity.x = t.velocity.x();
      o.velocity.y = t.velocity.y();
      o.observer_pose.header = out.header;
      o.observer_pose.header.stamp = ros::Time(std::max(0.0, t.last_seen));
      o.observer_pose.pose.position.x = t.observer.x;
      o.observer_pose.pose.position.y = t.observer.y;
      o.observer_pose.pose.orientation.z = std::sin(0.5 * t.observer.yaw);
      o.observer_pose.pose.orientation.w = std::cos(0.5 * t.observer.yaw);
      out.obstacles.push_back(o);
    }
    obstacles_pub_.publish(out);
    if (auto d = doors_.update(s)) addDoor(*d, frame, m->header.stamp);
    if (marker_pub_.getNumSubscribers() > 0) publishMarkers(out);
    if (lockstep_) {
      double out = m->header.stamp.toSec();  // when the scan went out: its last bank's firing
      for (float o : m->time_offsets) out = std::max(out, m->header.stamp.toSec() + o);
      hold_.taken(out);
    }
  }

  void addDoor(const Door& d, const std::string& frame, const ros::Time& stamp) {
    // The same door found again (passing it twice) replaces the old sighting.
    for (auto it = found_.doors.begin(); it != found_.doors.end(); ++it)
      if (std::hypot(it->center.x - d.center.x(), it->center.y - d.center.y()) < door_merge_) {
        found_.doors.erase(it);
        break;
      }
    aura_msgs::Door m;
    m.header.stamp = stamp;
    m.header.frame_id = frame;
    auto pt = [](const Vec2& v) {
      geometry_msgs::Point p;
      p.x = v.x();
      p.y = v.y();
      return p;
    };
    m.first_end = pt(d.first_end);
    m.second_end = pt(d.second_end);
    m.center = pt(d.center);
    m.width = d.width;
    m.heading = d.heading;
    m.side = d.side == 0 ? aura_msgs::Door::LEFT : aura_msgs::Door::RIGHT;
    found_.doors.push_back(m);
    found_.header.stamp = stamp;
    found_.header.frame_id = frame;
    doors_pub_.publish(found_);
    ROS_INFO("sonar_processor: door %.2f m wide at (%.2f, %.2f) on the %s", d.width, d.center.x(), d.center.y(),
             d.side == 0 ? "left" : "right");
  }

  void publishMarkers(const aura_msgs::PerceivedObstacles& obs) {
    visualization_msgs::MarkerArray ma;
    visualization_msgs::Marker del;
    del.action = visualization_msgs::Marker::DELETEALL;
    ma.markers.push_back(del);
    int k = 0;
    for (const auto& o : obs.obstacles) {
      visualization_msgs::Marker m;
      m.header = obs.header;
      m.ns = "perceived_obstacles";
      m.id = k++;
      m.type = visualization_msgs::Marker::CYLINDER;
      m.pose.position = o.position;
      m.pose.position.z = 0.4;
      m.pose.orientation.w = 1;
      m.scale.x = m.scale.y = 2 * std::max(o.radius, 0.05);
      m.scale.z = 0.8;
      m.color.r = 0.9;
      m.color.g = 0.2;
      m.color.b = 0.7;
      m.color.a = 0.15 + 0.75 * o.certainty;  // certainty as opacity
      ma.markers.push_back(m);
    }
    for (const auto& d : found_.doors) {
      visualization_msgs::Marker m;
      m.header = found_.header;
      m.ns = "doors";
      m.id = k++;
      m.type = visualization_msgs::Marker::ARROW;
      m.pose.orientation.w = 1;
      geometry_msgs::Point a = d.center, b = d.center;
      a.x -= 0.5 * std::cos(d.heading);
      a.y -= 0.5 * std::sin(d.heading);
      b.x += 0.5 * std::cos(d.heading);
      b.y += 0.5 * std::sin(d.heading);
      m.points = {a, b};
      m.scale.x = 0.06;
      m.scale.y = 0.14;
      m.scale.z = 0.14;
      m.color.g = 0.9;
      m.color.b = 0.9;
      m.color.a = 1;
      ma.markers.push_back(m);
    }
    marker_pub_.publish(ma);
  }

  ObstacleTracker tracker_;
  DoorFinder doors_;
  aura_msgs::Doors found_;
  double door_merge_ = 0.9144;  // m: 3 ft, the same door seen again
  ros::Publisher obstacles_pub_, doors_pub_, marker_pub_;
  ros::Subscriber scan_sub_;
  LockstepHold hold_;
  bool lockstep_ = false;
  double hold_ahead_ = 0.3;
  std::string hold_name_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sonar_processor");
  ros::NodeHandle nh, pnh("~");
  SonarProcessor p(nh, pnh);
  ros::spin();
  return 0;
}
