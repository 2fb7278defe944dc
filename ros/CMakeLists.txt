# ROS 1 adapters of the deployed high level (paper Sec. V): the node tandem_ros and the simulated robot pair
# tandem_ros_sim. Debian 12 ships ROS 1 (apt: ros-core-dev libtf2-ros-dev). ROS 1's generated message headers do not
# compile as C++20 with GCC 12 (std::allocator<void>::rebind), and tandem's headers need C++20, so the ROS
# translation units are C++17 and see tandem only through tandem_bridge.h (standard types), implemented in C++20.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TANDEM_ROSCPP QUIET IMPORTED_TARGET roscpp tf2_ros)
# The message packages are header-only and ship catkin configs, no pkg-config file: found by their headers.
find_path(TANDEM_ROS_MSGS_INCLUDE_DIR
          NAMES nav_msgs/Odometry.h sensor_msgs/PointCloud2.h sensor_msgs/Joy.h geometry_msgs/TwistStamped.h
                geometry_msgs/PoseArray.h diagnostic_msgs/DiagnosticArray.h tf2_msgs/TFMessage.h)
set(tandem_ros_found OFF)
if(TANDEM_ROSCPP_FOUND AND TANDEM_ROS_MSGS_INCLUDE_DIR AND EXISTS ${TANDEM_ROS_MSGS_INCLUDE_DIR}/nav_msgs/Odometry.h
   AND EXISTS ${TANDEM_ROS_MSGS_INCLUDE_DIR}/diagnostic_msgs/DiagnosticArray.h)
  set(tandem_ros_found ON)
endif()
option(TANDEM_ROS "Build the ROS 1 node tandem_ros and the simulated pair tandem_ros_sim (needs ros-core-dev)"
       ${tandem_ros_found})
if(TANDEM_ROS AND TANDEM_SANITIZE)
  message(STATUS "ros: tandem_ros is not built with TANDEM_SANITIZE (the Debian ROS libraries are uninstrumented)")
  set(TANDEM_ROS OFF)
endif()
if(NOT tandem_ros_found)
  message(STATUS "ros: roscpp, tf2_ros or the nav/sensor/geometry/diagnostic message headers are missing "
                 "(apt: ros-core-dev libtf2-ros-dev): tandem_ros is not built")
  set(TANDEM_ROS OFF)
endif()
if(NOT TANDEM_ROS)
  return()
endif()

# The C++20 side: tandem's deploy pipeline and env behind tandem_bridge.h.
add_library(tandem_ros_bridge STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tandem_bridge.cpp)
target_include_directories(tandem_ros_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_ros_bridge PRIVATE tandem_deploy)
target_compile_definitions(tandem_ros_bridge PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The C++17 side: roscpp and the message headers, tandem only through the bridge.
foreach(node tandem_ros tandem_ros_sim)
  if(node STREQUAL "tandem_ros")
    add_executable(${node} ${CMAKE_CURRENT_SOURCE_DIR}/tandem_ros_node.cpp)
  else()
    add_executable(${node} ${CMAKE_CURRENT_SOURCE_DIR}/tandem_ros_sim.cpp)
  endif()
  set_target_properties(${node} PROPERTIES CXX_STANDARD 17 RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_include_directories(${node} SYSTEM PRIVATE ${TANDEM_ROS_MSGS_INCLUDE_DIR})
  target_link_libraries(${node} PRIVATE tandem_ros_bridge PkgConfig::TANDEM_ROSCPP)
endforeach()

# roslaunch finds a node through its package (rospack, on ROS_PACKAGE_PATH) and an executable of that name under the
# package's folder; without catkin, BUILD/ros_package holds ros/package.xml and links to the two binaries:
#   ROS_PACKAGE_PATH=BUILD/ros_package roslaunch ros/tandem_pair.launch policy:=X.mlp
set(tandem_ros_package ${PROJECT_BINARY_DIR}/ros_package)
file(MAKE_DIRECTORY ${tandem_ros_package})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/package.xml ${tandem_ros_package}/package.xml COPYONLY)
foreach(node tandem_ros tandem_ros_sim)
  file(CREATE_LINK ${PROJECT_BINARY_DIR}/${node} ${tandem_ros_package}/${node} SYMBOLIC)
endforeach()

# The in-process check of tandem_ros (C++20, tandem's DeployPipeline directly): replays a node's ~record.
add_executable(tandem_ros_replay ${CMAKE_CURRENT_SOURCE_DIR}/tandem_ros_replay.cpp)
set_target_properties(tandem_ros_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tandem_ros_replay PRIVATE tandem_deploy)

# ros_pair (tests/ros/ros_pair_test.py): a ROS master on a free loopback port, tandem_ros_sim on Empty and tandem_ros;
# the goal, 20 +- 1 Hz, rejected faults, the tf and the joystick (tests/ros/ros_pair_probe.py, Debian's python3 with
# rospy), in-process equality (tandem_ros_replay) and the watchdog. About 40 s of wall time: the simulator runs in
# real time.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  tandem_test_script(tests/ros/ros_pair_test.py)  # CMakeLists.txt: a missing test script is a configure error
  add_test(NAME ros_pair
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/ros/ros_pair_test.py --bin ${PROJECT_BINARY_DIR}
                   --tandem $<TARGET_FILE:tandem> --src ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/ros_pair)
  # Serial: its assertions are timings (20 +- 1 Hz, the watchdog within 200 ms) of a real-time simulator.
  set_tests_properties(ros_pair PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()
