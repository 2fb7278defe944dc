#pragma once
// Simulated onboard sensing for the deploy pipeline (paper Sec. V, in simulation): from the MuJoCo world's state, each robot's
// odometry estimate (random-walk drift plus white noise) and its depth cameras' height samples (rays from the camera
// to a ground grid, limited range, noisy, occluded by the boxes and the other robot), both in its odometry frame.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "config/config.h"
#include "deploy/elevation_map.h"
#include "deploy/object_frame.h"
#include "sim/world.h"
#include "terrain/terrain.h"

namespace tandem {

/// First hit of the ray c + t (target - c), t in (0, 1], with an upright box of footprint `box` and heights [0, top]:
/// t, and whether it enters through the top face; nullopt when it misses. (The slab method in the box's frame.)
struct RayHit {
  double t;
  bool top;
};
std::optional<RayHit> ray_box(const Eigen::Vector3d& c, const Eigen::Vector3d& target, const Box& box);

/// One system's simulated sensors, re-seeded per trial.
class OnboardSensing {
 public:
  /// `perfect`: no drift, no noise (the sensing of the privileged mode and of the equality tests).
  OnboardSensing(const Config& cfg, std::uint64_t seed, bool perfect);
  /// Starts a trial: each odometry frame at its robot's true pose now (what the paper's alignment procedure
  /// establishes), drift zero.
  void reset(const World& world);
  /// T_world_odom of both robots.
  const std::array<SE2, 2>& world_from_odom() const { return world_from_odom_; }
  /// Robot i's odometry at time t: the true pose in its odometry frame with the drift accumulated since the last
  /// call and white noise; the twist in its base frame with noise.
  RobotEstimate estimate(int i, const World& world, double t);
  /// One depth scan of robot i: heights of the ground, `boxes` and the other robot seen from its camera, placed in
  /// its odometry frame with its drifted pose. Each ray's hit stands for its pixel's footprint (ray_spacing square,
  /// sampled at deploy.map.resolution). Cells under its own body are not seen.
  std::vector<HeightSample> scan(int i, const World& world, const std::vector<Box>& boxes);

 private:
  Config cfg_;
  bool perfect_;
  std::mt19937 rng_;
  std::array<SE2, 2> world_from_odom_{};
  std::array<SE2, 2> drift_{};  ///< accumulated odometry error (x, y, yaw) in each odometry frame
  std::array<double, 2> last_t_{};
  /// The drifted estimate of robot i's true world pose, in its odometry frame.
  SE2 drifted_pose_in_odom(int i, const SE2& true_in_world) const;
};

}  // namespace tandem
