// tandem_bridge.h over src/deploy (DeployPipeline, OnboardSensing) and src/env (CarryEnv on a scenario): C++20, the
// one translation unit of the ROS adapters that includes tandem headers.
#include "tandem_bridge.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/error.h"
#include "core/io.h"
#include "core/mlp.h"
#include "deploy/pipeline.h"
#include "deploy/sim_sensing.h"
#include "env/carry_env.h"
#include "env/episode_source.h"
#include "scenarios/scenario.h"

namespace tandem_ros {

namespace {

tandem::SE2 to_se2(const Pose2& p) { return tandem::SE2{p.x, p.y, p.yaw}; }
Pose2 to_pose(const tandem::SE2& p) { return Pose2{p.x, p.y, p.yaw}; }
Twist2 to_twist(const tandem::Twist2& t) { return Twist2{t.vx, t.vy, t.wz}; }
std::string reason(const std::optional<std::string>& why) { return why.value_or(std::string()); }

/// A relative input path that does not exist here is read from the source tree (as the CLI's resolve_input).
std::string resolve(const std::string& path) { return tandem::resolve_input_path(path, TANDEM_SOURCE_DIR); }

/// The config at `path` with `overrides` (the CLI's --set) and its locomotion policy resolved like the CLI's.
tandem::Config load(const std::string& path, const std::vector<std::string>& overrides = {}) {
  tandem::Config cfg = tandem::load_config(resolve(path), overrides);
  cfg.locomotion.policy = resolve(cfg.locomotion.policy);
  return cfg;
}

}  // namespace

struct Deploy::Impl {
  tandem::Config cfg;
  tandem::MlpPolicy policy;
  tandem::DeployPipeline pipeline;
  Impl(const tandem::Config& c, tandem::MlpPolicy p, const std::array<tandem::SE2, 2>& w)
      : cfg(c), policy(std::move(p)), pipeline(c, w) {}
};

Deploy::Deploy(const std::string& config_path, const std::string& policy_path,
               const std::array<Pose2, 2>& world_from_odom, std::optional<double> latency_allowance_s) {
  // The allowance goes through the config reader as a --set, so its range check is the reader's.
  std::vector<std::string> overrides;
  if (latency_allowance_s)
    overrides.push_back(fmt::format("deploy.watchdog_latency_allowance_s={}", *latency_allowance_s));
  const tandem::Config cfg = load(config_path, overrides);
  tandem::MlpPolicy policy = tandem::MlpPolicy::load(resolve(policy_path));
  impl_ = std::make_unique<Impl>(cfg, std::move(policy),
                                 std::array<tandem::SE2, 2>{to_se2(world_from_odom[0]), to_se2(world_from_odom[1])});
  const tandem::ObsLayout& layout = impl_->pipeline.layout();
  if (impl_->policy.obs_dim() != layout.dim() || impl_->policy.action_dim() != 6)
    throw tandem::UserError(policy_path + ": the policy takes " + std::to_string(impl_->policy.obs_dim()) +
                            " observations and gives " + std::to_string(impl_->policy.action_dim()) +
                            " actions, the config's layout has " + std::to_string(layout.dim()) + " and 6");
}

Deploy::~Deploy() = default;

std::array<Pose2, 2> Deploy::paper_alignment(const std::string& config_path) {
  const std::array<tandem::SE2, 2> w = tandem::paper_odometry_alignment(load(config_path).system.L);
  return {to_pose(w[0]), to_pose(w[1])};
}

double Deploy::rate_hz() const { return impl_->cfg.sim.hl_rate_hz; }
double Deploy::max_age_s() const { return impl_->cfg.deploy.watchdog_max_age_s; }
double Deploy::max_map_age_s() const { return impl_->cfg.deploy.watchdog_max_map_age_s; }
double Deploy::latency_allowance_s() const { return impl_->cfg.deploy.watchdog_latency_allowance_s; }
int Deploy::height_points() const { return impl_->pipeline.layout().height_points(); }

std::string Deploy::set_odometry(int robot, const Odometry& odom) {
  const tandem::RobotEstimate e{odom.stamp, to_se2(odom.pose_in_odom),
                                tandem::Twist2{odom.twist_in_base.vx, odom.twist_in_base.vy, odom.twist_in_base.wz}};
  return reason(impl_->pipeline.set_robot(robot, e));
}

std::string Deploy::add_scan(int robot, double stamp, const std::vector<HeightPoint>& points) {
  std::vector<tandem::HeightSample> scan;
  scan.reserve(points.size());
  for (const HeightPoint& p : points) scan.push_back({p.x, p.y, p.z});
  return reason(impl_->pipeline.add_scan(robot, stamp, scan));
}

std::string Deploy::set_height_map(double stamp, const std::vector<float>& z) {
  return reason(impl_->pipeline.set_height_map(stamp, z));
}

std::string Deploy::set_waypoints(double stamp, const std::vector<std::array<double, 2>>& waypoints_in_world) {
  if (!std::isfinite(stamp)) return "waypoint stamp is not finite";
  if (waypoints_in_world.empty()) return "an empty waypoint list";
  std::vector<tandem::Vec2> w;
  for (const auto& p : waypoints_in_world) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) return "a waypoint is not finite";
    w.emplace_back(p[0], p[1]);
  }
  impl_->pipeline.set_waypoints(stamp, std::move(w));
  return std::string();
}

std::string Deploy::set_joystick(double stamp, double forward, double left) {
  return reason(impl_->pipeline.set_joystick(stamp, forward, left));
}

Decision Deploy::decide(double now) {
  const tandem::DeployDecision d = impl_->pipeline.decide(now, impl_->policy);
  impl_->pipeline.take_age_log();
  Decision out;
  out.stamp = d.stamp;
  out.stopped = d.stopped;
  for (int i = 0; i < 2; ++i) out.cmd_in_base[i] = to_twist(d.cmd_in_base[i]);
  out.action_in_obj = d.action_in_obj;
  out.ages = Ages{d.ages.robot, d.ages.map, d.ages.command};
  out.object_in_world = to_pose(impl_->pipeline.object_state_now().object);
  out.c_obj = {impl_->pipeline.c_obj_now().x(), impl_->pipeline.c_obj_now().y()};
  return out;
}

Counters Deploy::counters() const {
  const tandem::DeployDiagnostics& g = impl_->pipeline.diagnostics();
  return Counters{g.rejected_non_finite,  g.rejected_out_of_order, g.rejected_map_size, g.rejected_joystick,
                  g.rejected_robot_index, g.watchdog_stops,        g.invalid_actions,   g.decisions,
                  g.last_reason};
}

bool Deploy::goal_reached() const { return impl_->pipeline.goal_reached(); }

std::string Deploy::command_source() const {
  if (impl_->pipeline.joystick_commands()) return "joystick";
  return impl_->pipeline.waypoints() != nullptr ? "waypoints" : "none";
}

struct SimPair::Impl {
  tandem::Config cfg;
  std::shared_ptr<const tandem::ScenarioSource> source;
  tandem::CarryEnv env;
  tandem::OnboardSensing sensing;
  std::vector<float> obs;
  long steps = 0;
  long last_scan = -1;
  bool success = false;
  Impl(const tandem::Config& c, std::shared_ptr<const tandem::ScenarioSource> s, unsigned long seed, bool perfect)
      : cfg(c),
        source(std::move(s)),
        env(cfg, source, tandem::compile_world_model(source->world_spec(cfg)), 0, seed),
        sensing(cfg, seed, perfect),
        obs(static_cast<std::size_t>(env.obs_dim())) {}
};

SimPair::SimPair(const std::string& config_path, const std::string& scenario_path, unsigned long seed, bool perfect) {
  const tandem::Config cfg = load(config_path);
  auto source = std::make_shared<const tandem::ScenarioSource>(cfg, tandem::load_scenario(resolve(scenario_path)));
  impl_ = std::make_unique<Impl>(cfg, std::move(source), seed, perfect);
  impl_->env.set_auto_reset(false);
  impl_->env.set_frame_turns(false);  // the deploy node's pipeline turns the frame (observation.turn)
  impl_->env.reset(impl_->obs.data());
  impl_->sensing.reset(impl_->env.world());
}

SimPair::~SimPair() = default;

double SimPair::dt() const { return 1.0 / impl_->cfg.sim.hl_rate_hz; }
double SimPair::time() const { return impl_->env.episode_time(); }

std::array<Pose2, 2> SimPair::world_from_odom() const {
  const std::array<tandem::SE2, 2>& w = impl_->sensing.world_from_odom();
  return {to_pose(w[0]), to_pose(w[1])};
}

std::vector<std::array<double, 2>> SimPair::waypoints() const {
  std::vector<std::array<double, 2>> out;
  for (const tandem::Vec2& p : impl_->env.episode().path) out.push_back({p.x(), p.y()});
  return out;
}

Odometry SimPair::odometry(int robot) {
  const tandem::RobotEstimate e = impl_->sensing.estimate(robot, impl_->env.world(), time());
  return Odometry{e.stamp, to_pose(e.pose_in_odom), to_twist(e.twist_in_base)};
}

bool SimPair::scan_due() const {
  const long k = static_cast<long>(std::floor(time() * impl_->cfg.deploy.map.update_rate_hz + 1e-6));
  return k > impl_->last_scan;
}

std::vector<HeightPoint> SimPair::scan(int robot) {
  impl_->last_scan = static_cast<long>(std::floor(time() * impl_->cfg.deploy.map.update_rate_hz + 1e-6));
  std::vector<tandem::Box> boxes = impl_->source->terrain().boxes;
  for (const tandem::MovingBox& m : impl_->source->moving_obstacles()) boxes.push_back(m.at(time()));
  std::vector<HeightPoint> out;
  for (const tandem::HeightSample& s : impl_->sensing.scan(robot, impl_->env.world(), boxes))
    out.push_back({s.x, s.y, s.z});
  return out;
}

bool SimPair::step(const std::array<Twist2, 2>& cmd_in_base) {
  // CarryEnv takes each base's velocity in the object frame: the received base-frame command rotated back by the
  // simulator's true psi_obj_base (the inverse of CarryEnv::step's rotation).
  const tandem::World& w = impl_->env.world();
  const double yaw_obj = w.object_pose().yaw;
  std::array<float, 6> a{};
  for (int i = 0; i < 2; ++i) {
    const double psi = tandem::wrap_angle(w.base_pose(i).yaw - yaw_obj);
    const tandem::Vec2 v = tandem::rotate({cmd_in_base[i].vx, cmd_in_base[i].vy}, psi);
    a[3 * i] = static_cast<float>(v.x());
    a[3 * i + 1] = static_cast<float>(v.y());
    a[3 * i + 2] = static_cast<float>(cmd_in_base[i].wz);
  }
  const tandem::StepResult r = impl_->env.step(a.data(), impl_->obs.data());
  ++impl_->steps;
  if (r.done()) {
    const std::optional<tandem::EpisodeLog> log = impl_->env.take_finished_episode();
    impl_->success = log && log->success;
    return false;
  }
  return true;
}

Pose2 SimPair::true_object() const { return to_pose(impl_->env.world().object_pose()); }
bool SimPair::success() const { return impl_->success; }

}  // namespace tandem_ros
