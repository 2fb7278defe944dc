#include "deploy/deploy_config.h"

#include "core/yaml_reader.h"

namespace tandem {

namespace {

DeployMapConfig read_map(const YamlMap& m) {
  DeployMapConfig c;
  c.size = m.number("size", Bound::left_open(0.5, 100.0));
  c.resolution = m.number("resolution", Bound::left_open(0.005, 1.0));
  c.max_filter_radius = m.number("max_filter_radius", Bound::closed(0.0, 5.0));
  c.unknown_height = m.number("unknown_height", Bound::closed(-10.0, 10.0));
  c.update_rate_hz = m.number("update_rate_hz", Bound::left_open(0.0, 1000.0));
  if (c.size / c.resolution > 2000.0)
    m.fail("resolution", "gives more than 2000 x 2000 cells per map; raise it or shrink map.size");
  m.finish();
  return c;
}

DeploySensingConfig read_sensing(const YamlMap& m) {
  DeploySensingConfig c;
  c.latency_s = m.number("latency_s", Bound::closed(0.0, 2.0));
  c.range = m.number("range", Bound::left_open(0.1, 20.0));
  c.ray_spacing = m.number("ray_spacing", Bound::left_open(0.01, 2.0));
  c.camera_height = m.number("camera_height", Bound::left_open(0.0, 5.0));
  c.noise_height = m.number("noise_height", Bound::closed(0.0, 1.0));
  c.robot_height = m.number("robot_height", Bound::left_open(0.0, 5.0));
  c.pose_drift_xy = m.number("pose_drift_xy", Bound::closed(0.0, 1.0));
  c.pose_drift_yaw = m.number("pose_drift_yaw", Bound::closed(0.0, 1.0));
  c.pose_noise_xy = m.number("pose_noise_xy", Bound::closed(0.0, 1.0));
  c.pose_noise_yaw = m.number("pose_noise_yaw", Bound::closed(0.0, 1.0));
  c.twist_noise_lin = m.number("twist_noise_lin", Bound::closed(0.0, 2.0));
  c.twist_noise_ang = m.number("twist_noise_ang", Bound::closed(0.0, 2.0));
  m.finish();
  return c;
}

}  // namespace

DeployConfig read_deploy(const YamlMap& m) {
  DeployConfig c;
  c.watchdog_max_age_s = m.number("watchdog_max_age_s", Bound::left_open(0.0, 10.0));
  c.watchdog_max_map_age_s = m.number("watchdog_max_map_age_s", Bound::left_open(0.0, 10.0));
  c.watchdog_latency_allowance_s = m.number("watchdog_latency_allowance_s", Bound::closed(0.0, 2.0));
  c.latency_compensation = m.boolean("latency_compensation");
  c.map = read_map(m.map("map"));
  const YamlMap joy = m.map("joystick");
  c.joystick.deadzone = joy.number("deadzone", Bound{0.0, 1.0, false, true});
  joy.finish();
  c.sensing = read_sensing(m.map("sensing"));
  m.finish();
  return c;
}

}  // namespace tandem
