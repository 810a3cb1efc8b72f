<!-- The whole system (interfaces.md section 4): the simulated DRV (sim.launch) and the AuRA nodes
     (aura.launch) on one world, plus rviz unless rviz:=false. A goal clicked in rviz ("2D Nav
     Goal", move_base_simple/goal), sent to the aura/navigate action or to move_base is planned
     over the meadow map and driven leg by leg.
       roslaunch launch/demo.launch                      the L1066 GRC mission world, real time
       roslaunch launch/demo.launch rviz:=false real_time_factor:=0 lockstep:=true
       roslaunch launch/demo.launch record:=/tmp/run.bag  also records the run with rosbag -->
<launch>
  <!-- ROS 1 has no authentication: unless ROS_IP or ROS_HOSTNAME names an interface, every node
       listens on loopback only (docs/robustness.md). -->
  <env name="ROS_IP" value="127.0.0.1" if="$(eval optenv('ROS_IP', '') == '' and optenv('ROS_HOSTNAME', '') == '')"/>
  <arg name="world" default="$(find aura_drv_sim)/worlds/grc_mission.yaml"/>
  <!-- The map the robot knows: empty, the world's own `map:`; a map the world is not built on is
       refused by the cartographer. -->
  <arg name="map" default=""/>
  <arg name="rviz" default="true"/>
  <arg name="ns" default=""/>
  <arg name="real_time_factor" default="1"/>  <!-- 0 = as fast as possible -->
  <arg name="lockstep" default="false"/>      <!-- the simulation waits for the schema manager each 0.1 s -->
  <arg name="lockstep_clients" default=""/>   <!-- scripts holding the simulation at t = 0 until they join -->
  <arg name="seed" default="0"/>
  <arg name="search" default="a1"/>
  <arg name="pilot" default="true"/>
  <arg name="record" default=""/>             <!-- a bag file path: rosbag records the run there -->
  <!-- s: in lockstep a panic stamped s acts at the vehicle interface's first control step at or
       after s + this; the panic monitor holds the simulation that long past each scan -->
  <arg name="lockstep_panic_delay" default="0.25"/>
  <!-- aura: the robot localizes itself with its camera, encoders and map (Ch. VII); odometry:
       the encoders alone; ground_truth: the simulator corrects map -> odom from the true pose. -->
  <arg name="localization" default="aura"/>
  <arg name="camera" default="true"/>          <!-- the simulated camera (needed by localization:=aura) -->

  <include file="$(dirname)/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_motor_period" value="$(eval 0.1 if arg('lockstep') else 0)"/>
    <arg name="control_rate" value="$(eval 10 if arg('lockstep') else 50)"/>
    <!-- In lockstep the AuRA nodes that join it (the pilot, STM, the sonar processor, the panic
         monitor) hold t = 0 too, until each is connected and has said so. -->
    <arg name="lockstep_clients" value="$(eval ','.join([c for c in [arg('lockstep_clients')] + (['pilot', 'cartographer_stm', 'sonar_processor', 'panic_monitor'] if arg('lockstep') and arg('pilot') else []) + (['uncertainty_manager', 'landmark_finder'] if arg('lockstep') and arg('localization') == 'aura' else []) if c]))"/>
    <arg name="lockstep_panic_delay" value="$(eval arg('lockstep_panic_delay') if arg('lockstep') and arg('pilot') else 0)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="localization" value="$(arg localization)"/>
    <arg name="camera" value="$(arg camera)"/>
  </include>
  <include file="$(dirname)/aura.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="search" value="$(arg search)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="pilot" value="$(arg pilot)"/>
    <arg name="lockstep_panic_delay" value="$(arg lockstep_panic_delay)"/>
    <arg name="localization" value="$(arg localization)"/>
  </include>
  <node if="$(eval bool(arg('record')))" pkg="rosbag" type="record" name="record"
        args="-O $(arg record) /clock /tf /tf_static /drv_sim/ground_truth /drv_sim/collisions /odom /sonar/scan
              /aura/route /aura/leg_status /aura/schema_command /aura/schema_status /aura/pilot/decisions
              /motor_command /drv/cmd /drv/status /drv/encoders /aura/panic /aura/blockage /aura/doors /aura/perceived_obstacles /aura/stm/obstacles /aura/stm/occupancy /aura/stm/meadows
              /aura/schema_vectors /aura/navigate/result /aura/sum /aura/landmarks/identified /aura/landmarks/find /camera/camera_info"/>
</launch>
