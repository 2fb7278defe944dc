#include "deploy/pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace tandem {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

bool finite_estimate(const RobotEstimate& e) {
  return std::isfinite(e.stamp) && std::isfinite(e.pose_in_odom.x) && std::isfinite(e.pose_in_odom.y) &&
         std::isfinite(e.pose_in_odom.yaw) && std::isfinite(e.twist_in_base.vx) && std::isfinite(e.twist_in_base.vy) &&
         std::isfinite(e.twist_in_base.wz);
}

}  // namespace

double InputAges::max_pose_or_command() const { return std::max({command, robot[0], robot[1]}); }
double InputAges::max_map() const { return std::max(map[0], map[1]); }
double InputAges::max() const { return std::max(max_pose_or_command(), max_map()); }

DeployPipeline::DeployPipeline(const Config& cfg, const std::array<SE2, 2>& world_from_odom)
    : cfg_(cfg),
      layout_(ObsLayout::from_config(cfg.observation)),
      world_from_odom_(world_from_odom),
      maps_{ElevationMap(cfg.deploy.map.size, cfg.deploy.map.resolution),
            ElevationMap(cfg.deploy.map.size, cfg.deploy.map.resolution)},
      map_stamp_{-kNever, -kNever},
      direct_map_stamp_(-kNever),
      joystick_(cfg.deploy.joystick.deadzone),
      command_stamp_(-kNever),
      turn_(layout_, cfg.observation, cfg.action) {
  // psi_fit needs the distance field of the goal's surroundings, which the pipeline's elevation maps do not hold.
  if (layout_.goal_yaw)
    throw UserError(
        "observation.goal_yaw is not in the deploy pipeline (it reads the yaw a waypoint leaves room for from a "
        "known map); run this policy with tandem eval, without --perception onboard or the pipeline");
}

std::optional<std::string> DeployPipeline::reject(int& counter, std::string reason) {
  ++counter;
  diag_.last_reason = reason;
  return reason;
}

std::optional<std::string> DeployPipeline::set_robot(int i, const RobotEstimate& e) {
  if (i != 0 && i != 1) return reject(diag_.rejected_robot_index, fmt::format("robot index {} is not 0 or 1", i));
  if (!finite_estimate(e))
    return reject(diag_.rejected_non_finite, fmt::format("robot {} estimate is not finite", i + 1));
  if (robot_[i] && e.stamp < robot_[i]->stamp)
    return reject(diag_.rejected_out_of_order,
                  fmt::format("robot {} estimate stamped {} after {}", i + 1, e.stamp, robot_[i]->stamp));
  robot_[i] = e;
  return std::nullopt;
}

std::optional<std::string> DeployPipeline::add_scan(int i, double stamp, const std::vector<HeightSample>& scan) {
  if (i != 0 && i != 1) return reject(diag_.rejected_robot_index, fmt::format("robot index {} is not 0 or 1", i));
  if (!std::isfinite(stamp)) return reject(diag_.rejected_non_finite, fmt::format("robot {} scan stamp", i + 1));
  if (stamp < map_stamp_[i])
    return reject(diag_.rejected_out_of_order,
                  fmt::format("robot {} scan stamped {} after {}", i + 1, stamp, map_stamp_[i]));
  for (const HeightSample& s : scan)
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z))
      return reject(diag_.rejected_non_finite, fmt::format("robot {} scan holds a non-finite point", i + 1));
  if (robot_[i]) maps_[i].recentre(robot_[i]->pose_in_odom.position());
  maps_[i].integrate(scan);
  map_stamp_[i] = stamp;
  use_direct_map_ = false;
  if (layout_.motion) {
    // Keep the maps back to the newest one at least motion_delay_s older than this scan.
    std::deque<MapSnapshot>& h = map_history_[i];
    h.push_back({stamp, maps_[i]});
    const double past = stamp - cfg_.observation.motion_delay_s;
    while (h.size() >= 2 && h[1].stamp <= past) h.pop_front();
  }
  return std::nullopt;
}

std::optional<std::string> DeployPipeline::set_height_map(double stamp, const std::vector<float>& z) {
  const int cells = layout_.maps() * layout_.height_points();
  if (static_cast<int>(z.size()) != cells)
    return reject(diag_.rejected_map_size, fmt::format("height map of {} cells, the layout has {}{}", z.size(), cells,
                                                       layout_.motion ? " (z, then the motion channel dz)" : ""));
  if (!std::isfinite(stamp)) return reject(diag_.rejected_non_finite, "height map stamp is not finite");
  for (const float h : z)
    if (!std::isfinite(h)) return reject(diag_.rejected_non_finite, "height map holds a non-finite height");
  if (stamp < direct_map_stamp_)
    return reject(diag_.rejected_out_of_order, fmt::format("height map stamped {} after {}", stamp, direct_map_stamp_));
  direct_map_ = z;
  direct_map_stamp_ = stamp;
  use_direct_map_ = true;
  return std::nullopt;
}

void DeployPipeline::set_waypoints(double stamp, std::vector<Vec2> waypoints) {
  waypoints_.emplace(std::move(waypoints), cfg_.paths.R_wp);
  route_.clear();
  use_joystick_ = false;
  command_stamp_ = stamp;
}

std::optional<std::string> DeployPipeline::set_route(std::vector<Vec2> route, double lookahead) {
  if (!std::isfinite(lookahead) || lookahead < 0.0)
    return reject(diag_.rejected_non_finite, fmt::format("route lookahead {} is not a distance", lookahead));
  for (const Vec2& p : route)
    if (!p.allFinite()) return reject(diag_.rejected_non_finite, "route holds a non-finite point");
  route_ = std::move(route);
  route_lookahead_ = lookahead;
  return std::nullopt;
}

std::optional<std::string> DeployPipeline::set_joystick(double stamp, double forward, double left) {
  if (!std::isfinite(stamp)) return reject(diag_.rejected_non_finite, "joystick stamp is not finite");
  if (stamp < command_stamp_ && use_joystick_)
    return reject(diag_.rejected_out_of_order, fmt::format("joystick stamped {} after {}", stamp, command_stamp_));
  if (auto why = joystick_.set_axes(forward, left)) return reject(diag_.rejected_joystick, *why);
  use_joystick_ = true;
  command_stamp_ = stamp;
  return std::nullopt;
}

InputAges DeployPipeline::ages(double now) const {
  InputAges a;
  a.now = now;
  for (int i = 0; i < 2; ++i) {
    a.robot[i] = robot_[i] ? now - robot_[i]->stamp : kNever;
    a.map[i] = now - (use_direct_map_ ? direct_map_stamp_ : map_stamp_[i]);
  }
  // A waypoint list does not expire; the stick does.
  a.command = use_joystick_ ? now - command_stamp_ : (waypoints_ ? 0.0 : kNever);
  return a;
}

bool DeployPipeline::observe(double now, float* obs) {
  const InputAges a = ages(now);
  age_log_.push_back(a);
  observed_ = false;
  // The ages are measured from the sensing stamps; the inputs' known transport delay is allowed on top of both
  // limits. Negated so that a NaN `now` (or age) stops too.
  const double allowance = cfg_.deploy.watchdog_latency_allowance_s;
  if (!(a.max_pose_or_command() <= cfg_.deploy.watchdog_max_age_s + allowance &&
        a.max_map() <= cfg_.deploy.watchdog_max_map_age_s + allowance))
    return false;
  // Latency compensation: the poses as they are now, not when they were sensed (the maps are of static ground).
  state_ = cfg_.deploy.latency_compensation
               ? object_state({predicted_to(*robot_[0], now), predicted_to(*robot_[1], now)}, world_from_odom_)
               : object_state({*robot_[0], *robot_[1]}, world_from_odom_);
  ObservationState s;
  s.v_obj_in_obj = state_.v_obj_in_obj;
  s.c_obj = use_joystick_ ? joystick_.c_obj() : waypoints_->update(state_.object, route_, route_lookahead_);
  c_obj_ = s.c_obj;
  s.last_action = last_action_;
  s.v_base1_in_obj = state_.v_base_in_obj[0];
  s.v_base2_in_obj = state_.v_base_in_obj[1];
  s.psi_obj_base1 = state_.psi_obj_base[0];
  s.psi_obj_base2 = state_.psi_obj_base[1];
  write_observation_state(s, obs);
  float* z = obs + ObsLayout::kHeightMap;
  if (use_direct_map_) {
    std::copy(direct_map_.begin(), direct_map_.end(), z);
    unknown_cells_ = 0;
  } else {
    const std::array<PlacedMap, 2> placed{PlacedMap{&maps_[0], world_from_odom_[0]},
                                          PlacedMap{&maps_[1], world_from_odom_[1]}};
    unknown_cells_ = merged_submap(layout_, state_.object, placed, cfg_.deploy.map.max_filter_radius,
                                   static_cast<float>(cfg_.deploy.map.unknown_height), z);
    if (layout_.motion) write_motion_from_maps(z, obs + layout_.motion_offset());
  }
  // The stick names a direction, not a goal: it reads as far as d_wp can.
  if (layout_.waypoint_distance)
    obs[layout_.waypoint_distance_index()] =
        static_cast<float>(std::min(use_joystick_ ? cfg_.observation.waypoint_distance_max : waypoints_->distance(),
                                    cfg_.observation.waypoint_distance_max));
  turn_.observe(c_obj_.x(), obs);
  observed_ = true;
  return true;
}

void DeployPipeline::write_motion_from_maps(const float* z, float* dz) const {
  // Each robot's map as it was motion_delay_s before its latest scan (the oldest kept while the history is
  // shorter), read at the current submap's points: a static box reads the same in both, a moving one shows where
  // it went. A point neither past map had measured reads no motion.
  std::array<PlacedMap, 2> past;
  for (int i = 0; i < 2; ++i) {
    const std::deque<MapSnapshot>& h = map_history_[i];
    const double t = map_stamp_[i] - cfg_.observation.motion_delay_s;
    const ElevationMap* m = &maps_[i];
    if (!h.empty()) {
      m = &h.front().map;
      for (const MapSnapshot& snap : h)
        if (snap.stamp <= t) m = &snap.map;
    }
    past[i] = PlacedMap{m, world_from_odom_[i]};
  }
  const int n = layout_.height_points();
  std::vector<float> z_past(static_cast<std::size_t>(n));
  merged_submap(layout_, state_.object, past, cfg_.deploy.map.max_filter_radius,
                std::numeric_limits<float>::quiet_NaN(), z_past.data());
  for (int k = 0; k < n; ++k)
    if (std::isnan(z_past[k])) z_past[k] = z[k];
  motion_map(n, z, z_past.data(), dz);
}

DeployDecision DeployPipeline::act(double now, const float* raw) {
  DeployDecision d;
  d.stamp = now;
  d.ages = age_log_.empty() ? ages(now) : age_log_.back();
  d.stopped = !observed_ || raw == nullptr;
  if (d.stopped) {
    ++diag_.watchdog_stops;
    diag_.last_reason = fmt::format("watchdog: oldest input {:.3f} s old at {:.3f} s", d.ages.max(), now);
  } else {
    for (int k = 0; k < 6; ++k)
      if (!std::isfinite(raw[k])) {
        d.stopped = true;
        ++diag_.invalid_actions;
        diag_.last_reason = fmt::format("the policy's action {} is not finite", k);
        break;
      }
  }
  d.action_in_obj = {};
  if (!d.stopped) {
    std::array<float, 6> plain;
    turn_.act(raw, plain.data());
    for (int k = 0; k < 6; ++k)
      d.action_in_obj[k] = std::clamp(static_cast<double>(plain[k]), cfg_.action.v_min, cfg_.action.v_max);
  }
  // As CarryEnv::step: each base's object-frame velocity rotated into its base frame.
  for (int i = 0; i < 2; ++i) {
    const double psi = observed_ ? state_.psi_obj_base[i] : 0.0;
    const Vec2 v = rotate({d.action_in_obj[3 * i], d.action_in_obj[3 * i + 1]}, -psi);
    d.cmd_in_base[i] = {v.x(), v.y(), d.action_in_obj[3 * i + 2]};
  }
  last_action_ = d.action_in_obj;
  observed_ = false;
  ++diag_.decisions;
  return d;
}

DeployDecision DeployPipeline::decide(double now, const DeployPolicy& policy) {
  std::vector<float> obs(static_cast<std::size_t>(layout_.dim()));
  std::array<float, 6> raw{};
  if (!observe(now, obs.data())) return act(now, nullptr);
  policy(obs.data(), raw.data());
  return act(now, raw.data());
}

DeployDecision DeployPipeline::decide(double now, const MlpPolicy& policy) {
  TANDEM_CHECK(policy.obs_dim() == layout_.dim() && policy.action_dim() == 6,
               fmt::format("the policy takes {} observations and gives {} actions, the layout has {} and 6",
                           policy.obs_dim(), policy.action_dim(), layout_.dim()));
  return decide(now, [&](const float* o, float* a) { policy.act(o, a); });
}

std::vector<InputAges> DeployPipeline::take_age_log() {
  std::vector<InputAges> out;
  out.swap(age_log_);
  return out;
}

}  // namespace tandem
