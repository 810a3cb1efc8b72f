// The landmark finder on ROS: the vision process that hosts the find-landmark SIs the pilot
// instantiates for each leg (L3299-3307) and the Expecter they ask for windows (L3315: one
// Expecter outside the motor schema manager, as in AuRA's first pass), and runs the Fast Line
// Finder in those windows. Per camera frame it posts every identification, time-stamped with
// the frame, to the identified-landmark buffer (L3335).
//   subscribes camera/image_raw + camera_info  sensor_msgs/Image, CameraInfo (image_transport)
//              aura/sum                        aura_msgs/SpatialUncertaintyMap (at each frame's instant)
//              aura/landmarks/find             aura_msgs/FindLandmarks (the pilot's SIs for the leg)
//              aura/meadow_map                 aura_msgs/MeadowMap (the landmarks of LTM)
//              tf base_footprint -> camera_link (the camera's mount)
//   publishes  aura/landmarks/identified       aura_msgs/LandmarkIdentifications (one per frame)
//              aura/landmarks/find_ack         std_msgs/Header (each FindLandmarks as it arrives)
//              aura/vision/debug_image         sensor_msgs/Image (bgr8: windows and lines found)
// With ~lockstep a frame waits for the map of its own instant, so a run repeats exactly.
#pragma once

#include "aura_perception/landmark_finder.h"
#include "aura_perception/lockstep_hold.h"

#include <aura_cartographer/map_file.h>
#include <aura_msgs/FindLandmarks.h>
#include <aura_msgs/MeadowMap.h>
#include <aura_msgs/SpatialUncertaintyMap.h>
#include <image_transport/image_transport.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace aura {
namespace vision {

// Parameters, read once (config/landmark_finder.yaml).
struct LandmarkFinderConfig {
  FinderParams finder;
  double default_threshold = 0.7;  // certainty an identification needs when the SI gives none (Fig. 51's 70%)
  bool seek_all = false;           // without the pilot's SIs, look for every recognizable landmark of LTM
  bool refuse_repeated = true;     // a frame that repeats the one before bit for bit identifies nothing (beyond the text)
  bool lockstep = false;
  double input_timeout = 2.0;      // s (wall) a lockstep frame waits for the map of its instant
  std::string robot_frame = "base_footprint", camera_link = "camera_link";

  void loadRosParam(const ros::NodeHandle& pnh);
};

class LandmarkFinder {
 public:
  LandmarkFinder(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  void onMap(const aura_msgs::MeadowMap::ConstPtr& m);
  void onSum(const aura_msgs::SpatialUncertaintyMap::ConstPtr& m);
  void onFind(const ros::MessageEvent<aura_msgs::FindLandmarks const>& ev);
  void onFrame(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info);

  bool mount(CameraMount* m);
  aura_msgs::SpatialUncertaintyMap::ConstPtr sumAt(const ros::Time& t);
  void instantiate(const aura_msgs::FindLandmarks& f);
  // Whether LTM's obstacles hide `to` from `from`; obstacles narrower than `min_width` (m) across
  // are seen past.
  bool occluded(const Vec2& from, const Vec2& to, double min_width = 0.0) const;
  static bool shareLine(const Sighting& a, const Sighting& b);
  void publishDebug(const sensor_msgs::Image& header_from, const cv::Mat& gray, const std::vector<Sighting>& seen);

  LandmarkFinderConfig cfg_;
  ros::NodeHandle nh_;
  image_transport::ImageTransport it_;
  image_transport::CameraSubscriber camera_sub_;
  image_transport::Publisher debug_pub_;
  ros::Subscriber map_sub_, sum_sub_, find_sub_;
  ros::Publisher id_pub_, ack_pub_;
  ros::CallbackQueue sum_queue_;  // the map, taken in while a lockstep frame waits for it
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;

  std::shared_ptr<ltm::MapFile> map_;
  std::vector<aura_msgs::SpatialUncertaintyMap::ConstPtr> sums_;  // the last few, oldest first
  aura_msgs::FindLandmarks::ConstPtr find_, pending_find_;
  std::vector<FindLandmarkSI> sis_;
  std::set<std::string> suspect_;  // the landmarks the last frame's map listed as suspect
  std::optional<CameraMount> mount_;
  FastLineFinder flf_;
  bool wait_sum_ = true;
  ros::Time gave_up_on_;  // the frame whose map never came; a newer map resumes the waiting
  // The frame before, to refuse a frame that repeats it bit for bit: a camera that no longer
  // refreshes (its pixel noise alone makes every real frame differ), whose stale lines would
  // pull the pose back to where the robot was.
  cv::Mat previous_;
  unsigned frozen_frames_ = 0;
  perception::LockstepHold hold_;  // the simulation waits for each frame to be processed
};

}  // namespace vision
}  // namespace aura
