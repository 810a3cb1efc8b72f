cmake_minimum_required(VERSION 3.10)
project(aura_schema_manager)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_cartographer aura_msgs dynamic_reconfigure roscpp rosgraph_msgs tf2 tf2_msgs tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

generate_dynamic_reconfigure_options(cfg/MotorSchemaManager.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_schemas
  CATKIN_DEPENDS aura_cartographer aura_msgs dynamic_reconfigure roscpp tf2 tf2_msgs tf2_ros visualization_msgs
)

# ROS-free core: the motor schemas' field equations and move-robot's combination rules.
add_library(aura_schemas src/schemas.cpp)
target_include_directories(aura_schemas PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_compile_options(aura_schemas PRIVATE ${AURA_WARNINGS})

# ./aura field: the combined field of a set of schemas over an area (Figs. 47-50).
add_executable(aura_field src/tools/aura_field.cpp)
target_link_libraries(aura_field aura_schemas yaml-cpp)
target_compile_options(aura_field PRIVATE ${AURA_WARNINGS})

# The node: a thin wrapper.
add_executable(motor_schema_manager src/nodes/motor_schema_manager_node.cpp)
target_include_directories(motor_schema_manager PRIVATE ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(motor_schema_manager aura_schemas ${catkin_LIBRARIES})
add_dependencies(motor_schema_manager ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)
target_compile_options(motor_schema_manager PRIVATE ${AURA_WARNINGS})

# bench/schema_cycle.sh part 4: a bare 100 Hz MotorCommand publisher, the floor under the node's figure.
add_executable(aura_publish_floor src/tools/aura_publish_floor.cpp)
target_include_directories(aura_publish_floor PRIVATE ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(aura_publish_floor ${catkin_LIBRARIES})
add_dependencies(aura_publish_floor ${catkin_EXPORTED_TARGETS})
target_compile_options(aura_publish_floor PRIVATE ${AURA_WARNINGS})

# bench/schema_paired.sh: the floors under the node's figure (a bare 100 Hz loop, one send a
# cycle, roscpp started, publishing, subscribing), each on an absolute deadline.
add_executable(aura_loop_floor src/tools/aura_loop_floor.cpp)
target_include_directories(aura_loop_floor PRIVATE ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(aura_loop_floor ${catkin_LIBRARIES})
add_dependencies(aura_loop_floor ${catkin_EXPORTED_TARGETS})
target_compile_options(aura_loop_floor PRIVATE ${AURA_WARNINGS})

add_executable(aura_schema_bench src/tools/aura_schema_bench.cpp)
target_link_libraries(aura_schema_bench aura_schemas)
target_compile_options(aura_schema_bench PRIVATE ${AURA_WARNINGS})

install(TARGETS aura_schemas aura_field aura_schema_bench aura_publish_floor aura_loop_floor motor_schema_manager
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_schemas test/test_schemas.cpp)
  target_link_libraries(test_schemas aura_schemas gtest_main)
  target_compile_options(test_schemas PRIVATE ${AURA_WARNINGS})
  find_package(rostest REQUIRED)
  add_rostest(test/schema_drive.test DEPENDENCIES motor_schema_manager)
  add_rostest(test/reconfigure.test DEPENDENCIES motor_schema_manager)
  # The Ch. VIII §2 experiments, one world each.
  foreach(e hall hall_door door_entry leader impatient herding explore stall sidewalk perceived)
    add_rostest(test/exp_${e}.test DEPENDENCIES motor_schema_manager)
  endforeach()
endif()
