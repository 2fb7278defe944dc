#pragma once
// The high-level training environment of the paper's Method section: at 20 Hz it takes the six object-frame
// base velocities, rotates them into each base frame for the low level, steps the physics, and returns the
// observation, the reward (a table of named terms), the terminations and the curriculum's level changes.
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "config/config.h"
#include "env/episode_source.h"
#include "env/observation.h"
#include "env/rewards.h"
#include "env/terminations.h"
#include "sim/locomotion.h"
#include "sim/world.h"

namespace tandem {

/// A finished episode, for logs: per-term sums, progress and outcome.
struct EpisodeLog {
  int env_id = 0;
  int level = 0;
  int steps = 0;
  double episode_return = 0.0;
  double progress = 0.0;  ///< fraction of the path covered
  bool success = false;   ///< the goal waypoint was reached
  EndReason reason = EndReason::kNone;
  std::vector<double> term_sums;   ///< one per reward term, in table order
  int contact_steps = 0;           ///< steps with any system-obstacle contact above threshold
  int obstacle_contact_steps = 0;  ///< steps with an obstacle's contact above threshold (the ground's left out)
  int ground_contact_steps = 0;    ///< steps with a leg, torso or bar on the ground or relief above threshold
};

/// What one high-level step returns beside the observation.
struct StepResult {
  double reward = 0.0;
  bool terminated = false;  ///< goal, tilt, height, out of bounds, invalid action or blow-up
  bool time_out = false;    ///< the episode's time ran out (bootstrap the value)
  bool done() const { return terminated || time_out; }
};

/// Six values squashed into [v_min, v_max] by the scaled tanh of the paper's actor head.
double squash_action(double raw, const ActionConfig& cfg);

/// One environment: a World, its low level, an episode source and the episode's state.
class CarryEnv {
 public:
  /// `prototype` is the compiled world of source->world_spec(cfg), shared by all envs; the env's rng is
  /// std::mt19937(seed + env_id).
  CarryEnv(const Config& cfg, std::shared_ptr<const EpisodeSource> source, std::shared_ptr<const mjModel> prototype,
           int env_id, std::uint64_t seed);

  const ObsLayout& layout() const { return layout_; }
  int obs_dim() const { return layout_.dim(); }
  const std::vector<RewardTerm>& reward_terms() const { return terms_; }

  /// Starts a new episode at the current level and writes its first observation.
  void reset(float* obs);
  /// One high-level step with `action` (6 values, clamped to [v_min, v_max]). On a finished episode the
  /// env logs it, updates its level and (unless auto-reset is off) resets, so `obs` is the next episode's.
  StepResult step(const float* action, float* obs);

  /// Writes the observation of the current state again (fresh noise), e.g. to time observation building.
  void observe(float* obs) { write_observation(obs); }
  /// Off: a finished episode stays finished (its last observation is written) until reset() is called.
  void set_auto_reset(bool on) { auto_reset_ = on; }
  int level() const { return level_; }
  void set_level(int level);
  const EpisodeSpec& episode() const { return episode_; }
  int next_waypoint() const { return next_wp_; }
  /// Guides the policy along `route` (world xy points from near the object on, e.g. a global planner's, through the
  /// remaining waypoints): the command points at the first route point at least `lookahead` [m] from the object
  /// (the last point when none is), and never at one past the next waypoint (a route point within R_wp of it stops
  /// the look-ahead there and the command points at the waypoint itself). The episode's waypoints still decide
  /// success. An empty route: the waypoints.
  void set_route(std::vector<Vec2> route, double lookahead);
  /// The route point the command points at, when a route is set.
  std::optional<Vec2> route_target() const;
  double episode_time() const { return steps_ * dt_hl_; }
  const World& world() const { return *world_; }
  /// Mutable access for tools and tests that perturb the physics (pushes, injected faults).
  World& mutable_world() { return *world_; }
  const std::vector<double>& last_terms() const { return last_terms_; }
  /// The finished episode of the last step, if any (taken once).
  std::optional<EpisodeLog> take_finished_episode();
  /// Episodes ended by a non-finite action, and by a numerical blow-up of the physics.
  int invalid_action_resets() const { return invalid_action_resets_; }
  int diverged_resets() const { return diverged_resets_; }
  /// Obstacles in range of the system that found no free box slot (raise sim.box_slots if non-zero).
  int slot_overflows() const { return slot_overflows_; }
  /// Largest force the bar's closing joint transmitted during the last step [N] (diagnostics); full body: the
  /// force at the end of the step, computed when asked (one extra RNE pass).
  double bar_constraint_force() const { return world_->full_body() ? world_->bar_constraint_force() : bar_force_; }
  /// Contact force on base1, base2, bar during the last step (max over physics steps) [N].
  const std::array<double, 3>& contact_forces() const { return contact_force_; }
  /// The base velocities applied at the last step, clamped to the action bounds, object frame, agents as the world
  /// labels them (with observation.turn, the policy's action turned back).
  std::array<float, 6> applied_action() const;
  /// True while the observation and the action are in the turned frame (observation.turn).
  bool turned() const { return turn_.turned(); }
  /// Whether this env turns its frame as observation.turn says (the default) or always observes and acts plain: the
  /// simulated world under a deploy pipeline, which turns the frame itself. Takes effect at once.
  void set_frame_turns(bool on);
  /// Distance to the nearest obstacle of base1, base2 and the object at the last step [m] (the object's at its
  /// origin or along the bar, rewards.d_min_obj).
  const std::array<double, 3>& d_min() const { return d_min_; }
  /// Distance from the object's origin to the nearest moving box's footprint at the last step [m]; infinity when the
  /// episode has none (what train --teacher-moving picks its teacher by).
  double moving_box_distance() const;
  /// Distance from the object's origin to the episode's last waypoint [m] (what train.teacher_goal_radius reads).
  double goal_distance() const { return (episode_.path.back() - object_.position()).norm(); }
  /// observation.goal_yaw's a at the last step: how strongly the next waypoint asks for its yaw (0: not at all).
  double goal_yaw_weight() const { return goal_yaw_a_; }
  /// The command latency of this episode, in physics steps (locomotion.randomization.latency_s).
  int latency_steps() const { return latency_steps_; }

 private:
  void start_episode();
  void stream_obstacles();
  void compute_state();
  /// observation.goal_yaw's a and dpsi for the next waypoint (its psi_fit computed once per waypoint).
  void update_goal_yaw(int waypoint);
  void write_observation(float* obs);
  void finish_episode(EndReason reason, float* obs, StepResult& r);
  std::vector<Box> moving_boxes_now(double t) const;
  double min_distance(const Vec2& p, const std::vector<Box>& moving) const;

  Config cfg_;
  std::shared_ptr<const EpisodeSource> source_;
  std::unique_ptr<World> world_;
  std::unique_ptr<LocomotionModel> loco_;
  ObsLayout layout_;
  std::vector<RewardTerm> terms_;
  int env_id_ = 0;
  std::mt19937 rng_;
  bool auto_reset_ = true;
  int decimation_ = 5;
  double dt_hl_ = 0.05;
  double L_ = 2.0;

  EpisodeSpec episode_;
  int level_ = 0;
  int steps_ = 0;
  int next_wp_ = 1;
  std::array<double, 6> action_{}, last_action_{};
  Twist2 v_obj_in_obj_, v_obj_in_obj_prev_;
  SE2 object_;
  Vec2 c_obj_{1.0, 0.0};
  double d_wp_ = 0.0;     ///< the way left to the next waypoint along the command (observation.waypoint_distance)
  int goal_yaw_wp_ = -1;  ///< the waypoint psi_fit_ belongs to (-1: none yet this episode)
  std::optional<double> psi_fit_;  ///< observation.goal_yaw's psi_fit there (nullopt: it constrains no yaw)
  double goal_yaw_a_ = 0.0, goal_yaw_dpsi_ = 0.0;  ///< its a and dpsi now
  TurnFrame turn_;                                 ///< observation.turn: the frame the policy sees and acts in
  std::array<double, 3> d_min_{}, contact_force_{}, ground_contact_force_{}, obstacle_contact_force_{};
  std::vector<Vec2> route_;  ///< set_route's points (empty: head for the next waypoint)
  double route_lookahead_ = 0.0;
  std::vector<Vec2> obj_history_;  ///< ring of the last T_stand + 1 object positions
  int history_count_ = 0;
  double bar_force_ = 0.0;
  /// Commands on their way to the low level: (physics step at which it arrives, command in each base frame).
  std::deque<std::pair<long, std::array<Twist2, 2>>> pending_;
  int latency_steps_ = 0;

  std::vector<int> slot_box_;  ///< static box index held by each slot (-1 free); moving boxes first
  int moving_slots_ = 0;
  std::vector<std::pair<double, int>> near_;
  std::vector<Box> moving_now_;
  std::vector<float> z_past_;  ///< scratch: the height map of motion_delay_s ago (observation.motion)

  double return_ = 0.0;
  std::vector<double> term_sums_, last_terms_;
  int contact_steps_ = 0, obstacle_contact_steps_ = 0, ground_contact_steps_ = 0;
  std::optional<EpisodeLog> finished_;
  int invalid_action_resets_ = 0, diverged_resets_ = 0, slot_overflows_ = 0;
};

}  // namespace tandem
