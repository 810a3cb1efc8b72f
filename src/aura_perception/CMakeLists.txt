cmake_minimum_required(VERSION 3.10)
project(aura_perception)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_msgs aura_cartographer roscpp rosgraph_msgs std_msgs nav_msgs geometry_msgs
  sensor_msgs visualization_msgs tf2 tf2_ros cv_bridge image_transport)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_panic aura_sonar aura_vision aura_uncertainty
  CATKIN_DEPENDS aura_msgs aura_cartographer roscpp rosgraph_msgs nav_msgs geometry_msgs sensor_msgs visualization_msgs tf2_ros
    cv_bridge image_transport
)

# ROS-free core: the panic processes (panic-stop, blockage, panic-avoid).
add_library(aura_panic src/panic.cpp)
target_include_directories(aura_panic PUBLIC include)
target_compile_options(aura_panic PRIVATE ${AURA_WARNINGS})

# ROS-free core: sonar processing (obstacle tracks with certainty, door finding).
add_library(aura_sonar src/sonar.cpp)
target_include_directories(aura_sonar PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_compile_options(aura_sonar PRIVATE ${AURA_WARNINGS})

# ROS-free core: vision (the camera model, the Fast Line Finder of App. C, the Expecter and the
# find-landmark SIs of Ch. VII).
add_library(aura_vision src/camera_model.cpp src/fast_line_finder.cpp src/expecter.cpp src/landmark_finder.cpp)
target_include_directories(aura_vision PUBLIC include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS} ${catkin_INCLUDE_DIRS})
target_link_libraries(aura_vision aura_uncertainty opencv_core)
target_compile_options(aura_vision PRIVATE ${AURA_WARNINGS})

# ROS-free core: spatial uncertainty management (the map of Ch. VII and the pose filter).
add_library(aura_uncertainty src/convex_polygon.cpp src/spatial_uncertainty_map.cpp src/pose_filter.cpp)
target_include_directories(aura_uncertainty PUBLIC include ${EIGEN3_INCLUDE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(aura_uncertainty ${catkin_LIBRARIES})
target_compile_options(aura_uncertainty PRIVATE ${AURA_WARNINGS})

# The ROS side of the uncertainty manager and of the landmark finder, and their thin nodes.
add_library(aura_perception_ros src/uncertainty_manager_ros.cpp src/landmark_finder_ros.cpp)
target_include_directories(aura_perception_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(aura_perception_ros aura_vision aura_uncertainty ${catkin_LIBRARIES} opencv_imgproc)
add_dependencies(aura_perception_ros ${catkin_EXPORTED_TARGETS})
target_compile_options(aura_perception_ros PRIVATE ${AURA_WARNINGS})
foreach(n uncertainty_manager landmark_finder)
  add_executable(${n} src/nodes/${n}_node.cpp)
  target_link_libraries(${n} aura_perception_ros)
  target_compile_options(${n} PRIVATE ${AURA_WARNINGS})
endforeach()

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

install(TARGETS aura_panic panic_monitor aura_sonar sonar_processor aura_vision aura_uncertainty aura_perception_ros
  uncertainty_manager landmark_finder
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
  foreach(t spatial_uncertainty_map pose_filter)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} aura_uncertainty gtest_main)
    target_compile_options(test_${t} PRIVATE ${AURA_WARNINGS})
  endforeach()
  foreach(t fast_line_finder expecter landmark_finder)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} aura_vision opencv_imgproc gtest_main)
    target_compile_options(test_${t} PRIVATE ${AURA_WARNINGS})
  endforeach()
  find_package(rostest REQUIRED)
  add_rostest(test/panic.test DEPENDENCIES panic_monitor)
endif()
