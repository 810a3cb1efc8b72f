// The uncertainty manager on ROS (Ch. VII; digest ch3 §4.2-4.5, §4.9): the spatial uncertainty
// map grown from the encoder reports with the Table 3 statistics of the terrain under it, and
// reduced by the landmark identifications of the find-landmark SIs; the most likely pose inside
// it from a filter fed with the same data (beyond the text); map -> odom from that pose (REP 105)
// so that every other node keeps asking tf where the robot is.
//   subscribes odom                       nav_msgs/Odometry (the encoders' pose)
//              aura/landmarks/identified  aura_msgs/LandmarkIdentifications (one per camera frame)
//              aura/meadow_map            aura_msgs/MeadowMap (terrain and landmarks of LTM)
//              initialpose                geometry_msgs/PoseWithCovarianceStamped (the start, or rviz's 2D Pose Estimate)
//   publishes  aura/sum                   aura_msgs/SpatialUncertaintyMap (every odometry tick)
//              aura/sum/markers           visualization_msgs/MarkerArray (polygon, wedge, most likely pose)
//              tf map -> odom
// With ~lockstep, the tick at t waits for the identifications of every camera frame up to
// t - ~vision_latency, so a run repeats exactly however loaded the machine is.
// Respawned in the same launch (~launch_id), it takes up the state it kept on the parameter
// server every ~memory_period (the map, the filter, the last encoder report, the counters) and
// ignores a start pose older than that state; the identifications of the frames since are lost.
#pragma once

#include "aura_perception/lockstep_hold.h"
#include "aura_perception/pose_filter.h"
#include "aura_perception/spatial_uncertainty_map.h"

#include <aura_cartographer/map_file.h>
#include <aura_cartographer/param_memory.h>
#include <aura_msgs/LandmarkIdentifications.h>
#include <aura_msgs/MeadowMap.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <deque>
#include <map>
#include <memory>
#include <string>

namespace aura {
namespace uncertainty {

// Parameters, read once (config/uncertainty_manager.yaml holds them in the text's units).
struct UncertaintyManagerConfig {
  double k_sigma = 3.0;                 // L3084: 95-99%, 2 or 3 sigma (digest G2: 3)
  double initial_uncertainty = 0.3048;  // m: the start known to +-1 ft (L3886)
  double initial_heading = 0.0349066;   // rad: +-2 deg (the text gives none for the start heading)
  double lost_area = 37.16;             // m^2: 400 ft^2 (digest G12)
  int lost_missed = 3;                  // frames in a row with predicted landmarks unseen (G12)
  double vision_latency = 0.2;          // s: a frame's identifications take effect this long after it
  std::string mode = "filter";          // filter: the filter's pose inside the map (default); sum: the map's own centre (1987)
  double camera_period = 0.5;           // s between camera frames (lockstep: the frames owed)
  double input_timeout = 2.0;           // s (wall) a lockstep tick waits for a frame's identifications
  int suspect_after = 3;                // rejections in a row that make a landmark suspect (misidentified, L3337)
  double sum_margin = 0.0762;           // m (0.25 ft) added to a distance's tolerance when the map is sliced
  double sum_angle_margin = 0.00873;    // rad (0.5 deg) added to an angle's
  double memory_period = 1.0;           // s (simulated) between copies of the state kept for a respawn; 0: none
  std::string map_frame = "map", odom_frame = "odom", robot_frame = "base_footprint";
  bool lockstep = false;

  void loadRosParam(const ros::NodeHandle& pnh);
};

class UncertaintyManager {
 public:
  UncertaintyManager(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  // One encoder report: its pose (x, y, yaw) between the 0.1 ft / 0.1 deg quanta of the report
  // (rx, ry, ryaw, L2894), from the wheels' speeds v and w integrated and kept inside the
  // quantum, so that a slow robot's map and pose move smoothly rather than in 3 cm jumps.
  struct OdomPose {
    double t = 0, x = 0, y = 0, yaw = 0;
    double rx = 0, ry = 0, ryaw = 0;
    double v = 0, w = 0;  // m/s, rad/s: moving or at rest, whatever the quanta say
  };
  OdomPose dequantize(const OdomPose& prev, OdomPose now) const;

  void onMap(const aura_msgs::MeadowMap::ConstPtr& m);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m);
  void onOdom(const nav_msgs::Odometry::ConstPtr& m);
  void onIdentified(const aura_msgs::LandmarkIdentifications::ConstPtr& m);

  void initialize(double x, double y, double yaw, double sigma_xy, double sigma_yaw);
  void grow(const OdomPose& prev, const OdomPose& now);
  void awaitFrames(double t);
  void applyDue(double t);
  void apply(const aura_msgs::LandmarkIdentifications& frame, const OdomPose& now);
  bool applyOne(const aura_msgs::LandmarkIdentification& id, const ltm::Landmark& lm, const Vec2& offset,
                double turned);
  // The identification's update of `f`; false when its gate refuses it. `surprise` (if given)
  // gets the largest normalized innovation of its parts.
  bool weigh(PoseFilter& f, const aura_msgs::LandmarkIdentification& id, const ltm::Landmark& lm, const Vec2& offset,
             double turned, double* surprise = nullptr) const;
  void updateLost(const aura_msgs::LandmarkIdentifications& frame, int accepted);
  void publish(const OdomPose& now);
  // The respawn memory: keep() the state now and then, restore() it in a respawned node.
  void keep(const OdomPose& now, const PoseRegion& flushed);
  bool restore();
  void publishMarkers(const ros::Time& stamp, const PoseRegion& r, double bx, double by, double byaw);
  const ltm::TerrainErrorStats& statsAt(const Vec2& p) const;
  PoseRegion current() const;
  // The belief in the map `r`: the filter's pose kept inside it, or its centre.
  void belief(const PoseRegion& r, double* x, double* y, double* yaw) const;

  UncertaintyManagerConfig cfg_;
  ros::Subscriber map_sub_, pose_sub_, odom_sub_, id_sub_;
  ros::Publisher sum_pub_, marker_pub_;
  tf2_ros::TransformBroadcaster tf_;
  ros::CallbackQueue id_queue_;  // identifications, taken in while a lockstep tick waits for them
  perception::LockstepHold hold_;  // holds t = 0 until the start pose, LTM and the encoders are in

  std::shared_ptr<ltm::MapFile> map_;
  std::map<std::string, ltm::TerrainErrorStats> stats_;
  ltm::TerrainErrorStats default_stats_{};
  std::unique_ptr<SpatialUncertaintyMap> sum_;
  PoseFilter filter_;
  bool initialized_ = false, have_odom_ = false, moving_ = false, camera_period_known_ = false;
  std::string terrain_;
  OdomPose last_;
  std::deque<OdomPose> history_;  // odometry of the last seconds, for frames applied late
  std::map<double, aura_msgs::LandmarkIdentifications::ConstPtr> pending_;
  double frames_done_until_ = -1.0;  // every frame up to here has been taken in
  bool wait_frames_ = true;
  double gave_up_on_ = -1.0;  // the frame whose identifications never came; a later one resumes the waiting
  // Counters and lost state (L3257).
  unsigned fixes_ = 0, rejections_ = 0, lost_events_ = 0;
  int missed_run_ = 0;
  bool lost_ = false;
  std::map<std::string, int> rejected_run_;
  double last_markers_ = -1.0;
  ParamMemory memory_;
  double kept_at_ = -1e9;      // when the state was last kept
  double known_since_ = -1.0;  // the instant of the state taken up: an older start pose is not taken
  bool resumed_ = false;       // taken up; the first encoder report since not yet in
};

}  // namespace uncertainty
}  // namespace aura
