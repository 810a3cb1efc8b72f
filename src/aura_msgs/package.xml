<?xml version="1.0"?>
<package format="2">
  <name>aura_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services and actions for every arrow of AuRA's block diagram (Arkin 1987, Fig. 2).</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <test_depend>rosunit</test_depend>
</package>
