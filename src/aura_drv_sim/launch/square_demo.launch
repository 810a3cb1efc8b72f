<!-- ./aura demo, part 2: drive the DRV around a square with move/turn and plot truth vs odometry. -->
<launch>
  <arg name="world" default="$(find aura_drv_sim)/worlds/grc_mission.yaml"/>
  <arg name="out" default="square.png"/>
  <include file="$(find aura_drv_sim)/../../launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="0"/>
    <arg name="lockstep" value="true"/>
  </include>
  <node pkg="aura_drv_sim" type="drive_square.py" name="drive_square" output="screen" required="true">
    <param name="out" value="$(arg out)"/>
  </node>
</launch>
