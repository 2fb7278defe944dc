#pragma once
// The deployed high level of paper V as one in-process object a ROS node (or the simulator) feeds: plain structs in
// (the two robots' odometry, their height scans or sampled submaps, a waypoint list or joystick axes, every input
// with an explicit stamp [s]), the two base commands out, at 20 Hz. It assembles the observation with the same
// layout and writer as CarryEnv (env/observation.h), runs the frozen actor (core/MlpPolicy), clamps, and a watchdog
// commands zero when a pose or command is older than deploy.watchdog_max_age_s or a map older than
// deploy.watchdog_max_map_age_s, each plus deploy.watchdog_latency_allowance_s (the inputs' known transport delay;
// ages are measured from the sensing stamps). With deploy.latency_compensation each robot's pose is carried forward
// to the decision time at its own twist before the object frame is formed. With observation.motion the pipeline
// also writes the dz channel: from the elevation maps as they were motion_delay_s ago (kept per scan), sampled at
// the current submap's points, or from the caller's direct map, which then carries dz after z. A route (set_route,
// re-planned by the caller from the map it holds) steers the command as CarryEnv::set_route does in training and
// evaluation. Bad input is rejected and counted.
#include <array>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/mlp.h"
#include "deploy/commands.h"
#include "deploy/elevation_map.h"
#include "deploy/object_frame.h"
#include "env/observation.h"

namespace tandem {

/// Why inputs were rejected and decisions stopped, counted since construction.
struct DeployDiagnostics {
  int rejected_non_finite = 0;    ///< NaN or infinite stamp, pose, twist, height or action
  int rejected_out_of_order = 0;  ///< a stamp older than the previous one of the same input
  int rejected_map_size = 0;      ///< a submap whose size is not the layout's
  int rejected_joystick = 0;      ///< a joystick axis outside [-1, 1]
  int rejected_robot_index = 0;   ///< a robot index other than 0 or 1
  int watchdog_stops = 0;         ///< decisions commanded zero because an input was missing or too old
  int invalid_actions = 0;        ///< decisions commanded zero because the policy gave a non-finite action
  int decisions = 0;
  std::string last_reason;  ///< the last rejection or stop, for logs
};

/// The age [s] of every input at one decision (now - its stamp; infinity when never received).
struct InputAges {
  double now;
  std::array<double, 2> robot, map;
  double command;
  /// The oldest pose or command, and the oldest map.
  double max_pose_or_command() const;
  double max_map() const;
  double max() const;
};

/// One decision's output.
struct DeployDecision {
  double stamp;
  bool stopped;  ///< the watchdog (or a non-finite action) commanded zero
  std::array<double, 6>
      action_in_obj;                  ///< the clamped action applied: base 1 then base 2 (v_x, v_y, w_z), object frame
  std::array<Twist2, 2> cmd_in_base;  ///< the two base commands, each in its base frame (the low level's input)
  InputAges ages;
};

/// A policy as the pipeline calls it: one observation in, 6 raw actions out.
using DeployPolicy = std::function<void(const float* obs, float* action)>;

/// The deployed 20 Hz loop.
class DeployPipeline {
 public:
  /// `world_from_odom`: each robot's odometry frame in the shared world (paper_odometry_alignment on hardware).
  DeployPipeline(const Config& cfg, const std::array<SE2, 2>& world_from_odom);

  const ObsLayout& layout() const { return layout_; }
  /// Inputs. Each returns the rejection reason (the input is then ignored and counted) or nullopt.
  std::optional<std::string> set_robot(int i, const RobotEstimate& e);
  /// A height scan of robot i in its odometry frame (from its depth cameras), stamped; the robot's map re-centres
  /// on its latest pose and takes the scan.
  std::optional<std::string> add_scan(int i, double stamp, const std::vector<HeightSample>& scan);
  /// A ready height map in the layout's order (both robots' sampled submaps already merged, or the simulator's
  /// privileged one): the layout's maps() blocks of height_points() cells, z and, with the motion channel, dz after
  /// it. It replaces the elevation maps until maps are cleared by add_scan.
  std::optional<std::string> set_height_map(double stamp, const std::vector<float>& z);
  /// Waypoints in world (waypoint 0 the start); the command source becomes the list (and any route is dropped).
  void set_waypoints(double stamp, std::vector<Vec2> waypoints);
  /// A route in world through the waypoints still ahead (a global planner's points, the object's position first
  /// or not): while the waypoint list is the command source, c_obj aims at route_lookahead_target(...). An empty
  /// route steers straight at the next waypoint again. Non-finite points are rejected.
  std::optional<std::string> set_route(std::vector<Vec2> route, double lookahead);
  /// The operator's stick (forward, left) in [-1, 1]; the command source becomes the joystick.
  std::optional<std::string> set_joystick(double stamp, double forward, double left);

  /// Writes the observation at `now` and returns true, or returns false when the watchdog stops (obs untouched).
  bool observe(double now, float* obs);
  /// Clamps the policy's `raw` action (ignored when observe returned false: pass nullptr) and returns the commands.
  DeployDecision act(double now, const float* raw);
  /// observe + policy + act.
  DeployDecision decide(double now, const DeployPolicy& policy);
  DeployDecision decide(double now, const MlpPolicy& policy);

  const DeployDiagnostics& diagnostics() const { return diag_; }
  /// The ages of every input at every decision so far (drained by the caller).
  std::vector<InputAges> take_age_log();
  /// The object state of the last observation (world frame), for logs and tf.
  const ObjectState& object_state_now() const { return state_; }
  /// The unit command c_obj (object frame) of the last observation.
  const Vec2& c_obj_now() const { return c_obj_; }
  /// True when the joystick is the command source (else the waypoint list, or none yet).
  bool joystick_commands() const { return use_joystick_; }
  /// The waypoint source, when it is the command source (else nullptr).
  const WaypointCommand* waypoints() const { return waypoints_ ? &*waypoints_ : nullptr; }
  const ElevationMap& map(int i) const { return maps_[i]; }
  /// True when the command was reached: the last waypoint of a waypoint list.
  bool goal_reached() const { return waypoints_ && waypoints_->done(); }
  /// Cells of the last observation's height map that no robot had measured (read deploy.map.unknown_height).
  int last_unknown_cells() const { return unknown_cells_; }

 private:
  std::optional<std::string> reject(int& counter, std::string reason);
  InputAges ages(double now) const;
  /// The dz channel from the elevation maps of motion_delay_s ago at the current object frame.
  void write_motion_from_maps(const float* z, float* dz) const;

  /// An elevation map as it was after the scan stamped `stamp`.
  struct MapSnapshot {
    double stamp;
    ElevationMap map;
  };

  Config cfg_;
  ObsLayout layout_;
  std::array<SE2, 2> world_from_odom_;
  std::array<std::optional<RobotEstimate>, 2> robot_;
  std::array<ElevationMap, 2> maps_;
  std::array<double, 2> map_stamp_;
  std::array<std::deque<MapSnapshot>, 2> map_history_;  ///< with the motion channel: the last motion_delay_s of scans
  std::vector<float> direct_map_;
  double direct_map_stamp_;
  bool use_direct_map_ = false;
  std::optional<WaypointCommand> waypoints_;
  std::vector<Vec2> route_;
  double route_lookahead_ = 0.0;
  JoystickCommand joystick_;
  bool use_joystick_ = false;
  double command_stamp_;
  std::array<double, 6> last_action_{};
  TurnFrame turn_;  ///< observation.turn: the frame the policy sees and acts in, as CarryEnv's
  ObjectState state_{};
  Vec2 c_obj_ = Vec2::Zero();
  bool observed_ = false;
  int unknown_cells_ = 0;
  DeployDiagnostics diag_;
  std::vector<InputAges> age_log_;
};

}  // namespace tandem
