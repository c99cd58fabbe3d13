cmake_minimum_required(VERSION 3.16)
project(armada CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# AVX2 (8 float lanes) is the baseline target; ARMADA_AVX512 builds 16-lane kernels instead.
option(ARMADA_AVX512 "Build the SIMD kernels for AVX-512 (16 float lanes)" OFF)
set(ARMADA_WARNINGS -Wall -Wextra -Wpedantic -Werror)
if(ARMADA_AVX512)
  set(ARMADA_SIMD_FLAGS -mavx512f -mavx512dq -mavx512vl -mavx2 -mfma)
  # GCC 12 flags the undefined pass-through operand inside its own AVX-512 intrinsics.
  list(APPEND ARMADA_WARNINGS -Wno-maybe-uninitialized)
else()
  set(ARMADA_SIMD_FLAGS -mavx2 -mfma)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs geometry_msgs sensor_msgs shape_msgs trajectory_msgs visualization_msgs
  actionlib actionlib_msgs tf2_ros message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)

add_message_files(FILES ContactPair.msg ErrorCodes.msg CollisionObject.msg AttachedObject.msg
  RobotInfo.msg)
add_service_files(FILES CheckState.srv GetStateMarkers.srv GetScene.srv AddObstacle.srv
  MoveObstacle.srv RemoveObstacle.srv SetBase.srv AttachObject.srv DetachObject.srv
  AllowContacts.srv SetCollisionPair.srv)
add_action_files(FILES Plan.action Shortcut.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs shape_msgs trajectory_msgs
  visualization_msgs actionlib_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES armada_core
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs sensor_msgs shape_msgs
    trajectory_msgs visualization_msgs actionlib_msgs)

# ---------------------------------------------------------------------------------------------
# ROS-free core: one folder per layer of the pipeline.
file(GLOB ARMADA_CORE_SOURCES CONFIGURE_DEPENDS
  src/model/*.cpp src/scene/*.cpp src/collision/*.cpp src/baseline/*.cpp
  src/planning/*.cpp src/shortcut/*.cpp)
add_library(armada_core ${ARMADA_CORE_SOURCES})
target_include_directories(armada_core PUBLIC include)
target_include_directories(armada_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_compile_options(armada_core PRIVATE ${ARMADA_WARNINGS} PUBLIC ${ARMADA_SIMD_FLAGS})
target_link_libraries(armada_core PUBLIC Eigen3::Eigen ${urdfdom_LIBRARIES} tinyxml2::tinyxml2
  yaml-cpp fcl)
target_compile_definitions(armada_core PUBLIC
  ARMADA_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

# Command-line tools wrapped by scripts/armada.
foreach(tool check plan shortcut bench_collision bench_planning bench_shortcut)
  add_executable(armada_${tool} src/tools/${tool}.cpp)
  target_compile_options(armada_${tool} PRIVATE ${ARMADA_WARNINGS})
  target_link_libraries(armada_${tool} armada_core)
endforeach()

# ---------------------------------------------------------------------------------------------
# ROS layer: thin adapters over the core.
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})
file(GLOB ARMADA_ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_executable(armada_planner ${ARMADA_ROS_SOURCES})
target_compile_options(armada_planner PRIVATE ${ARMADA_WARNINGS})
target_link_libraries(armada_planner armada_core ${catkin_LIBRARIES})
add_dependencies(armada_planner ${PROJECT_NAME}_generate_messages_cpp)

# ---------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # One gtest binary per core layer: test/<layer>/*.cpp.
  file(GLOB test_support CONFIGURE_DEPENDS test/support/*.cpp)
  foreach(layer model scene collision baseline planning shortcut)
    file(GLOB layer_tests CONFIGURE_DEPENDS test/${layer}/*.cpp)
    if(layer_tests)
      catkin_add_gtest(test_${layer} ${layer_tests} ${test_support}
        WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
      # src too: some tests read a layer's internals (the obstacle cache order).
      target_include_directories(test_${layer} PRIVATE test src)
      target_compile_options(test_${layer} PRIVATE ${ARMADA_WARNINGS})
      target_link_libraries(test_${layer} armada_core)
    endif()
  endforeach()
  foreach(rostest check_state plan_action scene_services robustness)
    add_rostest(test/ros/${rostest}.test DEPENDENCIES armada_planner)
  endforeach()
endif()
