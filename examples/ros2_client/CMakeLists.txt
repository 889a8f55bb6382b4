# A ROS 2-style client of a trustalloc team, written against Eclipse Cyclone DDS (C): it uses only
# what a ROS 2 node sees through `ros-bridge` (rt/trustalloc/... topics, the
# trustalloc_msgs::msg::dds_::..._ types of idl/ros2/trustalloc_msgs.idl, ROS 2's QoS).
# docs/interop.md, "ROS 2", walks through it.
#
#   cmake -S examples/ros2_client -B build-ros2-client && cmake --build build-ros2-client
cmake_minimum_required(VERSION 3.16)
project(trustalloc_ros2_client LANGUAGES C)

find_package(CycloneDDS REQUIRED)

idlc_generate(TARGET trustalloc_ros2_types
              FILES ${CMAKE_CURRENT_SOURCE_DIR}/../../idl/ros2/trustalloc_msgs.idl)

add_executable(trustalloc-ros2-client client.c)
target_compile_options(trustalloc-ros2-client PRIVATE -Wall -Wextra)
target_link_libraries(trustalloc-ros2-client PRIVATE trustalloc_ros2_types CycloneDDS::ddsc)
