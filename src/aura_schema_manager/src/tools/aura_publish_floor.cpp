// aura_publish_floor: the floor under the motor schema manager's CPU figure (bench/schema_cycle.sh
// part 4). A roscpp node that does nothing but what any 100 Hz motor source must: wake at
// ~control_rate (ros::Rate), spin its callback queue once, and publish one MotorCommand (to the
// bench's subscriber). Its share of a core is what roscpp and the kernel cost on this machine
// before a single schema is evaluated.
#include <aura_msgs/MotorCommand.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "aura_publish_floor");
  ros::NodeHandle nh, pnh("~");
  double rate = 100.0;
  pnh.param("control_rate", rate, rate);
  ros::Publisher pub = nh.advertise<aura_msgs::MotorCommand>("motor_command", 10);
  ros::Rate period(rate);
  while (ros::ok()) {
    ros::spinOnce();
    aura_msgs::MotorCommand cmd;
    cmd.header.stamp = ros::Time::now();
    cmd.header.frame_id = "base_footprint";
    pub.publish(cmd);
    period.sleep();
  }
  return 0;
}
