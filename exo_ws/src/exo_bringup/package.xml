<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_bringup</name>
  <version>0.1.0</version>
  <description>Bring-up of the exo graph: launch profiles and their parameter files, the launcher, the exo command (launch, topics, echo and the other tools' entry points) and the simulated overhead demo.</description>
  <maintainer email="exo-graph@example.com">exo graph team</maintainer>
  <license>BSD-3-Clause</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>exo_msgs</exec_depend>
  <exec_depend>exo_runtime</exec_depend>
  <exec_depend>exo_description</exec_depend>
  <exec_depend>exo_estimation</exec_depend>
  <exec_depend>exo_control</exec_depend>
  <exec_depend>exo_sim_bridge</exec_depend>
  <exec_depend>exo_bag</exec_depend>
  <exec_depend>exo_viz</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
