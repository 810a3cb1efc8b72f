// uncertainty_manager: AuRA's spatial uncertainty management (Ch. VII); see uncertainty_manager_ros.h.
#include "aura_perception/uncertainty_manager_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "uncertainty_manager");
  ros::NodeHandle nh, pnh("~");
  try {
    aura::uncertainty::UncertaintyManager manager(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
