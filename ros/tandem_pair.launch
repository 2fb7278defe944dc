<!--
  tandem_pair.launch: the simulated robot pair tandem_ros_sim on a scenario and the node tandem_ros next to it, as
  ros/tandem_ros_pair.sh starts them. roslaunch starts its own master when none answers on the port.

    ROS_PACKAGE_PATH=BUILD/ros_package roslaunch -p 11391 ros/tandem_pair.launch policy:=$PWD/X.mlp \
      [scenario:=ABS.yaml] [config:=ABS.yaml] [latency_s:=0.1] [latency_allowance_s:=0.1]

  BUILD/ros_package (made by ros/CMakeLists.txt) holds ros/package.xml and links to BUILD's tandem_ros and
  tandem_ros_sim: roslaunch finds a node only through a package on ROS_PACKAGE_PATH (Debian's ROS 1 has no catkin
  workspace here). X.mlp: the .mlp export of a policy (`tandem export`, README). Pass absolute paths (the
  nodes run in ROS_HOME). latency_s: the simulator's extra delay of every sensor message, s; latency_allowance_s:
  the node's watchdog allowance on top of deploy.watchdog_max_age_s / _max_map_age_s, s ("": the config's
  deploy.watchdog_latency_allowance_s). The node waits for the simulator's /tandem_ros_sim/world_from_odom2 (agent
  2's odometry frame in agent 1's). The launch ends when the episode does (the simulator is required): its last
  line says "success = 1" on the goal.
-->
<launch>
  <arg name="config" default="$(dirname)/../configs/paper.yaml"/>
  <arg name="policy"/>
  <arg name="scenario" default="$(dirname)/../configs/scenarios/empty.yaml"/>
  <arg name="latency_s" default="0.0"/>
  <arg name="latency_allowance_s" default=""/>

  <node pkg="tandem" type="tandem_ros_sim" name="tandem_ros_sim" required="true" clear_params="true" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="latency_s" type="double" value="$(arg latency_s)"/>
  </node>

  <node pkg="tandem" type="tandem_ros" name="tandem_ros" clear_params="true" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="world_from_odom2_from" value="/tandem_ros_sim/world_from_odom2"/>
    <param if="$(eval arg('latency_allowance_s') != '')" name="latency_allowance_s" type="double"
           value="$(arg latency_allowance_s)"/>
  </node>
</launch>
