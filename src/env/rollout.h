#pragma once
// One recorded episode of any controller on any episode source: the trajectory of the object and both
// bases, and the paper's metrics (success, path lengths of agent 1, agent 2 and the object, contacts).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "env/carry_env.h"
#include "env/episode_source.h"

namespace tandem {

/// A controller: observation in, six object-frame base velocities out.
using Policy = std::function<std::array<float, 6>(const float* obs)>;

/// One recorded high-level step.
struct RolloutSample {
  double t = 0.0;
  SE2 object, base1, base2;
  std::array<float, 6> action{};
  double reward = 0.0;
  std::array<double, 3> d_min{};          ///< base1, base2, object [m]
  std::array<double, 3> contact_force{};  ///< base1, base2, bar [N]
  double bar_force = 0.0;                 ///< bar closing-joint force [N]
  int next_waypoint = 1;
  std::vector<double> qpos;  ///< the world's full MuJoCo qpos, when the recorder keeps the state (replays)
};

/// A finished rollout and its metrics.
struct RolloutResult {
  std::vector<RolloutSample> samples;  ///< the first is the start state
  EndReason reason = EndReason::kNone;
  bool success = false;          ///< the goal was reached within R_wp before the time limit
  bool collision_free = false;   ///< success with no system-obstacle contact above threshold
  bool obstacle_free = false;    ///< success with no contact above threshold but the ground's (legs on a riser allowed)
  int ground_contact_steps = 0;  ///< steps with a leg, torso or bar on the ground or relief above threshold
  double time_s = 0.0;
  double length_agent1 = 0.0, length_agent2 = 0.0, length_object = 0.0;  ///< travelled path lengths [m]
  double turn_agent1 = 0.0, turn_agent2 = 0.0;                           ///< the bases' summed |yaw increments| [rad]
  double episode_return = 0.0;
  std::vector<std::string> term_names;
  std::vector<double> term_sums;
};

/// Sets the rollout's travelled path lengths of agent 1, agent 2 and the object, and the angles the two bases
/// turned (each yaw increment wrapped to (-pi, pi]), from its samples.
void measure_path_lengths(RolloutResult& r);

/// Records an env's episode step by step and turns it into a RolloutResult.
class RolloutRecorder {
 public:
  /// Records the env's current (start) state; `record_state` also keeps each sample's full qpos.
  explicit RolloutRecorder(const CarryEnv& env, bool record_state = false);
  /// Records the state after a step that earned `reward`, with the action the env applied (CarryEnv::applied_action).
  void record(const CarryEnv& env, double reward);
  /// The result, from the finished episode's log.
  RolloutResult finish(const CarryEnv& env, const EpisodeLog& log);

 private:
  RolloutResult out_;
  bool record_state_;
};

/// Called before every decision of a rollout with its env (a route above the policy sets the env's route here).
using BeforeDecision = std::function<void(CarryEnv& env)>;

/// Runs one episode of `policy` on `source` with env seed `seed` (the env's rng is seeded seed + 0);
/// `record_state` keeps every sample's full qpos (what a replay needs); `before`, when set, runs before each
/// decision.
RolloutResult run_rollout(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const Policy& policy,
                          std::uint64_t seed, bool record_state = false, const BeforeDecision& before = nullptr);

}  // namespace tandem
