<?xml version="1.0"?>
<package format="2">
  <name>aura_drv_sim</name>
  <version>0.1.0</version>
  <description>The simulated Denning DRV (HARV) and its vehicle interface (Arkin 1987, App. B): ODE physics over a URDF, sonar plugins, shaft encoders. Holds the world files now; the simulator arrives with its issue.</description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
  <depend>aura_cartographer</depend>
</package>
