#include "aura_drv_sim/robot_model.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aura {
namespace drv {

namespace {

// Pose of `link` in base_link, composing the joint origins up the tree.
void poseInBase(const urdf::ModelInterface& model, const std::string& link, Eigen::Vector3d* pos, double* yaw,
                double* pitch = nullptr, double* roll = nullptr) {
  urdf::Pose total;  // identity
  std::string current = link;
  while (current != "base_link") {
    urdf::LinkConstSharedPtr l = model.getLink(current);
    if (!l) throw std::runtime_error("URDF: link '" + current + "' does not exist");
    if (!l->parent_joint) break;  // reached the root without passing base_link
    const urdf::Pose& j = l->parent_joint->parent_to_joint_origin_transform;
    // total = j * total
    urdf::Pose composed;
    composed.rotation = j.rotation * total.rotation;
    const urdf::Vector3 rotated = j.rotation * total.position;
    composed.position = urdf::Vector3(rotated.x + j.position.x, rotated.y + j.position.y, rotated.z + j.position.z);
    total = composed;
    current = l->parent_joint->parent_link_name;
  }
  if (current != "base_link")
    throw std::runtime_error("URDF: link '" + link + "' is not under base_link (root is '" + current + "')");
  *pos = Eigen::Vector3d(total.position.x, total.position.y, total.position.z);
  double r, p, y;
  total.rotation.getRPY(r, p, y);
  *yaw = y;
  if (pitch) *pitch = p;
  if (roll) *roll = r;
}

// <aura_sensor|aura_camera name link plugin [optical_frame]><param name value/>...</...>.
SensorMount readMount(const urdf::ModelInterface& model, const tinyxml2::XMLElement* s, const std::string& tag) {
  SensorMount m;
  const char* name = s->Attribute("name");
  const char* link = s->Attribute("link");
  const char* plugin = s->Attribute("plugin");
  if (!name || !link || !plugin)
    throw std::runtime_error("URDF: every <" + tag + "> needs name, link and plugin attributes");
  m.name = name;
  m.link = link;
  m.plugin = plugin;
  const char* frame = s->Attribute("optical_frame");
  m.frame = frame ? frame : link;
  poseInBase(model, m.link, &m.position, &m.yaw, &m.pitch, &m.roll);
  for (const tinyxml2::XMLElement* p = s->FirstChildElement("param"); p; p = p->NextSiblingElement("param")) {
    const char* k = p->Attribute("name");
    const char* v = p->Attribute("value");
    if (!k || !v) throw std::runtime_error("URDF: " + tag + " " + m.name + ": <param> needs name and value");
    m.params[k] = v;
  }
  return m;
}

}  // namespace

RobotModel parseRobotModel(const std::string& urdf_xml) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::runtime_error("URDF: the robot description does not parse");
  RobotModel r;
  r.name = model->getName();
  urdf::LinkConstSharedPtr base = model->getLink("base_link");
  if (!base) throw std::runtime_error("URDF: no link named base_link");
  if (!base->collision || !base->collision->geometry ||
      base->collision->geometry->type != urdf::Geometry::CYLINDER)
    throw std::runtime_error("URDF: base_link needs a cylinder collision geometry (the DRV's body)");
  const auto* cyl = static_cast<const urdf::Cylinder*>(base->collision->geometry.get());
  r.body_radius = cyl->radius;
  r.body_height = cyl->length;
  if (!base->inertial || base->inertial->mass <= 0)
    throw std::runtime_error("URDF: base_link needs an inertial with a positive mass");
  r.mass = base->inertial->mass;
  r.inertia_z = base->inertial->izz;

  for (const auto& kv : model->joints_) {
    const urdf::Joint& j = *kv.second;
    if (j.type != urdf::Joint::CONTINUOUS) continue;
    if (j.name == "lower_body_joint") {
      r.lower_body_joint = j.name;
    } else if (j.name.rfind("wheel_", 0) == 0) {
      r.wheel_joints.push_back(j.name);
      urdf::LinkConstSharedPtr w = model->getLink(j.child_link_name);
      if (w && w->visual && w->visual->geometry && w->visual->geometry->type == urdf::Geometry::CYLINDER)
        r.wheel_radius = static_cast<const urdf::Cylinder*>(w->visual->geometry.get())->radius;
    }
  }

  // The sensor plugins: <aura_sensor name link plugin><param name value/>...</aura_sensor>.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf_xml.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(std::string("URDF: XML error: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (const tinyxml2::XMLElement* s = robot ? robot->FirstChildElement("aura_sensor") : nullptr; s;
       s = s->NextSiblingElement("aura_sensor"))
    r.sensors.push_back(readMount(*model, s, "aura_sensor"));
  for (const tinyxml2::XMLElement* s = robot ? robot->FirstChildElement("aura_camera") : nullptr; s;
       s = s->NextSiblingElement("aura_camera"))
    r.cameras.push_back(readMount(*model, s, "aura_camera"));
  return r;
}

RobotModel loadRobotModel(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  if (!in) throw std::runtime_error("cannot read " + urdf_path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parseRobotModel(ss.str());
}

}  // namespace drv
}  // namespace aura
