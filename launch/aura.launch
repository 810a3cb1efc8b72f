<!-- The AuRA nodes (everything but the simulator), for any robot (interfaces.md section 4).
     The cartographer (long-term memory), the navigator, the mission planner, the pilot, the motor
     schema manager, the sonar processor, the panic monitor and, with localization:=aura, the
     landmark finder and the uncertainty manager (Ch. VII). -->
<launch>
  <!-- ROS 1 has no authentication: unless ROS_IP or ROS_HOSTNAME names an interface, every node
       listens on loopback only (docs/robustness.md). -->
  <env name="ROS_IP" value="127.0.0.1" if="$(eval optenv('ROS_IP', '') == '' and optenv('ROS_HOSTNAME', '') == '')"/>
  <arg name="map" default="$(dirname)/../maps/umass_grc_outdoor.yaml"/>
  <!-- optional, with a simulated world: the cartographer serves its own map when map is empty,
       and refuses a map the world is not built on -->
  <arg name="world" default=""/>
  <arg name="ns" default=""/>
  <arg name="corner" default="arc"/>        <!-- arc | extend | chop (Fig. 17) -->
  <arg name="split" default="most"/>        <!-- most | least | first (Fig. 20) -->
  <arg name="victim" default="opposite"/>   <!-- opposite | leftmost | rightmost (Fig. 21) -->
  <arg name="edit" default="false"/>        <!-- drag obstacles, landmarks and places in rviz: edits the map file -->
  <arg name="search" default="a1"/>         <!-- a1 | a3: the navigator's A* variant (L1565) -->
  <arg name="tf_prefix" default="$(eval (arg('ns') + '/') if arg('ns') else '')"/>
  <arg name="lockstep" default="false"/>    <!-- with sim.launch lockstep:=true lockstep_motor_period:=0.1 -->
  <arg name="lockstep_panic_delay" default="0.25"/>  <!-- s: the panic monitor's hold past each scan (sim.launch's, the same) -->
  <arg name="pilot" default="true"/>        <!-- false: no pilot (a test drives the legs itself) -->
  <arg name="pilot_rules" default="$(find aura_pilot)/config/pilot_rules.yaml"/>
  <!-- aura: the robot finds where it is (Ch. VII): the landmark finder and the uncertainty manager
       publish map -> odom; anything else (external, odometry, ground_truth): map -> odom comes
       from elsewhere (the simulator, or a test). -->
  <arg name="localization" default="aura"/>

  <group ns="$(eval arg('ns') if arg('ns') else '/')">
    <node pkg="aura_cartographer" type="cartographer" name="cartographer" output="screen" respawn="true" respawn_delay="2">
      <rosparam file="$(find aura_cartographer)/config/cartographer.yaml" command="load"/>
      <param name="map" value="$(arg map)"/>
      <param name="world" value="$(arg world)"/>
      <param name="corner" value="$(arg corner)"/>
      <param name="split" value="$(arg split)"/>
      <param name="victim" value="$(arg victim)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
    <node pkg="aura_navigator" type="navigator" name="navigator" output="screen" respawn="true">
      <rosparam file="$(find aura_navigator)/config/navigator.yaml" command="load"/>
      <param name="launch_id" value="$(anon launch)"/>  <!-- a respawn takes up this launch's route, never another's -->
      <param name="search" value="$(arg search)"/>
      <param name="robot_frame" value="$(arg tf_prefix)base_footprint"/>
    </node>
    <node pkg="aura_navigator" type="mission_planner" name="mission_planner" output="screen" respawn="true">
      <rosparam file="$(find aura_navigator)/config/mission_planner.yaml" command="load"/>
      <param name="launch_id" value="$(anon launch)"/>  <!-- a respawn takes up this launch's goal, never another's -->
      <param name="search" value="$(arg search)"/>
      <param name="robot_frame" value="$(arg tf_prefix)base_footprint"/>
    </node>
    <node pkg="aura_schema_manager" type="motor_schema_manager" name="motor_schema_manager" output="screen" respawn="true">
      <rosparam file="$(find aura_schema_manager)/config/motor_schema_manager.yaml" command="load"/>
      <param name="robot_frame" value="$(arg tf_prefix)base_footprint"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
    <node if="$(arg pilot)" pkg="aura_pilot" type="pilot.py" name="pilot" output="screen" respawn="true">
      <param name="rules" value="$(arg pilot_rules)"/>
      <param name="robot_frame" value="$(arg tf_prefix)base_footprint"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
    <node pkg="aura_perception" type="sonar_processor" name="sonar_processor" output="screen" respawn="true">
      <rosparam file="$(find aura_perception)/config/sonar_processor.yaml" command="load"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
    <node pkg="aura_perception" type="panic_monitor" name="panic_monitor" output="screen" respawn="true">
      <rosparam file="$(find aura_perception)/config/panic_monitor.yaml" command="load"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="lockstep_delay" value="$(arg lockstep_panic_delay)"/>
    </node>
    <group if="$(eval arg('localization') == 'aura')">
      <node pkg="aura_perception" type="uncertainty_manager" name="uncertainty_manager" output="screen" respawn="true">
        <rosparam file="$(find aura_perception)/config/uncertainty_manager.yaml" command="load"/>
        <param name="launch_id" value="$(anon launch)"/>  <!-- a respawn takes up this launch's map and pose, never another's -->
        <param name="map_frame" value="map"/>
        <param name="odom_frame" value="$(arg tf_prefix)odom"/>
        <param name="robot_frame" value="$(arg tf_prefix)base_footprint"/>
        <param name="lockstep" value="$(arg lockstep)"/>
      </node>
      <node pkg="aura_perception" type="landmark_finder" name="landmark_finder" output="screen" respawn="true">
        <rosparam file="$(find aura_perception)/config/landmark_finder.yaml" command="load"/>
        <param name="robot_frame" value="$(arg tf_prefix)base_footprint"/>
        <param name="camera_link" value="$(arg tf_prefix)camera_link"/>
        <param name="lockstep" value="$(arg lockstep)"/>
      </node>
    </group>
    <node if="$(arg edit)" pkg="aura_cartographer" type="map_editor.py" name="map_editor" output="screen">
      <param name="map" value="$(arg map)"/>
    </node>
  </group>
</launch>
