<?xml version="1.0"?>
<package format="2">
  <name>aura_cartographer</name>
  <version>0.1.0</version>
  <description>
    AuRA's cartographic subsystem (Arkin 1987, Ch. IV): long-term memory (map files, the meadow map
    builder, the cartographer node), short-term
    memory and the meadow instantiator.
  </description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
  <depend>std_msgs</depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>interactive_markers</exec_depend>
  <depend>boost</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libpolyclipping-dev</depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
</package>
