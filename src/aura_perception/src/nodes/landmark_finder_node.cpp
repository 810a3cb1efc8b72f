// landmark_finder: the find-landmark SIs, the Expecter and the Fast Line Finder (Ch. VII §5,
// App. C); see landmark_finder_ros.h.
#include "aura_perception/landmark_finder_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "landmark_finder");
  ros::NodeHandle nh, pnh("~");
  try {
    aura::vision::LandmarkFinder finder(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
