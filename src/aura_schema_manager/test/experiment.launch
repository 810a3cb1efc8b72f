<!-- What every Ch. VIII experiment runs (exp_*.test): the simulated DRV in `world`, in lockstep
     (the simulator waits for the schema manager's answer every 0.1 s and holds t = 0 for the
     checker, as fast as the machine allows, so a run does not depend on its load), the motor
     schema manager, and the sonar processor when the experiment needs its tracks or doors. -->
<launch>
  <arg name="world"/>
  <arg name="sonar_processor" default="false"/>
  <include file="$(find aura_drv_sim)/../../launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="0"/>
    <arg name="lockstep" value="true"/>
    <arg name="lockstep_motor_period" value="0.1"/>
    <arg name="control_rate" value="10"/>
    <arg name="lockstep_clients" value="experiment_checker"/>
    <arg name="seed" value="3"/>
  </include>
  <node pkg="aura_schema_manager" type="motor_schema_manager" name="motor_schema_manager" output="screen">
    <rosparam file="$(find aura_schema_manager)/config/motor_schema_manager.yaml" command="load"/>
    <param name="lockstep" value="true"/>
  </node>
  <node if="$(arg sonar_processor)" pkg="aura_perception" type="sonar_processor" name="sonar_processor">
    <rosparam file="$(find aura_perception)/config/sonar_processor.yaml" command="load"/>
  </node>
</launch>
