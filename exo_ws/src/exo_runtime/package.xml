<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_runtime</name>
  <version>0.1.0</version>
  <description>How every exo graph node process runs: the shared node runner (init, spin, clean stop on Ctrl-C/SIGTERM, start-up errors), the nodes' /diagnostics message, and the ROS domain reservation of tests and benchmarks.</description>
  <maintainer email="exo-graph@example.com">exo graph team</maintainer>
  <license>BSD-3-Clause</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
