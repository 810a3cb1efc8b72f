// A running action goal kept on the parameter server, so that an action server that dies and is
// respawned takes it up again under the same goal id: the commander's client sees its goal go on
// (and can cancel it) rather than a lost one whose robot drives on.
//
// The memory listens on the action's own goal topic beside the server, keeps the newest goal
// (the one a simple action server runs: a newer goal preempts the older) as the ActionGoal
// message serialized into ~active_goal/<action>, and forgets it when the server's execute
// callback for it ends. After a restart, readopt() hands the kept goal to the new server over
// the goal topic, as the client once sent it; only by the same launch (param_memory.h).
#pragma once

#include <aura_cartographer/param_memory.h>

#include <ros/ros.h>

#include <mutex>
#include <string>
#include <vector>

namespace aura {
namespace nav {

template <class ActionGoal>
class GoalMemory {
 public:
  using Goal = typename ActionGoal::_goal_type;

  // action: the action's name under nh ("aura/navigate"); key: its name under ~active_goal.
  GoalMemory(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& action, const std::string& key)
      : memory_(pnh), key_("active_goal/" + key) {
    pub_ = nh.advertise<ActionGoal>(action + "/goal", 1);
    sub_ = nh.subscribe(action + "/goal", 10, &GoalMemory::onGoal, this);
  }

  // Right after the action server has started: the goal a predecessor was running, if any, sent
  // to it again. Returns whether there was one.
  bool readopt() {
    const auto g = memory_.kept<ActionGoal>(key_);
    if (!g) return false;
    ROS_WARN("%s: taking up goal %s again, which ran when this node stopped", ros::this_node::getName().c_str(),
             g->goal_id.id.c_str());
    {
      std::lock_guard<std::mutex> l(mu_);
      readopted_ = serializedBytes(g->goal);
    }
    pub_.publish(*g);  // the server's goal subscription is in this node: it has it at once
    return true;
  }

  // Whether `goal` is the one readopt() took up (true once): its mission was under way.
  bool readopted(const Goal& goal) {
    std::lock_guard<std::mutex> l(mu_);
    if (readopted_.empty() || readopted_ != serializedBytes(goal)) return false;
    readopted_.clear();
    return true;
  }

  // The server's execute callback for `goal` has ended: forget it, unless a newer goal has come
  // meanwhile (that one is kept).
  void ended(const Goal& goal) {
    std::lock_guard<std::mutex> l(mu_);
    if (kept_goal_.empty() || kept_goal_ != serializedBytes(goal)) return;
    kept_goal_.clear();
    memory_.forget(key_);
  }

 private:
  void onGoal(const typename ActionGoal::ConstPtr& g) {
    std::lock_guard<std::mutex> l(mu_);
    kept_goal_ = serializedBytes(g->goal);
    memory_.keep(key_, *g);
  }

  ParamMemory memory_;
  std::string key_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mu_;
  std::vector<char> kept_goal_, readopted_;
};

}  // namespace nav
}  // namespace aura
