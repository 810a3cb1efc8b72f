// panic_monitor: AuRA's panic processes (Ch. VI §6.2, L2896-2906), straight from the raw sonar
// ring to the vehicle interface; no planner, pilot or schema manager is in the loop, so the
// reflexes keep working when those are dead.
//   subscribes sonar/scan      aura_msgs/SonarScan (raw ring)
//              odom            nav_msgs/Odometry (the direction of motion)
//              motor_command   aura_msgs/MotorCommand (the intended direction while standing)
//   publishes  aura/panic      aura_msgs/Panic: STOP every scan while a reading in the direction
//                              of motion is under 2 ft (L2902), RELEASE when it clears; AVOID on
//                              a confirmed head-on approach (~avoid)
//              aura/blockage   aura_msgs/Blockage: any of the three leading sonars under 3.5 ft (L3967)
//              drv_sim/lockstep_hold  std_msgs/Header (~lockstep only)
// With ~lockstep (drv_sim's lockstep) it is a lockstep client: it holds the simulation at each
// scan's stamp + ~lockstep_delay (0.25 s: more than a ring's period after the scan went out) until
// it has taken that scan in, and from t = 0 until it is connected; the direction of motion is that
// of the odometry and motor command of at least 0.1 s before the scan went out (there in every
// run); the vehicle interface (its ~lockstep_panic_delay, the same 0.25 s) applies a panic
// stamped s at its first control step at or after s + 0.25. So reflexes act at the same instants in
// every run; 0.16 s after the scan went out instead of as soon as this node has read it.
#include "aura_perception/lockstep_hold.h"
#include "aura_perception/panic.h"

#include <aura_msgs/Blockage.h>
#include <aura_msgs/MotorCommand.h>
#include <aura_msgs/Panic.h>
#include <aura_msgs/SonarScan.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <deque>
#include <mutex>
#include <optional>

using namespace aura::perception;

namespace {

class PanicMonitor {
 public:
  PanicMonitor(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    pnh.param("stop_range", p_.stop_range, p_.stop_range);
    pnh.param("release_margin", p_.release_margin, p_.release_margin);
    pnh.param("sector", p_.sector, p_.sector);
    pnh.param("blockage_range", p_.blockage_range, p_.blockage_range);
    pnh.param("moving_speed", p_.moving_speed, p_.moving_speed);
    pnh.param("ttc", p_.ttc, p_.ttc);
    pnh.param("confirm_scans", p_.confirm_scans, p_.confirm_scans);
    pnh.param("closing_speed", p_.closing_speed, p_.closing_speed);
    pnh.param("max_closing_speed", p_.max_closing_speed, p_.max_closing_speed);
    pnh.param("avoid_distance", p_.avoid_distance, p_.avoid_distance);
    pnh.param("avoid", avoid_enabled_, avoid_enabled_);
    pnh.param("command_timeout", command_timeout_, command_timeout_);
    stop_ = PanicStop(p_);
    avoid_ = PanicAvoid(p_);
    pnh.param("lockstep", lockstep_, false);
    pnh.param("lockstep_delay", lockstep_delay_, 0.25);
    pnh.param<std::string>("lockstep_client", hold_name_, "panic_monitor");
    panic_pub_ = nh.advertise<aura_msgs::Panic>("aura/panic", 10);
    blockage_pub_ = nh.advertise<aura_msgs::Blockage>("aura/blockage", 10);
    odom_sub_ = nh.subscribe("odom", 10, &PanicMonitor::onOdom, this, ros::TransportHints().tcpNoDelay());
    motor_sub_ = nh.subscribe("motor_command", 10, &PanicMonitor::onMotor, this, ros::TransportHints().tcpNoDelay());
    scan_sub_ = nh.subscribe("sonar/scan", lockstep_ ? 50 : 5, &PanicMonitor::onScan, this, ros::TransportHints().tcpNoDelay());
    if (lockstep_) hold_.start(nh, &scan_sub_, hold_name_, lockstep_delay_);
  }

  struct Motion {
    double t, vx, vy, wz;
  };

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& o) {
    std::lock_guard<std::mutex> l(mu_);
    if (lockstep_) {
      odoms_.push_back({o->header.stamp.toSec(), o->twist.twist.linear.x, o->twist.twist.linear.y, o->twist.twist.angular.z});
      while (odoms_.size() > 200) odoms_.pop_front();
      return;
    }
    vx_ = o->twist.twist.linear.x;
    vy_ = o->twist.twist.linear.y;
    wz_ = o->twist.twist.angular.z;
  }
  void onMotor(const aura_msgs::MotorCommand::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mu_);
    if (lockstep_) {
      motors_.push_back({m->header.stamp.toSec(), m->velocity.x, m->velocity.y, 0.0});
      while (motors_.size() > 200) motors_.pop_front();
      return;
    }
    cmd_x_ = m->velocity.x;
    cmd_y_ = m->velocity.y;
    cmd_time_ = ros::Time::now();
  }

  void onScan(const aura_msgs::SonarScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(mu_);
    Scan s;
    s.stamp = msg->header.stamp.toSec();
    int dropped = 0;
    for (size_t i = 0; i < msg->ranges.size(); ++i) {
      double r = msg->ranges[i];
      if (!std::isfinite(r) || r < 0) {
        ++dropped;
        r = NAN;  // dropped and counted: never a trigger
      }
      s.ranges.push_back(r);
      s.angles.push_back(i < msg->angles.size() ? msg->angles[i] : 0.0);
    }
    dropped_ += dropped;
    ros::Time now = ros::Time::now();
    if (lockstep_) {
      // What the robot was doing at least 0.1 s before the scan went out.
      double out = s.stamp;
      for (float o : msg->time_offsets) out = std::max(out, s.stamp + o);
      const double before = out - 0.1 + 1e-6;
      while (odoms_.size() > 1 && odoms_[1].t <= before) odoms_.pop_front();
      if (!odoms_.empty() && odoms_.front().t <= before) {
        vx_ = odoms_.front().vx;
        vy_ = odoms_.front().vy;
        wz_ = odoms_.front().wz;
      }
      while (motors_.size() > 1 && motors_[1].t <= before) motors_.pop_front();
      if (!motors_.empty() && motors_.front().t <= before) {
        cmd_x_ = motors_.front().vx;
        cmd_y_ = motors_.front().vy;
        cmd_time_ = ros::Time(motors_.front().t);
      }
      now = ros::Time(out);
    }
    if (dropped) ROS_WARN_THROTTLE(10, "panic_monitor: %d invalid sonar readings dropped (%ld so far)", dropped, dropped_);
    // The direction of motion: the robot's velocity, or, standing, the one it is commanded.
    std::optional<double> dir;
    const double speed = std::hypot(vx_, vy_);
    if (speed > p_.moving_speed) {
      dir = std::atan2(vy_, vx_);
    } else if ((now - cmd_time_).toSec() < command_timeout_ && std::hypot(cmd_x_, cmd_y_) > 1e-3) {
      dir = std::atan2(cmd_y_, cmd_x_);
    }
    const auto d = stop_.update(s, dir);
    if (d.kind == PanicStop::Decision::kStop) {
      aura_msgs::Panic p;
      p.header = msg->header;
      p.action = aura_msgs::Panic::STOP;
      p.source = "panic_stop";
      p.sonar = d.sonar;
      p.range = d.range;
      p.reason = "sonar " + std::to_string(d.sonar) + " reads " + std::to_string(d.range) + " m in the direction of motion (< " +
                 std::to_string(p_.stop_range) + " m)";
      panic_pub_.publish(p);
    } else if (d.kind == PanicStop::Decision::kRelease) {
      aura_msgs::Panic p;
      p.header = msg->header;
      p.action = aura_msgs::Panic::RELEASE;
      p.source = "panic_stop";
      p.sonar = -1;
      p.reason = "safe readings in the direction of motion";
      panic_pub_.publish(p);
    }
    if (dir) {
      if (const auto b = blockage(s, *dir, p_)) {
        aura_msgs::Blockage m;
        m.header = msg->header;
        m.source = "panic_monitor";
        m.sonars = b->sonars;
        m.min_range = b->min_range;
        const int i = b->sonars.front();
        m.position.x = b->min_range * std::cos(s.angles[static_cast<size_t>(i)]);
        m.position.y = b->min_range * std::sin(s.angles[static_cast<size_t>(i)]);
        blockage_pub_.publish(m);
      }
    }
    if (avoid_enabled_ && !stop_.frozen()) {
      const auto a = avoid_.update(s, speed, dir ? *dir : 0.0, wz_);
      if (a.avoid) {
        aura_msgs::Panic p;
        p.header = msg->header;
        p.action = aura_msgs::Panic::AVOID;
        p.source = "panic_avoid";
        p.sonar = a.sonar;
        p.range = a.range;
        p.avoid_heading = a.heading;
        p.avoid_distance = a.distance;
        p.reason = "head-on approach on sonar " + std::to_string(a.sonar) + " closing at " + std::to_string(a.closing) +
                   " m/s (robot " + std::to_string(speed) + " m/s): flight";
        ROS_WARN("panic_monitor: %s", p.reason.c_str());
        panic_pub_.publish(p);
      }
    }
    if (lockstep_) hold_.taken(s.stamp);
  }

  std::mutex mu_;
  PanicParams p_;
  PanicStop stop_;
  PanicAvoid avoid_;
  bool avoid_enabled_ = true;
  double command_timeout_ = 1.0;
  double vx_ = 0, vy_ = 0, wz_ = 0, cmd_x_ = 0, cmd_y_ = 0;
  ros::Time cmd_time_;
  long dropped_ = 0;
  ros::Publisher panic_pub_, blockage_pub_;
  ros::Subscriber odom_sub_, motor_sub_, scan_sub_;
  LockstepHold hold_;
  bool lockstep_ = false;
  double lockstep_delay_ = 0.25;
  std::string hold_name_;
  std::deque<Motion> odoms_, motors_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "panic_monitor");
  ros::NodeHandle nh, pnh("~");
  PanicMonitor m(nh, pnh);
  ros::spin();
  return 0;
}
