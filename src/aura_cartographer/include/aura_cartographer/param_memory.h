// What a node must still know after it dies and roslaunch respawns it, kept on the parameter
// server: a ROS message serialized under a private parameter, tagged with the launch it belongs
// to (~launch_id, unique per roslaunch, which a respawn keeps), so that a later launch on the same
// master never takes up an old launch's state.
#pragma once

#include <ros/ros.h>
#include <ros/serialization.h>

#include <optional>
#include <string>
#include <vector>

namespace aura {

template <class M>
std::vector<char> serializedBytes(const M& m) {
  const uint32_t n = ros::serialization::serializationLength(m);
  std::vector<char> b(n);
  ros::serialization::OStream s(reinterpret_cast<uint8_t*>(b.data()), n);
  ros::serialization::serialize(s, m);
  return b;
}

class ParamMemory {
 public:
  explicit ParamMemory(const ros::NodeHandle& pnh) : pnh_(pnh) { pnh_.param<std::string>("launch_id", launch_, ""); }

  // ~key := {launch_id, message, and the numbers in `extra`}.
  template <class M>
  void keep(const std::string& key, const M& m, const std::vector<std::pair<std::string, double>>& extra = {}) const {
    std::vector<char> b = serializedBytes(m);
    XmlRpc::XmlRpcValue v;
    v["launch_id"] = launch_;
    v["message"] = XmlRpc::XmlRpcValue(b.data(), static_cast<int>(b.size()));
    for (const auto& e : extra) v[e.first] = e.second;
    pnh_.setParam(key, v);
  }

  // What keep() left under ~key by this launch, or nothing (another launch's state is erased).
  // `extra` gets the numbers kept beside it.
  template <class M>
  std::optional<M> kept(const std::string& key, std::vector<std::pair<std::string, double>>* extra = nullptr) const {
    XmlRpc::XmlRpcValue v;
    if (!pnh_.getParam(key, v) || v.getType() != XmlRpc::XmlRpcValue::TypeStruct || !v.hasMember("launch_id") ||
        !v.hasMember("message") || v["launch_id"].getType() != XmlRpc::XmlRpcValue::TypeString ||
        v["message"].getType() != XmlRpc::XmlRpcValue::TypeBase64)
      return std::nullopt;
    if (static_cast<std::string&>(v["launch_id"]) != launch_) {
      forget(key);
      return std::nullopt;
    }
    auto& bytes = static_cast<XmlRpc::XmlRpcValue::BinaryData&>(v["message"]);
    M m;
    try {
      ros::serialization::IStream s(reinterpret_cast<uint8_t*>(bytes.data()), static_cast<uint32_t>(bytes.size()));
      ros::serialization::deserialize(s, m);
    } catch (const ros::Exception& e) {
      ROS_WARN("%s: ~%s does not hold what it should (%s); forgotten", ros::this_node::getName().c_str(), key.c_str(), e.what());
      forget(key);
      return std::nullopt;
    }
    if (extra)
      for (auto& e : *extra)
        if (v.hasMember(e.first) && v[e.first].getType() == XmlRpc::XmlRpcValue::TypeDouble)
          e.second = static_cast<double>(v[e.first]);
    return m;
  }

  void forget(const std::string& key) const { pnh_.deleteParam(key); }

 private:
  ros::NodeHandle pnh_;
  std::string launch_;
};

}  // namespace aura
