<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>errand_lab</name>
  <version>0.1.0</version>
  <description>errand's headless experiments (no rclpy): the episode runner's front, the policy and reward trainers, the fan-out of episodes. The benchmarks and ./errand train stand on it.</description>
  <maintainer email="errand@example.com">errand developers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>errand</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
