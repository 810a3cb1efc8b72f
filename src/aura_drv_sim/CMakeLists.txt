cmake_minimum_required(VERSION 3.10)
project(aura_drv_sim)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_msgs aura_cartographer aura_perception roscpp pluginlib geometry_msgs
  nav_msgs sensor_msgs rosgraph_msgs std_msgs tf2_ros topic_tools visualization_msgs cv_bridge image_transport)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)
pkg_check_modules(TINYXML2 REQUIRED tinyxml2)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_drv_core
  CATKIN_DEPENDS aura_msgs aura_cartographer aura_perception roscpp pluginlib
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: robot model from the URDF, sonar model, synchro-drive, encoder error model, the
# scene renderer and the camera model.
add_library(aura_drv_core
  src/robot_model.cpp
  src/polaroid_sonar.cpp
  src/drive_model.cpp
  src/drv_world.cpp
  src/scene_renderer.cpp
  src/monochrome_camera.cpp
)
target_link_libraries(aura_drv_core ${catkin_LIBRARIES} ${urdfdom_LIBRARIES} ${TINYXML2_LIBRARIES} ${ODE_LIBRARIES}
  opencv_core opencv_imgproc)
target_compile_options(aura_drv_core PRIVATE ${AURA_WARNINGS})

# The loopback bind() preloaded into every process of a graph that listens on loopback only
# (./aura and the scenario runner do it while ROS_IP names loopback): roscpp's XML-RPC server
# binds every interface whatever ROS_IP says.
add_library(aura_loopback SHARED src/preload/loopback_bind.c)
target_link_libraries(aura_loopback ${CMAKE_DL_LIBS})

# The sensor plugins, loaded by name through pluginlib.
add_library(aura_drv_sonar_plugins src/plugins/polaroid_sonar_plugin.cpp)
target_link_libraries(aura_drv_sonar_plugins aura_drv_core ${catkin_LIBRARIES})
target_compile_options(aura_drv_sonar_plugins PRIVATE ${AURA_WARNINGS})
add_library(aura_drv_camera_plugins src/plugins/monochrome_camera_plugin.cpp)
target_link_libraries(aura_drv_camera_plugins aura_drv_core ${catkin_LIBRARIES})
target_compile_options(aura_drv_camera_plugins PRIVATE ${AURA_WARNINGS})

add_executable(drv_sim src/nodes/drv_sim_node.cpp src/world_markers.cpp)
target_link_libraries(drv_sim aura_drv_core ${catkin_LIBRARIES})
add_dependencies(drv_sim ${catkin_EXPORTED_TARGETS})
target_compile_options(drv_sim PRIVATE ${AURA_WARNINGS})

# ./aura camera: one frame at a pose, and the line finder on it.
add_executable(aura_camera src/tools/aura_camera.cpp)
target_link_libraries(aura_camera aura_drv_core ${catkin_LIBRARIES} opencv_imgcodecs)
target_compile_definitions(aura_camera PRIVATE AURA_DRV_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/drv.urdf")
target_compile_options(aura_camera PRIVATE ${AURA_WARNINGS})

# Ch. VIII §4 and the Ch. VII simulations (Figs. 79, 80, 103, 104) with the camera, the line
# finder, the Expecter and the uncertainty map.
add_executable(aura_localization_experiment src/tools/aura_localization_experiment.cpp)
target_link_libraries(aura_localization_experiment aura_drv_core ${catkin_LIBRARIES} opencv_imgcodecs)
target_compile_definitions(aura_localization_experiment PRIVATE AURA_DRV_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/drv.urdf"
  AURA_EE_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/worlds/ee_localization.yaml")
target_compile_options(aura_localization_experiment PRIVATE ${AURA_WARNINGS})

add_executable(vehicle_interface src/nodes/vehicle_interface_node.cpp)
target_link_libraries(vehicle_interface ${catkin_LIBRARIES})
add_dependencies(vehicle_interface ${catkin_EXPORTED_TARGETS})
target_compile_options(vehicle_interface PRIVATE ${AURA_WARNINGS})

install(TARGETS aura_drv_core aura_loopback aura_drv_sonar_plugins aura_drv_camera_plugins drv_sim vehicle_interface aura_camera
  aura_localization_experiment
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES sonar_plugins.xml camera_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY worlds urdf config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t sonar_model drive_model robot_model drv_world scene_renderer command_link)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} aura_drv_core gtest_main)
    target_compile_definitions(test_${t} PRIVATE AURA_DRV_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/drv.urdf")
    target_compile_options(test_${t} PRIVATE ${AURA_WARNINGS})
  endforeach()
  find_package(rostest REQUIRED)
  add_rostest(test/sim_rates.test DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins aura_drv_camera_plugins)
  add_rostest(test/vehicle.test DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins aura_drv_camera_plugins)
  add_rostest(test/watchdog.test DEPENDENCIES drv_sim aura_drv_sonar_plugins)
  add_rostest(test/vehicle_10hz.test DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins aura_drv_camera_plugins)
  catkin_add_nosetests(test/test_determinism.py DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins aura_drv_camera_plugins)
  catkin_add_nosetests(test/test_localization_experiment.py DEPENDENCIES aura_localization_experiment aura_camera)
endif()

catkin_install_python(PROGRAMS scripts/drive_square.py scripts/make_urdf.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
