// drv_sim: the simulated Denning DRV. Steps the ODE world at a fixed physics step, publishes
// simulated time on /clock (as fast as possible or at a real-time factor), fires the sonar ring
// bank by bank through its plugins, integrates the shaft encoders, and reports ground truth and
// collisions for tests. It takes motor setpoints from the vehicle interface on drv/cmd. Its camera
// plugins render what the camera sees at each frame's instant (camera/image_raw, camera_info and
// camera/depth), from the true pose, inside the same lockstep.
#include "aura_drv_sim/camera_plugin.h"
#include "aura_drv_sim/command_link.h"
#include "aura_drv_sim/drive_model.h"
#include "aura_drv_sim/drv_world.h"
#include "aura_drv_sim/robot_model.h"
#include "aura_drv_sim/sonar_plugin.h"
#include "aura_drv_sim/world_markers.h"

#include <aura_cartographer/map_file.h>
#include <aura_cartographer/terrain.h>
#include <aura_msgs/Collision.h>
#include <aura_msgs/DrvPrimitive.h>
#include <aura_msgs/DrvSetpoint.h>
#include <aura_msgs/ShaftEncoders.h>
#include <aura_msgs/SonarScan.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_loader.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Header.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <image_transport/image_transport.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/image_encodings.h>

#include <boost/bind/bind.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>

namespace aura {
namespace drv {

namespace {

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

// The header stamp at the front of any serialized message that starts with a Header.
bool stampOf(const topic_tools::ShapeShifter& m, ros::Time* stamp) {
  if (m.size() < 12) return false;
  std::vector<uint8_t> buf(m.size());
  ros::serialization::OStream os(buf.data(), buf.size());
  m.write(os);
  uint32_t sec, nsec;
  std::memcpy(&sec, buf.data() + 4, 4);
  std::memcpy(&nsec, buf.data() + 8, 4);
  *stamp = ros::Time(sec, nsec);
  return true;
}

}  // namespace

class DrvSim {
 public:
  DrvSim(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh), loader_("aura_drv_sim", "aura::drv::SonarPlugin"), camera_loader_("aura_drv_sim", "aura::drv::CameraPlugin"),
        it_(nh) {
    std::string world_path, urdf;
    if (!pnh.getParam("world", world_path)) throw std::runtime_error("drv_sim: parameter ~world (a world file) is required");
    if (!nh.getParam("robot_description", urdf)) throw std::runtime_error("drv_sim: parameter robot_description (the URDF) is required");
    world_file_ = ltm::loadWorld(world_path);  // throws MapError naming every problem
    robot_ = parseRobotModel(urdf);
    int seed = 0;
    pnh.param("seed", seed, 0);
    pnh.param("physics_step", dt_, 0.002);
    pnh.param("real_time_factor", rtf_, 1.0);
    pnh.param("clock_period", clock_period_, 0.01);
    double odom_rate;
    pnh.param("odom_rate", odom_rate, 50.0);
    odom_period_ = 1.0 / odom_rate;
    DriveLimits lim;
    pnh.param("max_speed", lim.max_speed, lim.max_speed);
    pnh.param("max_accel", lim.max_accel, lim.max_accel);
    pnh.param("max_steer_rate", lim.max_steer_rate, lim.max_steer_rate);
    pnh.param("max_steer_accel", lim.max_steer_accel, lim.max_steer_accel);
    drive_.setLimits(lim);
    bool odometry_error = true;
    pnh.param("odometry_error", odometry_error, true);
    error_ = OdometryErrorModel(static_cast<uint32_t>(seed) * 2654435761u + 17u);
    error_.setEnabled(odometry_error);
    pnh.param("lockstep", lockstep_, false);
    pnh.param("lockstep_period", lockstep_period_, 0.02);
    pnh.param("lockstep_timeout", lockstep_timeout_, 5.0);
    pnh.param("lockstep_startup_timeout", lockstep_startup_timeout_, 60.0);
    std::vector<std::string> topics{"drv/cmd"};
    pnh.param("lockstep_topics", topics, topics);
    pnh.param("max_sim_time", max_sim_time_, 0.0);
    // The drive's own watchdog: a host that has sent setpoints and then goes quiet for this
    // long (simulated) gets a controlled stop, as a motor controller's command timeout gives.
    pnh.param("setpoint_timeout", setpoint_timeout_, 0.25);
    if (!(setpoint_timeout_ > 0) || !std::isfinite(setpoint_timeout_))
      throw std::runtime_error("drv_sim: ~setpoint_timeout must be a finite number of seconds > 0");
    std::string log_path;
    pnh.param<std::string>("trajectory_log", log_path, "");
    if (!log_path.empty()) {
      // For tests and benches: every true pose, encoder pose and sonar reading, losslessly
      // (topics may drop under load; this file does not). Full precision, so runs compare bitwise.
      log_.open(log_path);
      if (!log_) throw std::runtime_error("drv_sim: cannot write ~trajectory_log " + log_path);
      log_.precision(17);
      log_ << "# kind,t,... pose: x,y,yaw (map, truth), x,y,heading (odom, encoders); sonar: index,range; frame: camera,hash\n";
    }
    if (dt_ <= 0 || clock_period_ < dt_ || rtf_ < 0 || odom_period_ < dt_)
      throw std::runtime_error("drv_sim: need physics_step > 0, clock_period >= physics_step, odom period >= physics_step, real_time_factor >= 0");

    world_ = std::make_unique<DrvWorld>(world_file_, robot_);
    for (const SensorMount& m : robot_.sensors) {
      Sensor s;
      s.mount = m;
      s.plugin = loader_.createSharedInstance(m.plugin);
      s.plugin->initialize(m.name, m.params, static_cast<uint32_t>(seed));
      s.range_pub = nh.advertise<sensor_msgs::Range>("sonar/" + m.name, 5);
      banks_[s.plugin->bank()].push_back(sensors_.size());
      sensors_.push_back(std::move(s));
    }
    loadCameras(pnh, static_cast<uint32_t>(seed));
    checkSensorFaults(world_path);
    link_ = std::make_unique<CommandLink<aura_msgs::DrvSetpoint::ConstPtr>>(world_file_.sensor_faults, static_cast<uint32_t>(seed));
    // When the first scan goes out (its last bank fires; the ring starts at t = 0), for lockstep
    // consumers that must know whether a scan is owed before any has come: ~first_scan_out.
    if (!banks_.empty()) {
      double t = 0.0;
      size_t b = 0;
      for (const auto& bank : banks_) {
        if (++b == banks_.size()) break;
        double ping = 0.0;
        for (size_t idx : bank.second) ping = std::max(ping, sensors_[idx].plugin->pingDuration());
        t = std::ceil((t + ping - 1e-6) / dt_ - 1e-9) * dt_;  // the first physics step at or after it
      }
      pnh.setParam("first_scan_out", t);
      // A ring takes the same time every time (each bank its longest ping, on the physics
      // step): a consumer started mid-run knows from this when each scan goes out.
      double ring = 0.0;
      for (const auto& bank : banks_) {
        double ping = 0.0;
        for (size_t idx : bank.second) ping = std::max(ping, sensors_[idx].plugin->pingDuration());
        ring = std::ceil((ring + ping - 1e-6) / dt_ - 1e-9) * dt_;
      }
      pnh.setParam("scan_period", ring);
    }
    ROS_INFO("drv_sim: %s, %zu sensor plugins in %zu banks, physics step %.4f s, real-time factor %s",
             world_path.c_str(), sensors_.size(), banks_.size(), dt_, rtf_ == 0 ? "max" : std::to_string(rtf_).c_str());

    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    // Ground truth is for observers (test checkers, the scenario runner) that measure the whole
    // run from it: a deep queue, so a Python observer behind a run at many times real time gets
    // every pose late rather than losing some (10 lost 1-8 of the last poses before a goal).
    truth_pub_ = nh.advertise<nav_msgs::Odometry>("drv_sim/ground_truth", 2000);
    collision_pub_ = nh.advertise<aura_msgs::Collision>("drv_sim/collisions", 10, true);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
    enc_pub_ = nh.advertise<aura_msgs::ShaftEncoders>("drv/encoders", 10);
    scan_pub_ = nh.advertise<aura_msgs::SonarScan>("sonar/scan", 5);
    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    // For rviz: the world as markers, the moving obstacles, and the true and odometric paths.
    world_pub_ = nh.advertise<visualization_msgs::MarkerArray>("drv_sim/world", 1, true);
    moving_pub_ = nh.advertise<visualization_msgs::MarkerArray>("drv_sim/moving_obstacles", 2);
    true_path_pub_ = nh.advertise<nav_msgs::Path>("drv_sim/true_path", 1, true);
    odom_path_pub_ = nh.advertise<nav_msgs::Path>("drv_sim/odom_path", 1, true);
    world_pub_.publish(worldMarkers(world_file_, "map"));
    true_path_.header.frame_id = "map";
    cmd_sub_ = nh.subscribe("drv/cmd", 10, &DrvSim::onSetpoint, this, ros::TransportHints().tcpNoDelay());
    setxy_srv_ = nh.advertiseService("drv/setxy", &DrvSim::onSetXY, this);
    for (const std::string& t : topics) {
      lockstep_stamps_[t] = ros::Time(0);
      lockstep_subs_.push_back(nh.subscribe<topic_tools::ShapeShifter>(
          t, 10, boost::bind(&DrvSim::onLockstep, this, t, boost::placeholders::_1), ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    }
    // Scripts and checkers join the lockstep by publishing holds (aura_drv_sim.lockstep).
    if (lockstep_) {
      hold_sub_ = nh.subscribe("drv_sim/lockstep_hold", 100, &DrvSim::onHold, this, ros::TransportHints().tcpNoDelay());
      // When every consumer has answered for t and only holds keep the simulation at t: stamp t,
      // frame_id the clients holding it (space-separated). A client that sees itself alone there
      // knows the system is at rest at t (the scenario runner kills a node only then).
      waiting_pub_ = nh.advertise<std_msgs::Header>("drv_sim/lockstep_waiting", 10);
    }
    // Clients named here hold the simulation at t = 0 until they speak (a rostest checker that
    // starts after the simulator would otherwise find it already far along): comma-separated.
    std::string clients;
    pnh.param<std::string>("lockstep_clients", clients, "");
    if (lockstep_) {
      std::stringstream ss(clients);
      for (std::string c; std::getline(ss, c, ',');) {
        c.erase(0, c.find_first_not_of(" \t"));
        c.erase(c.find_last_not_of(" \t") + 1);
        if (!c.empty()) {
          holds_[c] = ros::Time(0);
          hold_heard_[c] = ros::WallTime::now();
        }
      }
    }
    pnh.param<std::string>("tf_prefix", prefix_, "");
    odom_path_.header.frame_id = prefix_ + "odom";
    geometry_msgs::TransformStamped map_odom;
    map_odom.header.stamp = ros::Time(0);
    map_odom.header.frame_id = "map";
    map_odom.child_frame_id = prefix_ + "odom";
    map_odom.transform.translation.x = world_file_.robot_start.x;
    map_odom.transform.translation.y = world_file_.robot_start.y;
    map_odom.transform.rotation = yawQuaternion(world_file_.robot_start.yaw);
    bool publish_map_odom = true;
    pnh.param("publish_map_to_odom", publish_map_odom, true);
    // Localization: "odometry" (the robot knows only its start pose and its encoders: map -> odom
    // is the start pose, fixed; Table 3's drift accumulates, as on HARV without landmarks) or
    // "ground_truth" (map -> odom follows the true pose every cycle, so that map -> base_footprint
    // is where the robot really is: a stand-in for the spatial uncertainty management of Ch. VII
    // until it lands, like ROS's fake_localization; beyond the text).
    // "aura": the robot localizes itself (the uncertainty manager of Ch. VII publishes map ->
    // odom); the simulator only tells it where it starts, as the operator would (initialpose,
    // latched, the start known to ~initial_pose_sigma_ft, L3886).
    pnh.param<std::string>("localization", localization_, "odometry");
    if (localization_ != "odometry" && localization_ != "ground_truth" && localization_ != "aura")
      throw std::runtime_error("drv_sim: ~localization is aura, odometry or ground_truth, not '" + localization_ + "'");
    if (publish_map_odom && localization_ == "odometry") static_tf_.sendTransform(map_odom);
    localize_ = publish_map_odom && localization_ == "ground_truth";
    if (localization_ == "aura") {
      double sigma_ft = 1.0 / 3.0, sigma_deg = 2.0 / 3.0;
      pnh.param("initial_pose_sigma_ft", sigma_ft, sigma_ft);
      pnh.param("initial_heading_sigma_deg", sigma_deg, sigma_deg);
      geometry_msgs::PoseWithCovarianceStamped start;
      start.header.stamp = ros::Time(0);
      start.header.frame_id = "map";
      start.pose.pose.position.x = world_file_.robot_start.x;
      start.pose.pose.position.y = world_file_.robot_start.y;
      start.pose.pose.orientation = yawQuaternion(world_file_.robot_start.yaw);
      const double s = sigma_ft * ltm::kMetresPerFoot, a = sigma_deg * M_PI / 180.0;
      start.pose.covariance[0] = start.pose.covariance[7] = s * s;
      start.pose.covariance[35] = a * a;
      initial_pose_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 1, true);
      initial_pose_pub_.publish(start);
    }
  }

  void run() {
    ros::WallTime wall_start = ros::WallTime::now();
    double next_clock = 0.0, next_odom = odom_period_, next_viz = 0.0, next_lockstep = 0.0, next_bank = 0.0;
    size_t bank = 0;
    if (lockstep_ && std::fabs(lockstep_period_ - odom_period_) > 1e-9)
      ROS_WARN("drv_sim: lockstep period %.4f s differs from the encoder period %.4f s; consumers driven by the "
               "encoders will not answer every lockstep tick and runs may not repeat", lockstep_period_, odom_period_);
    publishClock();
    publishState();  // the state at t = 0, which lockstep consumers answer first
    // The schedules below compare sums of periods with a sum of physics steps: both drift by
    // ~1e-9 s over ten minutes, so they are compared with 1 us of slack (a step is 2 ms).
    while (ros::ok()) {
      const double t = world_->time();
      if (max_sim_time_ > 0 && t >= max_sim_time_) break;
      ros::spinOnce();
      if (lockstep_ && t + 1e-6 >= next_lockstep) {
        waitForConsumers(ros::Time(t), true);
        next_lockstep += lockstep_period_;
      } else if (lockstep_ && held(t)) {
        waitForConsumers(ros::Time(t), false);
      }

      // Sonar: bank `bank` fires now; its echoes are in after its ping, then the next bank.
      if (t + 1e-6 >= next_bank) {
        const double period = fireBank(bank, t);
        next_bank = t + period;
        bank = (bank + 1) % banks_.size();
      }

      for (const auto& m : link_->due(world_->time())) takeSetpoint(m);
      watchdog(world_->time());
      stepPhysics();

      const double now = world_->time();
      if (now + 1e-6 >= next_clock) {
        publishClock();
        next_clock += clock_period_;
      }
      if (now + 1e-6 >= next_odom) {
        publishState();
        next_odom += odom_period_;
      }
      for (Camera& c : cameras_)
        if (now + 1e-6 >= c.next) {
          capture(c, now);
          c.next = (++c.index) * c.period;
        }
      if (now + 1e-6 >= next_viz) {
        publishViz();
        next_viz += 0.2;
      }
      if (rtf_ > 0) {
        const double wall_target = now / rtf_;
        const double ahead = wall_target - (ros::WallTime::now() - wall_start).toSec();
        if (ahead > 0) ros::WallDuration(ahead).sleep();
      }
    }
  }

 private:
  struct Sensor {
    SensorMount mount;
    std::shared_ptr<SonarPlugin> plugin;
    ros::Publisher range_pub;
    SonarReading last;
  };

  struct Camera {
    SensorMount mount;
    std::shared_ptr<CameraPlugin> plugin;
    image_transport::CameraPublisher pub;
    image_transport::Publisher depth_pub;
    double period = 0.5, next = 0.0;  // frames at index * period, from the first period on
    uint64_t index = 1;
    CameraFrame held;  // a frozen camera's frame, sent again and again
  };

  // The <aura_camera>s of the URDF; ~camera false leaves them out, ~camera_rate (Hz, > 0)
  // overrides their rate. ~camera_period tells the robot's nodes how often a frame comes (0: no
  // camera).
  void loadCameras(ros::NodeHandle& pnh, uint32_t seed) {
    bool on = true;
    double rate = 0.0;
    pnh.param("camera", on, true);
    pnh.param("camera_rate", rate, 0.0);
    double period = 0.0;
    for (const SensorMount& m : on ? robot_.cameras : std::vector<SensorMount>()) {
      Camera c;
      c.mount = m;
      c.plugin = camera_loader_.createSharedInstance(m.plugin);
      c.plugin->initialize(m.name, m.params, world_file_, seed);
      c.period = 1.0 / (rate > 0 ? rate : c.plugin->rate());
      // On the physics step grid, so that a frame is taken at the same instant in every run.
      c.period = std::max(dt_, std::round(c.period / dt_) * dt_);
      c.pub = it_.advertiseCamera(m.name + "/image_raw", 2);
      c.depth_pub = it_.advertise(m.name + "/depth", 2);
      c.next = c.period;
      period = period > 0 ? std::min(period, c.period) : c.period;
      ROS_INFO("drv_sim: camera %s (%s) %dx%d, %.1f deg wide, a frame every %.3f s", m.name.c_str(), m.plugin.c_str(),
               c.plugin->intrinsics().width, c.plugin->intrinsics().height,
               c.plugin->intrinsics().horizontalFov() * 180.0 / M_PI, c.period);
      cameras_.push_back(std::move(c));
    }
    pnh.setParam("camera_period", period);
  }

  // The world's sensor_faults must name sensors this robot has.
  void checkSensorFaults(const std::string& world_path) const {
    using K = ltm::SensorFault::Kind;
    for (const ltm::SensorFault& f : world_file_.sensor_faults) {
      std::string why;
      if ((f.kind == K::kSonarStuck || f.kind == K::kSonarMax) && f.index >= static_cast<int>(sensors_.size()))
        why = "sonar " + std::to_string(f.index) + ": the robot has sonars 0 to " + std::to_string(sensors_.size() - 1);
      if (f.kind == K::kBankDead && !banks_.count(f.index)) {
        why = "bank " + std::to_string(f.index) + ": the robot's banks are";
        for (const auto& b : banks_) why += " " + std::to_string(b.first);
      }
      if (f.kind == K::kCameraFrozen &&
          std::none_of(cameras_.begin(), cameras_.end(), [&](const Camera& c) { return c.mount.name == f.camera; }))
        why = "camera '" + f.camera + "': " + (cameras_.empty() ? "the robot has no camera (or ~camera is false)"
                                                                 : "the robot's camera is '" + cameras_.front().mount.name + "'");
      if (!why.empty()) throw std::runtime_error("drv_sim: " + world_path + ": " + f.entry + ": " + why);
    }
  }

  // A sonar reading as the world's sensor_faults make it at t.
  void applySonarFaults(size_t idx, int bank, double t, SonarReading* r) const {
    using K = ltm::SensorFault::Kind;
    for (const ltm::SensorFault& f : world_file_.sensor_faults) {
      if (!f.activeAt(t)) continue;
      const bool mine = ((f.kind == K::kSonarStuck || f.kind == K::kSonarMax) && f.index == static_cast<int>(idx)) ||
                        (f.kind == K::kBankDead && f.index == bank);
      if (!mine) continue;
      if (f.kind == K::kSonarStuck) {
        r->range = f.range;
        r->echo = true;
        r->object = "fault";
      } else {
        r->range = sensors_[idx].plugin->maxRange();
        r->echo = false;
        r->object.clear();
      }
    }
  }

  bool frozen(const Camera& c, double t) const {
    for (const ltm::SensorFault& f : world_file_.sensor_faults)
      if (f.kind == ltm::SensorFault::Kind::kCameraFrozen && f.camera == c.mount.name && f.activeAt(t)) return true;
    return false;
  }

  bool covered(double t) const {
    for (const auto& iv : world_file_.camera_covered)
      if (t >= iv.first && t < iv.second) return true;
    return false;
  }

  // One frame at t from the true pose: rendered only when someone listens (the noise of a frame
  // depends on its index alone, so skipped frames change nothing).
  void capture(Camera& c, double t) {
    if (c.pub.getNumSubscribers() == 0 && c.depth_pub.getNumSubscribers() == 0 && !log_.is_open()) return;
    const Pose2D p = world_->robotPose();
    const vision::CameraMount mount = drv::cameraMount(c.mount);
    CameraFrame f;
    if (frozen(c, t) && !c.held.image.empty()) {
      f.image = c.held.image.clone();  // the frozen camera's frame again, under a new stamp
      f.depth = c.held.depth.clone();
    } else {
      f = c.plugin->capture(vision::CameraPose::fromRobot(p.x, p.y, p.yaw, mount), world_->movingObstaclePositions(),
                            c.index);
      c.held = CameraFrame();
      if (frozen(c, t)) c.held = CameraFrame{f.image.clone(), f.depth.clone()};
    }
    if (covered(t)) {
      f.image.setTo(0);  // the lens covered: nothing but black
      f.depth.setTo(0);
    }
    if (log_.is_open()) {
      // The frame's bytes hashed (FNV-1a), so that two runs compare frame for frame.
      uint64_t h = 1469598103934665603ull;
      for (int r = 0; r < f.image.rows; ++r)
        for (int k = 0; k < f.image.cols; ++k) h = (h ^ f.image.at<uint8_t>(r, k)) * 1099511628211ull;
      log_ << "frame," << t << ',' << c.mount.name << ',' << h << '\n';
    }
    std_msgs::Header h;
    h.stamp = ros::Time(t);
    h.frame_id = prefix_ + c.mount.frame;
    sensor_msgs::CameraInfo info;
    const vision::Intrinsics& k = c.plugin->intrinsics();
    info.header = h;
    info.width = static_cast<uint32_t>(k.width);
    info.height = static_cast<uint32_t>(k.height);
    info.distortion_model = "plumb_bob";
    info.D.assign(5, 0.0);
    info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
    info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
    c.pub.publish(*cv_bridge::CvImage(h, sensor_msgs::image_encodings::MONO8, f.image).toImageMsg(), info);
    if (c.depth_pub.getNumSubscribers() > 0)
      c.depth_pub.publish(cv_bridge::CvImage(h, sensor_msgs::image_encodings::TYPE_32FC1, f.depth).toImageMsg());
  }

  // A setpoint from the host, over the command link (lossy while a world's fault says so).
  void onSetpoint(const aura_msgs::DrvSetpoint::ConstPtr& m) {
    const double t = world_->time();
    const ltm::SensorFault* f = link_->active(t);
    if (f && f != link_fault_)
      ROS_WARN("drv_sim: %s: from t=%.2f s the command link loses %.0f%% of the setpoints and delivers the rest %.2f s late",
               f->entry.c_str(), t, 100.0 * f->drop, f->delay);
    link_fault_ = f;
    switch (link_->send(t, m)) {
      case CommandLink<aura_msgs::DrvSetpoint::ConstPtr>::Fate::kNow: takeSetpoint(m); break;
      case CommandLink<aura_msgs::DrvSetpoint::ConstPtr>::Fate::kLater: break;
      case CommandLink<aura_msgs::DrvSetpoint::ConstPtr>::Fate::kLost:
        if (link_->lost() % 100 == 1)
          ROS_WARN("drv_sim: the command link has lost %u of %u setpoints (t=%.2f s)", link_->lost(), link_->sent(), t);
        break;
    }
  }

  // A setpoint the drive takes: it refreshes the watchdog, and the controllers go for it.
  void takeSetpoint(const aura_msgs::DrvSetpoint::ConstPtr& m) {
    last_setpoint_ = world_->time();
    have_setpoint_ = true;
    if (watchdog_stopped_ && watchdog_stops_ % kWatchdogLogEvery == 1)
      ROS_INFO("drv_sim: setpoints again at t=%.3f; the drive takes them", last_setpoint_);
    watchdog_stopped_ = false;
    if (!std::isfinite(m->drive_velocity) || !std::isfinite(m->steer_rate)) {
      ROS_WARN_THROTTLE(5.0, "drv_sim: a setpoint with a non-finite velocity is refused; the drive stops");
      drive_.command(0.0, 0.0);
      return;
    }
    if (m->emergency_stop) {
      drive_.kill();
      emergency_ = true;
    } else {
      emergency_ = false;
      drive_.command(m->drive_velocity, m->steer_rate);
    }
  }

  void onLockstep(const std::string& topic, const ros::MessageEvent<topic_tools::ShapeShifter const>& ev) {
    ros::Time stamp;
    if (stampOf(*ev.getConstMessage(), &stamp)) {
      lockstep_stamps_[topic] = std::max(lockstep_stamps_[topic], stamp);
      lockstep_heard_.insert(topic);
    }
  }

  void onHold(const std_msgs::Header::ConstPtr& h) {
    if (h->frame_id.empty()) {
      ROS_WARN_THROTTLE(5.0, "drv_sim: a lockstep hold without a client name (frame_id) is ignored");
      return;
    }
    holds_[h->frame_id] = h->stamp;
    hold_heard_[h->frame_id] = ros::WallTime::now();
  }

  bool onSetXY(aura_msgs::DrvPrimitive::Request& req, aura_msgs::DrvPrimitive::Response& res) {
    if (req.command.command == aura_msgs::DrvCommand::INITXY) {
      encoders_.set(0, 0, 0);
    } else if (req.command.command == aura_msgs::DrvCommand::SETXY) {
      encoders_.set(req.command.x, req.command.y, req.command.heading);
    } else {
      res.accepted = false;
      res.reason = "drv/setxy takes SETXY or INITXY";
      return true;
    }
    res.accepted = true;
    return true;
  }

  // The drive stops itself when its host has gone quiet (it decelerates at its limits).
  void watchdog(double t) {
    if (!have_setpoint_ || watchdog_stopped_ || t - last_setpoint_ <= setpoint_timeout_ + 1e-9) return;
    // The first stop is told, then one in kWatchdogLogEvery (a lossy link stops it often).
    if (++watchdog_stops_ % kWatchdogLogEvery == 1)
      ROS_WARN("drv_sim: no setpoint on drv/cmd for %.2f s (t=%.3f): the drive stops until setpoints come again "
               "(%u such stops so far)", setpoint_timeout_, t, watchdog_stops_);
    drive_.command(0.0, 0.0);
    watchdog_stopped_ = true;
  }

  // Every consumer has answered for t; `holds_` alone keep the simulation there.
  void reportWaiting(const ros::Time& t) {
    std::string who;
    for (const auto& kv : holds_)
      if (kv.second.toSec() < t.toSec() + dt_ - 1e-7) who += (who.empty() ? "" : " ") + kv.first;
    if (t == waiting_at_ && who == waiting_for_) return;
    waiting_at_ = t;
    waiting_for_ = who;
    std_msgs::Header h;
    h.stamp = t;
    h.frame_id = who;
    waiting_pub_.publish(h);
  }

  // A lockstep client allows less than the next physics step.
  bool held(double t) const {
    for (const auto& kv : holds_)
      if (kv.second.toSec() < t + dt_ - 1e-7) return true;
    return false;
  }

  // Lockstep: hold simulated time until every consumer has answered for time t (at lockstep
  // ticks) and every client allows the next step. A consumer silent for lockstep_timeout of wall
  // time is gone on without, and so is a client that has sent nothing for that long (a dead
  // one); a client that keeps repeating its hold is alive and is waited for (a script holding
  // the simulation while a node it killed comes back).
  void waitForConsumers(const ros::Time& t, bool consumers) {
    publishClock();
    // At t = 0 the consumers may still be starting: give them longer.
    const double timeout = t.isZero() ? lockstep_startup_timeout_ : lockstep_timeout_;
    ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(timeout);
    ros::WallTime republish = ros::WallTime::now() + ros::WallDuration(0.2);
    while (ros::ok()) {
      // Waits for the next callback (up to 0.5 ms) rather than polling: the consumers it waits
      // for share the machine's cores, and a spinning wait takes their time.
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.0005));
      bool all = true;
      if (consumers)
        for (const auto& kv : lockstep_stamps_) all = all && lockstep_heard_.count(kv.first) && kv.second >= t;
      if (all && held(t.toSec())) reportWaiting(t);
      all = all && !held(t.toSec());
      if (all) return;
      // The first state may have gone out before the consumers subscribed: repeat it. Later,
      // repeat the clock while waiting: a waiting consumer or client that missed this instant's
      // /clock would otherwise wait for it until the timeout (5 s runs of silence were seen at
      // the same simulated instants run after run).
      if (ros::WallTime::now() > republish) {
        if (t.isZero()) publishState();
        else publishClock();
        republish = ros::WallTime::now() + ros::WallDuration(0.2);
      }
      const ros::WallTime now = ros::WallTime::now();
      if (now > give_up) {
        if (consumers) {
          bool silent = false;
          for (auto& kv : lockstep_stamps_) {
            silent = silent || !lockstep_heard_.count(kv.first) || kv.second < t;
            kv.second = std::max(kv.second, t);
            lockstep_heard_.insert(kv.first);
          }
          if (silent)
            ROS_WARN_THROTTLE(5.0, "drv_sim: lockstep consumers silent for %.1f s at t=%.3f; going on without them",
                              timeout, t.toSec());
        }
        for (auto it = holds_.begin(); it != holds_.end();) {
          if (it->second.toSec() < t.toSec() + dt_ - 1e-7 && (now - hold_heard_[it->first]).toSec() > timeout) {
            ROS_WARN("drv_sim: lockstep client %s held t=%.3f and has said nothing for %.1f s; it no longer holds the simulation",
                     it->first.c_str(), t.toSec(), timeout);
            it = holds_.erase(it);
          } else {
            ++it;
          }
        }
        give_up = now + ros::WallDuration(timeout);
      }
    }
  }

  void stepPhysics() {
    drive_.step(dt_);
    const Pose2D p = world_->robotPose();
    const std::string& terrain = world_file_.map.terrainAt(Eigen::Vector2d(p.x, p.y));
    const auto stats = ltm::table3Stats(terrain);
    const BodyTwist b = error_.apply(drive_.v(), drive_.w(), dt_, stats ? &*stats : nullptr, terrain);
    world_->setBodyVelocity(b.forward, b.lateral, b.yaw_rate, emergency_);
    world_->step(dt_);
    encoders_.step(drive_.v(), drive_.w(), dt_);
    wheel_angle_ += drive_.v() * dt_ / std::max(1e-6, robot_.wheel_radius);
    for (const ContactEvent& c : world_->newContacts()) {
      aura_msgs::Collision m;
      m.header.stamp = ros::Time(world_->time());
      m.header.frame_id = "map";
      m.other = c.other;
      m.other_kind = c.kind;
      m.position.x = c.point.x();
      m.position.y = c.point.y();
      m.normal.x = c.normal.x();
      m.normal.y = c.normal.y();
      m.depth = c.depth;
      m.speed = c.speed;
      collision_pub_.publish(m);
      ROS_WARN("drv_sim: collision with %s '%s' at (%.2f, %.2f) at %.2f m/s", c.kind.c_str(), c.other.c_str(),
               c.point.x(), c.point.y(), c.speed);
    }
  }

  // Fires one bank; returns how long until the next bank may fire (its longest ping).
  double fireBank(size_t bank, double t) {
    if (bank == 0) {
      scan_start_ = t;
      scan_pose_ = encoders_.report();
    }
    const Pose2D p = world_->robotPose();
    double period = 0.0;
    auto it = banks_.begin();
    std::advance(it, bank);
    for (size_t idx : it->second) {
      Sensor& s = sensors_[idx];
      const double c = std::cos(p.yaw), sn = std::sin(p.yaw);
      const Eigen::Vector3d origin(p.x + c * s.mount.position.x() - sn * s.mount.position.y(),
                                   p.y + sn * s.mount.position.x() + c * s.mount.position.y(), s.mount.position.z());
      s.last = s.plugin->measure(*world_, origin, p.yaw + s.mount.yaw);
      applySonarFaults(idx, it->first, t, &s.last);
      period = std::max(period, s.plugin->pingDuration());
      sensor_msgs::Range r;
      r.header.stamp = ros::Time(t);
      r.header.frame_id = prefix_ + s.mount.link;
      r.radiation_type = sensor_msgs::Range::ULTRASOUND;
      r.field_of_view = static_cast<float>(s.plugin->fieldOfView());
      r.min_range = static_cast<float>(s.plugin->minRange());
      r.max_range = static_cast<float>(s.plugin->maxRange());
      r.range = static_cast<float>(s.last.range);
      s.range_pub.publish(r);
      if (log_.is_open()) log_ << "sonar," << t << ',' << idx << ',' << s.last.range << '\n';
      scan_offsets_[idx] = static_cast<float>(t - scan_start_);
    }
    if (bank + 1 == banks_.size()) publishScan(t + period);
    return period;
  }

  // next_start: when the next ring starts (this ring's last bank's ping done).
  void publishScan(double next_start) {
    aura_msgs::SonarScan m;
    m.header.stamp = ros::Time(scan_start_);
    m.scan_period = static_cast<float>(next_start - scan_start_);
    m.header.frame_id = prefix_ + "base_link";
    for (size_t i = 0; i < sensors_.size(); ++i) {
      m.ranges.push_back(static_cast<float>(sensors_[i].last.range));
      m.angles.push_back(static_cast<float>(sensors_[i].mount.yaw));
      m.time_offsets.push_back(scan_offsets_.count(i) ? scan_offsets_[i] : 0.0f);
    }
    if (!sensors_.empty()) {
      const SonarPlugin& p = *sensors_.front().plugin;
      m.min_range = static_cast<float>(p.minRange());
      m.max_range = static_cast<float>(p.maxRange());
      m.resolution = static_cast<float>(0.1 * ltm::kMetresPerFoot);
      m.field_of_view = static_cast<float>(p.fieldOfView());
    }
    m.pose.header.stamp = m.header.stamp;
    m.pose.header.frame_id = prefix_ + "odom";
    m.pose.pose.position.x = scan_pose_.x;
    m.pose.pose.position.y = scan_pose_.y;
    m.pose.pose.orientation = yawQuaternion(scan_pose_.heading);
    scan_pub_.publish(m);
  }

  // Paths grow by a pose every 5 cm or 3 degrees, keep the last 5,000 to 10,000 and go out at
  // most twice a second (simulated): they are latched, so every publication is serialized even
  // with nobody listening, and a long run's path at the odometry rate once slowed the simulator
  // to a crawl. The moving obstacles at 5 Hz (simulated).
  void publishViz() {
    const ros::Time stamp(world_->time());
    const Pose2D p = world_->robotPose();
    const EncoderReport e = encoders_.report();
    auto grow = [&](nav_msgs::Path* path, double x, double y, double yaw, const ros::Publisher& pub) {
      if (!path->poses.empty()) {
        const auto& last = path->poses.back().pose;
        const double last_yaw = 2 * std::atan2(last.orientation.z, last.orientation.w);
        if (std::hypot(x - last.position.x, y - last.position.y) < 0.05 &&
            std::fabs(std::remainder(yaw - last_yaw, 2 * M_PI)) < 0.05)
          return;
      }
      if (path->poses.size() >= 10000) path->poses.erase(path->poses.begin(), path->poses.begin() + 5000);
      geometry_msgs::PoseStamped ps;
      ps.header.stamp = stamp;
      ps.header.frame_id = path->header.frame_id;
      ps.pose.position.x = x;
      ps.pose.position.y = y;
      ps.pose.orientation = yawQuaternion(yaw);
      path->poses.push_back(ps);
      if (!path->header.stamp.isZero() && stamp - path->header.stamp < ros::Duration(0.5) && path->poses.size() > 1) return;
      path->header.stamp = stamp;
      pub.publish(*path);
    };
    grow(&true_path_, p.x, p.y, p.yaw, true_path_pub_);
    grow(&odom_path_, e.x, e.y, e.heading, odom_path_pub_);
    if (!world_file_.moving_obstacles.empty())
      moving_pub_.publish(movingMarkers(world_file_, world_->movingObstaclePositions(), "map"));
  }

  void publishClock() {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(world_->time());
    clock_pub_.publish(c);
  }

  void publishState() {
    const ros::Time stamp(world_->time());
    const Pose2D p = world_->robotPose();
    const Eigen::Vector3d v = world_->robotVelocity();
    nav_msgs::Odometry truth;
    truth.header.stamp = stamp;
    truth.header.frame_id = "map";
    truth.child_frame_id = prefix_ + "base_footprint";
    truth.pose.pose.position.x = p.x;
    truth.pose.pose.position.y = p.y;
    truth.pose.pose.orientation = yawQuaternion(p.yaw);
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    truth.twist.twist.linear.x = c * v.x() + s * v.y();
    truth.twist.twist.linear.y = -s * v.x() + c * v.y();
    truth.twist.twist.angular.z = v.z();
    truth_pub_.publish(truth);

    const EncoderReport e = encoders_.report();
    if (log_.is_open() && (stamp > last_logged_ || !logged_any_)) {
      log_ << "pose," << world_->time() << ',' << p.x << ',' << p.y << ',' << p.yaw << ',' << e.x << ',' << e.y << ','
           << e.heading << '\n';
      last_logged_ = stamp;
      logged_any_ = true;
    }
    nav_msgs::Odometry odom;
    odom.header.stamp = stamp;
    odom.header.frame_id = prefix_ + "odom";
    // The URDF's root is base_footprint (base_link, the turret, sits on it): odometry moves it.
    odom.child_frame_id = prefix_ + "base_footprint";
    odom.pose.pose.position.x = e.x;
    odom.pose.pose.position.y = e.y;
    odom.pose.pose.orientation = yawQuaternion(e.heading);
    odom.twist.twist.linear.x = drive_.v();
    odom.twist.twist.angular.z = drive_.w();
    odom_pub_.publish(odom);

    geometry_msgs::TransformStamped tf;
    tf.header = odom.header;
    tf.child_frame_id = odom.child_frame_id;
    tf.transform.translation.x = e.x;
    tf.transform.translation.y = e.y;
    tf.transform.rotation = odom.pose.pose.orientation;
    tf_.sendTransform(tf);
    if (localize_) {
      // map -> odom = truth * (odom -> base)^-1, stamped like the odometry it corrects.
      const double yaw = std::remainder(p.yaw - e.heading, 2.0 * M_PI);
      const double cy = std::cos(yaw), sy = std::sin(yaw);
      geometry_msgs::TransformStamped mo;
      mo.header.stamp = stamp;
      mo.header.frame_id = "map";
      mo.child_frame_id = prefix_ + "odom";
      mo.transform.translation.x = p.x - (cy * e.x - sy * e.y);
      mo.transform.translation.y = p.y - (sy * e.x + cy * e.y);
      mo.transform.rotation = yawQuaternion(yaw);
      tf_.sendTransform(mo);
    }

    aura_msgs::ShaftEncoders enc;
    enc.header = odom.header;
    enc.x_tenths_ft = e.x_tenths_ft;
    enc.y_tenths_ft = e.y_tenths_ft;
    enc.heading_tenths_deg = e.heading_tenths_deg;
    enc.x = e.x;
    enc.y = e.y;
    enc.heading = e.heading;
    enc.drive_position = encoders_.drivePosition();
    enc.steer_position = encoders_.steerPosition();
    enc_pub_.publish(enc);

    sensor_msgs::JointState js;
    js.header.stamp = stamp;
    for (const std::string& w : robot_.wheel_joints) {
      js.name.push_back(w);
      js.position.push_back(wheel_angle_);
    }
    if (!robot_.lower_body_joint.empty()) {
      // The lower body does not turn with the steering (L3993): it keeps its start heading.
      js.name.push_back(robot_.lower_body_joint);
      js.position.push_back(-encoders_.steerPosition());
    }
    joint_pub_.publish(js);
  }

  ros::NodeHandle nh_;
  pluginlib::ClassLoader<SonarPlugin> loader_;  // outlives the plugin instances below
  pluginlib::ClassLoader<CameraPlugin> camera_loader_;
  image_transport::ImageTransport it_;
  std::vector<Camera> cameras_;
  ros::Publisher initial_pose_pub_;
  ltm::WorldFile world_file_;
  RobotModel robot_;
  std::unique_ptr<DrvWorld> world_;
  std::vector<Sensor> sensors_;
  std::map<int, std::vector<size_t>> banks_;
  std::map<size_t, float> scan_offsets_;
  SynchroDrive drive_;
  OdometryErrorModel error_;
  EncoderIntegrator encoders_;
  EncoderReport scan_pose_;
  double scan_start_ = 0.0, wheel_angle_ = 0.0;
  bool emergency_ = false;
  std::unique_ptr<CommandLink<aura_msgs::DrvSetpoint::ConstPtr>> link_;
  const ltm::SensorFault* link_fault_ = nullptr;  // the link's fault at the last setpoint
  double setpoint_timeout_ = 0.25, last_setpoint_ = 0.0;
  bool have_setpoint_ = false, watchdog_stopped_ = false;
  unsigned watchdog_stops_ = 0;
  static constexpr unsigned kWatchdogLogEvery = 20;
  std::ofstream log_;
  ros::Publisher world_pub_, moving_pub_, true_path_pub_, odom_path_pub_;
  nav_msgs::Path true_path_, odom_path_;
  ros::Time last_logged_;
  bool logged_any_ = false;
  double dt_ = 0.002, rtf_ = 1.0, clock_period_ = 0.01, odom_period_ = 0.02;
  bool lockstep_ = false;
  double lockstep_period_ = 0.02, lockstep_timeout_ = 5.0, lockstep_startup_timeout_ = 60.0, max_sim_time_ = 0.0;
  std::map<std::string, ros::Time> lockstep_stamps_;
  std::set<std::string> lockstep_heard_;
  std::map<std::string, ros::Time> holds_;  // lockstep clients: name -> time they allow up to
  std::map<std::string, ros::WallTime> hold_heard_;  // lockstep clients: name -> when they last spoke
  ros::Subscriber hold_sub_;
  ros::Publisher waiting_pub_;
  ros::Time waiting_at_;
  std::string waiting_for_;
  std::vector<ros::Subscriber> lockstep_subs_;
  std::string prefix_;
  ros::Publisher clock_pub_, truth_pub_, collision_pub_, odom_pub_, enc_pub_, scan_pub_, joint_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer setxy_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::string localization_ = "odometry";
  bool localize_ = false;
};

}  // namespace drv
}  // namespace aura

int main(int argc, char** argv) {
  ros::init(argc, argv, "drv_sim");
  ros::NodeHandle nh, pnh("~");
  try {
    aura::drv::DrvSim sim(nh, pnh);
    sim.run();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
