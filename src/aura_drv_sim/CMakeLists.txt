cmake_minimum_required(VERSION 3.10)
project(aura_drv_sim)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_msgs aura_cartographer roscpp pluginlib geometry_msgs
  nav_msgs sensor_msgs rosgraph_msgs std_msgs tf2_ros topic_tools visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED ode)
pkg_check_modules(TINYXML2 REQUIRED tinyxml2)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_drv_core
  CATKIN_DEPENDS aura_msgs aura_cartographer roscpp pluginlib
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})

# ROS-free core: robot model from the URDF, sonar model, synchro-drive, encoder error model.
add_library(aura_drv_core
  src/robot_model.cpp
  src/polaroid_sonar.cpp
  src/drive_model.cpp
  src/drv_world.cpp
)
target_link_libraries(aura_drv_core ${catkin_LIBRARIES} ${urdfdom_LIBRARIES} ${TINYXML2_LIBRARIES} ${ODE_LIBRARIES})
target_compile_options(aura_drv_core PRIVATE ${AURA_WARNINGS})

# The sensor plugins, loaded by name through pluginlib.
add_library(aura_drv_sonar_plugins src/plugins/polaroid_sonar_plugin.cpp)
target_link_libraries(aura_drv_sonar_plugins aura_drv_core ${catkin_LIBRARIES})
target_compile_options(aura_drv_sonar_plugins PRIVATE ${AURA_WARNINGS})

add_executable(drv_sim src/nodes/drv_sim_node.cpp src/world_markers.cpp)
target_link_libraries(drv_sim aura_drv_core ${catkin_LIBRARIES})
add_dependencies(drv_sim ${catkin_EXPORTED_TARGETS})
target_compile_options(drv_sim PRIVATE ${AURA_WARNINGS})

add_executable(vehicle_interface src/nodes/vehicle_interface_node.cpp)
target_link_libraries(vehicle_interface ${catkin_LIBRARIES})
add_dependencies(vehicle_interface ${catkin_EXPORTED_TARGETS})
target_compile_options(vehicle_interface PRIVATE ${AURA_WARNINGS})

install(TARGETS aura_drv_core aura_drv_sonar_plugins drv_sim vehicle_interface
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES sonar_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY worlds urdf config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t sonar_model drive_model robot_model drv_world)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} aura_drv_core gtest_main)
    target_compile_definitions(test_${t} PRIVATE AURA_DRV_URDF="${CMAKE_CURRENT_SOURCE_DIR}/urdf/drv.urdf")
    target_compile_options(test_${t} PRIVATE ${AURA_WARNINGS})
  endforeach()
  find_package(rostest REQUIRED)
  add_rostest(test/sim_rates.test DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins)
  add_rostest(test/vehicle.test DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins)
  add_rostest(test/vehicle_10hz.test DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins)
  catkin_add_nosetests(test/test_determinism.py DEPENDENCIES drv_sim vehicle_interface aura_drv_sonar_plugins)
endif()

catkin_install_python(PROGRAMS scripts/drive_square.py scripts/make_urdf.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
