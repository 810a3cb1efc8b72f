<?xml version="1.0"?>
<package format="2">
  <name>aura_pilot</name>
  <version>0.1.0</version>
  <description>AuRA's pilot (Arkin 1987, Ch. IV sec. 7.2-7.3): turns each leg into motor and perceptual schema instantiations and replans locally. Code arrives with its issue.</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
</package>
