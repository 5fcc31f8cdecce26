cmake_minimum_required(VERSION 3.8)
project(exo_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ImuFrame.msg"
  "msg/SegmentKinematics.msg"
  "msg/HumanState.msg"
  "msg/JointTorques.msg"
  "msg/LinkWrenches.msg"
  "msg/PaexoForces.msg"
  "msg/EffortSummary.msg"
  "msg/GameTarget.msg"
  "msg/GameStatus.msg"
  "msg/WexosState.msg"
  "msg/WexosCommand.msg"
  "msg/AircraftState.msg"
  DEPENDENCIES std_msgs geometry_msgs sensor_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
