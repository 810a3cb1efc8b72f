<?xml version="1.0"?>
<package format="2">
  <name>aura_perception</name>
  <version>0.1.0</version>
  <description>AuRA's perception (Arkin 1987, Ch. VI): the panic processes (panic-stop, blockage, panic-avoid) straight from the sonar ring to the vehicle interface; the sonar processor (perceived obstacles with certainty, door finding); vision (the Fast Line Finder, the Expecter, the find-landmark SIs) and the spatial uncertainty management of Ch. VII (the landmark finder and uncertainty manager nodes).</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>aura_cartographer</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <test_depend>rostest</test_depend>
</package>
