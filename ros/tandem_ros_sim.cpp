// tandem_ros_sim: a simulated robot pair for tandem_ros (C++17; tandem only through tandem_bridge.h). Steps tandem's
// MuJoCo world of a scenario at the config's high-level rate in wall-clock time, publishes what two real robots
// would (agent{1,2}/odom as nav_msgs/Odometry in each robot's odometry frame, agent{1,2}/elevation_points as
// sensor_msgs/PointCloud2 at the elevation-map rate, both from tandem's simulated onboard sensing), the scenario's
// waypoints on hl/waypoints (latched, in world = agent 1's odometry frame, the paper's alignment), and applies the
// agent{1,2}/hl_cmd (geometry_msgs/TwistStamped, base frame) it receives. It starts stepping when both robots have
// received a command and exits when the episode ends: 0 on the goal, 1 otherwise.
// Parameters: ~config, ~scenario (default configs/scenarios/empty.yaml), ~seed (0), ~perfect (false: drift and
// noise), ~latency_s (0: extra delay of every published sensor message), ~cmd_timeout_s (0.5: an older command
// applies zero), ~stop_odom_after_s (-1: never; odometry stops after this simulated time, to test the watchdog),
// ~max_time_s (-1: the scenario's own duration), ~log (CSV of every received command, "" none), ~inject_faults_at_s
// (-1: never; at this simulated time one bad message of each kind: NaN and out-of-order odometry, a height map of
// the wrong size, a joystick axis out of range, a cloud without z).
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Joy.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float32MultiArray.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tandem_bridge.h"

namespace tandem_ros {
namespace {

/// `a` expressed in frame `f` (both given in the same parent frame).
Pose2 relative(const Pose2& f, const Pose2& a) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw), dx = a.x - f.x, dy = a.y - f.y;
  return Pose2{c * dx + s * dy, -s * dx + c * dy, std::remainder(a.yaw - f.yaw, 2.0 * M_PI)};
}

geometry_msgs::Quaternion yaw_quaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

/// A cloud of float32 x, y, z points.
sensor_msgs::PointCloud2 to_cloud(const std::vector<HeightPoint>& points) {
  sensor_msgs::PointCloud2 c;
  c.height = 1;
  c.width = static_cast<unsigned>(points.size());
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = names[k];
    f.offset = 4 * k;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.is_bigendian = false;
  c.point_step = 12;
  c.row_step = 12 * c.width;
  c.is_dense = true;
  c.data.resize(c.row_step);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float v[3] = {static_cast<float>(points[i].x), static_cast<float>(points[i].y), points[i].z};
    std::memcpy(c.data.data() + 12 * i, v, 12);
  }
  return c;
}

/// One bad message of each kind the node must reject (counted, never a crash or a NaN command).
void inject_faults(ros::Publisher& odom, ros::Publisher& map, ros::Publisher& joy, ros::Publisher& cloud) {
  const ros::Time now = ros::Time::now();
  nav_msgs::Odometry o;
  o.header.stamp = now;
  o.pose.pose.position.x = std::nan("");
  o.pose.pose.orientation.w = 1.0;
  odom.publish(o);
  o.pose.pose.position.x = 0.0;
  o.header.stamp = now - ros::Duration(1.0);
  odom.publish(o);
  std_msgs::Float32MultiArray m;
  m.data.assign(5, 0.0f);
  map.publish(m);
  sensor_msgs::Joy j;
  j.header.stamp = now;
  j.axes = {0.0f, 3.0f};
  joy.publish(j);
  sensor_msgs::PointCloud2 c = to_cloud({{0.0, 0.0, 0.0f}});
  c.header.stamp = now;
  c.fields.pop_back();
  cloud.publish(c);
  std::printf("tandem_ros_sim: injected 5 faults at wall %.6f\n", ros::WallTime::now().toSec());
}

struct Received {
  Twist2 twist{0.0, 0.0, 0.0};
  ros::WallTime at;
  bool any = false;
};

/// The private parameters (see the file comment).
struct Params {
  std::string config, scenario, log;
  int seed;
  bool perfect;
  double latency, cmd_timeout, stop_odom_after, max_time, faults_at;
};

Params read_params(ros::NodeHandle& pn) {
  Params p;
  if (!pn.getParam("config", p.config)) throw std::runtime_error("the parameter ~config (tandem YAML) is not set");
  pn.param<std::string>("scenario", p.scenario, "configs/scenarios/empty.yaml");
  pn.param<std::string>("log", p.log, "");
  pn.param("seed", p.seed, 0);
  pn.param("perfect", p.perfect, false);
  pn.param("latency_s", p.latency, 0.0);
  pn.param("cmd_timeout_s", p.cmd_timeout, 0.5);
  pn.param("stop_odom_after_s", p.stop_odom_after, -1.0);
  pn.param("max_time_s", p.max_time, -1.0);
  pn.param("inject_faults_at_s", p.faults_at, -1.0);
  return p;
}

nav_msgs::Odometry odometry_msg(int i, const Odometry& o, const ros::Time& stamp) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp;
  m.header.frame_id = "agent" + std::to_string(i + 1) + "/odom";
  m.child_frame_id = "agent" + std::to_string(i + 1) + "/base";
  m.pose.pose.position.x = o.pose_in_odom.x;
  m.pose.pose.position.y = o.pose_in_odom.y;
  m.pose.pose.orientation = yaw_quaternion(o.pose_in_odom.yaw);
  m.twist.twist.linear.x = o.twist_in_base.vx;
  m.twist.twist.linear.y = o.twist_in_base.vy;
  m.twist.twist.angular.z = o.twist_in_base.wz;
  return m;
}

/// The scenario's waypoints in the node's world (agent 1's odometry frame `odom1`, in the simulator's world).
geometry_msgs::PoseArray waypoints_msg(SimPair& sim, const Pose2& odom1) {
  geometry_msgs::PoseArray wp;
  wp.header.stamp = ros::Time::now();
  wp.header.frame_id = "world";
  for (const auto& p : sim.waypoints()) {
    const Pose2 q = relative(odom1, Pose2{p[0], p[1], 0.0});
    geometry_msgs::Pose pose;
    pose.position.x = q.x;
    pose.position.y = q.y;
    pose.orientation.w = 1.0;
    wp.poses.push_back(pose);
  }
  return wp;
}

geometry_msgs::PoseStamped truth_msg(SimPair& sim, const Pose2& odom1, const ros::Time& stamp) {
  geometry_msgs::PoseStamped truth;
  truth.header.stamp = stamp;
  truth.header.frame_id = "world";
  const Pose2 t = relative(odom1, sim.true_object());
  truth.pose.position.x = t.x;
  truth.pose.position.y = t.y;
  truth.pose.orientation = yaw_quaternion(t.yaw);
  return truth;
}

int run(ros::NodeHandle& nh, ros::NodeHandle& pn) {
  const Params prm = read_params(pn);
  SimPair sim(prm.config, prm.scenario, static_cast<unsigned long>(prm.seed), prm.perfect);
  // World of tandem_ros = agent 1's odometry frame; agent 2's odometry frame in it (the paper's alignment when the
  // bases start side by side, both along the object's x) is set as ~world_from_odom2 for the node's launcher.
  const std::array<Pose2, 2> w = sim.world_from_odom();
  const Pose2 odom2 = relative(w[0], w[1]);
  pn.setParam("world_from_odom2", std::vector<double>{odom2.x, odom2.y, odom2.yaw});
  ROS_INFO("tandem_ros_sim: %s, agent 2's odometry frame in agent 1's: (%.4f, %.4f, %.4f)", prm.scenario.c_str(),
           odom2.x, odom2.y, odom2.yaw);
  std::FILE* log = nullptr;
  if (!prm.log.empty()) {
    log = std::fopen(prm.log.c_str(), "w");
    if (log == nullptr) throw std::runtime_error("cannot write " + prm.log);
    std::fprintf(log, "wall_s,agent,stamp_s,vx,vy,wz,sim_t\n");
  }
  std::array<Received, 2> cmd;
  std::array<ros::Publisher, 2> odom_pub, cloud_pub;
  std::array<ros::Subscriber, 2> cmd_sub;
  for (int i = 0; i < 2; ++i) {
    const std::string agent = "agent" + std::to_string(i + 1);
    odom_pub[i] = nh.advertise<nav_msgs::Odometry>(agent + "/odom", 10);
    cloud_pub[i] = nh.advertise<sensor_msgs::PointCloud2>(agent + "/elevation_points", 2);
    cmd_sub[i] = nh.subscribe<
        geometry_msgs::TwistStamped>(agent + "/hl_cmd", 10, [&, i](const geometry_msgs::TwistStamped::ConstPtr& m) {
      cmd[i] = Received{Twist2{m->twist.linear.x, m->twist.linear.y, m->twist.angular.z}, ros::WallTime::now(), true};
      if (log)
        std::fprintf(log, "%.6f,%d,%.6f,%.9g,%.9g,%.9g,%.3f\n", cmd[i].at.toSec(), i + 1, m->header.stamp.toSec(),
                     cmd[i].twist.vx, cmd[i].twist.vy, cmd[i].twist.wz, sim.time());
    });
  }
  ros::Publisher wp_pub = nh.advertise<geometry_msgs::PoseArray>("hl/waypoints", 1, true);
  ros::Publisher truth_pub = nh.advertise<geometry_msgs::PoseStamped>("sim/true_object", 10);
  ros::Publisher map_pub = nh.advertise<std_msgs::Float32MultiArray>("hl/height_map", 2);
  ros::Publisher joy_pub = nh.advertise<sensor_msgs::Joy>("joy", 2);
  wp_pub.publish(waypoints_msg(sim, w[0]));

  // Outgoing sensor messages wait `latency` seconds of wall time (stamped when sensed).
  std::deque<std::pair<ros::WallTime, std::function<void()>>> outbox;
  ros::WallRate rate(1.0 / sim.dt());
  bool stepping = false, running = true, odom_stopped = false, faults_done = prm.faults_at < 0.0;
  while (ros::ok() && running) {
    const ros::Time stamp = ros::Time::now();
    const ros::WallTime release = ros::WallTime::now() + ros::WallDuration(prm.latency);
    if (!odom_stopped && prm.stop_odom_after >= 0.0 && sim.time() >= prm.stop_odom_after) {
      odom_stopped = true;
      std::printf("tandem_ros_sim: odometry stopped at wall %.6f (sim t = %.2f s)\n", ros::WallTime::now().toSec(),
                  sim.time());
    }
    for (int i = 0; i < 2; ++i) {
      const nav_msgs::Odometry m = odometry_msg(i, sim.odometry(i), stamp);
      if (!odom_stopped) outbox.emplace_back(release, [&odom_pub, i, m] { odom_pub[i].publish(m); });
    }
    if (sim.scan_due())
      for (int i = 0; i < 2; ++i) {
        sensor_msgs::PointCloud2 c = to_cloud(sim.scan(i));
        c.header.stamp = stamp;
        c.header.frame_id = "agent" + std::to_string(i + 1) + "/odom";
        outbox.emplace_back(release, [&cloud_pub, i, c] { cloud_pub[i].publish(c); });
      }
    truth_pub.publish(truth_msg(sim, w[0], stamp));
    if (!faults_done && sim.time() >= prm.faults_at) {
      faults_done = true;
      inject_faults(odom_pub[0], map_pub, joy_pub, cloud_pub[0]);
    }
    for (; !outbox.empty() && outbox.front().first <= ros::WallTime::now(); outbox.pop_front()) outbox.front().second();
    rate.sleep();
    ros::spinOnce();
    stepping = stepping || (cmd[0].any && cmd[1].any);
    if (!stepping) continue;
    std::array<Twist2, 2> applied{};
    const ros::WallTime now = ros::WallTime::now();
    for (int i = 0; i < 2; ++i)
      applied[i] = (now - cmd[i].at).toSec() <= prm.cmd_timeout ? cmd[i].twist : Twist2{0.0, 0.0, 0.0};
    running = sim.step(applied) && (prm.max_time < 0.0 || sim.time() < prm.max_time);
  }
  if (log) std::fclose(log);
  const Pose2 end = relative(w[0], sim.true_object());
  std::printf("tandem_ros_sim: episode ended at t = %.2f s, success = %d, object at (%.3f, %.3f, %.3f)\n", sim.time(),
              sim.success() ? 1 : 0, end.x, end.y, end.yaw);
  return sim.success() ? 0 : 1;
}

}  // namespace
}  // namespace tandem_ros

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the log reaches a file (roslaunch, the ros_ test) line by line
  ros::init(argc, argv, "tandem_ros_sim");
  ros::NodeHandle nh, pn("~");
  try {
    return tandem_ros::run(nh, pn);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tandem_ros_sim: %s\n", e.what());
    return 2;
  }
}
