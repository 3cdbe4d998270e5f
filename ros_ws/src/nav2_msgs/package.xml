<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>nav2_msgs</name>
  <version>1.3.9</version>
  <description>nav2_msgs/action/NavigateToPose only, its definition exactly as in ros-navigation/navigation2 (Nav2), jazzy release 1.3.9 (nav2_msgs/action/NavigateToPose.action, Apache-2.0): wire-compatible with a Nav2 robot's navigate_to_pose action, for errand's Nav2 adapter (the PyPI ROS wheels lack nav2_msgs).</description>
  <maintainer email="errand@example.com">errand developers</maintainer>
  <license>Apache-2.0</license>
  <url type="repository">https://github.com/ros-navigation/navigation2</url>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>action_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
