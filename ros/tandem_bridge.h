#pragma once
// The plain C++17 interface between the ROS 1 adapters (tandem_ros, tandem_ros_sim) and tandem. ROS 1's generated
// message headers do not compile as C++20 with GCC 12 (std::allocator<void>::rebind, removed in C++20) and tandem's
// headers need C++20 (std::numbers, std::source_location), so the ROS translation units are C++17 and see only this
// header: standard types, no tandem or ROS type. tandem_bridge.cpp (C++20) implements it over src/deploy and env.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tandem_ros {

/// A planar pose (x, y [m], yaw [rad]).
struct Pose2 {
  double x, y, yaw;
};

/// A planar twist (vx, vy [m/s], wz [rad/s]).
struct Twist2 {
  double vx, vy, wz;
};

/// One robot's odometry as nav_msgs/Odometry carries it: pose in its odometry frame, twist in its base frame.
struct Odometry {
  double stamp;  ///< [s]
  Pose2 pose_in_odom;
  Twist2 twist_in_base;
};

/// One measured height at a point of a robot's odometry frame (a sensor_msgs/PointCloud2 point).
struct HeightPoint {
  double x, y;
  float z;
};

/// The age [s] of every input at one decision (infinity when never received).
struct Ages {
  std::array<double, 2> robot, map;
  double command;
};

/// One 20 Hz decision: the two base commands (each in its base frame), or zero when stopped.
struct Decision {
  double stamp;  ///< [s]
  bool stopped;  ///< the watchdog (or a non-finite action) commanded zero
  std::array<Twist2, 2> cmd_in_base;
  std::array<double, 6> action_in_obj;  ///< base 1 then base 2 (v_x, v_y, w_z), object frame
  Ages ages;
  Pose2 object_in_world;  ///< the object frame of this decision (valid when not stopped)
  std::array<double, 2>
      c_obj;  ///< the unit command of this decision's observation, object frame (valid when not stopped)
};

/// The pipeline's rejection and watchdog counters (tandem::DeployDiagnostics).
struct Counters {
  int rejected_non_finite, rejected_out_of_order, rejected_map_size, rejected_joystick, rejected_robot_index;
  int watchdog_stops, invalid_actions, decisions;
  std::string last_reason;
};

/// The deployed high level of paper V (tandem::DeployPipeline) with its frozen actor (a tandem .mlp file).
class Deploy {
 public:
  /// Reads the config YAML at `config_path` and the frozen actor at `policy_path`; `world_from_odom`: each robot's
  /// odometry frame in the shared world; `latency_allowance_s`: the watchdog's allowance for the inputs' transport
  /// delay [s] in [0, 2] (nullopt: deploy.watchdog_latency_allowance_s). Bad files or values throw
  /// std::runtime_error (tandem::UserError) with the reason.
  Deploy(const std::string& config_path, const std::string& policy_path, const std::array<Pose2, 2>& world_from_odom,
         std::optional<double> latency_allowance_s = std::nullopt);
  ~Deploy();
  Deploy(const Deploy&) = delete;
  Deploy& operator=(const Deploy&) = delete;

  /// The paper's odometry alignment for the config's bar length L: agent 1's odometry frame is world, agent 2's is
  /// world translated by +L along y.
  static std::array<Pose2, 2> paper_alignment(const std::string& config_path);
  /// The decision rate of the config (sim.hl_rate_hz, the paper's 20 Hz) [Hz].
  double rate_hz() const;
  /// The watchdog's age limits [s] (deploy.watchdog_max_age_s, deploy.watchdog_max_map_age_s), before the allowance.
  double max_age_s() const;
  double max_map_age_s() const;
  /// The allowance [s] added to both limits (the constructor's, else deploy.watchdog_latency_allowance_s).
  double latency_allowance_s() const;
  /// The observation's height-map cell count (a ready submap must have this many points).
  int height_points() const;

  /// Inputs; each returns "" when taken, else the reason it was rejected (counted).
  std::string set_odometry(int robot, const Odometry& odom);
  std::string add_scan(int robot, double stamp, const std::vector<HeightPoint>& points);
  std::string set_height_map(double stamp, const std::vector<float>& z);
  std::string set_waypoints(double stamp, const std::vector<std::array<double, 2>>& waypoints_in_world);
  std::string set_joystick(double stamp, double forward, double left);

  /// One decision at `now` [s].
  Decision decide(double now);
  Counters counters() const;
  /// True when the last waypoint of the waypoint command was reached.
  bool goal_reached() const;
  /// The command source: "joystick", "waypoints" or "none" (nothing received yet).
  std::string command_source() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The simulated robot pair (tandem's MuJoCo world of a scenario, stepped at the config's high-level rate): what two
/// real robots would publish (onboard odometry and depth scans, tandem::OnboardSensing) and the base commands applied.
class SimPair {
 public:
  /// `scenario_path`: a scenario YAML (configs/scenarios/*.yaml); `perfect`: no odometry drift or sensing noise.
  SimPair(const std::string& config_path, const std::string& scenario_path, unsigned long seed, bool perfect);
  ~SimPair();
  SimPair(const SimPair&) = delete;
  SimPair& operator=(const SimPair&) = delete;

  /// The high-level step [s] (1 / sim.hl_rate_hz).
  double dt() const;
  /// Simulated time since the episode started [s].
  double time() const;
  /// Each robot's odometry frame in the simulator's world at the start (what the paper's alignment establishes).
  std::array<Pose2, 2> world_from_odom() const;
  /// The scenario's waypoints in the simulator's world (waypoint 0 the start).
  std::vector<std::array<double, 2>> waypoints() const;
  /// Robot i's odometry now (drift and noise unless perfect).
  Odometry odometry(int robot);
  /// Robot i's depth scan now, in its odometry frame.
  std::vector<HeightPoint> scan(int robot);
  /// True when a scan is due at the config's elevation-map rate (deploy.map.update_rate_hz) this step.
  bool scan_due() const;
  /// Applies the two base commands (each in its base frame) for one high-level step; returns false when the
  /// episode ended (goal, failure or time out).
  bool step(const std::array<Twist2, 2>& cmd_in_base);
  /// The simulator's true object pose in its world.
  Pose2 true_object() const;
  /// True when the episode ended by reaching the last waypoint.
  bool success() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tandem_ros
