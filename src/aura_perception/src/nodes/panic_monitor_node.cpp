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
//   subscribes aura/panic_ack  std_msgs/Header (~lockstep only: the vehicle interface's receipt of each panic)
// With ~lockstep (drv_sim's lockstep) it is a lockstep client: it holds the simulation at each
// scan's stamp + ~lockstep_delay (0.25 s: more than a ring's period after the scan went out) until
// it has taken that scan in, and from t = 0 until it is connected; the direction of motion is that
// of the odometry and motor command of at least 0.1 s before the scan went out (waited for:
// awaitMotion); the vehicle interface (its ~lockstep_panic_delay, the same 0.25 s) applies a panic
// stamped s at its first control step at or after s + 0.25, and acknowledges each panic as it
// comes: this node lets the simulation on past the scan only once the vehicle interface has its
// panics (at most ~lockstep_ack_timeout, 1 s of wall time, each). So reflexes act at the same
// instants in every run; 0.16 s after the scan went out instead of as soon as this node has read it.
#include "aura_perception/lockstep_hold.h"
#include "aura_perception/panic.h"

#include <aura_msgs/Blockage.h>
#include <aura_msgs/MotorCommand.h>
#include <aura_msgs/Panic.h>
#include <aura_cartographer/sonar_health.h>
#include <aura_msgs/SonarScan.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <ros/callback_queue.h>
#include <std_msgs/Header.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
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
    // In lockstep the odometry, motor commands and panic receipts come in on a queue of their
    // own: onScan waits for them.
    ros::NodeHandle side_nh;
    if (lockstep_) side_nh.setCallbackQueue(&side_queue_);
    odom_sub_ = side_nh.subscribe("odom", lockstep_ ? 50 : 10, &PanicMonitor::onOdom, this, ros::TransportHints().tcpNoDelay());
    motor_sub_ = side_nh.subscribe("motor_command", lockstep_ ? 50 : 10, &PanicMonitor::onMotor, this, ros::TransportHints().tcpNoDelay());
    scan_sub_ = nh.subscribe("sonar/scan", lockstep_ ? 50 : 5, &PanicMonitor::onScan, this, ros::TransportHints().tcpNoDelay());
    if (lockstep_) {
      pnh.param("lockstep_ack_timeout", ack_timeout_, ack_timeout_);
      pnh.param("lockstep_input_timeout", input_timeout_, input_timeout_);
      ack_sub_ = side_nh.subscribe("aura/panic_ack", 50, &PanicMonitor::onAck, this, ros::TransportHints().tcpNoDelay());
      side_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &side_queue_);
      side_spinner_->start();
      hold_.start(nh, &scan_sub_, hold_name_, lockstep_delay_);
    }
  }

  struct Motion {
    double t, vx, vy, wz;
  };

 private:
  aura::SonarHealth health_;  // stuck transducers silenced (sonar_health.h)
  void onOdom(const nav_msgs::Odometry::ConstPtr& o) {
    std::lock_guard<std::mutex> l(mu_);
    if (lockstep_) {
      odoms_.push_back({o->header.stamp.toSec(), o->twist.twist.linear.x, o->twist.twist.linear.y, o->twist.twist.angular.z});
      while (odoms_.size() > 200) odoms_.pop_front();
      odom_last_ = odoms_.back().t;
      inputs_cv_.notify_all();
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
      motor_last_ = motors_.back().t;
      inputs_cv_.notify_all();
      return;
    }
    cmd_x_ = m->velocity.x;
    cmd_y_ = m->velocity.y;
    cmd_time_ = ros::Time::now();
  }

  void onAck(const std_msgs::Header::ConstPtr& h) {
    if (h->frame_id != ros::this_node::getName()) return;
    std::lock_guard<std::mutex> l(ack_mu_);
    acks_.push_back(h->stamp.toSec());
    while (acks_.size() > 50) acks_.pop_front();
    ack_cv_.notify_all();
  }

  // Lockstep: the vehicle interface has the panics stamped `stamp` (one connection keeps their
  // order: the last one's receipt is all of theirs), or the wait ran out, or nobody acknowledges.
  void awaitAck(double stamp) {
    if (ack_sub_.getNumPublishers() == 0) return;
    std::unique_lock<std::mutex> l(ack_mu_);
    const bool got = ack_cv_.wait_for(l, std::chrono::duration<double>(ack_timeout_), [&] {
      for (double a : acks_)
        if (a == stamp) return true;
      return !ros::ok();
    });
    if (!got) ROS_WARN_THROTTLE(10, "panic_monitor: no receipt of the panic of %.3f s on aura/panic_ack after %.1f s", stamp, ack_timeout_);
  }

  // Lockstep: the odometry and motor command of 0.1 s before the scan went out are in once one
  // stamped after that instant has come (one connection each keeps their order; drv_sim and the
  // schema manager publish one every 0.1 s, and this node's hold lets the simulation that far).
  // Motor commands are waited for once one has come. At most ~lockstep_input_timeout (1 s of wall
  // time), then no longer for the rest of the run.
  void awaitMotion(const aura_msgs::SonarScan::ConstPtr& msg, std::unique_lock<std::mutex>& l) {
    double out = msg->header.stamp.toSec();
    for (float o : msg->time_offsets) out = std::max(out, msg->header.stamp.toSec() + o);
    const double before = out - 0.1 + 1e-6;
    // Respawned at `joined`: what was stamped before then never reaches this node.
    const double joined = hold_.joinedAt();
    if (joined > 0 && before < joined) return;
    auto in = [&] {
      return !ros::ok() || ((!wait_odom_ || odom_last_ > before) && (!wait_motor_ || motor_last_ < -1e9 || motor_last_ > before));
    };
    if (inputs_cv_.wait_for(l, std::chrono::duration<double>(input_timeout_), in)) return;
    if (wait_odom_ && odom_last_ <= before) {
      ROS_WARN("panic_monitor: no odometry after %.3f s for the scan of %.3f s after %.1f s; scans no longer wait for it", before,
               msg->header.stamp.toSec(), input_timeout_);
      wait_odom_ = false;
    }
    if (wait_motor_ && motor_last_ > -1e9 && motor_last_ <= before) {
      ROS_WARN("panic_monitor: no motor command after %.3f s for the scan of %.3f s after %.1f s; scans no longer wait for it",
               before, msg->header.stamp.toSec(), input_timeout_);
      wait_motor_ = false;
    }
  }

  void publishPanic(const aura_msgs::Panic& p) {
    panic_pub_.publish(p);
    panic_out_ = true;
  }

  void onScan(const aura_msgs::SonarScan::ConstPtr& raw) {
    std::unique_lock<std::mutex> l(mu_);
    std::vector<int> stuck;
    const aura_msgs::SonarScan::ConstPtr msg = health_.check(raw, &stuck);
    for (int i : stuck) ROS_WARN("panic_monitor: %s", aura::SonarHealth::describe(*raw, i).c_str());
    panic_out_ = false;
    if (lockstep_) awaitMotion(msg, l);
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
      publishPanic(p);
    } else if (d.kind == PanicStop::Decision::kRelease) {
      aura_msgs::Panic p;
      p.header = msg->header;
      p.action = aura_msgs::Panic::RELEASE;
      p.source = "panic_stop";
      p.sonar = -1;
      p.reason = "safe readings in the direction of motion";
      publishPanic(p);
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
        publishPanic(p);
      }
    }
    if (lockstep_) {
      const bool out = panic_out_;
      l.unlock();  // the odometry and motor commands come in on the thread that brings the receipt
      if (out) awaitAck(msg->header.stamp.toSec());
      hold_.taken(s.stamp);
    }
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
  bool panic_out_ = false;  // a panic went out for the scan in hand
  double ack_timeout_ = 1.0, input_timeout_ = 1.0;
  double odom_last_ = -1e18, motor_last_ = -1e18;  // lockstep: the newest stamps that came
  bool wait_odom_ = true, wait_motor_ = true;
  std::condition_variable inputs_cv_;
  ros::CallbackQueue side_queue_;
  std::unique_ptr<ros::AsyncSpinner> side_spinner_;
  ros::Subscriber ack_sub_;
  std::mutex ack_mu_;
  std::condition_variable ack_cv_;
  std::deque<double> acks_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "panic_monitor");
  ros::NodeHandle nh, pnh("~");
  PanicMonitor m(nh, pnh);
  ros::spin();
  return 0;
}
