cmake_minimum_required(VERSION 3.10)
project(aura_navigator)

# No code yet: this package is the home of the AuRA block named in package.xml, built by a
# later issue. It builds and installs nothing but its manifest until then.
find_package(catkin REQUIRED COMPONENTS aura_msgs aura_cartographer)
catkin_package(CATKIN_DEPENDS aura_msgs aura_cartographer)
