<?xml version="1.0"?>
<package format="2">
  <name>aura_drv_sim</name>
  <version>0.1.0</version>
  <description>
    The simulated Denning DRV ("HARV") of Arkin 1987 and its vehicle interface (App. B): ODE
    physics over a URDF, one pluginlib sensor plugin per sonar of the 24-transducer ring and one for the camera (a
    software renderer of the world), shaft
    encoders with the Table 3 error model, and the world files the simulator reads.
  </description>
  <maintainer email="aura@example.org">AuRA developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>aura_msgs</depend>
  <depend>aura_cartographer</depend>
  <depend>aura_perception</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>libopencv-dev</depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <depend>tf2_ros</depend>
  <depend>topic_tools</depend>
  <depend>urdfdom</depend>
  <depend>tinyxml2</depend>
  <depend>libode-dev</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <aura_drv_sim plugin="${prefix}/sonar_plugins.xml"/>
    <aura_drv_sim plugin="${prefix}/camera_plugins.xml"/>
  </export>
</package>
