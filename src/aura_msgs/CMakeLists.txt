cmake_minimum_required(VERSION 3.10)
project(aura_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation actionlib_msgs geometry_msgs nav_msgs sensor_msgs std_msgs)

add_message_files(FILES
  Blockage.msg
  Collision.msg
  Door.msg
  Doors.msg
  DrvCommand.msg
  DrvSetpoint.msg
  DrvStatus.msg
  FindLandmark.msg
  FindLandmarks.msg
  InstantiatedMeadow.msg
  InstantiatedMeadows.msg
  Landmark.msg
  LandmarkIdentification.msg
  LandmarkIdentifications.msg
  Leg.msg
  LegStatus.msg
  Meadow.msg
  MeadowEdge.msg
  MeadowMap.msg
  MissionParams.msg
  MotorCommand.msg
  NavigatorStatus.msg
  Panic.msg
  PerceivedObstacle.msg
  PerceivedObstacles.msg
  Place.msg
  Route.msg
  SchemaCommand.msg
  SchemaInstantiation.msg
  SchemaParameter.msg
  SchemaStatus.msg
  SchemaVector.msg
  SchemaVectors.msg
  ShaftEncoders.msg
  SonarScan.msg
  SpatialUncertaintyMap.msg
  TerrainRegion.msg
  TerrainStats.msg
  TransitionZone.msg
)
add_service_files(FILES
  DrvPrimitive.srv
  GetDrvStatus.srv
  GetMeadowAt.srv
  GetMeadowMap.srv
  GetMeadowsAlongRoute.srv
  PlanPath.srv
)
add_action_files(FILES
  Navigate.action
)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs nav_msgs sensor_msgs std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime actionlib_msgs geometry_msgs nav_msgs sensor_msgs std_msgs)

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_messages.py DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)
endif()
