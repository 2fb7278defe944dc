#pragma once
// Deploy section of the config: the paper's hardware pipeline (Sec. V) — the 20 Hz decision loop and its watchdog,
// the per-robot elevation maps, the command sources and the simulated onboard sensing of `tandem eval
// --perception onboard`. The struct holds no defaults: configs/paper.yaml does, the reader below checks ranges.

namespace tandem {

class YamlMap;

/// Per-robot elevation maps and the submap the policy sees (paper V: 8 x 8 m at 4 cm, max filter, merge).
struct DeployMapConfig {
  double size;               ///< side of each robot's square map, centred on the robot, odometry frame [m]
  double resolution;         ///< cell side [m]
  double max_filter_radius;  ///< an empty cell takes the highest measured height within this radius [m]
  double unknown_height;     ///< height of cells still empty after the max filter [m]
  double update_rate_hz;     ///< elevation-map updates per second (paper: 5 Hz)
};

/// The operator's joystick as a command source.
struct DeployJoystickConfig {
  double deadzone;  ///< a stick deflection below this norm gives no new direction (the last one is kept)
};

/// Simulated onboard sensing (depth rays from each robot, odometry with drift, end-to-end latency).
struct DeploySensingConfig {
  double latency_s;        ///< end-to-end delay of every input (paper: 25 + 50 + 25 ms)
  double range;            ///< depth-sensing range from the camera [m]
  double ray_spacing;      ///< spacing of the ground grid the depth rays aim at [m]
  double camera_height;    ///< camera height above the ground [m]
  double noise_height;     ///< std of each sensed height [m]
  double robot_height;     ///< top of the other robot's body as the rays see it [m]
  double pose_drift_xy;    ///< odometry position random walk [m / sqrt(s)]
  double pose_drift_yaw;   ///< odometry yaw random walk [rad / sqrt(s)]
  double pose_noise_xy;    ///< white noise on each position estimate [m]
  double pose_noise_yaw;   ///< white noise on each yaw estimate [rad]
  double twist_noise_lin;  ///< white noise on each estimated linear velocity [m/s]
  double twist_noise_ang;  ///< white noise on each estimated yaw rate [rad/s]
};

/// The deployed loop of paper V.
struct DeployConfig {
  double watchdog_max_age_s;            ///< a pose or command older than this commands zero velocity [s]
  double watchdog_max_map_age_s;        ///< a robot's map older than this commands zero velocity [s]
  double watchdog_latency_allowance_s;  ///< the inputs' known transport delay, added to both age limits [s]
  bool latency_compensation;            ///< carry each robot's pose forward to the decision time at its own twist
  DeployMapConfig map;
  DeployJoystickConfig joystick;
  DeploySensingConfig sensing;
};

/// Reads and range-checks the `deploy` section; a bad value is a UserError naming file, line and key.
DeployConfig read_deploy(const YamlMap& m);

}  // namespace tandem
