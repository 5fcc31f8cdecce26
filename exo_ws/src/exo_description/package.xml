<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exo_description</name>
  <version>0.1.0</version>
  <description>The project's own 48-DoF human subjects (URDF, generated from anthropometrics with the 17 Xsens IMUs, the shoe F/T sensor frames and the hand CoM frames), found through the ament index (package://exo_description/urdf/...).</description>
  <maintainer email="exo-graph@example.com">exo graph team</maintainer>
  <license>BSD-3-Clause</license>


  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
