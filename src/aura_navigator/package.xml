<?xml version="1.0"?>
<package format="2">
  <name>aura_navigator</name>
  <version>0.1.0</version>
  <description>AuRA's navigator and mission planner (Arkin 1987, Ch. IV sec. 4-5, 7.1): A*-1 and A*-3 over the meadow map, the 1987 path improvement, multi-terrain relaxation, a funnel option and the exact optimum for comparison.</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
  <depend>aura_cartographer</depend>
  <depend>roscpp</depend>
  <depend>ompl</depend>
  <depend>actionlib</depend>
  <depend>geometry_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rostest</test_depend>
</package>
