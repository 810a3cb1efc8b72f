// A perception node's part in drv_sim's lockstep (~lockstep): it holds the simulation `ahead`
// seconds past the last input it has taken in (taken()), so that it takes in every scan however
// loaded the machine is, and from t = 0 until its input subscription is connected. The hold goes
// out again every half second of wall time (one sent before drv_sim connected is lost).
#pragma once

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Header.h>

#include <algorithm>
#include <functional>
#include <mutex>
#include <string>

namespace aura {
namespace perception {

class LockstepHold {
 public:
  // input: the subscription whose messages are taken in; name: the client's name in drv_sim's
  // lockstep_clients. The subscription must outlive this object.
  void start(ros::NodeHandle& nh, const ros::Subscriber* input, const std::string& name, double ahead) {
    start(nh, [input] { return input->getNumPublishers() > 0; }, name, ahead);
  }
  // connected: whether the inputs are connected (their publishers known), so that the hold
  // released past t = 0 never lets through an input this node would miss.
  void start(ros::NodeHandle& nh, std::function<bool()> connected, const std::string& name, double ahead) {
    connected_ = std::move(connected);
    name_ = name;
    ahead_ = ahead;
    pub_ = nh.advertise<std_msgs::Header>("drv_sim/lockstep_hold", 10);
    clock_sub_ = nh.subscribe("/clock", 1, &LockstepHold::onClock, this);
    timer_ = nh.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) {
      if (!connected_()) return;
      {
        // A node that has taken nothing yet (one respawned mid-run) holds from the instant it
        // is connected: every input from then on reaches it.
        std::lock_guard<std::mutex> l(mu_);
        if (!took_) last_ = std::max(last_, ros::Time::now().toSec());
      }
      publish();
    });
  }

  // When this node joined a run mid-way (respawned): the first simulated instant it heard; the
  // simulation stands while it comes back, so nothing stamped after it goes out before it
  // listens, and nothing stamped before reaches it. 0 for a node there from the run's start
  // (the run's nodes are all up, in lockstep, before its first second) or before any /clock.
  double joinedAt() const {
    std::lock_guard<std::mutex> l(mu_);
    return joined_ > kMidRun ? joined_ : 0.0;
  }
  static constexpr double kMidRun = 1.0;  // s

  // The input stamped `t` (s) has been taken in: the simulation may run to t + ahead.
  void taken(double t) {
    {
      std::lock_guard<std::mutex> l(mu_);
      last_ = std::max(last_, t);
      took_ = true;
    }
    publish();
  }

 private:
  void publish() {
    std_msgs::Header h;
    {
      std::lock_guard<std::mutex> l(mu_);
      h.stamp = ros::Time(last_ + ahead_);
    }
    h.frame_id = name_;
    pub_.publish(h);
  }

  void onClock(const rosgraph_msgs::Clock::ConstPtr& c) {
    std::lock_guard<std::mutex> l(mu_);
    if (joined_ < 0) joined_ = c->clock.toSec();
  }

  std::function<bool()> connected_;
  std::string name_;
  double ahead_ = 0.3, last_ = 0.0;
  bool took_ = false;
  double joined_ = -1.0;
  mutable std::mutex mu_;
  ros::Publisher pub_;
  ros::Subscriber clock_sub_;
  ros::WallTimer timer_;
};

}  // namespace perception
}  // namespace aura
