#include "bench/locomotion_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/error.h"
#include "core/stats.h"
#include "env/locomotion_env.h"
#include "sim/locomotion.h"
#include "sim/world.h"

namespace tandem {

namespace {

constexpr double kStandBeforeStepS = 1.0;  // standing before each recorded step [s]
constexpr int kTimingRepeats = 2000;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// One robot driven by the frozen policy.
struct Driver {
  Driver(const Config& cfg, std::shared_ptr<const mjModel> proto, std::shared_ptr<const MlpPolicy> p, unsigned seed)
      : policy(std::move(p)), env(cfg, std::move(proto), 0, seed) {
    env.set_disturbances(false);
    env.set_auto_reset(false);
    env.reset(obs.data());
  }
  /// One policy step; true when the robot fell.
  bool step() {
    policy->act(obs.data(), action.data());
    const StepResult r = env.step(action.data(), obs.data());
    return r.terminated;
  }
  void restart(const Twist2& cmd) {
    env.reset(obs.data());
    env.set_fixed_command(cmd);
    env.take_finished_episode();
  }
  std::shared_ptr<const MlpPolicy> policy;
  LocomotionEnv env;
  std::vector<float> obs = std::vector<float>(static_cast<std::size_t>(env.obs_dim()));
  std::array<float, LocomotionLayout::kActionDim> action{};
};

}  // namespace

std::vector<Twist2> locomotion_tracking_commands(double r) {
  std::vector<Twist2> c;
  for (double s : {1.0, 0.5, -0.5, -1.0}) {
    c.push_back({s * r, 0.0, 0.0});
    c.push_back({0.0, s * r, 0.0});
    c.push_back({0.0, 0.0, s * r});
  }
  c.push_back({0.0, 0.0, 0.0});
  for (double sx : {1.0, -1.0})
    for (double sw : {1.0, -1.0}) c.push_back({0.6 * sx * r, 0.4 * r, 0.5 * sw * r});
  return c;
}

namespace {

double component(const Twist2& t, const std::string& axis) {
  return axis == "v_x" ? t.vx : axis == "v_y" ? t.vy : t.wz;
}

}  // namespace

namespace {

/// Steady-state tracking: each command of the grid held `hold_s`, errors after `settle_s`, raw and stride-averaged.
void measure_tracking(Driver& drv, const GaitConfig& gait, const LocomotionBenchOptions& opt,
                      LocomotionBenchResult& r) {
  const double dt = gait.policy_dt;
  double sum_lin = 0.0, sum_ang = 0.0, stride_lin = 0.0, stride_ang = 0.0;
  long samples = 0;
  for (const Twist2& cmd : locomotion_tracking_commands(opt.command_range)) {
    drv.restart(cmd);
    CommandTracking ct;
    ct.command = cmd;
    double e_lin = 0.0, e_ang = 0.0;
    int n = 0;
    std::vector<double> vx, vy, wz;
    const int steps = static_cast<int>(std::lround(opt.hold_s / dt));
    const int settle = static_cast<int>(std::lround(opt.settle_s / dt));
    for (int k = 0; k < steps && !ct.fell; ++k) {
      ct.fell = drv.step();
      if (k < settle || ct.fell) continue;
      const RobotState s = drv.env.robot_state();
      const double el = std::hypot(s.v_base_in_base.x() - cmd.vx, s.v_base_in_base.y() - cmd.vy);
      const double ea = s.w_base_in_base.z() - cmd.wz;
      e_lin += el * el;
      e_ang += ea * ea;
      ct.mean.vx += s.v_base_in_base.x();
      ct.mean.vy += s.v_base_in_base.y();
      ct.mean.wz += s.w_base_in_base.z();
      vx.push_back(s.v_base_in_base.x());
      vy.push_back(s.v_base_in_base.y());
      wz.push_back(s.w_base_in_base.z());
      ++n;
    }
    if (n > 0) {
      const int window = std::max(1, static_cast<int>(std::lround(1.0 / (gait.frequency * dt))));
      const auto ax = centred_moving_average(vx, window), ay = centred_moving_average(vy, window),
                 aw = centred_moving_average(wz, window);
      double sl = 0.0, sa = 0.0;
      for (int k = 0; k < n; ++k) {
        sl += std::pow(ax[k] - cmd.vx, 2) + std::pow(ay[k] - cmd.vy, 2);
        sa += std::pow(aw[k] - cmd.wz, 2);
      }
      ct.stride_rms_lin = std::sqrt(sl / n);
      ct.stride_rms_ang = std::sqrt(sa / n);
      stride_lin += sl;
      stride_ang += sa;
    }
    if (n > 0) {
      ct.rms_lin = std::sqrt(e_lin / n);
      ct.rms_ang = std::sqrt(e_ang / n);
      ct.mean = {ct.mean.vx / n, ct.mean.vy / n, ct.mean.wz / n};
      sum_lin += e_lin;
      sum_ang += e_ang;
      samples += n;
    }
    r.worst_rms_lin = std::max(r.worst_rms_lin, ct.rms_lin);
    r.worst_rms_ang = std::max(r.worst_rms_ang, ct.rms_ang);
    r.tracking.push_back(ct);
  }
  r.rms_lin = samples > 0 ? std::sqrt(sum_lin / samples) : 0.0;
  r.rms_ang = samples > 0 ? std::sqrt(sum_ang / samples) : 0.0;
  r.stride_rms_lin = samples > 0 ? std::sqrt(stride_lin / samples) : 0.0;
  r.stride_rms_ang = samples > 0 ? std::sqrt(stride_ang / samples) : 0.0;
}

/// Step responses from standing: 0.4 and 0.8 (scaled to command_range) on each axis, every policy step.
void measure_step_responses(Driver& drv, double dt, const LocomotionBenchOptions& opt, LocomotionBenchResult& r) {
  for (const char* axis : {"v_x", "v_y", "w_z"})
    for (double mag : {0.4 * opt.command_range / 0.8, opt.command_range}) {
      StepResponse sr;
      sr.axis = axis;
      sr.magnitude = mag;
      drv.restart({});
      const Twist2 cmd{std::string(axis) == "v_x" ? mag : 0.0, std::string(axis) == "v_y" ? mag : 0.0,
                       std::string(axis) == "w_z" ? mag : 0.0};
      const int before = static_cast<int>(std::lround(kStandBeforeStepS / dt));
      const int after = static_cast<int>(std::lround(opt.step_s / dt));
      for (int k = 0; k < before + after; ++k) {
        if (k == before) drv.env.set_fixed_command(cmd);
        if (drv.step()) break;
        const RobotState s = drv.env.robot_state();
        const Twist2 now{s.v_base_in_base.x(), s.v_base_in_base.y(), s.w_base_in_base.z()};
        sr.t.push_back((k + 1 - before) * dt);
        sr.command.push_back(k >= before ? mag : 0.0);
        sr.measured.push_back(component(now, axis));
      }
      r.steps.push_back(sr);
    }
}

/// Falls under random commands, resampled every command_resample_s, over fall_test_s.
void count_falls(Driver& drv, double dt, const LocomotionBenchOptions& opt, LocomotionBenchResult& r) {
  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> u(-opt.command_range, opt.command_range);
  drv.restart({u(rng), u(rng), u(rng)});
  const int steps = static_cast<int>(std::lround(opt.fall_test_s / dt));
  const int resample = std::max(1, static_cast<int>(std::lround(opt.command_resample_s / dt)));
  for (int k = 1; k <= steps; ++k) {
    const bool fell = drv.step();
    const bool over = drv.env.take_finished_episode().has_value();  // fell or timed out (20 s episodes)
    if (fell) ++r.falls;
    if (over)
      drv.restart({u(rng), u(rng), u(rng)});
    else if (k % resample == 0)
      drv.env.set_fixed_command(Twist2{u(rng), u(rng), u(rng)});
  }
  r.fall_test_s = steps * dt;
}

/// Costs: the policy alone, a whole policy step, and bare mj_step of the same world.
void time_costs(Driver& drv, const MlpPolicy& policy, LocomotionBenchResult& r) {
  std::vector<double> us;
  std::array<float, LocomotionLayout::kActionDim> a{};
  for (int k = 0; k < kTimingRepeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    policy.act(drv.obs.data(), a.data());
    us.push_back(1e6 * seconds_since(t0));
  }
  r.policy_us = median(us);
  drv.restart({0.5, 0.0, 0.0});
  const int n = 1000;
  auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) drv.step();
  r.policy_steps_per_s = n / seconds_since(t0);
  mjData* d = mj_copyData(nullptr, drv.env.model(), drv.env.data());
  t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n * r.decimation; ++k) mj_step(drv.env.model(), d);
  r.bare_mj_steps_per_s = n * r.decimation / seconds_since(t0);
  mj_deleteData(d);
}

}  // namespace

LocomotionBenchResult bench_locomotion(const Config& given, std::shared_ptr<const MlpPolicy> policy,
                                       const LocomotionBenchOptions& opt) {
  TANDEM_CHECK(policy != nullptr, "bench_locomotion needs a policy");
  LocomotionBenchResult r;
  // Flat ground, whatever the config's relief curriculum (bench_locomotion_relief walks the relief).
  Config cfg = given;
  cfg.locomotion_task.relief.enabled = false;
  const LocomotionTaskConfig& t = cfg.locomotion_task;
  Driver drv(cfg, locomotion_task_model(cfg), policy, opt.seed);
  const double dt = cfg.gait.policy_dt;
  r.decimation = static_cast<int>(std::lround(cfg.gait.policy_dt / t.physics_dt));

  measure_tracking(drv, cfg.gait, opt, r);
  measure_step_responses(drv, dt, opt, r);
  count_falls(drv, dt, opt, r);
  time_costs(drv, *policy, r);
  return r;
}

std::vector<ReliefCase> locomotion_relief_cases(const Config& cfg, const ReliefBenchOptions& walk) {
  const double slope_deg = walk.slope_deg, stair_rise = walk.stair_rise;
  ReliefTileParams p;
  p.tile_size = cfg.locomotion_task.relief.tile_size;
  p.stair_steps = 8;
  p.stair_run = 0.3;
  p.stair_rise = stair_rise;
  p.slope_deg = slope_deg;
  const long cm = std::lround(100.0 * stair_rise);
  return {{"flat", {ReliefTileType::kFlat, p}},
          {fmt::format("slope_{}deg", std::lround(slope_deg)), {ReliefTileType::kSlope, p}},
          {fmt::format("stairs_up_{}cm", cm), {ReliefTileType::kStairsUp, p}},
          {fmt::format("stairs_down_{}cm", cm), {ReliefTileType::kStairsDown, p}}};
}

std::vector<ReliefTracking> bench_locomotion_relief(const Config& cfg, std::shared_ptr<const MlpPolicy> policy,
                                                    const std::vector<ReliefCase>& cases,
                                                    const ReliefBenchOptions& walk, double settle_s, unsigned seed) {
  TANDEM_CHECK(policy != nullptr, "bench_locomotion_relief needs a policy");
  const double angle = walk.command_angle_deg * M_PI / 180.0;
  const Vec2 along(std::cos(angle), std::sin(angle));
  const Vec2 v_cmd = walk.speed * along;
  const LocomotionTaskConfig& t = cfg.locomotion_task;
  std::size_t slots = 0;
  for (const ReliefCase& c : cases) {
    std::mt19937 rng(seed);
    slots = std::max(slots, relief_tile(c.tile.type, c.tile.params, rng).size());
  }
  const auto proto = compile_mjcf_model(
      locomotion_task_mjcf(cfg.quadruped, cfg.system, t.physics_dt, t.payload, static_cast<int>(slots)));
  const double dt = cfg.gait.policy_dt;
  const int settle = static_cast<int>(std::lround(settle_s / dt));
  const int window = std::max(1, static_cast<int>(std::lround(1.0 / (cfg.gait.frequency * dt))));
  std::vector<ReliefTracking> out;
  for (const ReliefCase& c : cases) {
    Driver drv(cfg, proto, policy, seed);
    drv.env.set_disturbances(walk.pulls);
    drv.env.set_fixed_tile(c.tile);
    ReliefTracking rt;
    rt.name = c.name;
    double sum_stride = 0.0, sum_raw = 0.0, sum_speed = 0.0, climb = 0.0;
    long n = 0, policy_steps = 0, contact_steps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (rt.walked_s < walk.seconds) {
      drv.restart({v_cmd.x(), v_cmd.y(), 0.0});
      const double ground0 = drv.env.ground_height();
      double largest = 0.0;
      std::vector<double> vx, vy;
      bool fell = false, done = false;
      int k = 0;
      for (; !done; ++k) {
        policy->act(drv.obs.data(), drv.action.data());
        const StepResult r = drv.env.step(drv.action.data(), drv.obs.data());
        fell = r.terminated;
        done = r.done();
        contact_steps += drv.env.last_collisions() > 0 ? 1 : 0;
        if (done) break;
        largest = std::max(largest, std::abs(drv.env.ground_height() - ground0));
        if (k < settle) continue;
        const RobotState s = drv.env.robot_state();
        vx.push_back(s.v_base_in_base.x());
        vy.push_back(s.v_base_in_base.y());
      }
      const auto ax = centred_moving_average(vx, window), ay = centred_moving_average(vy, window);
      for (std::size_t j = 0; j < vx.size(); ++j) {
        sum_stride += std::pow(ax[j] - v_cmd.x(), 2) + std::pow(ay[j] - v_cmd.y(), 2);
        sum_raw += std::pow(vx[j] - v_cmd.x(), 2) + std::pow(vy[j] - v_cmd.y(), 2);
        sum_speed += along.x() * vx[j] + along.y() * vy[j];
      }
      n += static_cast<long>(vx.size());
      policy_steps += k + 1;
      rt.walked_s += k * dt;
      rt.falls += fell ? 1 : 0;
      ++rt.episodes;
      climb += largest;
    }
    rt.stride_rms_lin = n > 0 ? std::sqrt(sum_stride / n) : 0.0;
    rt.rms_lin = n > 0 ? std::sqrt(sum_raw / n) : 0.0;
    rt.mean_speed = n > 0 ? sum_speed / n : 0.0;
    rt.mean_climb = rt.episodes > 0 ? climb / rt.episodes : 0.0;
    rt.policy_steps_per_s = policy_steps / seconds_since(t0);
    rt.leg_contact_fraction = policy_steps > 0 ? static_cast<double>(contact_steps) / policy_steps : 0.0;
    out.push_back(rt);
  }
  return out;
}

}  // namespace tandem
