<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>errand_ros</name>
  <version>0.1.0</version>
  <description>Thin rclpy nodes of the errand graph: simulator, observation model, and the rest as they arrive.</description>
  <maintainer email="errand@example.com">errand developers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>errand</exec_depend>
  <exec_depend>errand_lab</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>errand_interfaces</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>nav2_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
