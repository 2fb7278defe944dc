#include "env/observation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem {

ObsLayout ObsLayout::from_config(const ObservationConfig& cfg) {
  ObsLayout l;
  // A small epsilon keeps 6.0 / 0.3 = 19.999... from losing its last point.
  l.nx = static_cast<int>(std::floor(cfg.H / cfg.h_res + 1e-6)) + 1;
  l.ny = static_cast<int>(std::floor(cfg.W / cfg.h_res + 1e-6)) + 1;
  l.h_res = cfg.h_res;
  l.motion = cfg.motion;
  l.waypoint_distance = cfg.waypoint_distance;
  l.goal_yaw = cfg.goal_yaw;
  l.relief = cfg.relief;
  return l;
}

std::vector<std::string> ObsLayout::names() const {
  std::vector<std::string> n = {"v_obj_in_obj.vx", "v_obj_in_obj.vy", "v_obj_in_obj.wz", "c_obj.x", "c_obj.y"};
  for (int b = 1; b <= 2; ++b)
    for (const char* a : {"vx", "vy", "wz"}) n.push_back(fmt::format("last_action.base{}.{}", b, a));
  for (int b = 1; b <= 2; ++b)
    for (const char* a : {"vx", "vy", "wz"}) n.push_back(fmt::format("v_base{}_in_obj.{}", b, a));
  n.push_back("psi_obj_base1");
  n.push_back("psi_obj_base2");
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) n.push_back(fmt::format("z[{},{}]", i, j));
  if (motion)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) n.push_back(fmt::format("dz[{},{}]", i, j));
  if (waypoint_distance) n.push_back("d_wp");
  if (goal_yaw) {
    n.push_back("goal_yaw.cos2");
    n.push_back("goal_yaw.sin2");
  }
  return n;
}

void write_observation_state(const ObservationState& s, float* obs) {
  const auto put_twist = [&](int at, const Twist2& v) {
    obs[at] = static_cast<float>(v.vx);
    obs[at + 1] = static_cast<float>(v.vy);
    obs[at + 2] = static_cast<float>(v.wz);
  };
  put_twist(ObsLayout::kObjTwist, s.v_obj_in_obj);
  obs[ObsLayout::kCommand] = static_cast<float>(s.c_obj.x());
  obs[ObsLayout::kCommand + 1] = static_cast<float>(s.c_obj.y());
  for (int k = 0; k < ObsLayout::kActionDim; ++k)
    obs[ObsLayout::kLastAction + k] = static_cast<float>(s.last_action[k]);
  put_twist(ObsLayout::kBase1Twist, s.v_base1_in_obj);
  put_twist(ObsLayout::kBase2Twist, s.v_base2_in_obj);
  obs[ObsLayout::kPsi1] = static_cast<float>(s.psi_obj_base1);
  obs[ObsLayout::kPsi2] = static_cast<float>(s.psi_obj_base2);
}

std::vector<AgentSlice> mappo_agent_slices(const ObsLayout& layout) {
  const int columns = (layout.ny + 1) / 2;  // ceil(ny / 2): the centre column of an odd ny is in both halves
  std::vector<AgentSlice> agents(2);
  for (int agent = 0; agent < 2; ++agent) {
    std::vector<int>& o = agents[agent].obs_indices;
    for (int k = 0; k < 3; ++k) o.push_back(ObsLayout::kObjTwist + k);
    for (int k = 0; k < 2; ++k) o.push_back(ObsLayout::kCommand + k);
    const int twist = agent == 0 ? ObsLayout::kBase1Twist : ObsLayout::kBase2Twist;
    for (int k = 0; k < 3; ++k) o.push_back(twist + k);
    o.push_back(agent == 0 ? ObsLayout::kPsi1 : ObsLayout::kPsi2);
    const int j0 = agent == 0 ? 0 : layout.ny - columns;
    for (int c = 0; c < layout.maps(); ++c) {
      const int at = ObsLayout::kHeightMap + c * layout.height_points();
      for (int i = 0; i < layout.nx; ++i)
        for (int j = j0; j < j0 + columns; ++j) o.push_back(at + i * layout.ny + j);
    }
    if (layout.waypoint_distance) o.push_back(layout.waypoint_distance_index());
    if (layout.goal_yaw)
      for (int k = 0; k < 2; ++k) o.push_back(layout.goal_yaw_index() + k);
    for (int k = 0; k < 3; ++k) agents[agent].action_indices.push_back(3 * agent + k);
  }
  return agents;
}

void sample_height_map(const ObsLayout& layout, const SE2& object, const Terrain& terrain,
                       const std::vector<Box>& moving, float* z) {
  const double c = std::cos(object.yaw), s = std::sin(object.yaw);
  // heights: the higher of boxes and relief, relative to the ground under the object; cliffs: the obstacles the
  // distance field sees (boxes and cliffs), walkable relief as floor; none: the boxes alone.
  const bool relief = layout.relief == ReliefView::kHeights && !terrain.relief.empty();
  const HeightGrid& base =
      layout.relief == ReliefView::kCliffs && !terrain.relief.empty() ? terrain.obstacles : terrain.height;
  const float ground = relief ? terrain.ground.sample(object.x, object.y) : 0.0f;
  for (int i = 0; i < layout.nx; ++i) {
    for (int j = 0; j < layout.ny; ++j) {
      const Vec2 p = layout.point_in_obj(i, j);
      const double wx = object.x + c * p.x() - s * p.y();
      const double wy = object.y + s * p.x() + c * p.y();
      float h = base.sample(wx, wy);
      if (relief) h = std::max(h, terrain.ground.sample(wx, wy));
      for (const Box& b : moving)
        if (b.contains({wx, wy})) h = std::max(h, static_cast<float>(b.height));
      z[i * layout.ny + j] = h - ground;
    }
  }
}

namespace {

/// Calls set(k) for every cell k < n that reads an outlier, each with probability `prob`: the gaps between outliers
/// are geometric, so one draw per outlier instead of per cell.
template <typename Set>
void for_each_outlier(int n, double prob, std::mt19937& rng, Set&& set) {
  std::geometric_distribution<int> gap(prob);
  for (int k = gap(rng); k < n; k += 1 + gap(rng)) set(k);
}

}  // namespace

void motion_map(int n, const float* z_now, const float* z_past, float* dz) {
  for (int k = 0; k < n; ++k) dz[k] = z_now[k] - z_past[k];
}

void augment_motion_map(const ObsLayout& layout, const ObservationConfig& cfg, double H_obs, std::mt19937& rng,
                        float* dz) {
  const int n = layout.height_points();
  if (cfg.noise_height > 0.0) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(std::sqrt(2.0) * cfg.noise_height));
    for (int k = 0; k < n; ++k) dz[k] += noise(rng);
  }
  if (cfg.height_outlier_prob > 0.0) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for_each_outlier(n, std::min(1.0, 2.0 * cfg.height_outlier_prob), rng,
                     [&](int k) { dz[k] = u(rng) * static_cast<float>(H_obs); });
  }
}

void augment_height_map(const ObsLayout& layout, const ObservationConfig& cfg, double H_obs, double L,
                        std::mt19937& rng, float* z) {
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const int n = layout.height_points();
  if (cfg.noise_height > 0.0) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(cfg.noise_height));
    for (int k = 0; k < n; ++k) z[k] += noise(rng);
  }
  if (cfg.height_outlier_prob > 0.0) {
    for_each_outlier(n, cfg.height_outlier_prob, rng, [&](int k) { z[k] = u01(rng) * static_cast<float>(H_obs); });
  }
  if (u01(rng) < cfg.bar_artifact_prob) {
    // The bar enters the cameras' view: the cells on the object's y-axis between the mounts read high.
    const int i_mid = layout.nx / 2;
    for (int j = 0; j < layout.ny; ++j)
      if (std::abs(layout.point_in_obj(i_mid, j).y()) <= 0.5 * L)
        z[i_mid * layout.ny + j] = static_cast<float>(cfg.bar_artifact_height);
  }
}

namespace {

/// The form both symmetries share on the observation: the agents swap; every twist (the object's, each base's, each
/// last action) is scaled entry-wise by `twist`, the command by `command`; each relative yaw takes the other's
/// value times `psi`; height point (i, j) takes (flip_rows ? nx - 1 - i : i, ny - 1 - j) in every map; d_wp stays;
/// the goal yaw's sine is scaled by `goal_yaw_sin`, its cosine stays.
SignedPermutation agents_swapped_map(const ObsLayout& layout, const std::array<float, 3>& twist,
                                     const std::array<float, 2>& command, float psi, bool flip_rows,
                                     float goal_yaw_sin) {
  SignedPermutation m;
  m.index.resize(static_cast<std::size_t>(layout.dim()));
  m.sign.assign(m.index.size(), 1.0f);
  const auto set = [&](int to, int from, float sign) {
    m.index[static_cast<std::size_t>(to)] = from;
    m.sign[static_cast<std::size_t>(to)] = sign;
  };
  const auto set_twist = [&](int to, int from) {
    for (int k = 0; k < 3; ++k) set(to + k, from + k, twist[k]);
  };
  set_twist(ObsLayout::kObjTwist, ObsLayout::kObjTwist);
  set(ObsLayout::kCommand, ObsLayout::kCommand, command[0]);
  set(ObsLayout::kCommand + 1, ObsLayout::kCommand + 1, command[1]);
  set_twist(ObsLayout::kLastAction, ObsLayout::kLastAction + 3);
  set_twist(ObsLayout::kLastAction + 3, ObsLayout::kLastAction);
  set_twist(ObsLayout::kBase1Twist, ObsLayout::kBase2Twist);
  set_twist(ObsLayout::kBase2Twist, ObsLayout::kBase1Twist);
  set(ObsLayout::kPsi1, ObsLayout::kPsi2, psi);
  set(ObsLayout::kPsi2, ObsLayout::kPsi1, psi);
  for (int c = 0; c < layout.maps(); ++c) {
    const int at = ObsLayout::kHeightMap + c * layout.height_points();
    for (int i = 0; i < layout.nx; ++i)
      for (int j = 0; j < layout.ny; ++j)
        set(at + i * layout.ny + j, at + (flip_rows ? layout.nx - 1 - i : i) * layout.ny + (layout.ny - 1 - j), 1.0f);
  }
  if (layout.waypoint_distance) set(layout.waypoint_distance_index(), layout.waypoint_distance_index(), 1.0f);
  if (layout.goal_yaw) {
    set(layout.goal_yaw_index(), layout.goal_yaw_index(), 1.0f);
    set(layout.goal_yaw_index() + 1, layout.goal_yaw_index() + 1, goal_yaw_sin);
  }
  return m;
}

}  // namespace

SignedPermutation mirror_observation_map(const ObsLayout& layout) {
  // (vx, vy, wz) -> (vx, -vy, -wz); (cx, cy) -> (cx, -cy); psi_1 <-> -psi_2; (i, j) <-> (i, ny - 1 - j);
  // dpsi -> -dpsi.
  return agents_swapped_map(layout, {1.0f, -1.0f, -1.0f}, {1.0f, -1.0f}, -1.0f, false, -1.0f);
}

SignedPermutation mirror_action_map() { return {{3, 4, 5, 0, 1, 2}, {1.0f, -1.0f, -1.0f, 1.0f, -1.0f, -1.0f}}; }

SignedPermutation turn_observation_map(const ObsLayout& layout) {
  // (vx, vy, wz) -> (-vx, -vy, wz); (cx, cy) -> (-cx, -cy); psi_1 <-> psi_2 (turn_observation adds -pi);
  // (i, j) <-> (nx - 1 - i, ny - 1 - j); dpsi -> dpsi - pi, the same 2 dpsi.
  return agents_swapped_map(layout, {-1.0f, -1.0f, 1.0f}, {-1.0f, -1.0f}, 1.0f, true, 1.0f);
}

SignedPermutation turn_action_map() { return {{3, 4, 5, 0, 1, 2}, {-1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f}}; }

void turn_observation(const ObsLayout& layout, const SignedPermutation& map, const float* in, float* out) {
  TANDEM_CHECK(map.size() == layout.dim(), "turn map of the layout's size");
  map.apply(in, out);
  for (int k : {ObsLayout::kPsi1, ObsLayout::kPsi2})
    out[k] = static_cast<float>(wrap_angle(static_cast<double>(out[k]) - std::numbers::pi));
}

TurnFrame::TurnFrame(const ObsLayout& layout, const ObservationConfig& cfg, const ActionConfig& action)
    : layout_(layout), hysteresis_(cfg.turn_hysteresis) {
  if (!cfg.turn) return;
  if (action.v_min != -action.v_max)
    throw UserError(fmt::format("observation.turn needs action.v_min = -action.v_max, got v_min {} and v_max {}",
                                action.v_min, action.v_max));
  obs_map_ = turn_observation_map(layout);
  action_map_ = turn_action_map();
  scratch_.resize(static_cast<std::size_t>(layout.dim()));
}

void TurnFrame::observe(double c_x, float* obs) {
  if (!enabled()) return;
  if (c_x < -hysteresis_) turned_ = true;
  if (c_x > hysteresis_) turned_ = false;
  if (!turned_) return;
  std::copy_n(obs, scratch_.size(), scratch_.begin());
  turn_observation(layout_, obs_map_, scratch_.data(), obs);
}

void TurnFrame::act(const float* in, float* out) const {
  if (turned_)
    action_map_.apply(in, out);
  else
    std::copy_n(in, ObsLayout::kActionDim, out);
}

}  // namespace tandem
