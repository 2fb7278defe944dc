#include "locomotion_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cmath>
#include <filesystem>

#include "bench/locomotion_bench.h"
#include "cli_util.h"
#include "config/config.h"
#include "core/text.h"
#include "sim/locomotion.h"
#include "viz/curves.h"

namespace tandem::cli {

namespace {

using json = nlohmann::json;

constexpr double kReliefSettleS = 1.0;  // relief walks: from standing to the held speed [s]
constexpr unsigned kReliefSeed = 11;

json step_json(const StepResponse& s) {
  return {{"axis", s.axis}, {"magnitude", s.magnitude}, {"t", s.t}, {"command", s.command}, {"measured", s.measured}};
}

/// The step responses as a table over time (one column pair per response) for draw_series_figure.
TrainingLog step_table(const std::vector<StepResponse>& steps) {
  TrainingLog t;
  t.source = "step responses";
  t.columns = {"t"};
  std::size_t n = 0;
  for (const StepResponse& s : steps) n = std::max(n, s.t.size());
  const StepResponse* longest = nullptr;
  for (const StepResponse& s : steps)
    if (s.t.size() == n) longest = &s;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    t.columns.push_back(fmt::format("cmd{}", k));
    t.columns.push_back(fmt::format("meas{}", k));
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> row{longest->t[i]};
    for (const StepResponse& s : steps) {
      const std::size_t j = std::min(i, s.t.size() - 1);  // a response cut short by a fall holds its last value
      row.push_back(s.command[j]);
      row.push_back(s.measured[j]);
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

int run_bench_locomotion(const std::string& config_path, const std::string& policy_path, double fall_s,
                         const std::string& figure_out, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  const auto policy =
      load_locomotion_policy(policy_path.empty() ? cfg.locomotion.policy : policy_path, cfg.quadruped.height_scan);
  LocomotionBenchOptions opt;
  opt.fall_test_s = fall_s;
  std::fprintf(stderr, "bench locomotion: %zu held commands, 6 step responses, %.0f s of random commands...\n",
               locomotion_tracking_commands(opt.command_range).size(), fall_s);
  const auto t0 = std::chrono::steady_clock::now();
  const LocomotionBenchResult r = bench_locomotion(cfg, policy, opt);
  std::printf("%-22s %-22s %9s %9s %s\n", "command (vx vy wz)", "measured mean", "rms v", "rms w", "");
  json tracking = json::array();
  for (const CommandTracking& c : r.tracking) {
    std::printf("%+5.2f %+5.2f %+5.2f      %+5.2f %+5.2f %+5.2f      %6.3f    %6.3f  %s\n", c.command.vx, c.command.vy,
                c.command.wz, c.mean.vx, c.mean.vy, c.mean.wz, c.rms_lin, c.rms_ang, c.fell ? "FELL" : "");
    tracking.push_back({{"command", {c.command.vx, c.command.vy, c.command.wz}},
                        {"mean", {c.mean.vx, c.mean.vy, c.mean.wz}},
                        {"rms_lin", c.rms_lin},
                        {"rms_ang", c.rms_ang},
                        {"fell", c.fell},
                        {"stride_rms_lin", c.stride_rms_lin},
                        {"stride_rms_ang", c.stride_rms_ang}});
  }
  std::printf("steady-state RMS over all commands: %.3f m/s (worst %.3f), %.3f rad/s (worst %.3f); target <= 0.1\n",
              r.rms_lin, r.worst_rms_lin, r.rms_ang, r.worst_rms_ang);
  std::printf("the same of stride-averaged velocities (one gait cycle): %.3f m/s, %.3f rad/s\n", r.stride_rms_lin,
              r.stride_rms_ang);
  std::printf("falls: %d in %.0f s of random commands (|cmd| <= %.1f, redrawn every %.0f s); target 0\n", r.falls,
              r.fall_test_s, opt.command_range, opt.command_resample_s);
  std::printf(
      "cost: policy %.1f us; %.0f policy steps/s (%d physics steps each) vs bare mj_step %.0f/s = %.0f "
      "policy-step equivalents/s (%.2fx)  [%.0f s]\n",
      r.policy_us, r.policy_steps_per_s, r.decimation, r.bare_mj_steps_per_s, r.bare_mj_steps_per_s / r.decimation,
      r.bare_mj_steps_per_s / r.decimation / r.policy_steps_per_s, since(t0));
  if (!figure_out.empty()) {
    const TrainingLog table = step_table(r.steps);
    std::vector<SeriesPanel> panels;
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      const char* unit = r.steps[k].axis.rfind("w", 0) == 0 ? "rad/s" : "m/s";  // wz is a yaw rate
      panels.push_back(
          {fmt::format("step {} = {:.1f} {} (velocity [{}])", r.steps[k].axis, r.steps[k].magnitude, unit, unit),
           {fmt::format("cmd{}", k), fmt::format("meas{}", k)},
           {"command", "measured (base frame)"}});
    }
    draw_series_figure(table, "t", "time since the step [s]", panels,
                       "step responses of the full-body robot, base frame (blue: command, orange: measured)",
                       figure_out);
    std::printf("wrote %s\n", figure_out.c_str());
  }
  json steps = json::array();
  for (const StepResponse& s : r.steps) steps.push_back(step_json(s));
  emit_json(json_text(json{{"rms_lin", r.rms_lin},
                           {"rms_ang", r.rms_ang},
                           {"stride_rms_lin", r.stride_rms_lin},
                           {"stride_rms_ang", r.stride_rms_ang},
                           {"worst_rms_lin", r.worst_rms_lin},
                           {"worst_rms_ang", r.worst_rms_ang},
                           {"falls", r.falls},
                           {"fall_test_s", r.fall_test_s},
                           {"policy_us", r.policy_us},
                           {"policy_steps_per_s", r.policy_steps_per_s},
                           {"bare_mj_steps_per_s", r.bare_mj_steps_per_s},
                           {"decimation", r.decimation},
                           {"tracking", tracking},
                           {"steps", steps}},
                      2),
            json_out);
  return 0;
}

int run_bench_locomotion_relief(const std::string& config_path, const std::string& policy_path,
                                const ReliefBenchOptions& walk, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  const std::string path = policy_path.empty() ? cfg.locomotion.policy : policy_path;
  const auto policy = load_locomotion_policy(path, cfg.quadruped.height_scan);
  const std::vector<ReliefCase> cases = locomotion_relief_cases(cfg, walk);
  const double speed = walk.speed, seconds = walk.seconds;
  std::fprintf(stderr, "bench locomotion --relief: %zu tiles, %.0f s of walking each at %.2f m/s, %.0f deg%s...\n",
               cases.size(), seconds, speed, walk.command_angle_deg, walk.pulls ? ", pushed and pulled" : "");
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ReliefTracking> r = bench_locomotion_relief(cfg, policy, cases, walk, kReliefSettleS, kReliefSeed);
  std::printf("%-18s %9s %6s %6s %15s %10s %9s %9s %11s %12s\n", "tile", "walked s", "runs", "falls", "stride rms m/s",
              "rms m/s", "speed", "climb m", "leg contact", "steps/s");
  json rows = json::array();
  for (const ReliefTracking& c : r) {
    std::printf("%-18s %9.0f %6d %6d %15.3f %10.3f %9.3f %9.2f %10.1f%% %12.0f\n", c.name.c_str(), c.walked_s,
                c.episodes, c.falls, c.stride_rms_lin, c.rms_lin, c.mean_speed, c.mean_climb,
                100.0 * c.leg_contact_fraction, c.policy_steps_per_s);
    rows.push_back({{"tile", c.name},
                    {"walked_s", c.walked_s},
                    {"episodes", c.episodes},
                    {"falls", c.falls},
                    {"stride_rms_lin", c.stride_rms_lin},
                    {"rms_lin", c.rms_lin},
                    {"mean_speed", c.mean_speed},
                    {"mean_climb", c.mean_climb},
                    {"leg_contact_fraction", c.leg_contact_fraction},
                    {"policy_steps_per_s", c.policy_steps_per_s}});
  }
  std::printf(
      "targets: stride rms <= 0.12 m/s on the 20 deg slope and the 15 cm stairs, 0 falls; steps/s on relief "
      ">= 0.8x flat's  [%.0f s, %s]\n",
      since(t0), path.c_str());
  emit_json(json_text(json{{"policy", path},
                           {"speed", speed},
                           {"seconds", seconds},
                           {"command_angle_deg", walk.command_angle_deg},
                           {"pulls", walk.pulls},
                           {"cases", rows}},
                      2),
            json_out);
  return 0;
}

int run_sysid(const std::string& config_path, const std::string& policy_path, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  const auto policy =
      load_locomotion_policy(policy_path.empty() ? cfg.locomotion.policy : policy_path, cfg.quadruped.height_scan);
  LocomotionBenchOptions opt;
  opt.fall_test_s = 0.0;
  const LocomotionBenchResult r = bench_locomotion(cfg, policy, opt);
  const int window = std::max(1, static_cast<int>(std::lround(1.0 / (cfg.gait.frequency * cfg.gait.policy_dt))));
  const SysIdResult s = fit_reduced_order(r.steps, cfg.gait.policy_dt, window);
  const LocomotionConfig& now = cfg.locomotion;
  std::printf("%-16s %10s %10s\n", "parameter", "fitted", "config");
  std::printf("%-16s %10.3f %10.3f\n", "lag_tau_lin", s.lag_tau_lin, now.lag_tau_lin);
  std::printf("%-16s %10.3f %10.3f\n", "lag_tau_ang", s.lag_tau_ang, now.lag_tau_ang);
  std::printf("%-16s %10.3f %10.3f\n", "acc_limit_lin", s.acc_limit_lin, now.acc_limit_lin);
  std::printf("%-16s %10.3f %10.3f\n", "acc_limit_ang", s.acc_limit_ang, now.acc_limit_ang);
  std::printf("%-16s %10.3f %10.3f\n", "cmd_noise_lin", s.cmd_noise_lin, now.cmd_noise_lin);
  std::printf("%-16s %10.3f %10.3f\n", "cmd_noise_ang", s.cmd_noise_ang, now.cmd_noise_ang);
  std::printf("responses averaged over one stride (%d policy steps = %.2f s) before fitting\n", window,
              window * cfg.gait.policy_dt);
  std::printf("steady-state gain (measured / commanded): linear %.2f, angular %.2f; fit RMS %.3f m/s, %.3f rad/s\n",
              s.gain_lin, s.gain_ang, s.fit_rms_lin, s.fit_rms_ang);
  std::printf(
      "within-stride swing of the raw velocities (std): %.3f m/s, %.3f rad/s (not in the reduced-order model)\n",
      s.stride_std_lin, s.stride_std_ang);
  std::printf(
      "as YAML for locomotion: (configs/paper.yaml)\n  lag_tau_lin: %.2f\n  lag_tau_ang: %.2f\n  acc_limit_lin: "
      "%.1f\n  acc_limit_ang: %.1f\n  cmd_noise_lin: %.3f\n  cmd_noise_ang: %.3f\n",
      s.lag_tau_lin, s.lag_tau_ang, s.acc_limit_lin, s.acc_limit_ang, s.cmd_noise_lin, s.cmd_noise_ang);
  emit_json(json_text(json{{"lag_tau_lin", s.lag_tau_lin},
                           {"lag_tau_ang", s.lag_tau_ang},
                           {"acc_limit_lin", s.acc_limit_lin},
                           {"acc_limit_ang", s.acc_limit_ang},
                           {"cmd_noise_lin", s.cmd_noise_lin},
                           {"cmd_noise_ang", s.cmd_noise_ang},
                           {"gain_lin", s.gain_lin},
                           {"gain_ang", s.gain_ang},
                           {"fit_rms_lin", s.fit_rms_lin},
                           {"fit_rms_ang", s.fit_rms_ang},
                           {"stride_std_lin", s.stride_std_lin},
                           {"stride_std_ang", s.stride_std_ang},
                           {"smoothing_window", window}},
                      2),
            json_out);
  return 0;
}

int run_sysid_relief(const std::string& config_path, const std::string& policy_path, const ReliefBenchOptions& walk,
                     const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  const std::string path = policy_path.empty() ? cfg.locomotion.policy : policy_path;
  const auto policy = load_locomotion_policy(path, cfg.quadruped.height_scan);
  const std::vector<ReliefCase> cases = locomotion_relief_cases(cfg, walk);
  std::fprintf(stderr, "sysid --relief: %zu tiles x head-on and sideways, %.0f s each at %.2f m/s...\n", cases.size(),
               walk.seconds, walk.speed);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ReliefWalk> walks;
  json rows = json::array();
  std::printf("%-18s %9s %9s %6s %12s %9s\n", "tile", "heading", "walked s", "falls", "speed m/s", "falls/m");
  for (const bool sideways : {false, true}) {
    ReliefBenchOptions heading = walk;
    heading.command_angle_deg = sideways ? 90.0 : 0.0;
    const std::vector<ReliefTracking> r =
        bench_locomotion_relief(cfg, policy, cases, heading, kReliefSettleS, kReliefSeed);
    for (std::size_t k = 0; k < r.size(); ++k) {
      const ReliefTileType type = cases[k].tile.type;
      ReliefWalk w;
      TANDEM_CHECK(type != ReliefTileType::kRough, "the relief cases hold no rough tile");
      w.kind = type == ReliefTileType::kFlat    ? GroundKind::kFlat
               : type == ReliefTileType::kSlope ? GroundKind::kSlope
                                                : GroundKind::kStairs;
      w.up = type != ReliefTileType::kStairsDown;
      w.sideways = sideways;
      w.speed = walk.speed;
      w.walked_s = r[k].walked_s;
      w.mean_speed = r[k].mean_speed;
      w.falls = r[k].falls;
      walks.push_back(w);
      const double per_m = w.falls_per_m();
      std::printf("%-18s %9s %9.0f %6d %12.3f %9.4f\n", r[k].name.c_str(), sideways ? "sideways" : "head-on",
                  w.walked_s, w.falls, w.mean_speed, per_m);
      rows.push_back({{"tile", r[k].name},
                      {"sideways", sideways},
                      {"walked_s", w.walked_s},
                      {"falls", w.falls},
                      {"mean_speed", w.mean_speed},
                      {"falls_per_m", per_m}});
    }
  }
  const LowLevelRelief fit = fit_relief_limits(walks, cfg.locomotion.relief);
  const auto list = [](const double* v, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += fmt::format("{}{:.3f}", i ? ", " : "", v[i]);
    return "[" + s + "]";
  };
  std::printf("as YAML for locomotion.relief: (%.0f deg slope, %.0f cm stairs, %s, %.0f s, %s)\n", walk.slope_deg,
              100.0 * walk.stair_rise, walk.pulls ? "pulled" : "no pulls", since(t0), path.c_str());
  std::printf("  slope_gain: %s\n  slope_fall_per_m: %s\n  stairs_gain: %s\n  stairs_fall_per_m: %s\n",
              list(fit.slope_gain, 2).c_str(), list(fit.slope_fall_per_m, 2).c_str(), list(fit.stairs_gain, 4).c_str(),
              list(fit.stairs_fall_per_m, 4).c_str());
  const auto arr = [](const double* v, int n) { return std::vector<double>(v, v + n); };
  emit_json(json_text(json{{"policy", path},
                           {"speed", walk.speed},
                           {"seconds", walk.seconds},
                           {"slope_deg", walk.slope_deg},
                           {"stair_rise", walk.stair_rise},
                           {"pulls", walk.pulls},
                           {"walks", rows},
                           {"slope_gain", arr(fit.slope_gain, 2)},
                           {"slope_fall_per_m", arr(fit.slope_fall_per_m, 2)},
                           {"stairs_gain", arr(fit.stairs_gain, 4)},
                           {"stairs_fall_per_m", arr(fit.stairs_fall_per_m, 4)}},
                      2),
            json_out);
  return 0;
}

}  // namespace tandem::cli
