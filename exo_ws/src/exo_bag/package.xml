<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_bag</name>
  <version>0.1.0</version>
  <description>Bags: rosbag2 (MCAP/SQLite3) reading and writing without ROS, the recorder and replay nodes, offline re-estimation (exo reestimate) and the study's NE/WE effort analysis (exo analyze).</description>
  <maintainer email="exo-graph@example.com">exo graph team</maintainer>
  <license>BSD-3-Clause</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>exo_msgs</exec_depend>
  <exec_depend>exo_estimation</exec_depend>
  <exec_depend>exo_runtime</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
