cmake_minimum_required(VERSION 3.10)
project(aura_perception)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_msgs roscpp std_msgs nav_msgs geometry_msgs visualization_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_panic aura_sonar
  CATKIN_DEPENDS aura_msgs roscpp nav_msgs geometry_msgs visualization_msgs
)

# ROS-free core: the panic processes (panic-stop, blockage, panic-avoid).
add_library(aura_panic src/panic.cpp)
target_include_directories(aura_panic PUBLIC include)
target_compile_options(aura_panic PRIVATE ${AURA_WARNINGS})

# ROS-free core: sonar processing (obstacle tracks with certainty, door finding).
add_library(aura_sonar src/sonar.cpp)
target_include_directories(aura_sonar PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_compile_options(aura_sonar PRIVATE ${AURA_WARNINGS})

add_executable(sonar_processor src/nodes/sonar_processor_node.cpp)
target_include_directories(sonar_processor PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sonar_processor aura_sonar ${catkin_LIBRARIES})
add_dependencies(sonar_processor ${catkin_EXPORTED_TARGETS})
target_compile_options(sonar_processor PRIVATE ${AURA_WARNINGS})

add_executable(panic_monitor src/nodes/panic_monitor_node.cpp)
target_include_directories(panic_monitor PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(panic_monitor aura_panic ${catkin_LIBRARIES})
add_dependencies(panic_monitor ${catkin_EXPORTED_TARGETS})
target_compile_options(panic_monitor PRIVATE ${AURA_WARNINGS})

install(TARGETS aura_panic panic_monitor aura_sonar sonar_processor
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_panic test/test_panic.cpp)
  target_link_libraries(test_panic aura_panic gtest_main)
  target_compile_options(test_panic PRIVATE ${AURA_WARNINGS})
  catkin_add_gtest(test_sonar test/test_sonar.cpp)
  target_link_libraries(test_sonar aura_sonar gtest_main)
  target_compile_options(test_sonar PRIVATE ${AURA_WARNINGS})
  find_package(rostest REQUIRED)
  add_rostest(test/panic.test DEPENDENCIES panic_monitor)
endif()
