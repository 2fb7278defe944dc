#include "sim/sim_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

const char* to_string(LocomotionFidelity f) { return choice_name(kLocomotionFidelityNames, f); }

int SimConfig::decimation() const { return static_cast<int>(std::lround(1.0 / (hl_rate_hz * dt))); }

SystemConfig read_system(const YamlMap& m) {
  SystemConfig c;
  TANDEM_SYSTEM_KEYS(TANDEM_CONFIG_READ)
  if (c.L <= c.base_length)
    m.fail("L", fmt::format("must exceed base_length ({}) so the robots do not overlap, got {}", c.base_length, c.L));
  m.finish();
  return c;
}

SimConfig read_sim(const YamlMap& m) {
  SimConfig c;
  TANDEM_SIM_KEYS(TANDEM_CONFIG_READ)
  const double ratio = 1.0 / (c.hl_rate_hz * c.dt);
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    m.fail("hl_rate_hz", fmt::format("must divide the physics rate 1/dt = {} Hz into a whole number of steps, got {}",
                                     1.0 / c.dt, c.hl_rate_hz));
  m.finish();
  return c;
}

namespace {

LowLevelRandomization read_randomization(const YamlMap& m) {
  LowLevelRandomization c;
  TANDEM_LOW_LEVEL_RANDOMIZATION_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

ReliefGovernor read_relief_governor(const YamlMap& m) {
  ReliefGovernor c;
  TANDEM_RELIEF_GOVERNOR_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

LowLevelRelief read_low_level_relief(const YamlMap& m) {
  LowLevelRelief c;
  TANDEM_LOW_LEVEL_RELIEF_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

HeightScanConfig read_height_scan(const YamlMap& m) {
  HeightScanConfig c;
  TANDEM_HEIGHT_SCAN_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "x[0]", c.x[0], "x", c.x[1]);
  require_order(m, "y[0]", c.y[0], "y", c.y[1]);
  m.finish();
  return c;
}

}  // namespace

LocomotionConfig read_locomotion(const YamlMap& m) {
  LocomotionConfig c;
  TANDEM_LOCOMOTION_KEYS(TANDEM_CONFIG_READ)
  c.randomization = read_randomization(m.map("randomization"));
  c.relief = read_low_level_relief(m.map("relief"));
  c.governor = read_relief_governor(m.map("governor"));
  m.finish();
  return c;
}

QuadrupedConfig read_quadruped(const YamlMap& m) {
  QuadrupedConfig c;
  TANDEM_QUADRUPED_KEYS(TANDEM_CONFIG_READ)
  c.height_scan = read_height_scan(m.map("height_scan"));
  require_order(m, "hfe_range[0]", c.hfe_range[0], "hfe_range", c.hfe_range[1]);
  require_order(m, "kfe_range[0]", c.kfe_range[0], "kfe_range", c.kfe_range[1]);
  if (c.kfe_range[1] >= 0.0)
    m.fail("kfe_range", fmt::format("must stay negative (knees bend backward), got upper {}", c.kfe_range[1]));
  if (c.shank_length - c.foot_radius - c.shank_radius <= 0.0)
    m.fail("shank_radius",
           fmt::format("must leave a shank above the foot (shank_length - foot_radius - shank_radius > 0), "
                       "got {} with shank_length {} and foot_radius {}",
                       c.shank_radius, c.shank_length, c.foot_radius));
  const double reach = c.thigh_length + c.shank_length - 0.02;
  if (c.stand_height - c.foot_radius > reach)
    m.fail("stand_height", fmt::format("must leave the knees bent (foot centre within {} m of the hip), got {}", reach,
                                       c.stand_height));
  m.finish();
  return c;
}

GaitConfig read_gait(const YamlMap& m) {
  GaitConfig c;
  TANDEM_GAIT_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> system_keys() { return {TANDEM_SYSTEM_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> sim_keys() { return {TANDEM_SIM_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> locomotion_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_LOCOMOTION_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "randomization.", {TANDEM_LOW_LEVEL_RANDOMIZATION_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "relief.", {TANDEM_LOW_LEVEL_RELIEF_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "governor.", {TANDEM_RELIEF_GOVERNOR_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}
std::vector<ConfigKeyDoc> quadruped_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_QUADRUPED_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "height_scan.", {TANDEM_HEIGHT_SCAN_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}
std::vector<ConfigKeyDoc> gait_keys() { return {TANDEM_GAIT_KEYS(TANDEM_CONFIG_DOC)}; }

}  // namespace tandem
