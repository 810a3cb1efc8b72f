// A perception node's part in drv_sim's lockstep (~lockstep): it holds the simulation `ahead`
// seconds past the last input it has taken in (taken()), so that it takes in every scan however
// loaded the machine is, and from t = 0 until its input subscription is connected. The hold goes
// out again every half second of wall time (one sent before drv_sim connected is lost).
#pragma once

#include <ros/master.h>
#include <ros/ros.h>
#include <ros/topic_manager.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Header.h>

#include <algorithm>
#include <functional>
#include <map>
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
    started_ = ros::WallTime::now();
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

  // Whether every subscriber the master lists for each topic this node publishes (tf and
  // rosout too) is connected to it. A node that comes back mid-run holds the simulation until
  // they are: what it publishes before its subscribers have connected again is lost, and they
  // would wait for it in vain. After kSubscriberWait of wall time it goes on regardless.
  bool subscribersConnected() {
    if (ros::WallTime::now() - started_ > ros::WallDuration(kSubscriberWait)) return true;
    XmlRpc::XmlRpcValue req, res, payload;
    req[0] = ros::this_node::getName();
    if (!ros::master::execute("getSystemState", req, res, payload, false) || payload.size() < 2) return false;
    std::map<std::string, size_t> registered;
    for (int i = 0; i < payload[1].size(); ++i)
      registered[static_cast<std::string&>(payload[1][i][0])] = static_cast<size_t>(payload[1][i][1].size());
    for (int i = 0; i < payload[0].size(); ++i) {
      XmlRpc::XmlRpcValue& nodes = payload[0][i][1];
      const std::string topic = static_cast<std::string&>(payload[0][i][0]);
      for (int k = 0; k < nodes.size(); ++k)
        if (static_cast<std::string&>(nodes[k]) == ros::this_node::getName() &&
            ros::TopicManager::instance()->getNumSubscribers(topic) < registered[topic])
          return false;
    }
    return true;
  }
  static constexpr double kSubscriberWait = 10.0;  // s (wall)

  // An `ahead` of an input's period plus this holds the simulation at the next input's instant
  // exactly: less than one physics step (drv_sim's ~physics_step, 2 ms) past it.
  static constexpr double kWithinStep = 0.0005;  // s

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
  ros::WallTime started_;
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
