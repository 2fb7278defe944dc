#include "deploy/sim_sensing.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.h"

namespace tandem {

std::optional<RayHit> ray_box(const Eigen::Vector3d& c, const Eigen::Vector3d& target, const Box& box) {
  // The ray in the box's frame: origin o, direction d (t in (0, 1] reaches the target).
  const Vec2 o2 = rotate(Vec2(c.x() - box.x, c.y() - box.y), -box.yaw);
  const Vec2 d2 = rotate(Vec2(target.x() - c.x(), target.y() - c.y()), -box.yaw);
  const double o[3] = {o2.x(), o2.y(), c.z()}, d[3] = {d2.x(), d2.y(), target.z() - c.z()};
  const double lo[3] = {-0.5 * box.size_x, -0.5 * box.size_y, 0.0},
               hi[3] = {0.5 * box.size_x, 0.5 * box.size_y, box.height};
  double t_in = 0.0, t_out = 1.0;
  int enter_axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
      continue;
    }
    double t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      enter_axis = a;
    }
    t_out = std::min(t_out, t1);
    if (t_in > t_out) return std::nullopt;
  }
  if (enter_axis < 0) return std::nullopt;  // the camera is inside the box
  return RayHit{t_in, enter_axis == 2};
}

OnboardSensing::OnboardSensing(const Config& cfg, std::uint64_t seed, bool perfect)
    : cfg_(cfg), perfect_(perfect), rng_(static_cast<std::mt19937::result_type>(seed)) {}

void OnboardSensing::reset(const World& world) {
  for (int i = 0; i < 2; ++i) {
    world_from_odom_[i] = world.base_pose(i);
    drift_[i] = SE2{0.0, 0.0, 0.0};
    last_t_[i] = world.time();
  }
}

SE2 OnboardSensing::drifted_pose_in_odom(int i, const SE2& true_in_world) const {
  const SE2& odom = world_from_odom_[i];
  const Vec2 p = odom.inverse_transform(true_in_world.position());
  return {p.x() + drift_[i].x, p.y() + drift_[i].y, wrap_angle(true_in_world.yaw - odom.yaw + drift_[i].yaw)};
}

RobotEstimate OnboardSensing::estimate(int i, const World& world, double t) {
  const DeploySensingConfig& s = cfg_.deploy.sensing;
  std::normal_distribution<double> n01(0.0, 1.0);
  if (!perfect_ && t > last_t_[i]) {
    const double sq = std::sqrt(t - last_t_[i]);
    drift_[i].x += s.pose_drift_xy * sq * n01(rng_);
    drift_[i].y += s.pose_drift_xy * sq * n01(rng_);
    drift_[i].yaw += s.pose_drift_yaw * sq * n01(rng_);
  }
  last_t_[i] = std::max(last_t_[i], t);
  RobotEstimate e;
  e.stamp = t;
  const SE2 true_pose = world.base_pose(i);
  e.pose_in_odom = drifted_pose_in_odom(i, true_pose);
  const Twist2 v = world.base_twist_in_world(i).expressed_in_rotated(true_pose.yaw);
  e.twist_in_base = v;
  if (!perfect_) {
    e.pose_in_odom.x += s.pose_noise_xy * n01(rng_);
    e.pose_in_odom.y += s.pose_noise_xy * n01(rng_);
    e.pose_in_odom.yaw = wrap_angle(e.pose_in_odom.yaw + s.pose_noise_yaw * n01(rng_));
    e.twist_in_base.vx += s.twist_noise_lin * n01(rng_);
    e.twist_in_base.vy += s.twist_noise_lin * n01(rng_);
    e.twist_in_base.wz += s.twist_noise_ang * n01(rng_);
  }
  return e;
}

std::vector<HeightSample> OnboardSensing::scan(int i, const World& world, const std::vector<Box>& boxes) {
  const DeploySensingConfig& s = cfg_.deploy.sensing;
  const SystemConfig& sys = cfg_.system;
  const SE2 me = world.base_pose(i), other = world.base_pose(1 - i);
  const Box own{me.x, me.y, sys.base_length, sys.base_width, s.robot_height, me.yaw};
  // The other robot as its cameras' rays meet it; the bar is above the cameras (camera_height < bar_height).
  const Box other_body{other.x, other.y, sys.base_length, sys.base_width, s.robot_height, other.yaw};
  std::vector<const Box*> near;
  for (const Box& b : boxes)
    if (b.distance(me.position()) < s.range) near.push_back(&b);
  near.push_back(&other_body);
  const Eigen::Vector3d cam(me.x, me.y, s.camera_height);
  // The measured point goes into the odometry frame through the drifted pose: p_odom = T_est (T_true^-1 p_world).
  const SE2 est = drifted_pose_in_odom(i, me);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(s.noise_height));
  std::vector<HeightSample> out;
  const double sp = s.ray_spacing;
  const int n = static_cast<int>(std::floor(s.range / sp));
  const int k = std::max(1, static_cast<int>(std::lround(sp / cfg_.deploy.map.resolution)));
  // Rays aim at a ground grid aligned with the world axes, anchored on whole multiples of the spacing.
  const double gx0 = std::round(me.x / sp) * sp, gy0 = std::round(me.y / sp) * sp;
  for (int a = -n; a <= n; ++a) {
    for (int b = -n; b <= n; ++b) {
      const Eigen::Vector3d target(gx0 + a * sp, gy0 + b * sp, 0.0);
      const double horizontal = std::hypot(target.x() - cam.x(), target.y() - cam.y());
      if (horizontal > s.range || own.contains({target.x(), target.y()})) continue;
      double t_best = 1.0;
      float z = 0.0f;  // the ground
      for (const Box* box : near) {
        const auto hit = ray_box(cam, target, *box);
        // A face hit reads the obstacle's top: the camera's vertical field of view covers the face above the ray.
        if (hit && hit->t < t_best) {
          t_best = hit->t;
          z = static_cast<float>(box->height);
        }
      }
      const Vec2 p_world(cam.x() + t_best * (target.x() - cam.x()), cam.y() + t_best * (target.y() - cam.y()));
      // A depth pixel covers the ray's share of the ground grid: k x k samples at the map's resolution around the
      // hit, one noise draw each.
      for (int u = 0; u < k; ++u)
        for (int v = 0; v < k; ++v) {
          const Vec2 q = p_world + Vec2((u - 0.5 * (k - 1)) * sp / k, (v - 0.5 * (k - 1)) * sp / k);
          const Vec2 p_odom = est.transform(me.inverse_transform(q));
          out.push_back({p_odom.x(), p_odom.y(), perfect_ ? z : z + noise(rng_)});
        }
    }
  }
  return out;
}

}  // namespace tandem
