<!-- One seeded, lockstepped waypoint mission in the test room, logged losslessly by drv_sim.
     test_determinism.py runs it twice (the second time with the CPU loaded) and compares. -->
<launch>
  <arg name="seed" default="7"/>
  <arg name="ns" default="harv"/>
  <arg name="log"/>
  <include file="$(find aura_drv_sim)/../../launch/sim.launch">
    <arg name="world" value="$(find aura_drv_sim)/test/data/room_world.yaml"/>
    <arg name="real_time_factor" value="0"/>
    <arg name="lockstep" value="true"/>
    <arg name="lockstep_motor_period" value="0.1"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="max_sim_time" value="60"/>
    <arg name="trajectory_log" value="$(arg log)"/>
  </include>
  <group ns="$(arg ns)">
    <node pkg="aura_drv_sim" type="lockstep_mission.py" name="lockstep_mission" output="screen">
      <param name="period" value="0.1"/>
      <!-- odometry frame: start (8, 5) facing +x; the box is at odom x 4..5, y -1..1 -->
      <rosparam param="waypoints">[[3.0, 2.5], [7.0, 2.5], [9.0, 0.0], [7.0, -2.5], [3.0, -2.5], [1.0, 0.0]]</rosparam>
    </node>
  </group>
</launch>
