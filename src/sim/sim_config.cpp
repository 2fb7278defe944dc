#include "sim/sim_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

const char* to_string(LocomotionFidelity f) {
  return f == LocomotionFidelity::kFullBody ? "full_body" : "reduced_order";
}

int SimConfig::decimation() const { return static_cast<int>(std::lround(1.0 / (hl_rate_hz * dt))); }

SystemConfig read_system(const YamlMap& m) {
  SystemConfig c;
  c.L = m.number("L", Bound::closed(0.5, 10.0));
  c.bar_radius = m.number("bar_radius", Bound::closed(0.005, 0.2));
  c.bar_mass = m.number("bar_mass", Bound::closed(0.1, 100.0));
  c.bar_height = m.number("bar_height", Bound::closed(0.2, 2.0));
  c.base_length = m.number("base_length", Bound::closed(0.2, 2.0));
  c.base_width = m.number("base_width", Bound::closed(0.1, 1.5));
  c.base_height = m.number("base_height", Bound::closed(0.1, 1.5));
  c.base_thickness = m.number("base_thickness", Bound::closed(0.05, 1.0));
  c.base_mass = m.number("base_mass", Bound::closed(1.0, 500.0));
  if (c.L <= c.base_length)
    m.fail("L", fmt::format("must exceed base_length ({}) so the robots do not overlap, got {}", c.base_length, c.L));
  m.finish();
  return c;
}

SimConfig read_sim(const YamlMap& m) {
  SimConfig c;
  c.dt = m.number("dt", Bound::closed(0.0005, 0.05));
  c.hl_rate_hz = m.number("hl_rate_hz", Bound::closed(1.0, 200.0));
  const double ratio = 1.0 / (c.hl_rate_hz * c.dt);
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    m.fail("hl_rate_hz", fmt::format("must divide the physics rate 1/dt = {} Hz into a whole number of steps, got {}",
                                     1.0 / c.dt, c.hl_rate_hz));
  c.box_slots = m.integer("box_slots", Bound::closed(1, 256));
  c.near_field_radius = m.number("near_field_radius", Bound::left_open(0.0, 50.0));
  c.contact_friction = m.number("contact_friction", Bound::closed(0.0, 10.0));
  m.finish();
  return c;
}

LocomotionConfig read_locomotion(const YamlMap& m) {
  LocomotionConfig c;
  c.model = m.text("model", {"reduced_order", "full_body"}) == "full_body" ? LocomotionFidelity::kFullBody
                                                                           : LocomotionFidelity::kReducedOrder;
  c.policy = m.text("policy");
  c.command_filter_tau = m.number("command_filter_tau", Bound::closed(0.0, 10.0));
  c.command_filter_acc_lin = m.number("command_filter_acc_lin", Bound::left_open(0.0, 100.0));
  c.command_filter_acc_ang = m.number("command_filter_acc_ang", Bound::left_open(0.0, 100.0));
  c.lag_tau_lin = m.number("lag_tau_lin", Bound::closed(0.0, 10.0));
  c.lag_tau_ang = m.number("lag_tau_ang", Bound::closed(0.0, 10.0));
  c.acc_limit_lin = m.number("acc_limit_lin", Bound::left_open(0.0, 100.0));
  c.acc_limit_ang = m.number("acc_limit_ang", Bound::left_open(0.0, 100.0));
  c.kv_lin = m.number("kv_lin", Bound::left_open(0.0, 1000000.0));
  c.kv_ang = m.number("kv_ang", Bound::left_open(0.0, 1000000.0));
  c.force_limit = m.number("force_limit", Bound::left_open(0.0, 100000.0));
  c.torque_limit = m.number("torque_limit", Bound::left_open(0.0, 100000.0));
  c.cmd_noise_lin = m.number("cmd_noise_lin", Bound::closed(0.0, 5.0));
  c.cmd_noise_ang = m.number("cmd_noise_ang", Bound::closed(0.0, 5.0));
  const YamlMap r = m.map("randomization");
  c.randomization.enabled = r.boolean("enabled");
  read_range(r, "lag_tau_lin", c.randomization.lag_tau_lin, Bound::closed(0.0, 10.0));
  read_range(r, "lag_tau_ang", c.randomization.lag_tau_ang, Bound::closed(0.0, 10.0));
  read_range(r, "acc_limit_lin", c.randomization.acc_limit_lin, Bound::left_open(0.0, 100.0));
  read_range(r, "acc_limit_ang", c.randomization.acc_limit_ang, Bound::left_open(0.0, 100.0));
  read_range(r, "cmd_noise_scale", c.randomization.cmd_noise_scale, Bound::closed(0.0, 10.0));
  read_range(r, "latency_s", c.randomization.latency_s, Bound::closed(0.0, 1.0));
  r.finish();
  m.finish();
  return c;
}

QuadrupedConfig read_quadruped(const YamlMap& m) {
  QuadrupedConfig c;
  c.stand_height = m.number("stand_height", Bound::closed(0.1, 2.0));
  c.torso_mass = m.number("torso_mass", Bound::closed(1.0, 500.0));
  read_array(m, "torso_size", c.torso_size, Bound::closed(0.05, 3.0));
  c.hip_x = m.number("hip_x", Bound::closed(0.01, 1.5));
  c.hip_y = m.number("hip_y", Bound::closed(0.01, 1.0));
  c.hip_offset = m.number("hip_offset", Bound::closed(0.0, 0.5));
  c.thigh_length = m.number("thigh_length", Bound::closed(0.05, 1.5));
  c.shank_length = m.number("shank_length", Bound::closed(0.05, 1.5));
  c.hip_mass = m.number("hip_mass", Bound::closed(0.01, 50.0));
  c.thigh_mass = m.number("thigh_mass", Bound::closed(0.01, 50.0));
  c.shank_mass = m.number("shank_mass", Bound::closed(0.01, 50.0));
  c.link_radius = m.number("link_radius", Bound::closed(0.005, 0.3));
  c.foot_radius = m.number("foot_radius", Bound::closed(0.005, 0.3));
  c.foot_friction = m.number("foot_friction", Bound::closed(0.01, 10.0));
  c.haa_range = m.number("haa_range", Bound::left_open(0.0, 3.14159));
  read_array(m, "hfe_range", c.hfe_range, Bound::closed(-3.14159, 3.14159));
  require_order(m, "hfe_range[0]", c.hfe_range[0], "hfe_range", c.hfe_range[1]);
  read_array(m, "kfe_range", c.kfe_range, Bound::closed(-3.14159, 3.14159));
  require_order(m, "kfe_range[0]", c.kfe_range[0], "kfe_range", c.kfe_range[1]);
  if (c.kfe_range[1] >= 0.0)
    m.fail("kfe_range", fmt::format("must stay negative (knees bend backward), got upper {}", c.kfe_range[1]));
  c.armature = m.number("armature", Bound::closed(0.0, 10.0));
  c.joint_damping = m.number("joint_damping", Bound::closed(0.0, 100.0));
  c.kp = m.number("kp", Bound::left_open(0.0, 100000.0));
  c.kd = m.number("kd", Bound::closed(0.0, 10000.0));
  c.torque_limit = m.number("torque_limit", Bound::left_open(0.0, 10000.0));
  c.mount_mass = m.number("mount_mass", Bound::closed(0.01, 50.0));
  c.mount_roll_pitch_limit = m.number("mount_roll_pitch_limit", Bound{0.0, 1.5, true, false});
  c.mount_damping = m.number("mount_damping", Bound::closed(0.0, 100.0));
  const double reach = c.thigh_length + c.shank_length - 0.02;
  if (c.stand_height - c.foot_radius > reach)
    m.fail("stand_height", fmt::format("must leave the knees bent (foot centre within {} m of the hip), got {}", reach,
                                       c.stand_height));
  m.finish();
  return c;
}

GaitConfig read_gait(const YamlMap& m) {
  GaitConfig c;
  c.frequency = m.number("frequency", Bound::left_open(0.0, 10.0));
  c.swing_height = m.number("swing_height", Bound::closed(0.0, 0.5));
  read_array(m, "phase_offsets", c.phase_offsets, Bound::closed(-6.3, 6.3));
  c.step_gain = m.number("step_gain", Bound::closed(0.0, 5.0));
  c.feedback_gain = m.number("feedback_gain", Bound::closed(0.0, 5.0));
  c.feedback_limit = m.number("feedback_limit", Bound::closed(0.0, 1.0));
  c.residual_scale = m.number("residual_scale", Bound::closed(0.0, 3.0));
  c.frequency_scale = m.number("frequency_scale", Bound::closed(0.0, 10.0));
  c.policy_dt = m.number("policy_dt", Bound::closed(0.001, 0.2));
  m.finish();
  return c;
}

}  // namespace tandem
