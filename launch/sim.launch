<!-- The simulated Denning DRV: drv_sim (ODE physics, sonar plugins, encoders), the vehicle
     interface, and robot_state_publisher for rviz (interfaces.md section 4). -->
<launch>
  <!-- ROS 1 has no authentication: unless ROS_IP or ROS_HOSTNAME names an interface, every node
       listens on loopback only (docs/robustness.md). -->
  <env name="ROS_IP" value="127.0.0.1" if="$(eval optenv('ROS_IP', '') == '' and optenv('ROS_HOSTNAME', '') == '')"/>
  <arg name="world" default="$(find aura_drv_sim)/worlds/grc_mission.yaml"/>
  <arg name="real_time_factor" default="1"/>   <!-- 0 = as fast as possible -->
  <arg name="gui" default="false"/>
  <arg name="rviz" default="$(arg gui)"/>
  <arg name="ns" default=""/>
  <arg name="seed" default="0"/>
  <arg name="lockstep" default="false"/>       <!-- advance only when the vehicle interface has answered -->
  <arg name="control_rate" default="50"/>      <!-- Hz, vehicle interface (and lockstep period) -->
  <arg name="odometry_error" default="true"/>  <!-- Table 3 errors between the wheels and the body -->
  <arg name="max_sim_time" default="0"/>       <!-- s; 0 = run until shut down -->
  <!-- With lockstep: the period (s) at which the motor source (schema manager or a test) answers
       the encoder ticks; the vehicle interface waits for its command each such tick. 0 = use
       motor commands as they come (the run then depends on their timing). -->
  <arg name="lockstep_motor_period" default="0"/>
  <arg name="trajectory_log" default=""/>      <!-- CSV of every true pose and sonar reading -->
  <!-- With lockstep: names of lockstep clients (aura_drv_sim.lockstep) that hold the simulation
       at t = 0 until they join, comma-separated. -->
  <arg name="lockstep_clients" default=""/>
  <!-- With lockstep and the panic monitor in it (aura.launch lockstep:=true): a panic stamped s
       acts at the vehicle interface's first step at or after s + this (s); 0: as it comes. -->
  <arg name="lockstep_panic_delay" default="0"/>
  <!-- odometry: the robot knows its start pose and its encoders only (map -> odom fixed; Table 3
       drift accumulates); ground_truth: map -> odom follows the true pose (a testing aid, like
       fake_localization); aura: the robot's uncertainty manager publishes map -> odom (Ch. VII)
       and the simulator only gives it the start pose on initialpose, as the operator would. -->
  <arg name="localization" default="odometry"/>
  <arg name="camera" default="true"/>          <!-- the camera plugins (camera/image_raw, camera_info, depth) -->
  <arg name="camera_rate" default="0"/>        <!-- Hz; 0: the URDF's (2 Hz) -->

  <param name="/use_sim_time" value="true"/>

  <group ns="$(eval arg('ns') if arg('ns') else '/')">
    <param name="robot_description" textfile="$(find aura_drv_sim)/urdf/drv.urdf"/>

    <node pkg="aura_drv_sim" type="drv_sim" name="drv_sim" output="screen" required="true">
      <rosparam file="$(find aura_drv_sim)/config/drv_sim.yaml" command="load"/>
      <param name="world" value="$(arg world)"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="lockstep_period" value="$(eval 1.0 / float(arg('control_rate')))"/>
      <param name="odometry_error" value="$(arg odometry_error)"/>
      <param name="max_sim_time" value="$(arg max_sim_time)"/>
      <param name="trajectory_log" value="$(arg trajectory_log)"/>
      <param name="lockstep_clients" value="$(arg lockstep_clients)"/>
      <param name="localization" value="$(arg localization)"/>
      <param name="camera" value="$(arg camera)"/>
      <param name="camera_rate" value="$(arg camera_rate)"/>
      <param name="odom_rate" value="$(arg control_rate)"/>
      <param name="tf_prefix" value="$(eval (arg('ns') + '/') if arg('ns') else '')"/>
    </node>

    <node pkg="aura_drv_sim" type="vehicle_interface" name="vehicle_interface" output="screen" respawn="true">
      <rosparam file="$(find aura_drv_sim)/config/vehicle_interface.yaml" command="load"/>
      <param name="control_rate" value="$(arg control_rate)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="lockstep_motor_period" value="$(arg lockstep_motor_period)"/>
      <param name="lockstep_panic_delay" value="$(arg lockstep_panic_delay)"/>
    </node>

    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="tf_prefix" value="$(arg ns)"/>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/aura.rviz"/>
</launch>
