#pragma once
// Deploy section of the config: the paper's hardware pipeline (Sec. V) — the 20 Hz decision loop and its watchdog,
// the per-robot elevation maps, the command sources and the simulated onboard sensing of `tandem eval
// --perception onboard`. Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.

#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

// clang-format off
/// The keys of `deploy.map`, one line each (core/config_fields.h).
#define TANDEM_DEPLOY_MAP_KEYS(X) \
  X(number, size, Bound::left_open(0.5, 100.0), "side of each robot's square map, centred on the robot, odometry frame [m]") \
  X(number, resolution, Bound::left_open(0.005, 1.0), "cell side [m]") \
  X(number, max_filter_radius, Bound::closed(0.0, 5.0), "an empty cell takes the highest measured height within this radius [m]") \
  X(number, unknown_height, Bound::closed(-10.0, 10.0), "height of cells still empty after the max filter [m]") \
  X(number, update_rate_hz, Bound::left_open(0.0, 1000.0), "elevation-map updates per second (paper: 5 Hz)")
// clang-format on

/// Per-robot elevation maps and the submap the policy sees (paper V: 8 x 8 m at 4 cm, max filter, merge).
struct DeployMapConfig {
  TANDEM_DEPLOY_MAP_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `deploy.joystick`, one line each (core/config_fields.h).
#define TANDEM_DEPLOY_JOYSTICK_KEYS(X) \
  X(number, deadzone, Bound::right_open(0.0, 1.0), "a stick deflection below this norm gives no new direction (the last one is kept)")
// clang-format on

/// The operator's joystick as a command source.
struct DeployJoystickConfig {
  TANDEM_DEPLOY_JOYSTICK_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `deploy.sensing`, one line each (core/config_fields.h).
#define TANDEM_DEPLOY_SENSING_KEYS(X) \
  X(number, latency_s, Bound::closed(0.0, 2.0), "end-to-end delay of every input (paper: 25 + 50 + 25 ms)") \
  X(number, range, Bound::left_open(0.1, 20.0), "depth-sensing range from the camera [m]") \
  X(number, ray_spacing, Bound::left_open(0.01, 2.0), "spacing of the ground grid the depth rays aim at [m]") \
  X(number, camera_height, Bound::left_open(0.0, 5.0), "camera height above the ground [m]") \
  X(number, noise_height, Bound::closed(0.0, 1.0), "std of each sensed height [m]") \
  X(number, robot_height, Bound::left_open(0.0, 5.0), "top of the other robot's body as the rays see it [m]") \
  X(number, pose_drift_xy, Bound::closed(0.0, 1.0), "odometry position random walk [m / sqrt(s)]") \
  X(number, pose_drift_yaw, Bound::closed(0.0, 1.0), "odometry yaw random walk [rad / sqrt(s)]") \
  X(number, pose_noise_xy, Bound::closed(0.0, 1.0), "white noise on each position estimate [m]") \
  X(number, pose_noise_yaw, Bound::closed(0.0, 1.0), "white noise on each yaw estimate [rad]") \
  X(number, twist_noise_lin, Bound::closed(0.0, 2.0), "white noise on each estimated linear velocity [m/s]") \
  X(number, twist_noise_ang, Bound::closed(0.0, 2.0), "white noise on each estimated yaw rate [rad/s]")
// clang-format on

/// Simulated onboard sensing (depth rays from each robot, odometry with drift, end-to-end latency).
struct DeploySensingConfig {
  TANDEM_DEPLOY_SENSING_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `deploy`, one line each (core/config_fields.h).
#define TANDEM_DEPLOY_KEYS(X) \
  X(number, watchdog_max_age_s, Bound::left_open(0.0, 10.0), "a pose or command older than this commands zero velocity [s]") \
  X(number, watchdog_max_map_age_s, Bound::left_open(0.0, 10.0), "a robot's map older than this commands zero velocity [s]") \
  X(number, watchdog_latency_allowance_s, Bound::closed(0.0, 2.0), "the inputs' known transport delay, added to both age limits [s]") \
  X(flag, latency_compensation, "carry each robot's pose forward to the decision time at its own twist")
// clang-format on

/// The deployed loop of paper V.
struct DeployConfig {
  TANDEM_DEPLOY_KEYS(TANDEM_CONFIG_MEMBER)
  DeployMapConfig map;
  DeployJoystickConfig joystick;
  DeploySensingConfig sensing;
};

/// Reads and range-checks the `deploy` section; a bad value is a UserError naming file, line and key.
DeployConfig read_deploy(const YamlMap& m);
/// The `deploy` keys (`map.`, `joystick.`, `sensing.` before the nested maps'), for `tandem check --keys`.
std::vector<ConfigKeyDoc> deploy_keys();

}  // namespace tandem
