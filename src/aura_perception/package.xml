<?xml version="1.0"?>
<package format="2">
  <name>aura_perception</name>
  <version>0.1.0</version>
  <description>AuRA's perception: sonar processing, panic shunts, vision (Arkin 1987, Ch. VI). Code arrives with its issue.</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
</package>
