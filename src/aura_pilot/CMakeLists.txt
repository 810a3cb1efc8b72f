cmake_minimum_required(VERSION 3.10)
project(aura_pilot)

# The pilot (Ch. IV §6): a rule base in config/pilot_rules.yaml, its ROS-free engine
# (python/aura_pilot/rules.py) and the node (scripts/pilot.py).
find_package(catkin REQUIRED COMPONENTS aura_msgs rospy std_msgs)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS aura_msgs rospy std_msgs)

catkin_install_python(PROGRAMS scripts/pilot.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_rules.py)
  catkin_add_nosetests(test/test_look_around.py)
  # The whole system through tools/scenario.py (its own ROS master per mission, lockstep).
  catkin_add_nosetests(test/test_scenario.py)
  # Localization (Ch. VII) in whole missions, beside the other scenarios.
  catkin_add_nosetests(test/test_localization.py)
  # launch/aura.rviz against its generator, tools/make_rviz.py.
  catkin_add_nosetests(test/test_rviz_config.py)
endif()
