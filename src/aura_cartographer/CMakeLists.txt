cmake_minimum_required(VERSION 3.10)
project(aura_cartographer)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(AURA_WARNINGS -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS aura_msgs roscpp std_msgs geometry_msgs nav_msgs std_srvs tf2 tf2_ros visualization_msgs)
find_package(Boost REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aura_ltm
  CATKIN_DEPENDS aura_msgs roscpp geometry_msgs nav_msgs std_srvs tf2 tf2_ros visualization_msgs
  DEPENDS Boost
)

# ROS-free core: geometry, terrain knowledge, map and world files.
add_library(aura_ltm
  src/geometry.cpp
  src/terrain.cpp
  src/map_file.cpp
  src/meadow_builder.cpp
  src/meadow_check.cpp
  src/random_map.cpp
  src/stm_grid.cpp
)
target_include_directories(aura_ltm PUBLIC include ${EIGEN3_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED polyclipping)
target_link_libraries(aura_ltm yaml-cpp ${POLYCLIPPING_LIBRARIES})
target_compile_options(aura_ltm PRIVATE ${AURA_WARNINGS})

add_executable(aura_map_tool src/tools/aura_map_tool.cpp)
target_link_libraries(aura_map_tool aura_ltm)
target_compile_options(aura_map_tool PRIVATE ${AURA_WARNINGS})

add_executable(aura_meadows src/tools/aura_meadows.cpp)
target_link_libraries(aura_meadows aura_ltm)
target_compile_options(aura_meadows PRIVATE ${AURA_WARNINGS})

add_executable(aura_map_edit src/tools/aura_map_edit.cpp)
target_link_libraries(aura_map_edit aura_ltm)
target_compile_options(aura_map_edit PRIVATE ${AURA_WARNINGS})

# The cartographer node: a thin wrapper that serves the library's meadow map on ROS.
add_executable(cartographer src/nodes/cartographer_node.cpp)
target_include_directories(cartographer PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(cartographer aura_ltm ${catkin_LIBRARIES})
add_dependencies(cartographer ${catkin_EXPORTED_TARGETS})
target_compile_options(cartographer PRIVATE ${AURA_WARNINGS})

install(TARGETS aura_ltm aura_map_tool aura_meadows aura_map_edit cartographer
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/map_editor.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The maps and worlds the tests read: every shipped one, found from the workspace root.
  get_filename_component(AURA_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  set(_test_defs AURA_ROOT="${AURA_ROOT}")
  foreach(t geometry map_validation map_roundtrip map_fuzz meadow_builder stm_grid sonar_health)
    catkin_add_gtest(test_${t} test/test_${t}.cpp)
    target_link_libraries(test_${t} aura_ltm gtest_main)
    target_include_directories(test_${t} PRIVATE ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
    add_dependencies(test_${t} ${catkin_EXPORTED_TARGETS})
    target_compile_definitions(test_${t} PRIVATE ${_test_defs})
    target_compile_options(test_${t} PRIVATE ${AURA_WARNINGS})
  endforeach()
  catkin_add_nosetests(test/test_map_tool.py DEPENDENCIES aura_map_tool)
  catkin_add_nosetests(test/test_map_edit.py DEPENDENCIES aura_map_edit aura_meadows)
  find_package(rostest REQUIRED)
  add_rostest(test/cartographer.test DEPENDENCIES cartographer)
  add_rostest(test/map_editor.test DEPENDENCIES cartographer aura_map_edit)
endif()
