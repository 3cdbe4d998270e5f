cmake_minimum_required(VERSION 3.16)
project(errand_interfaces)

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
# See NOTES.md, "Custom interfaces with colcon".
foreach(dep builtin_interfaces std_msgs geometry_msgs service_msgs action_msgs
    unique_identifier_msgs)
  if(TARGET ${dep}::${dep}__rosidl_generator_py)
    set_target_properties(${dep}::${dep}__rosidl_generator_py PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${Python3_INCLUDE_DIRS};${Python3_NumPy_INCLUDE_DIRS}")
  endif()
endforeach()

set(msg_files
  msg/WallSegment.msg
  msg/Room.msg
  msg/Door.msg
  msg/Region.msg
  msg/RegionEdge.msg
  msg/EntityModel.msg
  msg/OfficeMap.msg
  msg/EntityState.msg
  msg/EntityStates.msg
  msg/Detection.msg
  msg/EntityObservations.msg
  msg/Belief.msg
  msg/BeliefArray.msg
  msg/Task.msg
  msg/TaskQueue.msg
  msg/RobotCommand.msg
  msg/RobotEvent.msg
  msg/Handover.msg
  msg/Refusal.msg
  msg/RobotState.msg
  msg/ActionValue.msg
  msg/PolicyDecision.msg
  msg/LabelledDetection.msg
  msg/LabelledDetectionArray.msg
)
set(srv_files
  srv/AddTask.srv
  srv/CancelTask.srv
  srv/SmoothedBeliefs.srv
)
set(action_files
  action/Command.action
  action/Deliver.action
)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${msg_files}
  ${srv_files}
  ${action_files}
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
