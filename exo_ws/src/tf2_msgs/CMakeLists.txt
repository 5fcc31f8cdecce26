# tf2_msgs: the standard ROS 2 transform interfaces (/tf, /tf_static), built here because the
# package registry carries no tf2_msgs wheel. Same package name, same message names and the
# same fields as the ROS 2 Jazzy definition, so the types (and their RIHS01 hashes) are the
# standard ones and RViz, Foxglove and rosbag2 tools read them as tf2_msgs/msg/TFMessage.
# Only the messages are built (the graph does not use the services).
cmake_minimum_required(VERSION 3.8)
project(tf2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TF2Error.msg"
  "msg/TFMessage.msg"
  DEPENDENCIES builtin_interfaces geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
