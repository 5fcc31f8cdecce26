<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_estimation</name>
  <version>0.1.0</version>
  <description>Human model, sensor ingestion (Xsens MVN, force-sensing shoes), human state and the stack-of-tasks MAP whole-body joint-torque estimator.</description>
  <maintainer email="exo-graph@example.com">exo graph team</maintainer>
  <license>BSD-3-Clause</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>exo_msgs</exec_depend>
  <exec_depend>exo_runtime</exec_depend>
  <exec_depend>exo_description</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
