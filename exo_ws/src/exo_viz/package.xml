<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_viz</name>
  <version>0.1.0</version>
  <description>The subject seen by ROS tools and in a browser: human_viz publishes /robot_description, /tf (every link, Pinocchio forward kinematics of the human state) and the effort, force and target markers; exo view serves the live web page (viser).</description>
  <maintainer email="exo-graph@example.com">exo graph team</maintainer>
  <license>BSD-3-Clause</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>exo_msgs</exec_depend>
  <exec_depend>exo_runtime</exec_depend>
  <exec_depend>exo_estimation</exec_depend>
  <exec_depend>exo_bag</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
