<?xml version="1.0"?>
<package format="2">
  <name>armada</name>
  <version>0.1.0</version>
  <description>Vectorized multi-robot-arm collision checking, planning and execution service.</description>
  <maintainer email="armada@example.com">armada developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>rosgraph_msgs</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <depend>fcl</depend>
  <depend>assimp</depend>

  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>
