#include "aura_drv_sim/drv_world.h"

#include <ode/ode.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

namespace aura {
namespace drv {

namespace {

constexpr int kMaxContacts = 8;

struct GeomInfo {
  std::string name;
  std::string kind;
};

// ODE's global state is initialised once per process.
void initOde() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

struct Mover {
  ltm::MovingObstacle spec;
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
  size_t target = 1;   // index of the waypoint it heads for
  int direction = 1;   // +1 forward through the list, -1 back (when not looping)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

}  // namespace

struct DrvWorld::Impl {
  WorldParams params;
  double mass = 0.0;
  double body_height = 0.0;
  double body_radius = 0.0;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID robot = nullptr;
  dGeomID robot_geom = nullptr;
  dJointID plane = nullptr;
  dGeomID ray = nullptr;
  std::vector<std::unique_ptr<GeomInfo>> infos;
  std::vector<Mover> movers;
  std::map<std::string, ContactEvent> touching_now;  // filled by the near callback
  bool emergency = false;
  std::map<std::string, double> last_touch;  // s, when each obstacle last touched the robot

  GeomInfo* info(const std::string& name, const std::string& kind) {
    infos.push_back(std::make_unique<GeomInfo>(GeomInfo{name, kind}));
    return infos.back().get();
  }

  // Each polygon edge as a box of the wall thickness, on the outside of the free space: inside
  // an obstacle (free space to the right of a counter-clockwise obstacle edge), outside the
  // border (free space to its left).
  void addPolygon(const ltm::Polygon& p, double height, bool is_border, GeomInfo* gi) {
    const double t = params.wall_thickness;
    for (size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d a = p[i], b = p[(i + 1) % p.size()];
      const Eigen::Vector2d d = b - a;
      const double len = d.norm();
      if (len <= 0.0) continue;
      const Eigen::Vector2d out(d.y() / len, -d.x() / len);  // right of a->b
      const Eigen::Vector2d c = 0.5 * (a + b) + (is_border ? 1.0 : -1.0) * out * (0.5 * t);
      dGeomID g = dCreateBox(space, len + (is_border ? 2 * t : 0.0), t, height);
      dGeomSetPosition(g, c.x(), c.y(), 0.5 * height);
      dMatrix3 R;
      dRFromAxisAndAngle(R, 0, 0, 1, std::atan2(d.y(), d.x()));
      dGeomSetRotation(g, R);
      dGeomSetData(g, gi);
    }
  }

  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<Impl*>(data);
    dGeomID other = a == self->robot_geom ? b : a;
    if (other == self->ray) return;
    dContactGeom cg[kMaxContacts];
    const int n = dCollide(self->robot_geom, other, kMaxContacts, cg, sizeof(dContactGeom));
    if (n <= 0) return;
    auto* gi = static_cast<GeomInfo*>(dGeomGetData(other));
    for (int i = 0; i < n; ++i) {
      dContact c;
      c.geom = cg[i];
      c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
      c.surface.mu = self->params.contact_friction;
      c.surface.soft_erp = 0.8;
      c.surface.soft_cfm = 1e-5;
      dJointID j = dJointCreateContact(self->world, self->contacts, &c);
      dJointAttach(j, self->robot, dGeomGetBody(other));
    }
    if (gi) {
      ContactEvent& e = self->touching_now[gi->name];
      if (e.other.empty() || cg[0].depth > e.depth) {
        e.other = gi->name;
        e.kind = gi->kind;
        e.point = Eigen::Vector2d(cg[0].pos[0], cg[0].pos[1]);
        // dCollide(robot, other) gives the normal pushing the robot out, toward it.
        Eigen::Vector2d nrm(cg[0].normal[0], cg[0].normal[1]);
        if (nrm.norm() > 1e-9) nrm.normalize();
        e.normal = nrm;
        e.depth = cg[0].depth;
      }
    }
  }

  static void rayCallback(void* data, dGeomID a, dGeomID b) {
    auto* hit = static_cast<std::pair<RayHit, dGeomID>*>(data);
    dGeomID other = a == hit->second ? b : a;
    dContactGeom cg;
    if (dCollide(hit->second, other, 1, &cg, sizeof(dContactGeom)) < 1) return;
    if (!hit->first.hit || cg.depth < hit->first.range) {
      hit->first.hit = true;
      hit->first.range = cg.depth;
      hit->first.normal = Eigen::Vector2d(cg.normal[0], cg.normal[1]);
      auto* gi = static_cast<GeomInfo*>(dGeomGetData(other));
      hit->first.object = gi ? gi->name : "";
    }
  }
};

DrvWorld::DrvWorld(const ltm::WorldFile& w, const RobotModel& robot, const WorldParams& params)
    : impl_(std::make_unique<Impl>()) {
  initOde();
  Impl& m = *impl_;
  m.params = params;
  m.world = dWorldCreate();
  dWorldSetGravity(m.world, 0, 0, 0);  // the Plane2D joint holds the body on the floor
  dWorldSetERP(m.world, 0.8);
  dWorldSetCFM(m.world, 1e-6);
  dWorldSetContactMaxCorrectingVel(m.world, params.max_correcting_velocity);
  m.space = dHashSpaceCreate(nullptr);
  m.contacts = dJointGroupCreate(0);

  // Static world. The border's walls are as tall as the robot's body: tall enough to be seen
  // by the ring and to stop the robot.
  if (w.border_walls) m.addPolygon(w.map.border, std::max(robot.body_height, 1.0), true, m.info("border", "border"));
  for (const auto& o : w.map.obstacles) m.addPolygon(o.polygon, o.height, false, m.info(o.name, "obstacle"));
  for (const auto& u : w.unmodeled_obstacles) {
    GeomInfo* gi = m.info(u.name, "unmodeled");
    if (u.shape == ltm::UnmodeledObstacle::Shape::kCircle) {
      dGeomID g = dCreateCylinder(m.space, u.radius, u.height);
      dGeomSetPosition(g, u.center.x(), u.center.y(), 0.5 * u.height);
      dGeomSetData(g, gi);
    } else {
      m.addPolygon(u.polygon, u.height, false, gi);
    }
  }
  for (const auto& mv : w.moving_obstacles) {
    Mover k;
    k.spec = mv;
    k.position = mv.waypoints.front();
    k.body = dBodyCreate(m.world);
    dBodySetKinematic(k.body);
    k.geom = dCreateCylinder(m.space, mv.radius, mv.height);
    dGeomSetBody(k.geom, k.body);
    dBodySetPosition(k.body, k.position.x(), k.position.y(), 0.5 * mv.height);
    dGeomSetData(k.geom, m.info(mv.name, "moving"));
    k.target = mv.waypoints.size() > 1 ? 1 : 0;
    m.movers.push_back(k);
  }

  // The robot: the URDF's body cylinder and mass.
  m.mass = robot.mass;
  m.body_height = robot.body_height;
  m.body_radius = robot.body_radius;
  m.robot = dBodyCreate(m.world);
  dMass mass;
  dMassSetCylinderTotal(&mass, robot.mass, 3, robot.body_radius, robot.body_height);
  dBodySetMass(m.robot, &mass);
  m.robot_geom = dCreateCylinder(nullptr, robot.body_radius, robot.body_height);
  dGeomSetBody(m.robot_geom, m.robot);
  dBodySetPosition(m.robot, w.robot_start.x, w.robot_start.y, 0.5 * robot.body_height);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, w.robot_start.yaw);
  dBodySetRotation(m.robot, R);
  m.plane = dJointCreatePlane2D(m.world, nullptr);
  dJointAttach(m.plane, m.robot, nullptr);
  m.ray = dCreateRay(nullptr, 1.0);
}

DrvWorld::~DrvWorld() {
  Impl& m = *impl_;
  dGeomDestroy(m.ray);
  dGeomDestroy(m.robot_geom);
  dJointGroupDestroy(m.contacts);
  dSpaceDestroy(m.space);  // destroys the static and moving geoms it holds
  dWorldDestroy(m.world);
}

void DrvWorld::setBodyVelocity(double forward, double lateral, double yaw_rate, bool emergency) {
  Impl& m = *impl_;
  const Pose2D p = robotPose();
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double vx = forward * c - lateral * s, vy = forward * s + lateral * c;
  const double g = 9.81;
  const double fmax = emergency ? m.params.emergency_force : m.params.traction * m.mass * g;
  dJointSetPlane2DXParam(m.plane, dParamVel, vx);
  dJointSetPlane2DXParam(m.plane, dParamFMax, fmax);
  dJointSetPlane2DYParam(m.plane, dParamVel, vy);
  dJointSetPlane2DYParam(m.plane, dParamFMax, fmax);
  dJointSetPlane2DAngleParam(m.plane, dParamVel, yaw_rate);
  dJointSetPlane2DAngleParam(m.plane, dParamFMax, fmax * 0.5);
  m.emergency = emergency;
  if (emergency) {
    // killdrive/killsteer: the motors lock at once, whatever the body's momentum.
    dBodySetLinearVel(m.robot, 0, 0, 0);
    dBodySetAngularVel(m.robot, 0, 0, 0);
  }
}

void DrvWorld::step(double dt) {
  Impl& m = *impl_;
  // Moving obstacles walk their waypoints at their speed, kinematically; one that yields waits
  // while its step would bring it within its yield distance of the robot's body.
  const dReal* rp = dBodyGetPosition(m.robot);
  const Eigen::Vector2d robot_xy(rp[0], rp[1]);
  for (Mover& k : m.movers) {
    Eigen::Vector2d vel = Eigen::Vector2d::Zero();
    const Eigen::Vector2d before = k.position;
    const size_t target_before = k.target;
    const int direction_before = k.direction;
    const bool done = k.spec.stop_at_end && k.target + 1 == k.spec.waypoints.size() &&
                      (k.position - k.spec.waypoints.back()).norm() < 1e-9 && k.spec.waypoints.size() > 1;
    if (k.spec.waypoints.size() > 1 && time_ >= k.spec.start_time && !done) {
      double left = k.spec.speed * dt;
      while (left > 1e-12) {
        const Eigen::Vector2d goal = k.spec.waypoints[k.target];
        const Eigen::Vector2d d = goal - k.position;
        const double dist = d.norm();
        if (dist <= left) {
          k.position = goal;
          left -= dist;
          const size_t n = k.spec.waypoints.size();
          if (k.spec.stop_at_end && k.target + 1 == n) break;  // arrived: it stays
          if (k.spec.loop) {
            k.target = (k.target + 1) % n;
          } else {
            if (k.target + k.direction >= n || (k.direction < 0 && k.target == 0)) k.direction = -k.direction;
            k.target = static_cast<size_t>(static_cast<long>(k.target) + k.direction);
          }
          if (dist < 1e-12 && left >= k.spec.speed * dt) break;  // degenerate: all waypoints equal
        } else {
          k.position += d / dist * left;
          vel = d / dist * k.spec.speed;
          left = 0.0;
        }
      }
    }
    if (k.spec.yield_distance > 0) {
      const double keep = k.spec.radius + m.body_radius + k.spec.yield_distance;
      const double now_d = (k.position - robot_xy).norm(), was_d = (before - robot_xy).norm();
      if (now_d < keep && now_d < was_d) {  // it would close in: it stands where it was
        k.position = before;
        k.target = target_before;
        k.direction = direction_before;
        vel.setZero();
      }
    }
    dBodySetPosition(k.body, k.position.x(), k.position.y(), 0.5 * k.spec.height);
    dBodySetLinearVel(k.body, vel.x(), vel.y(), 0.0);
  }

  const Eigen::Vector3d v = robotVelocity();  // the speed it hits with, before contacts act
  m.touching_now.clear();
  dSpaceCollide2(m.robot_geom, reinterpret_cast<dGeomID>(m.space), &m, &Impl::nearCallback);
  dWorldQuickStep(m.world, dt);
  dJointGroupEmpty(m.contacts);

  // Plane2D leaves tiny rotations about x and y from numerical drift: keep the body upright.
  const dReal* q = dBodyGetQuaternion(m.robot);
  dReal upright[4] = {q[0], 0, 0, q[3]};
  const dReal len = std::sqrt(upright[0] * upright[0] + upright[3] * upright[3]);
  upright[0] /= len;
  upright[3] /= len;
  dBodySetQuaternion(m.robot, upright);
  const dReal* av = dBodyGetAngularVel(m.robot);
  dBodySetAngularVel(m.robot, 0, 0, av[2]);
  const dReal* pos = dBodyGetPosition(m.robot);
  dBodySetPosition(m.robot, pos[0], pos[1], 0.5 * m.body_height);

  // Time as a count of equal steps, not a running sum: summed 2 ms steps drift below round
  // instants (521.279999999 s after 260,640 steps), and lockstep clients waiting for a round
  // instant waited for ever.
  if (dt != step_dt_) {
    time_base_ = time_;
    step_dt_ = dt;
    steps_ = 0;
  }
  ++steps_;
  time_ = time_base_ + static_cast<double>(steps_) * step_dt_;
  new_contacts_.clear();
  std::set<std::string> now;
  for (auto& kv : m.touching_now) {
    now.insert(kv.first);
    // A body pressed against a wall chatters in and out of contact from step to step: a contact
    // is new only when that obstacle was not touched within the release time.
    auto last = m.last_touch.find(kv.first);
    if (last == m.last_touch.end() || time_ - last->second > m.params.contact_release_time) {
      kv.second.speed = v.head<2>().norm();
      new_contacts_.push_back(kv.second);
    }
    m.last_touch[kv.first] = time_;
  }
  touching_ = now;
}

Pose2D DrvWorld::robotPose() const {
  const dReal* p = dBodyGetPosition(impl_->robot);
  const dReal* q = dBodyGetQuaternion(impl_->robot);
  return Pose2D{p[0], p[1], 2.0 * std::atan2(q[3], q[0])};
}

Eigen::Vector3d DrvWorld::robotVelocity() const {
  const dReal* v = dBodyGetLinearVel(impl_->robot);
  const dReal* w = dBodyGetAngularVel(impl_->robot);
  return Eigen::Vector3d(v[0], v[1], w[2]);
}

std::vector<Eigen::Vector2d> DrvWorld::movingObstaclePositions() const {
  std::vector<Eigen::Vector2d> out;
  for (const Mover& k : impl_->movers) out.push_back(k.position);
  return out;
}

RayHit DrvWorld::cast(const Eigen::Vector3d& o, const Eigen::Vector2d& d, double max_range) const {
  std::pair<RayHit, dGeomID> hit{RayHit(), impl_->ray};
  dGeomRaySetLength(impl_->ray, max_range);
  dGeomRaySet(impl_->ray, o.x(), o.y(), o.z(), d.x(), d.y(), 0.0);
  dSpaceCollide2(impl_->ray, reinterpret_cast<dGeomID>(impl_->space), &hit, &Impl::rayCallback);
  return hit.first;
}

}  // namespace drv
}  // namespace aura
