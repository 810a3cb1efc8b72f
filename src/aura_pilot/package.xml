<?xml version="1.0"?>
<package format="2">
  <name>aura_pilot</name>
  <version>0.1.0</version>
  <description>AuRA's pilot (Arkin 1987, Ch. IV sec. 6): a rule base over each leg's facts chooses the motor and perceptual schema instantiations, hands them to the motor schema manager and watches the leg: goal reached, blocked, stopped, deadline missed.</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>aura_drv_sim</test_depend>
  <test_depend>aura_cartographer</test_depend>
  <test_depend>aura_navigator</test_depend>
  <test_depend>aura_schema_manager</test_depend>
</package>
