<?xml version="1.0"?>
<package format="2">
  <name>aura_schema_manager</name>
  <version>0.1.0</version>
  <description>AuRA's motor schema manager with move-robot (Arkin 1987, Ch. V): the motor schemas' field equations, move-robot's combination rules, and the field plotter.</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_cartographer</depend>
  <depend>aura_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rostest</test_depend>
  <test_depend>aura_perception</test_depend>
  <test_depend>aura_drv_sim</test_depend>
  <depend>yaml-cpp</depend>
</package>
