<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>errand</name>
  <version>0.1.0</version>
  <description>errand's core library: observation model, tracking, policy, rewards. Imports no rclpy.</description>
  <maintainer email="errand@example.com">errand developers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>errand_spec</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
