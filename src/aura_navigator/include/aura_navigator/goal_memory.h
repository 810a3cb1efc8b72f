// A running action goal kept on the parameter server, so that an action server that dies and is
// respawned takes it up again under the same goal id: the commander's client sees its goal go on
// (and can cancel it) rather than a lost one whose robot drives on.
//
// The memory listens on the action's own goal topic beside the server, keeps the newest goal
// (the one a simple action server runs: a newer goal preempts the older) as the ActionGoal
// message serialized into ~active_goal/<action>, and forgets it when the server's execute
// callback for it ends. After a restart, readopt() hands the kept goal to the new server over
// the goal topic, as the client once sent it. A goal is taken up only by the same launch
// (~launch_id, unique per roslaunch, which a respawn keeps): a later launch on the same master
// never drives an old mission.
#pragma once

#include <ros/ros.h>
#include <ros/serialization.h>

#include <mutex>
#include <string>
#include <vector>

namespace aura {
namespace nav {

template <class M>
std::vector<char> serializedBytes(const M& m) {
  const uint32_t n = ros::serialization::serializationLength(m);
  std::vector<char> b(n);
  ros::serialization::OStream s(reinterpret_cast<uint8_t*>(b.data()), n);
  ros::serialization::serialize(s, m);
  return b;
}

template <class ActionGoal>
class GoalMemory {
 public:
  using Goal = typename ActionGoal::_goal_type;

  // action: the action's name under nh ("aura/navigate"); key: its name under ~active_goal.
  GoalMemory(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& action, const std::string& key)
      : pnh_(pnh), key_("active_goal/" + key) {
    pnh_.param<std::string>("launch_id", launch_, "");
    pub_ = nh.advertise<ActionGoal>(action + "/goal", 1);
    sub_ = nh.subscribe(action + "/goal", 10, &GoalMemory::onGoal, this);
  }

  // Right after the action server has started: the goal a predecessor was running, if any, sent
  // to it again. Returns whether there was one.
  bool readopt() {
    XmlRpc::XmlRpcValue v;
    if (!pnh_.getParam(key_, v) || v.getType() != XmlRpc::XmlRpcValue::TypeStruct || !v.hasMember("launch_id") ||
        !v.hasMember("goal") || v["launch_id"].getType() != XmlRpc::XmlRpcValue::TypeString ||
        v["goal"].getType() != XmlRpc::XmlRpcValue::TypeBase64)
      return false;
    if (static_cast<std::string&>(v["launch_id"]) != launch_) {
      pnh_.deleteParam(key_);  // another launch's mission
      return false;
    }
    auto& bytes = static_cast<XmlRpc::XmlRpcValue::BinaryData&>(v["goal"]);
    ActionGoal g;
    try {
      ros::serialization::IStream s(reinterpret_cast<uint8_t*>(bytes.data()), static_cast<uint32_t>(bytes.size()));
      ros::serialization::deserialize(s, g);
    } catch (const ros::Exception& e) {
      ROS_WARN("%s: ~%s does not hold a goal (%s); forgotten", ros::this_node::getName().c_str(), key_.c_str(), e.what());
      pnh_.deleteParam(key_);
      return false;
    }
    ROS_WARN("%s: taking up goal %s again, which ran when this node stopped", ros::this_node::getName().c_str(),
             g.goal_id.id.c_str());
    pub_.publish(g);  // the server's goal subscription is in this node: it has it at once
    return true;
  }

  // The server's execute callback for `goal` has ended: forget it, unless a newer goal has come
  // meanwhile (that one is kept).
  void ended(const Goal& goal) {
    std::lock_guard<std::mutex> l(mu_);
    if (kept_.empty() || kept_goal_ != serializedBytes(goal)) return;
    kept_.clear();
    kept_goal_.clear();
    pnh_.deleteParam(key_);
  }

 private:
  void onGoal(const typename ActionGoal::ConstPtr& g) {
    std::lock_guard<std::mutex> l(mu_);
    kept_ = serializedBytes(*g);
    kept_goal_ = serializedBytes(g->goal);
    XmlRpc::XmlRpcValue v;
    v["launch_id"] = launch_;
    v["goal"] = XmlRpc::XmlRpcValue(kept_.data(), static_cast<int>(kept_.size()));
    pnh_.setParam(key_, v);
  }

  ros::NodeHandle pnh_;
  std::string key_, launch_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mu_;
  std::vector<char> kept_, kept_goal_;
};

}  // namespace nav
}  // namespace aura
