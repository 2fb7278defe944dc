#pragma once
// The centralized observation of paper III-D: its exact index layout (written once, here, and in the
// docs/design.md), the two agents' local observations of the decentralized baseline, the height-map sampler and the
// noise augmentation.
#include <array>
#include <random>
#include <string>
#include <vector>

#include "core/agent_slice.h"
#include "config/config.h"
#include "core/geometry.h"
#include "core/symmetry.h"
#include "terrain/terrain.h"

namespace tandem {

/// Index layout of the observation vector.
///   [0, 3)    v_obj_in_obj       object twist (v_x, v_y, w_z) in the object frame
///   [3, 5)    c_obj              command: unit direction to the next waypoint, object frame
///   [5, 11)   last_action        a^{t-1}: (v_x, v_y, w_z) of base 1, then base 2, object frame
///   [11, 14)  v_base1_in_obj     base 1 twist in the object frame
///   [14, 17)  v_base2_in_obj     base 2 twist in the object frame
///   [17]      psi_obj_base1      yaw of base 1 relative to the object frame [rad]
///   [18]      psi_obj_base2      yaw of base 2 relative to the object frame [rad]
///   [19, 19 + nx*ny)  z          heights [m]; point (i, j) at index 19 + i*ny + j lies at object-frame
///                                x = (i - (nx-1)/2) h_res, y = (j - (ny-1)/2) h_res
///   [19 + nx*ny, 19 + 2 nx*ny)   dz, only with observation.motion: z(t) - z(t - delay_s) at the same points,
///                                both from world-fixed maps (static obstacles cancel; a moving box shows as a
///                                band of + cells ahead of it and - cells behind)
///   [19 + maps*nx*ny]            d_wp, only with observation.waypoint_distance: min(|next waypoint - object|, max) [m]
///   [goal_yaw_index(), +2)        only with observation.goal_yaw: (a cos 2 dpsi, a sin 2 dpsi), dpsi = psi_fit -
///                                psi_obj, psi_fit the yaw of most clearance at the next waypoint (modulo pi: the
///                                turned pair fits alike) and a in [0, 1] how near it is, 0 where it constrains no yaw
struct ObsLayout {
  static constexpr int kObjTwist = 0;
  static constexpr int kCommand = 3;
  static constexpr int kLastAction = 5;
  static constexpr int kBase1Twist = 11;
  static constexpr int kBase2Twist = 14;
  static constexpr int kPsi1 = 17;
  static constexpr int kPsi2 = 18;
  static constexpr int kHeightMap = 19;
  static constexpr int kActionDim = 6;

  int nx = 14;  ///< points along object x: floor(H / h_res) + 1
  int ny = 21;  ///< points along object y: floor(W / h_res) + 1
  double h_res = 0.3;
  bool motion = false;                       ///< the dz channel follows the height map
  bool waypoint_distance = false;            ///< d_wp follows the maps
  bool goal_yaw = false;                     ///< the goal-yaw pair follows d_wp (or the maps)
  ReliefView relief = ReliefView::kHeights;  ///< what the map reads of relief (observation.relief)

  static ObsLayout from_config(const ObservationConfig& cfg);
  int height_points() const { return nx * ny; }
  /// Maps of height_points() each from kHeightMap on: z, then dz with `motion`.
  int maps() const { return motion ? 2 : 1; }
  int dim() const { return goal_yaw_index() + (goal_yaw ? 2 : 0); }
  /// First index of the dz channel (valid with `motion`).
  int motion_offset() const { return kHeightMap + height_points(); }
  /// Index of d_wp (valid with `waypoint_distance`).
  int waypoint_distance_index() const { return kHeightMap + height_points() * maps(); }
  /// Index of a cos 2 dpsi, a sin 2 dpsi following it (valid with `goal_yaw`).
  int goal_yaw_index() const { return waypoint_distance_index() + (waypoint_distance ? 1 : 0); }
  /// Object-frame position of height-map point (i, j).
  Vec2 point_in_obj(int i, int j) const { return {(i - 0.5 * (nx - 1)) * h_res, (j - 0.5 * (ny - 1)) * h_res}; }
  /// A name per index, e.g. "v_obj_in_obj.vx", "z[3,7]" (for logs and docs/design.md).
  std::vector<std::string> names() const;
};

/// The non-map entries of the observation ([0, kHeightMap)), all in the object frame: CarryEnv fills it from the
/// simulator's state (plus its noise), the deploy pipeline (src/deploy) from the two robots' estimates. One writer,
/// write_observation_state, puts it into the layout for both.
struct ObservationState {
  Twist2 v_obj_in_obj;
  Vec2 c_obj;
  std::array<double, ObsLayout::kActionDim> last_action;
  Twist2 v_base1_in_obj, v_base2_in_obj;
  double psi_obj_base1, psi_obj_base2;
};

/// Writes entries [0, ObsLayout::kHeightMap) of an observation from `s`.
void write_observation_state(const ObservationState& s, float* obs);

/// The decentralized MAPPO baseline (paper IV): each agent's local observation as indices of the global one,
/// and its entries of the joint action. Agent 1 is base 1 (at -y of the object frame), agent 2 base 2 (+y):
///   local [0, 3)   <- [0, 3)    object twist          local [5, 8)  <- own base twist: [11, 14) or [14, 17)
///   local [3, 5)   <- [3, 5)    command               local [8]     <- own relative yaw: [17] or [18]
///   local [9, 9 + nx*c)         own half of the height map, row by row (i = 0..nx-1), columns j ascending:
///                               (with the motion channel, its own half of dz after it; then d_wp and the goal yaw)
///                               agent 1 j = 0..c-1 (y <= 0), agent 2 j = ny-c..ny-1 (y >= 0), c = ceil(ny/2).
/// With an odd ny the centre column j = (ny-1)/2 (y = 0) is seen by both agents; for the paper's 14 x 21 map
/// c = 11 and the local observation has 9 + 154 = 163 entries. The last action is not observed. Agent 1
/// outputs joint actions 0..2 (base 1's v_x, v_y, w_z), agent 2 outputs 3..5, both in the object frame.
std::vector<AgentSlice> mappo_agent_slices(const ObsLayout& layout);

/// The task's mirror symmetry: reflecting the world about the object's x-axis and swapping the agents' labels
/// keeps the object frame (its y-axis still points from agent 1 to agent 2). On the observation:
///   object twist (vx, vy, wz) -> (vx, -vy, -wz); command (cx, cy) -> (cx, -cy);
///   last action and base twists: base 1's (vx, vy, wz) <-> base 2's (vx, -vy, -wz);
///   psi_obj_base1 <-> -psi_obj_base2;  height point (i, j) <-> (i, ny - 1 - j);  d_wp unchanged;
///   goal yaw (a cos 2 dpsi, a sin 2 dpsi) -> (a cos 2 dpsi, -a sin 2 dpsi).
SignedPermutation mirror_observation_map(const ObsLayout& layout);
/// On the action: a' = (a3, -a4, -a5, a0, -a1, -a2) (0-based: base 1's and base 2's (vx, vy, wz) swap, y and
/// yaw rate flip).
SignedPermutation mirror_action_map();

/// The task's turn symmetry: turning the object frame by pi about its z-axis and swapping the agents' labels keeps
/// the object frame's convention (its y-axis from agent 1 to agent 2) and the physics (the robots are alike). On the
/// observation: object twist (vx, vy, wz) -> (-vx, -vy, wz); command (cx, cy) -> (-cx, -cy); last action and base
/// twists: base 1's (vx, vy, wz) <-> base 2's (-vx, -vy, wz); height point (i, j) <-> (nx - 1 - i, ny - 1 - j) (the
/// map is centred on the object); d_wp and the goal yaw unchanged (2 dpsi moves by 2 pi); and psi_obj_base1 <->
/// psi_obj_base2 - pi, which no signed permutation writes: turn_observation adds it. The map is that permutation with
/// psi's swap.
SignedPermutation turn_observation_map(const ObsLayout& layout);
/// On the action: a' = (-a3, -a4, a5, -a0, -a1, a2): the bases swap, their x and y velocities flip.
SignedPermutation turn_action_map();
/// Writes the turned image of `in` into `out` (they must not overlap): turn_observation_map(layout), then each
/// relative yaw psi' = wrap(psi - pi). Applied twice it gives `in` back (up to the wrap of a yaw at +-pi).
void turn_observation(const ObsLayout& layout, const SignedPermutation& map, const float* in, float* out);

/// observation.turn: which frame the policy sees, shared by CarryEnv and the deploy pipeline. Turned (the task's turn
/// symmetry) once the plain command's c_x falls below -hysteresis, plain again once it rises above +hysteresis, so the
/// policy always sees its command ahead of or across the bar and never behind; off, it passes everything through.
class TurnFrame {
 public:
  TurnFrame() = default;
  /// Off unless cfg.turn; on, action.v_min must be -action.v_max (the turned action flips signs): else a UserError.
  TurnFrame(const ObsLayout& layout, const ObservationConfig& cfg, const ActionConfig& action);
  bool enabled() const { return !obs_map_.empty(); }
  bool turned() const { return turned_; }
  /// A new episode starts plain.
  void reset() { turned_ = false; }
  /// Updates the frame from the plain observation's command x and, while turned, turns `obs` in place.
  void observe(double c_x, float* obs);
  /// Writes the plain frame's action for the policy's `in` (turned back while turned); `out` may not be `in`.
  void act(const float* in, float* out) const;

 private:
  ObsLayout layout_;
  double hysteresis_ = 0.0;
  bool turned_ = false;
  SignedPermutation obs_map_, action_map_;
  std::vector<float> scratch_;
};

/// Writes the noiseless height map seen from `object`: the static boxes and, with layout.relief, the relief (the
/// higher of the two), plus the moving boxes, relative to the relief's height under the object (legged_gym's scan is
/// relative to the base; on flat ground the heights as they are).
void sample_height_map(const ObsLayout& layout, const SE2& object, const Terrain& terrain,
                       const std::vector<Box>& moving, float* z);

/// The motion channel from two noiseless maps at the same points: dz = z_now - z_past.
void motion_map(int n, const float* z_now, const float* z_past, float* dz);

/// Perception augmentation of the motion channel: the noise of two maps (sqrt 2 x the per-cell std) and their
/// outliers (twice the rate, either sign).
void augment_motion_map(const ObsLayout& layout, const ObservationConfig& cfg, double H_obs, std::mt19937& rng,
                        float* dz);

/// Perception augmentation of the height map (hardware section): per-cell Gaussian noise, rare outliers,
/// and, with probability bar_artifact_prob, the bar seen as an obstacle along the object's y-axis.
void augment_height_map(const ObsLayout& layout, const ObservationConfig& cfg, double H_obs, double L,
                        std::mt19937& rng, float* z);

}  // namespace tandem
