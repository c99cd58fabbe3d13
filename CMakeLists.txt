cmake_minimum_required(VERSION 3.16)
project(armada CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# AVX2 (8 float lanes) is the baseline target: everything is built for it. The collision
# kernels are built a second time for AVX-512 (16 lanes) into a plugin, which the core opens
# only on a CPU that runs it (src/collision/simd_dispatch.cpp).
set(ARMADA_WARNINGS -Wall -Wextra -Wpedantic -Werror)
set(ARMADA_SIMD_FLAGS -mavx2 -mfma)
set(ARMADA_AVX512_FLAGS -mavx512f -mavx512dq -mavx512vl)

find_package(catkin REQUIRED COMPONENTS
  roscpp std_msgs geometry_msgs sensor_msgs shape_msgs trajectory_msgs visualization_msgs
  actionlib actionlib_msgs tf2_ros message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)

add_message_files(FILES ContactPair.msg ErrorCodes.msg CollisionObject.msg AttachedObject.msg
  RobotInfo.msg TemporalPlanGraph.msg JointTolerance.msg CollisionPair.msg LinkPoseGoal.msg
  GraphModeChange.msg GraphSkill.msg GraphSpan.msg ModalPlanGraph.msg)
add_service_files(FILES CheckState.srv GetStateMarkers.srv GetScene.srv AddObstacle.srv
  MoveObstacle.srv RemoveObstacle.srv SetBase.srv AttachObject.srv DetachObject.srv
  AllowContacts.srv SetCollisionPair.srv SetDelays.srv ComputeIk.srv)
add_action_files(FILES Plan.action Shortcut.action BuildTpg.action FollowJointTrajectory.action
  PlanTask.action
  ExecuteTpg.action)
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
  src/common/*.cpp src/planning/*.cpp src/shortcut/*.cpp src/tpg/*.cpp src/execution/*.cpp
  src/task/*.cpp)
add_library(armada_core ${ARMADA_CORE_SOURCES})
target_include_directories(armada_core PUBLIC include)
target_include_directories(armada_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_compile_options(armada_core PRIVATE ${ARMADA_WARNINGS} PUBLIC ${ARMADA_SIMD_FLAGS})
target_link_libraries(armada_core PUBLIC Eigen3::Eigen ${urdfdom_LIBRARIES} tinyxml2::tinyxml2
  yaml-cpp fcl PRIVATE assimp::assimp ${CMAKE_DL_LIBS})
target_compile_definitions(armada_core PUBLIC
  ARMADA_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

# The kernels' AVX-512 build. Hidden symbols bound inside the plugin (-Bsymbolic), and opened
# RTLD_LOCAL: none of its code, inline library code included, can stand in for the core's.
set(ARMADA_KERNEL_SOURCES src/collision/simd_checker.cpp src/collision/simd_compile.cpp
  src/collision/single_kernels.cpp src/collision/obstacle_order.cpp src/collision/convex.cpp)
add_library(armada_simd_avx512 MODULE ${ARMADA_KERNEL_SOURCES})
# Eigen would align its fixed-size types to 64 bytes for AVX-512, changing the layout of the
# scene types the plugin reads from the core: keep the core's 32.
target_compile_definitions(armada_simd_avx512 PRIVATE ARMADA_SIMD_PLUGIN EIGEN_MAX_ALIGN_BYTES=32)
# GCC 12 flags the undefined pass-through operand inside its own AVX-512 intrinsics.
target_compile_options(armada_simd_avx512 PRIVATE ${ARMADA_WARNINGS} -Wno-maybe-uninitialized
  ${ARMADA_AVX512_FLAGS} -fvisibility=hidden -fvisibility-inlines-hidden)
target_link_libraries(armada_simd_avx512 PRIVATE armada_core)
target_link_options(armada_simd_avx512 PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined)

# Command-line tools wrapped by scripts/armada. The benchmarks print the flags the core was
# built with (armada/tools/backends.hpp, build_flags).
string(TOUPPER "${CMAKE_BUILD_TYPE}" ARMADA_BUILD_TYPE)
string(JOIN " " ARMADA_FLAGS_TEXT ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ARMADA_BUILD_TYPE}}
  ${ARMADA_SIMD_FLAGS})
string(JOIN " " ARMADA_AVX512_TEXT ${ARMADA_AVX512_FLAGS})
foreach(tool assemble check ik plan spherize shortcut tpg execute bench_collision bench_planning
    bench_shortcut bench_tpg bench_execution bench_assembly)
  add_executable(armada_${tool} src/tools/${tool}.cpp)
  target_compile_options(armada_${tool} PRIVATE ${ARMADA_WARNINGS})
  target_compile_definitions(armada_${tool} PRIVATE ARMADA_BUILD_FLAGS="${ARMADA_FLAGS_TEXT}"
    ARMADA_AVX512_BUILD_FLAGS="${ARMADA_AVX512_TEXT}")
  target_link_libraries(armada_${tool} armada_core)
  add_dependencies(armada_${tool} armada_simd_avx512)
endforeach()

# ---------------------------------------------------------------------------------------------
# ROS layer: thin adapters over the core.
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})
# The adapters every node shares in one library; each node's main in src/ros/*_node.cpp.
file(GLOB ARMADA_ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
list(FILTER ARMADA_ROS_SOURCES EXCLUDE REGEX "_node\\.cpp$")
add_library(armada_ros STATIC ${ARMADA_ROS_SOURCES})
target_compile_options(armada_ros PRIVATE ${ARMADA_WARNINGS})
target_link_libraries(armada_ros armada_core ${catkin_LIBRARIES})
add_dependencies(armada_ros ${PROJECT_NAME}_generate_messages_cpp)
foreach(node planner executor sim_controller sim_clock)
  add_executable(armada_${node} src/ros/${node}_node.cpp)
  target_compile_options(armada_${node} PRIVATE ${ARMADA_WARNINGS})
  target_link_libraries(armada_${node} armada_ros armada_core ${catkin_LIBRARIES})
  add_dependencies(armada_${node} ${PROJECT_NAME}_generate_messages_cpp armada_simd_avx512)
endforeach()

# ---------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # One gtest binary per core layer: test/<layer>/*.cpp.
  # The helpers every suite shares, compiled once (with main(): test_main.cpp).
  file(GLOB test_support CONFIGURE_DEPENDS test/support/*.cpp)
  add_library(armada_test_support STATIC EXCLUDE_FROM_ALL ${test_support})
  target_include_directories(armada_test_support PUBLIC test src)
  target_include_directories(armada_test_support SYSTEM PUBLIC ${GTEST_INCLUDE_DIRS})
  target_compile_options(armada_test_support PRIVATE ${ARMADA_WARNINGS})
  target_link_libraries(armada_test_support PUBLIC armada_core ${GTEST_LIBRARIES})
  foreach(layer model scene collision baseline planning shortcut tpg execution task)
    file(GLOB layer_tests CONFIGURE_DEPENDS test/${layer}/*.cpp)
    if(layer_tests)
      catkin_add_gtest(test_${layer} ${layer_tests}
        WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
      # src too: some tests read a layer's internals (the obstacle cache order).
      target_include_directories(test_${layer} PRIVATE test src)
      target_compile_options(test_${layer} PRIVATE ${ARMADA_WARNINGS})
      target_link_libraries(test_${layer} armada_test_support armada_core)
      add_dependencies(test_${layer} armada_simd_avx512)
    endif()
  endforeach()
  # The collision tests once more on the AVX2 kernels, which the run above passes over on a CPU
  # with AVX-512.
  set(avx2_results ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/gtest-test_collision_avx2.xml)
  catkin_run_tests_target("gtest" test_collision_avx2 "gtest-test_collision_avx2.xml"
    COMMAND "env ARMADA_SIMD=avx2 $<TARGET_FILE:test_collision> --gtest_output=xml:${avx2_results}"
    DEPENDENCIES test_collision WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(rostest check_state plan_action scene_services robustness tpg_action)
    add_rostest(test/ros/${rostest}.test DEPENDENCIES armada_planner)
  endforeach()
  foreach(rostest execution demo_pipeline demo_task)
    add_rostest(test/ros/${rostest}.test
      DEPENDENCIES armada_planner armada_executor armada_sim_controller armada_sim_clock)
  endforeach()
  # The benchmarks' figures (test/scripts): plain Python, run by ctest.
  add_test(NAME armada_scripts_bench_plot
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/scripts/bench_plot_test.py)
  add_test(NAME armada_scripts_planner_spec
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/scripts/planner_spec_test.py)
endif()
