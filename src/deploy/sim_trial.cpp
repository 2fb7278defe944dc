#include "deploy/sim_trial.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tandem {

const char* perception_name(Perception p) { return p == Perception::kOnboard ? "onboard" : "privileged"; }

Perception parse_perception(const std::string& name) {
  if (name == "onboard") return Perception::kOnboard;
  if (name == "privileged") return Perception::kPrivileged;
  throw UserError(fmt::format("perception '{}' is neither onboard nor privileged", name));
}

void DeployStats::merge(const DeployStats& o) {
  estimates += o.estimates;
  sum_position_error += o.sum_position_error;
  max_position_error = std::max(max_position_error, o.max_position_error);
  sum_yaw_error += o.sum_yaw_error;
  max_yaw_error = std::max(max_yaw_error, o.max_yaw_error);
  cells += o.cells;
  cells_within += o.cells_within;
  unknown_cells += o.unknown_cells;
  decisions += o.decisions;
  stopped += o.stopped;
  sum_max_age += o.sum_max_age;
  max_age = std::max(max_age, o.max_age);
}

DeployedTrial::DeployedTrial(const Config& cfg, std::shared_ptr<const EpisodeSource> source, Perception perception,
                             double latency_s, std::uint64_t seed)
    : cfg_(cfg),
      source_(std::move(source)),
      perception_(perception),
      latency_s_(latency_s),
      layout_(ObsLayout::from_config(cfg.observation)),
      sensing_(cfg, seed, perception == Perception::kPrivileged) {
  TANDEM_CHECK(latency_s >= 0.0, "a negative latency");
  cfg_.deploy.watchdog_latency_allowance_s = latency_s;
  truth_.resize(static_cast<std::size_t>(layout_.height_points()));
}

std::vector<Box> DeployedTrial::moving_at(double t) const {
  std::vector<Box> moving;
  for (const MovingBox& m : source_->moving_obstacles()) moving.push_back(m.at(t));
  return moving;
}

std::vector<Box> DeployedTrial::boxes_at(double t) const {
  std::vector<Box> boxes = source_->terrain().boxes;
  for (const Box& b : moving_at(t)) boxes.push_back(b);
  return boxes;
}

DeployedTrial::Snapshot DeployedTrial::sense(const CarryEnv& env) {
  const World& w = env.world();
  Snapshot s;
  s.stamp = env.episode_time();
  s.true_object = w.object_pose();
  for (int i = 0; i < 2; ++i) s.robots[i] = sensing_.estimate(i, w, s.stamp);
  if (perception_ == Perception::kPrivileged) {
    // The simulator's map as CarryEnv writes it: z, and with the motion channel dz against motion_delay_s ago.
    const int n = layout_.height_points();
    s.height_map.emplace(static_cast<std::size_t>(layout_.maps() * n));
    float* z = s.height_map->data();
    sample_height_map(layout_, s.true_object, source_->terrain(), moving_at(s.stamp), z);
    if (layout_.motion) {
      std::vector<float> z_past(static_cast<std::size_t>(n));
      sample_height_map(layout_, s.true_object, source_->terrain(),
                        moving_at(std::max(0.0, s.stamp - cfg_.observation.motion_delay_s)), z_past.data());
      motion_map(n, z, z_past.data(), z + n);
    }
  } else {
    // The elevation maps update at deploy.map.update_rate_hz (paper: 5 Hz), on the decision grid.
    const long k = static_cast<long>(std::floor(s.stamp * cfg_.deploy.map.update_rate_hz + 1e-6));
    if (k > last_scan_) {
      last_scan_ = k;
      const std::vector<Box> boxes = boxes_at(s.stamp);
      for (int i = 0; i < 2; ++i) s.scans[i] = sensing_.scan(i, w, boxes);
    }
  }
  // The object frame the robots' estimates give against the simulator's, at the same instant.
  const ObjectState est = object_state(s.robots, sensing_.world_from_odom());
  const double dp = (est.object.position() - s.true_object.position()).norm();
  const double dy = std::abs(wrap_angle(est.object.yaw - s.true_object.yaw));
  ++stats_.estimates;
  stats_.sum_position_error += dp;
  stats_.max_position_error = std::max(stats_.max_position_error, dp);
  stats_.sum_yaw_error += dy;
  stats_.max_yaw_error = std::max(stats_.max_yaw_error, dy);
  return s;
}

void DeployedTrial::reset(CarryEnv& env) {
  env.set_frame_turns(false);
  sensing_.reset(env.world());
  pipeline_ = std::make_unique<DeployPipeline>(cfg_, sensing_.world_from_odom());
  pipeline_->set_waypoints(env.episode_time(), env.episode().path);
  in_flight_.clear();
  delivered_true_object_.reset();
  last_scan_ = -1;
}

void DeployedTrial::observe(const CarryEnv& env, float* obs) {
  TANDEM_CHECK(pipeline_ != nullptr, "DeployedTrial::observe before reset");
  const double now = env.episode_time();
  in_flight_.push_back(sense(env));
  while (!in_flight_.empty() && in_flight_.front().stamp <= now - latency_s_ + 1e-9) {
    Snapshot& s = in_flight_.front();
    for (int i = 0; i < 2; ++i) pipeline_->set_robot(i, s.robots[i]);
    for (int i = 0; i < 2; ++i)
      if (s.scans[i]) pipeline_->add_scan(i, s.stamp, *s.scans[i]);
    if (s.height_map) pipeline_->set_height_map(s.stamp, *s.height_map);
    delivered_true_object_ = s.true_object;
    in_flight_.pop_front();
  }
  const bool ok = pipeline_->observe(now, obs);
  const std::vector<InputAges> ages = pipeline_->take_age_log();
  const double age = ages.empty() ? 0.0 : ages.back().max();
  ++stats_.decisions;
  if (std::isfinite(age)) {
    stats_.sum_max_age += age;
    stats_.max_age = std::max(stats_.max_age, age);
  }
  if (!ok) {
    std::fill(obs, obs + layout_.dim(), 0.0f);
    return;
  }
  // The submap against the true height map at the true object frame of the same instant.
  sample_height_map(layout_, *delivered_true_object_, source_->terrain(), moving_at(std::max(0.0, now - latency_s_)),
                    truth_.data());
  stats_.unknown_cells += pipeline_->last_unknown_cells();
  const float* z = obs + ObsLayout::kHeightMap;
  for (int k = 0; k < layout_.height_points(); ++k) {
    ++stats_.cells;
    stats_.cells_within += std::abs(z[k] - truth_[k]) <= kMapTolerance;
  }
}

void DeployedTrial::set_route(std::vector<Vec2> route, double lookahead) {
  TANDEM_CHECK(pipeline_ != nullptr, "DeployedTrial::set_route before reset");
  const auto why = pipeline_->set_route(std::move(route), lookahead);
  TANDEM_CHECK(!why, "the route planner gave a bad route: " + why.value_or(""));
}

int DeployedTrial::next_waypoint() const {
  TANDEM_CHECK(pipeline_ != nullptr && pipeline_->waypoints() != nullptr, "DeployedTrial::next_waypoint before reset");
  return pipeline_->waypoints()->next_waypoint();
}

std::array<float, 6> DeployedTrial::act(const CarryEnv& env, const float* raw) {
  const DeployDecision d = pipeline_->act(env.episode_time(), raw);
  stats_.stopped += d.stopped;
  std::array<float, 6> a;
  for (int k = 0; k < 6; ++k) a[k] = static_cast<float>(d.action_in_obj[k]);
  return a;
}

}  // namespace tandem
