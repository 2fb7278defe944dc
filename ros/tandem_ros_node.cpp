// tandem_ros: the deployed high level of paper V as a ROS 1 node (C++17; tandem only through tandem_bridge.h).
// Subscribes agent{1,2}/odom (nav_msgs/Odometry: pose in the robot's odometry frame, twist in its base frame),
// agent{1,2}/elevation_points (sensor_msgs/PointCloud2: x, y, z float32 in the robot's odometry frame), joy
// (sensor_msgs/Joy), hl/waypoints (geometry_msgs/PoseArray in world) and hl/height_map (std_msgs/Float32MultiArray:
// a ready submap in the observation's order); publishes agent{1,2}/hl_cmd (geometry_msgs/TwistStamped, base frame)
// at the config's rate (20 Hz), world -> object on tf and /diagnostics (rate, input ages, watchdog, rejections).
// Parameters: ~config (tandem YAML), ~policy (.mlp of `tandem export`), ~world_from_odom1 / ~world_from_odom2
// ([x, y, yaw]; default the paper's alignment), ~world_from_odom2_from (the name of a parameter to wait for, up to
// ~world_from_odom2_wait_s (60 s), and read ~world_from_odom2 from when it is not set, e.g.
// /tandem_ros_sim/world_from_odom2 under roslaunch; "" none), ~latency_allowance_s (the inputs' known transport delay
// the watchdog allows on top of its age limits, s; default deploy.watchdog_latency_allowance_s), ~joy_axis_forward
// (1), ~joy_axis_left (0), ~world_frame ("world"), ~object_frame ("object"), ~record (a text file of every input the
// pipeline was given and every decision, for tandem_ros_replay: L latency allowance, A world_from_odom, then O
// odometry, S scan, M height map, W waypoints, J joystick, D decision lines in the order the node took them; ""
// none), ~record_points (false: scans are recorded by stamp and size only).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Joy.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float32MultiArray.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tandem_bridge.h"

namespace tandem_ros {
namespace {

/// Yaw of a unit quaternion (rotation about z of the ZYX decomposition).
double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

/// `~name` as [x, y, yaw], or `fallback` when unset; a list of another length is an error.
Pose2 pose_param(ros::NodeHandle& pn, const std::string& name, const Pose2& fallback) {
  std::vector<double> v;
  if (!pn.getParam(name, v)) return fallback;
  if (v.size() != 3) throw std::runtime_error("~" + name + " must be [x, y, yaw], got " + std::to_string(v.size()));
  return Pose2{v[0], v[1], v[2]};
}

/// Message faults the node rejects before the pipeline sees them (the pipeline counts its own).
struct NodeCounters {
  int bad_cloud = 0;  ///< a point cloud without float32 x, y, z or with a data size its fields do not give
  int bad_joy = 0;    ///< a joystick message without the configured axes
  int bad_waypoints = 0;
  std::string last_reason;
};

class Node {
 public:
  Node(ros::NodeHandle& nh, ros::NodeHandle& pn) {
    std::string config, policy;
    if (!pn.getParam("config", config)) throw std::runtime_error("the parameter ~config (tandem YAML) is not set");
    if (!pn.getParam("policy", policy)) throw std::runtime_error("the parameter ~policy (.mlp) is not set");
    const std::array<Pose2, 2> paper = Deploy::paper_alignment(config);
    wait_for_alignment(pn);
    const std::array<Pose2, 2> w{pose_param(pn, "world_from_odom1", paper[0]),
                                 pose_param(pn, "world_from_odom2", paper[1])};
    std::optional<double> allowance;
    double a = 0.0;
    if (pn.getParam("latency_allowance_s", a)) allowance = a;
    deploy_ = std::make_unique<Deploy>(config, policy, w, allowance);
    pn.param("joy_axis_forward", joy_forward_, 1);
    pn.param("joy_axis_left", joy_left_, 0);
    pn.param<std::string>("world_frame", world_frame_, "world");
    pn.param<std::string>("object_frame", object_frame_, "object");
    std::string record;
    pn.param<std::string>("record", record, "");
    pn.param("record_points", record_points_, false);
    if (!record.empty()) {
      rec_ = std::fopen(record.c_str(), "w");
      if (rec_ == nullptr) throw std::runtime_error("cannot write ~record " + record);
      std::setvbuf(rec_, nullptr, _IOFBF, 1 << 20);
      std::fprintf(rec_, "L %.17g\n", deploy_->latency_allowance_s());
      std::fprintf(rec_, "A %.17g %.17g %.17g %.17g %.17g %.17g\n", w[0].x, w[0].y, w[0].yaw, w[1].x, w[1].y, w[1].yaw);
    }
    for (int i = 0; i < 2; ++i) {
      const std::string agent = "agent" + std::to_string(i + 1);
      odom_sub_[i] = nh.subscribe<nav_msgs::Odometry>(
          agent + "/odom", 10, [this, i](const nav_msgs::Odometry::ConstPtr& m) { on_odom(i, *m); });
      cloud_sub_[i] = nh.subscribe<sensor_msgs::PointCloud2>(
          agent + "/elevation_points", 2, [this, i](const sensor_msgs::PointCloud2::ConstPtr& m) { on_cloud(i, *m); });
      cmd_pub_[i] = nh.advertise<geometry_msgs::TwistStamped>(agent + "/hl_cmd", 10);
      base_frame_[i] = agent + "/base";
    }
    joy_sub_ = nh.subscribe<sensor_msgs::Joy>("joy", 10, [this](const sensor_msgs::Joy::ConstPtr& m) { on_joy(*m); });
    wp_sub_ = nh.subscribe<geometry_msgs::PoseArray>(
        "hl/waypoints", 1, [this](const geometry_msgs::PoseArray::ConstPtr& m) { on_waypoints(*m); });
    map_sub_ = nh.subscribe<std_msgs::Float32MultiArray>(
        "hl/height_map", 2, [this](const std_msgs::Float32MultiArray::ConstPtr& m) { on_height_map(*m); });
    diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 2);
    timer_ = nh.createTimer(ros::Duration(1.0 / deploy_->rate_hz()), [this](const ros::TimerEvent&) { tick(); });
    diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { publish_diagnostics(); });
    ROS_INFO("tandem_ros: %.1f Hz, watchdog %.3f s (maps %.3f s) + latency allowance %.3f s, config %s, policy %s",
             deploy_->rate_hz(), deploy_->max_age_s(), deploy_->max_map_age_s(), deploy_->latency_allowance_s(),
             config.c_str(), policy.c_str());
  }

  /// Prints the counters (the ros_ test reads them) and flushes the record.
  ~Node() {
    const Counters c = deploy_->counters();
    std::printf(
        "tandem_ros: decisions %d, watchdog_stops %d, invalid_actions %d, rejected_non_finite %d, "
        "rejected_out_of_order %d, rejected_map_size %d, rejected_joystick %d, rejected_cloud %d, goal_reached %d\n",
        c.decisions, c.watchdog_stops, c.invalid_actions, c.rejected_non_finite, c.rejected_out_of_order,
        c.rejected_map_size, c.rejected_joystick + node_.bad_joy, node_.bad_cloud, deploy_->goal_reached() ? 1 : 0);
    if (rec_) std::fclose(rec_);
  }
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

 private:
  /// With ~world_from_odom2 unset and ~world_from_odom2_from naming a parameter, waits for that parameter (set by
  /// the simulator once its world is built) and copies it to ~world_from_odom2.
  static void wait_for_alignment(ros::NodeHandle& pn) {
    std::string from;
    pn.param<std::string>("world_from_odom2_from", from, "");
    if (from.empty() || pn.hasParam("world_from_odom2")) return;
    double wait_s = 60.0;
    pn.param("world_from_odom2_wait_s", wait_s, 60.0);
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wait_s);
    std::vector<double> v;
    while (!ros::param::get(from, v)) {
      if (!ros::ok() || ros::WallTime::now() > until)
        throw std::runtime_error("the parameter " + from + " (~world_from_odom2_from) was not set within " +
                                 std::to_string(wait_s) + " s");
      ros::WallDuration(0.1).sleep();
    }
    pn.setParam("world_from_odom2", v);
    ROS_INFO("tandem_ros: ~world_from_odom2 from %s", from.c_str());
  }

  void note(const std::string& why) {
    if (!why.empty()) ROS_WARN_THROTTLE(1.0, "tandem_ros: rejected: %s", why.c_str());
  }

  void on_odom(int i, const nav_msgs::Odometry& m) {
    const Odometry o{m.header.stamp.toSec(),
                     Pose2{m.pose.pose.position.x, m.pose.pose.position.y, yaw_of(m.pose.pose.orientation)},
                     Twist2{m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.angular.z}};
    if (rec_)
      std::fprintf(rec_, "O %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", i, o.stamp, o.pose_in_odom.x,
                   o.pose_in_odom.y, o.pose_in_odom.yaw, o.twist_in_base.vx, o.twist_in_base.vy, o.twist_in_base.wz);
    note(deploy_->set_odometry(i, o));
  }

  void on_cloud(int i, const sensor_msgs::PointCloud2& m) {
    int ox = -1, oy = -1, oz = -1;
    for (const sensor_msgs::PointField& f : m.fields) {
      if (f.datatype != sensor_msgs::PointField::FLOAT32 || f.count != 1) continue;
      if (f.name == "x") ox = static_cast<int>(f.offset);
      if (f.name == "y") oy = static_cast<int>(f.offset);
      if (f.name == "z") oz = static_cast<int>(f.offset);
    }
    const std::size_t n = static_cast<std::size_t>(m.width) * m.height;
    const int top = std::max(ox, std::max(oy, oz));
    if (ox < 0 || oy < 0 || oz < 0 || m.is_bigendian || m.point_step < static_cast<unsigned>(top + 4) ||
        m.row_step != m.width * m.point_step || m.data.size() != static_cast<std::size_t>(m.row_step) * m.height) {
      ++node_.bad_cloud;
      node_.last_reason = "agent" + std::to_string(i + 1) + " point cloud without float32 x, y, z or of wrong size";
      note(node_.last_reason);
      return;
    }
    std::vector<HeightPoint> points(n);
    for (std::size_t k = 0; k < n; ++k) {
      const unsigned char* p = m.data.data() + k * m.point_step;
      float x, y, z;
      std::memcpy(&x, p + ox, 4);
      std::memcpy(&y, p + oy, 4);
      std::memcpy(&z, p + oz, 4);
      points[k] = HeightPoint{x, y, z};
    }
    cloud_points_[i] = static_cast<int>(n);
    if (rec_) {
      std::fprintf(rec_, "S %d %.17g %zu", i, m.header.stamp.toSec(), record_points_ ? n : std::size_t{0});
      if (record_points_)
        for (const HeightPoint& p : points) std::fprintf(rec_, " %.9g %.9g %.9g", p.x, p.y, p.z);
      std::fputc('\n', rec_);
    }
    note(deploy_->add_scan(i, m.header.stamp.toSec(), points));
  }

  void on_joy(const sensor_msgs::Joy& m) {
    const int need = std::max(joy_forward_, joy_left_);
    if (joy_forward_ < 0 || joy_left_ < 0 || static_cast<int>(m.axes.size()) <= need) {
      ++node_.bad_joy;
      node_.last_reason = "joy message of " + std::to_string(m.axes.size()) + " axes";
      note(node_.last_reason);
      return;
    }
    // joy_node leaves the stamp zero unless asked: such a reading is as old as its arrival.
    const double stamp = m.header.stamp.isZero() ? ros::Time::now().toSec() : m.header.stamp.toSec();
    if (rec_) std::fprintf(rec_, "J %.17g %.9g %.9g\n", stamp, m.axes[joy_forward_], m.axes[joy_left_]);
    note(deploy_->set_joystick(stamp, m.axes[joy_forward_], m.axes[joy_left_]));
  }

  void on_waypoints(const geometry_msgs::PoseArray& m) {
    std::vector<std::array<double, 2>> w;
    for (const geometry_msgs::Pose& p : m.poses) w.push_back({p.position.x, p.position.y});
    const double stamp = m.header.stamp.isZero() ? ros::Time::now().toSec() : m.header.stamp.toSec();
    if (rec_) {
      std::fprintf(rec_, "W %.17g %zu", stamp, w.size());
      for (const auto& p : w) std::fprintf(rec_, " %.17g %.17g", p[0], p[1]);
      std::fputc('\n', rec_);
    }
    const std::string why = deploy_->set_waypoints(stamp, w);
    if (!why.empty()) {
      ++node_.bad_waypoints;
      node_.last_reason = why;
    }
    note(why);
  }

  void on_height_map(const std_msgs::Float32MultiArray& m) {
    const double stamp = ros::Time::now().toSec();
    if (rec_) {
      std::fprintf(rec_, "M %.17g %zu", stamp, m.data.size());
      for (const float z : m.data) std::fprintf(rec_, " %.9g", z);
      std::fputc('\n', rec_);
    }
    note(deploy_->set_height_map(stamp, m.data));
  }

  void tick() {
    const ros::Time now = ros::Time::now();
    const Decision d = deploy_->decide(now.toSec());
    last_ = d;
    if (rec_)
      std::fprintf(rec_, "D %.17g %d %.9g %.9g %.9g %.9g %.9g %.9g\n", now.toSec(), d.stopped ? 1 : 0,
                   d.cmd_in_base[0].vx, d.cmd_in_base[0].vy, d.cmd_in_base[0].wz, d.cmd_in_base[1].vx,
                   d.cmd_in_base[1].vy, d.cmd_in_base[1].wz);
    stamps_.push_back(now.toSec());
    while (!stamps_.empty() && stamps_.front() < now.toSec() - 1.0) stamps_.pop_front();
    for (int i = 0; i < 2; ++i) {
      geometry_msgs::TwistStamped t;
      t.header.stamp = now;
      t.header.frame_id = base_frame_[i];
      t.twist.linear.x = d.cmd_in_base[i].vx;
      t.twist.linear.y = d.cmd_in_base[i].vy;
      t.twist.angular.z = d.cmd_in_base[i].wz;
      cmd_pub_[i].publish(t);
    }
    if (!d.stopped) {
      geometry_msgs::TransformStamped tf;
      tf.header.stamp = now;
      tf.header.frame_id = world_frame_;
      tf.child_frame_id = object_frame_;
      tf.transform.translation.x = d.object_in_world.x;
      tf.transform.translation.y = d.object_in_world.y;
      tf.transform.rotation.z = std::sin(0.5 * d.object_in_world.yaw);
      tf.transform.rotation.w = std::cos(0.5 * d.object_in_world.yaw);
      tf_.sendTransform(tf);
    }
  }

  static diagnostic_msgs::KeyValue kv(const std::string& key, double value) {
    diagnostic_msgs::KeyValue k;
    k.key = key;
    std::ostringstream s;
    s << value;
    k.value = s.str();
    return k;
  }

  void publish_diagnostics() {
    diagnostic_msgs::DiagnosticArray a;
    a.header.stamp = ros::Time::now();
    diagnostic_msgs::DiagnosticStatus s;
    s.name = "tandem_ros: deploy";
    s.hardware_id = "tandem";
    const Counters c = deploy_->counters();
    const bool stopped = !last_.has_value() || last_->stopped;
    s.level = stopped ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
    s.message = stopped ? "watchdog: commanding zero" : "running";
    s.values.push_back(kv("rate_hz", static_cast<double>(stamps_.size())));
    if (last_) {
      s.values.push_back(kv("age_odom1_s", last_->ages.robot[0]));
      s.values.push_back(kv("age_odom2_s", last_->ages.robot[1]));
      s.values.push_back(kv("age_map1_s", last_->ages.map[0]));
      s.values.push_back(kv("age_map2_s", last_->ages.map[1]));
      s.values.push_back(kv("age_command_s", last_->ages.command));
    }
    s.values.push_back(kv("watchdog_stopped", stopped ? 1.0 : 0.0));
    s.values.push_back(kv("latency_allowance_s", deploy_->latency_allowance_s()));
    diagnostic_msgs::KeyValue source;
    source.key = "command_source";
    source.value = deploy_->command_source();
    s.values.push_back(source);
    if (last_ && !last_->stopped) {
      s.values.push_back(kv("c_obj_x", last_->c_obj[0]));
      s.values.push_back(kv("c_obj_y", last_->c_obj[1]));
    }
    s.values.push_back(kv("decisions", c.decisions));
    s.values.push_back(kv("watchdog_stops", c.watchdog_stops));
    s.values.push_back(kv("invalid_actions", c.invalid_actions));
    s.values.push_back(kv("rejected_non_finite", c.rejected_non_finite));
    s.values.push_back(kv("rejected_out_of_order", c.rejected_out_of_order));
    s.values.push_back(kv("rejected_map_size", c.rejected_map_size));
    s.values.push_back(kv("rejected_joystick", c.rejected_joystick + node_.bad_joy));
    s.values.push_back(kv("rejected_cloud", node_.bad_cloud));
    s.values.push_back(kv("cloud_points1", cloud_points_[0]));
    s.values.push_back(kv("cloud_points2", cloud_points_[1]));
    s.values.push_back(kv("rejected_waypoints", node_.bad_waypoints));
    s.values.push_back(kv("goal_reached", deploy_->goal_reached() ? 1.0 : 0.0));
    diagnostic_msgs::KeyValue why;
    why.key = "last_reason";
    why.value = c.last_reason.empty() ? node_.last_reason : c.last_reason;
    s.values.push_back(why);
    a.status.push_back(s);
    diag_pub_.publish(a);
  }

  std::unique_ptr<Deploy> deploy_;
  int joy_forward_ = 1, joy_left_ = 0;
  std::string world_frame_, object_frame_;
  std::array<std::string, 2> base_frame_;
  std::array<ros::Subscriber, 2> odom_sub_, cloud_sub_;
  ros::Subscriber joy_sub_, wp_sub_, map_sub_;
  std::array<ros::Publisher, 2> cmd_pub_;
  ros::Publisher diag_pub_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Timer timer_, diag_timer_;
  std::deque<double> stamps_;
  std::optional<Decision> last_;
  NodeCounters node_;
  std::array<int, 2> cloud_points_{};
  std::FILE* rec_ = nullptr;  ///< ~record, flushed when the node shuts down (SIGINT)
  bool record_points_ = false;
};

}  // namespace
}  // namespace tandem_ros

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the log reaches a file (roslaunch, the ros_ test) line by line
  ros::init(argc, argv, "tandem_ros");
  ros::NodeHandle nh, pn("~");
  try {
    tandem_ros::Node node(nh, pn);
    ros::spin();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tandem_ros: %s\n", e.what());
    return 2;
  }
  return 0;
}
