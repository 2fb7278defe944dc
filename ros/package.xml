<?xml version="1.0"?>
<!-- The ROS 1 package manifest of tandem's nodes, for roslaunch only (no catkin): ros/CMakeLists.txt copies it to
     BUILD/ros_package next to links to the tandem_ros and tandem_ros_sim binaries; with that folder on
     ROS_PACKAGE_PATH, `<node pkg="tandem" type="tandem_ros">` finds them (see ros/tandem_pair.launch). -->
<package format="2">
  <name>tandem</name>
  <version>0.1.0</version>
  <description>tandem's deployed high level (tandem_ros) and its simulated robot pair (tandem_ros_sim)</description>
  <maintainer email="tandem@localhost">tandem</maintainer>
  <license>unspecified</license>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>std_msgs</depend>
</package>
