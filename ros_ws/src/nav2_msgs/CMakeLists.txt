cmake_minimum_required(VERSION 3.16)
project(nav2_msgs)

# nav2_msgs/action/NavigateToPose only, the text of Nav2's jazzy release 1.3.9 unchanged (its type
# hash is then upstream's, and a Nav2 robot's navigate_to_pose server matches this client).

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(service_msgs REQUIRED)
find_package(action_msgs REQUIRED)
find_package(unique_identifier_msgs REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)

# The PyPI ROS wheels export <pkg>::<pkg>__rosidl_generator_py targets whose include directories
# point at the machine that built the wheels (/opt/python/...). Point them at this interpreter.
# See NOTES.md, "Custom interfaces with colcon". An action needs action_msgs and, under it,
# unique_identifier_msgs (the goal id) and service_msgs (its services' event messages).
foreach(dep builtin_interfaces std_msgs geometry_msgs service_msgs action_msgs
    unique_identifier_msgs)
  if(TARGET ${dep}::${dep}__rosidl_generator_py)
    set_target_properties(${dep}::${dep}__rosidl_generator_py PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${Python3_INCLUDE_DIRS};${Python3_NumPy_INCLUDE_DIRS}")
  endif()
endforeach()

set(action_files action/NavigateToPose.action)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${action_files}

  DEPENDENCIES builtin_interfaces geometry_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
