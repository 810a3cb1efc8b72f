cmake_minimum_required(VERSION 3.10)
project(aura_navigator)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_msgs aura_cartographer roscpp actionlib geometry_msgs move_base_msgs
  nav_msgs std_srvs tf2 tf2_ros visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_nav
  CATKIN_DEPENDS aura_msgs aura_cartographer roscpp actionlib geometry_msgs move_base_msgs nav_msgs std_srvs tf2 tf2_ros
    visualization_msgs
)

# ROS-free core: A*-1 / A*-3 over the meadow map, the 1987 path improvement, multi-terrain
# relaxation, the funnel option and the exact optimum for tests and benchmarks.
add_library(aura_nav src/navigator.cpp src/any_angle.cpp src/ompl_planner.cpp)
target_include_directories(aura_nav PUBLIC include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_include_directories(aura_nav SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(aura_nav ${catkin_LIBRARIES} ${OMPL_LIBRARIES})
target_compile_options(aura_nav PRIVATE ${AURA_WARNINGS})
# The exact search at -O3 (4% fewer instructions; no fast-math, so the same arithmetic and paths).
set_source_files_properties(src/any_angle.cpp PROPERTIES COMPILE_OPTIONS "-O3")

foreach(t aura_plan aura_plan_bench)
  add_executable(${t} src/tools/${t}.cpp)
  target_link_libraries(${t} aura_nav)
  target_compile_options(${t} PRIVATE ${AURA_WARNINGS})
endforeach()

# Thin node wrappers.
foreach(n navigator mission_planner)
  add_executable(${n} src/nodes/${n}_node.cpp)
  target_link_libraries(${n} aura_nav ${catkin_LIBRARIES})
  add_dependencies(${n} ${catkin_EXPORTED_TARGETS})
  target_compile_options(${n} PRIVATE ${AURA_WARNINGS})
endforeach()

install(TARGETS aura_nav aura_plan aura_plan_bench navigator mission_planner
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  get_filename_component(AURA_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  catkin_add_gtest(test_navigator test/test_navigator.cpp)
  target_link_libraries(test_navigator aura_nav gtest_main)
  target_compile_definitions(test_navigator PRIVATE AURA_ROOT="${AURA_ROOT}")
  find_package(rostest REQUIRED)
  add_rostest(test/navigate.test DEPENDENCIES navigator mission_planner)
  add_rostest(test/local_plan.test DEPENDENCIES navigator)
  target_compile_options(test_navigator PRIVATE ${AURA_WARNINGS})
endif()
