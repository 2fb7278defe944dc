#include "env/carry_env.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <cmath>

#include "core/error.h"
#include "env/curriculum.h"
#include "env/route_target.h"
#include "terrain/relief.h"

namespace tandem {

double squash_action(double raw, const ActionConfig& cfg) {
  return cfg.v_min + 0.5 * (std::tanh(raw) + 1.0) * (cfg.v_max - cfg.v_min);
}

CarryEnv::CarryEnv(const Config& cfg, std::shared_ptr<const EpisodeSource> source,
                   std::shared_ptr<const mjModel> prototype, int env_id, std::uint64_t seed)
    : cfg_(cfg),
      source_(std::move(source)),
      layout_(ObsLayout::from_config(cfg.observation)),
      terms_(make_reward_terms(cfg.rewards)),
      env_id_(env_id),
      rng_(static_cast<std::mt19937::result_type>(seed + static_cast<std::uint64_t>(env_id))),
      turn_(layout_, cfg.observation, cfg.action) {
  TANDEM_CHECK(source_ != nullptr, "an env needs an episode source");
  const WorldSpec spec = source_->world_spec(cfg);
  L_ = spec.system.L;
  world_ = std::make_unique<World>(std::move(prototype), spec);
  TANDEM_CHECK(world_->num_box_slots() == spec.box_slots, "prototype built for another slot count");
  loco_ = make_locomotion_model(spec, cfg.gait);
  decimation_ = cfg.sim.decimation();
  dt_hl_ = decimation_ * cfg.sim.dt;
  moving_slots_ = source_->max_moving_obstacles();
  TANDEM_CHECK(moving_slots_ <= spec.box_slots, "more moving boxes than slots passed validation");
  slot_box_.assign(spec.box_slots, -1);
  obj_history_.assign(cfg.rewards.T_stand + 1, Vec2::Zero());
  term_sums_.assign(terms_.size(), 0.0);
  last_terms_.assign(terms_.size(), 0.0);
  if (source_->uses_curriculum())
    level_ =
        std::uniform_int_distribution<int>(0, std::min(cfg.curriculum.init_max_level, source_->num_levels() - 1))(rng_);
}

void CarryEnv::set_level(int level) {
  TANDEM_CHECK(level >= 0 && level < source_->num_levels(), fmt::format("level {} out of range", level));
  level_ = level;
}

std::optional<EpisodeLog> CarryEnv::take_finished_episode() {
  std::optional<EpisodeLog> out;
  out.swap(finished_);
  return out;
}

std::vector<Box> CarryEnv::moving_boxes_now(double t) const {
  std::vector<Box> out;
  for (const MovingBox& m : episode_.moving) out.push_back(m.at(t));
  return out;
}

double CarryEnv::moving_box_distance() const {
  double d = std::numeric_limits<double>::infinity();
  for (const Box& b : moving_now_) d = std::min(d, b.distance(object_.position()));
  return d;
}

double CarryEnv::min_distance(const Vec2& p, const std::vector<Box>& moving) const {
  double d = source_->terrain().distance.query(p.x(), p.y());
  for (const Box& b : moving) d = std::min(d, b.distance(p));
  return d;
}

void CarryEnv::set_route(std::vector<Vec2> route, double lookahead) {
  TANDEM_CHECK(lookahead >= 0.0, "a route's lookahead is a distance");
  route_ = std::move(route);
  route_lookahead_ = lookahead;
}

std::optional<Vec2> CarryEnv::route_target() const {
  if (route_.empty()) return std::nullopt;
  // A route point within R_wp of the next waypoint stands for it (a grid route may pass a waypoint a cell off).
  const int n = static_cast<int>(episode_.path.size());
  return route_lookahead_target(route_, episode_.path[std::min(next_wp_, n - 1)], object_.position(), cfg_.paths.R_wp,
                                route_lookahead_);
}

void CarryEnv::reset(float* obs) {
  start_episode();
  write_observation(obs);
}

void CarryEnv::start_episode() {
  episode_ = source_->sample(level_, rng_);
  route_.clear();
  turn_.reset();
  world_->reset(episode_.start, 0.0, 0.0);
  const LowLevelRandomization& rnd = cfg_.locomotion.randomization;
  latency_steps_ = 0;
  if (rnd.enabled) {
    const LowLevelDraw draw = draw_low_level(rnd, rng_);
    loco_->set_parameters(draw);
    latency_steps_ = static_cast<int>(std::lround(draw.latency_s / cfg_.sim.dt));
  }
  pending_.clear();
  loco_->set_ground(source_->terrain().relief.empty() ? nullptr : &source_->terrain().ground);
  loco_->reset(*world_);
  steps_ = 0;
  next_wp_ = 1;
  goal_yaw_wp_ = -1;
  action_ = {};
  last_action_ = {};
  return_ = 0.0;
  contact_steps_ = obstacle_contact_steps_ = ground_contact_steps_ = 0;
  std::fill(term_sums_.begin(), term_sums_.end(), 0.0);
  std::fill(last_terms_.begin(), last_terms_.end(), 0.0);
  std::fill(slot_box_.begin(), slot_box_.end(), -1);
  contact_force_ = ground_contact_force_ = obstacle_contact_force_ = {};
  bar_force_ = 0.0;
  TANDEM_CHECK(static_cast<int>(episode_.moving.size()) <= moving_slots_,
               "an episode holds more moving boxes than slots");
  moving_now_ = moving_boxes_now(0.0);
  for (int k = 0; k < moving_slots_; ++k) {
    if (k < static_cast<int>(moving_now_.size())) {
      world_->set_box(k, moving_now_[k]);
    } else {
      world_->clear_box(k);
    }
  }
  compute_state();
  stream_obstacles();
  v_obj_in_obj_prev_ = v_obj_in_obj_;
  obj_history_[0] = object_.position();
  history_count_ = 1;
}

void CarryEnv::stream_obstacles() {
  const int K = static_cast<int>(slot_box_.size());
  source_->box_index().query(object_.position(), cfg_.sim.near_field_radius, near_);
  const int wanted = std::min(static_cast<int>(near_.size()), K - moving_slots_);
  if (static_cast<int>(near_.size()) > wanted) ++slot_overflows_;
  auto is_wanted = [&](int box) {
    for (int w = 0; w < wanted; ++w)
      if (near_[w].second == box) return true;
    return false;
  };
  for (int s = moving_slots_; s < K; ++s)
    if (slot_box_[s] >= 0 && !is_wanted(slot_box_[s])) {
      world_->clear_box(s);
      slot_box_[s] = -1;
    }
  const auto& boxes = source_->terrain().boxes;
  for (int w = 0; w < wanted; ++w) {
    const int box = near_[w].second;
    if (std::find(slot_box_.begin() + moving_slots_, slot_box_.end(), box) != slot_box_.end()) continue;
    const auto free_slot = std::find(slot_box_.begin() + moving_slots_, slot_box_.end(), -1);
    TANDEM_CHECK(free_slot != slot_box_.end(), "no free slot although the wanted set fits");
    *free_slot = box;
    world_->set_box(static_cast<int>(free_slot - slot_box_.begin()), boxes[box]);
  }
}

void CarryEnv::compute_state() {
  object_ = world_->object_pose();
  v_obj_in_obj_ = world_->object_twist_in_world().expressed_in_rotated(object_.yaw);
  d_min_[0] = min_distance(world_->base_pose(0).position(), moving_now_);
  d_min_[1] = min_distance(world_->base_pose(1).position(), moving_now_);
  if (cfg_.rewards.d_min_obj == ObjectDistance::kBar) {
    // The bar between the two robots' footprints, sampled every grid cell.
    const double half = std::max(0.0, 0.5 * (L_ - cfg_.system.base_length));
    const double res = source_->terrain().height.resolution();
    const int n = std::max(1, static_cast<int>(std::ceil(2.0 * half / res)));
    const Vec2 y_axis = rotate({0.0, 1.0}, object_.yaw);
    d_min_[2] = kNoObstacleDistance;
    for (int k = 0; k <= n; ++k)
      d_min_[2] =
          std::min(d_min_[2], min_distance(object_.position() + y_axis * (-half + 2.0 * half * k / n), moving_now_));
  } else {
    d_min_[2] = min_distance(object_.position(), moving_now_);
  }
  const int n = static_cast<int>(episode_.path.size());
  while (next_wp_ < n && (episode_.path[next_wp_] - object_.position()).norm() < cfg_.paths.R_wp) ++next_wp_;
  const std::optional<Vec2> target = route_target();
  const int w = std::min(next_wp_, n - 1);  // the waypoint ahead (the last once all are reached)
  const Vec2& wp = episode_.path[w];
  const Vec2 to_wp = (target ? *target : wp) - object_.position();
  if (to_wp.norm() > 1e-9) c_obj_ = rotate(to_wp, -object_.yaw).normalized();
  if (layout_.waypoint_distance || layout_.goal_yaw)
    d_wp_ = route_length_to_waypoint(route_, wp, object_.position(), cfg_.paths.R_wp, route_lookahead_);
  if (layout_.goal_yaw) update_goal_yaw(w);
}

void CarryEnv::update_goal_yaw(int waypoint) {
  const ObservationConfig& nc = cfg_.observation;
  if (waypoint != goal_yaw_wp_) {
    psi_fit_ = goal_fit_yaw(source_->terrain(), episode_.path[waypoint], cfg_.system, nc.goal_yaw_samples,
                            nc.goal_yaw_fit_clearance, nc.goal_yaw_max_fit_fraction);
    goal_yaw_wp_ = waypoint;
  }
  goal_yaw_a_ =
      psi_fit_ ? std::clamp((nc.goal_yaw_radius + nc.goal_yaw_ramp - d_wp_) / nc.goal_yaw_ramp, 0.0, 1.0) : 0.0;
  goal_yaw_dpsi_ = psi_fit_ ? wrap_angle(*psi_fit_ - object_.yaw) : 0.0;
}

void CarryEnv::write_observation(float* obs) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const ObservationConfig& nc = cfg_.observation;
  // The noise is drawn in layout order: object twist, base 1 twist, base 2 twist, the two relative yaws.
  const auto noisy = [&](const Twist2& v) {
    Twist2 o;
    o.vx = v.vx + nc.noise_lin_vel * n01(rng_);
    o.vy = v.vy + nc.noise_lin_vel * n01(rng_);
    o.wz = v.wz + nc.noise_ang_vel * n01(rng_);
    return o;
  };
  ObservationState s;
  s.v_obj_in_obj = noisy(v_obj_in_obj_);
  s.c_obj = c_obj_;
  s.last_action = action_;
  s.v_base1_in_obj = noisy(world_->base_twist_in_world(0).expressed_in_rotated(object_.yaw));
  s.v_base2_in_obj = noisy(world_->base_twist_in_world(1).expressed_in_rotated(object_.yaw));
  s.psi_obj_base1 = wrap_angle(world_->base_pose(0).yaw - object_.yaw) + nc.noise_yaw * n01(rng_);
  s.psi_obj_base2 = wrap_angle(world_->base_pose(1).yaw - object_.yaw) + nc.noise_yaw * n01(rng_);
  write_observation_state(s, obs);
  float* z = obs + ObsLayout::kHeightMap;
  sample_height_map(layout_, object_, source_->terrain(), moving_now_, z);
  if (layout_.motion) {
    // The world-fixed map of delay_s ago at today's points: only the moving boxes differ.
    float* dz = obs + layout_.motion_offset();
    const int n = layout_.height_points();
    if (episode_.moving.empty()) {
      std::fill(dz, dz + n, 0.0f);
    } else {
      z_past_.resize(static_cast<std::size_t>(n));
      sample_height_map(layout_, object_, source_->terrain(),
                        moving_boxes_now(std::max(0.0, episode_time() - nc.motion_delay_s)), z_past_.data());
      motion_map(n, z, z_past_.data(), dz);
    }
  }
  augment_height_map(layout_, nc, cfg_.terrain.H_obs, L_, rng_, z);
  if (layout_.motion) augment_motion_map(layout_, nc, cfg_.terrain.H_obs, rng_, obs + layout_.motion_offset());
  if (layout_.waypoint_distance)
    obs[layout_.waypoint_distance_index()] = static_cast<float>(std::min(d_wp_, nc.waypoint_distance_max));
  if (layout_.goal_yaw) {
    obs[layout_.goal_yaw_index()] = static_cast<float>(goal_yaw_a_ * std::cos(2.0 * goal_yaw_dpsi_));
    obs[layout_.goal_yaw_index() + 1] = static_cast<float>(goal_yaw_a_ * std::sin(2.0 * goal_yaw_dpsi_));
  }
  turn_.observe(c_obj_.x(), obs);
}

void CarryEnv::set_frame_turns(bool on) {
  turn_ = on ? TurnFrame(layout_, cfg_.observation, cfg_.action) : TurnFrame();
}

std::array<float, 6> CarryEnv::applied_action() const {
  std::array<float, 6> a;
  for (int k = 0; k < ObsLayout::kActionDim; ++k) a[k] = static_cast<float>(action_[k]);
  return a;
}

StepResult CarryEnv::step(const float* action, float* obs) {
  StepResult r;
  for (int k = 0; k < ObsLayout::kActionDim; ++k)
    if (!std::isfinite(action[k])) {
      ++invalid_action_resets_;
      finish_episode(EndReason::kInvalidAction, obs, r);
      return r;
    }
  std::array<float, ObsLayout::kActionDim> plain;
  turn_.act(action, plain.data());
  action = plain.data();
  last_action_ = action_;
  for (int k = 0; k < ObsLayout::kActionDim; ++k)
    action_[k] = std::clamp(static_cast<double>(action[k]), cfg_.action.v_min, cfg_.action.v_max);

  // The action is each base's velocity in the object frame; the low level wants it in its base frame.
  std::array<Twist2, 2> cmd_in_base;
  for (int i = 0; i < 2; ++i) {
    const double psi_obj_base = wrap_angle(world_->base_pose(i).yaw - object_.yaw);
    const Vec2 v_in_base = rotate({action_[3 * i], action_[3 * i + 1]}, -psi_obj_base);
    cmd_in_base[i] = {v_in_base.x(), v_in_base.y(), action_[3 * i + 2]};
  }
  // The command reaches the low level latency_steps_ physics steps from now (at once without latency).
  const long now = static_cast<long>(steps_) * decimation_;
  pending_.emplace_back(now + latency_steps_, cmd_in_base);
  const auto deliver = [&](long t) {
    while (!pending_.empty() && pending_.front().first <= t) {
      loco_->set_command(pending_.front().second, rng_);
      pending_.pop_front();
    }
  };
  deliver(now);
  stream_obstacles();

  contact_force_ = ground_contact_force_ = obstacle_contact_force_ = {};
  bar_force_ = 0.0;
  const double t0 = episode_time();
  for (int k = 0; k < decimation_; ++k) {
    if (k > 0) deliver(now + k);
    if (!episode_.moving.empty()) {
      const std::vector<Box> now = moving_boxes_now(t0 + k * cfg_.sim.dt);
      for (std::size_t s = 0; s < now.size(); ++s) world_->set_box(static_cast<int>(s), now[s]);
    }
    loco_->pre_physics_step(*world_, cfg_.sim.dt);
    world_->step();
    const World::ContactForces f = world_->contact_forces_by_kind();
    for (int b = 0; b < 3; ++b) {
      contact_force_[b] = std::max(contact_force_[b], f.total[b]);
      ground_contact_force_[b] = std::max(ground_contact_force_[b], f.ground[b]);
      obstacle_contact_force_[b] = std::max(obstacle_contact_force_[b], f.total[b] - f.ground[b]);
    }
    if (!world_->full_body()) bar_force_ = std::max(bar_force_, world_->bar_constraint_force());
  }
  if (world_->diverged()) {
    ++diverged_resets_;
    finish_episode(EndReason::kDiverged, obs, r);
    return r;
  }
  ++steps_;
  moving_now_ = moving_boxes_now(episode_time());
  v_obj_in_obj_prev_ = v_obj_in_obj_;
  compute_state();

  // Stand-in-place history: the accumulated |increments| of the object over the last T_stand steps.
  const int T = cfg_.rewards.T_stand;
  obj_history_[history_count_ % (T + 1)] = object_.position();
  ++history_count_;
  RewardState s;
  const int n_inc = std::min(history_count_ - 1, T);
  for (int k = 0; k < n_inc; ++k) {
    const Vec2 d = obj_history_[(history_count_ - 1 - k) % (T + 1)] - obj_history_[(history_count_ - 2 - k) % (T + 1)];
    s.stand_dx += std::abs(d.x());
    s.stand_dy += std::abs(d.y());
  }
  s.stand_history_full = n_inc >= T;
  s.c_obj = c_obj_;
  s.v_obj_in_obj = v_obj_in_obj_;
  s.v_obj_in_obj_prev = v_obj_in_obj_prev_;
  s.dt_hl = dt_hl_;
  s.d_min = d_min_;
  s.action = action_;
  s.last_action = last_action_;
  s.contact_force = contact_force_;
  const Twist2 v_base1 = world_->base_twist_in_world(0), v_base2 = world_->base_twist_in_world(1);
  s.w_base1_z = v_base1.wz;
  s.w_base2_z = v_base2.wz;
  s.speed_base1 = std::hypot(v_base1.vx, v_base1.vy);
  s.speed_base2 = std::hypot(v_base2.vx, v_base2.vy);
  if (cfg_.rewards.w_relief_sideways != 0.0 && !source_->terrain().relief.empty())
    for (int i = 0; i < 2; ++i) {
      const SE2 pose = world_->base_pose(i);
      const Twist2 v = i == 0 ? v_base1 : v_base2;
      s.sideways_speed[i] = rotate(Vec2(v.vx, v.vy), -pose.yaw).y();  // along the base's own y axis
      s.on_relief[i] =
          !ground_level_at(source_->terrain().ground, pose, cfg_.rewards.relief_probe, cfg_.rewards.relief_level_tol);
    }
  s.goal_reached = next_wp_ >= static_cast<int>(episode_.path.size());
  s.goal_distance = goal_distance();
  s.goal_yaw_weight = goal_yaw_a_;
  s.goal_yaw_error = goal_yaw_dpsi_;
  s.base_safety_shrink = goal_yaw_a_ * cfg_.rewards.goal_yaw_safety_shrink;
  r.reward = evaluate_rewards(terms_, s, cfg_.rewards, last_terms_.data());
  for (std::size_t k = 0; k < terms_.size(); ++k) term_sums_[k] += last_terms_[k];
  return_ += r.reward;
  const auto above = [this](const std::array<double, 3>& f) {
    return *std::max_element(f.begin(), f.end()) > cfg_.rewards.contact_threshold;
  };
  contact_steps_ += above(contact_force_);
  obstacle_contact_steps_ += above(obstacle_contact_force_);
  ground_contact_steps_ += above(ground_contact_force_);

  TerminationState ts;
  ts.goal_reached = s.goal_reached;
  ts.max_tilt = std::max(world_->base_tilt(0), world_->base_tilt(1));
  ts.min_base_height = std::min(world_->base_height(0), world_->base_height(1));
  ts.low_level_fell = loco_->fallen();
  ts.leaves_terrain = source_->uses_curriculum() && !source_->terrain().bounds.contains(object_.position());
  ts.episode_time = episode_time();
  ts.duration = episode_.duration_s;
  const EndReason reason = check_terminations(ts, cfg_.terminations);
  if (reason != EndReason::kNone) {
    finish_episode(reason, obs, r);
  } else {
    write_observation(obs);
  }
  return r;
}

void CarryEnv::finish_episode(EndReason reason, float* obs, StepResult& r) {
  EpisodeLog log;
  log.env_id = env_id_;
  log.level = episode_.level;
  log.steps = steps_;
  log.episode_return = return_;
  log.success = reason == EndReason::kGoal;
  log.progress = log.success ? 1.0 : path_progress(episode_.path, next_wp_, object_.position());
  log.reason = reason;
  log.term_sums = term_sums_;
  log.contact_steps = contact_steps_;
  log.obstacle_contact_steps = obstacle_contact_steps_;
  log.ground_contact_steps = ground_contact_steps_;
  finished_ = log;
  r.time_out = reason == EndReason::kTimeOut;
  r.terminated = !r.time_out;
  if (source_->uses_curriculum())
    level_ = next_level(level_, log.progress, source_->num_levels(), cfg_.curriculum, rng_);
  if (auto_reset_) start_episode();
  write_observation(obs);
}

}  // namespace tandem
