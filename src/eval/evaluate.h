#pragma once
// `tandem eval`: a policy over N seeded trials of a scenario, run in lockstep so the policy sees a batch;
// success, collisions, path lengths (over successful trials, as in the paper), time to goal, and the
// measured decision rate of observation building plus policy on one core.
#include <cstdint>
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/config.h"
#include "deploy/sim_trial.h"
#include "env/rollout.h"
#include "eval/metrics.h"
#include "planner/trial.h"
#include "scenarios/scenario.h"

namespace tandem {

/// A batched controller: `n` observations in, `n` x 6 actions out.
using BatchPolicy = std::function<void(const float* obs, float* actions, int n)>;

/// Mean and (population) standard deviation.
struct MeanStd {
  double mean = 0.0, std = 0.0;
  int n = 0;
};
MeanStd mean_std(const std::vector<double>& v);

/// Command smoothness of recorded high-level actions (the env's 6 entries per step, clamped to [v_min, v_max]
/// as the env applies them; samples[0] is the start state and carries no action, so it is skipped).
struct ActionSmoothness {
  double mean_action_rate = 0.0;    ///< mean of |a_t - a_{t-1}| over consecutive steps of a trial and all 6 entries
  double fraction_at_bounds = 0.0;  ///< fraction of action entries within kAtBoundTolerance of v_min or v_max
  long rate_terms = 0;              ///< |a_t - a_{t-1}| terms averaged (6 per consecutive pair)
  long entries = 0;                 ///< action entries counted for fraction_at_bounds (6 per step)
};
/// [m/s, rad/s] an action entry this close to a bound counts as at the bound.
inline constexpr double kAtBoundTolerance = 1e-3;
/// The smoothness of all `rollouts` pooled: every step of every trial weighs the same; zeros when none has a step.
ActionSmoothness action_smoothness(const std::vector<RolloutResult>& rollouts, double v_min, double v_max);

/// What `evaluate` measures.
struct EvalResult {
  std::string scenario, method;
  int trials = 0;
  double duration_s = 0.0;
  double bar_length = 0.0;
  double success_rate = 0.0;                 ///< the paper's: goal reached within the time limit, over all trials
  double collision_free_success_rate = 0.0;  ///< goal reached, no obstacle contact above threshold; over all trials
  WilsonInterval success_rate_ci95, collision_free_success_rate_ci95;  ///< 95 % Wilson score intervals
  /// Command smoothness over all trials (not only successes); measured when action_metrics is set (RL methods and
  /// low-level planner execution, not kinematic planners, which issue no velocity commands).
  bool action_metrics = false;
  double mean_action_rate = 0.0;    ///< mean |a_t - a_{t-1}| per step and entry [m/s, rad/s]
  double fraction_at_bounds = 0.0;  ///< fraction of action entries at v_min or v_max
  /// Mean |pi(o) - M_a pi(M_o o)| per action entry over every decision (the mirror maps of env/observation.h);
  /// 0 for a perfectly mirror-symmetric controller. RL and scripted methods only.
  double equivariance_error = 0.0;
  double control_rate_hz = 20.0;
  double decisions_per_s = 0.0;  ///< observation + policy, batch 1, one core (RL methods)
  double frequency_hz = 0.0;     ///< planner: plans per second of wall-clock, one core (0 for RL methods)
  int plans = 0;                 ///< planner: plans over all trials
  MeanStd length_agent1, length_agent2, length_object, time_to_goal;  ///< over successful trials
  std::vector<std::string> end_reasons;                               ///< per trial
  std::vector<RolloutResult> rollouts;                                ///< per trial (kept for figures)
  double wall_s = 0.0;
  /// "env": CarryEnv's privileged observation; "privileged" / "onboard": through the deploy pipeline (src/deploy).
  std::string perception = "env";
  double latency_ms = 0.0;  ///< end-to-end input latency of the deploy pipeline
  DeployStats deploy;       ///< deploy pipeline only: estimation and map accuracy, watchdog
  /// "none", or the RouteGuide's name; with a route, its re-plans over all trials, those that found no route, and
  /// their mean wall-clock [ms].
  /// Path efficiency (SPL, Anderson et al. 2018): `shortest_route_m` is the object's shortest collision-free route
  /// for the whole system's footprint from the scenario's start through its waypoints (planner/route.h over the
  /// static boxes, once per evaluation; NaN when none); per trial S x shortest / max(object path, shortest), S the
  /// success (spl) or the collision-free success (spl_collision_free), averaged over all trials.
  double shortest_route_m = 0.0, spl = 0.0, spl_collision_free = 0.0;
  /// Mean over successful trials of (agent 1 path + agent 2 path) / (2 x object path): 1 when the robots walk the
  /// way the object does.
  double agent_path_ratio = 0.0;
  /// Mean over successful trials of (agent 1's + agent 2's turned angle) / (2 x time to goal) [rad/s]: how much the
  /// bases spin under the bar (bases that turn only with the object through the paper's 45 deg waypoint in 27 s:
  /// 0.79 rad / 27 s = 0.03).
  double base_turn_rate = 0.0;
  /// Falls: trials that ended with a base tilted past terminations.gamma or below terminations.T_h above the ground
  /// beneath it (the full-body robots), or tripped by the reduced order's relief model (locomotion.relief), and the
  /// simulated seconds all trials ran.
  int falls = 0;
  double simulated_s = 0.0;
  /// Success with no contact above threshold but the ground's, over all trials, with its interval: a leg on a
  /// riser or a torso on a tread is then not an obstacle contact (collision_free_success_rate counts it); and
  /// the share of all trials' decisions with a leg, torso or bar on the ground or relief above threshold.
  double obstacle_free_success_rate = 0.0;
  WilsonInterval obstacle_free_success_rate_ci95;
  double ground_contact_fraction = 0.0;
  std::string route = "none";
  long route_plans = 0, route_failures = 0;
  double route_plan_ms = 0.0;
};

/// `tandem eval --route global|explored`: a route above the policy. Every `replan_s` of simulated time each trial
/// asks `plan` for a route (world xy points) from its object pose through the waypoints from `next_waypoint` on,
/// and the env commands the policy along it (CarryEnv::set_route with `lookahead`). `plan` is called from worker
/// threads, for one trial at a time (its per-trial state needs no lock), and returns an empty route when it finds
/// none (the env then heads for the waypoints). `begin`, when set, is called once with the number of trials first.
struct RouteGuide {
  std::function<void(int trials)> begin;
  std::function<std::vector<Vec2>(int trial, const SE2& object, int next_waypoint)> plan;
  double replan_s = 1.0;
  double lookahead = 1.5;
  std::string name = "global";
  /// Whether a trial last planned at `last_plan` (-infinity: never) plans again at episode time `now`.
  bool due(double now, double last_plan) const { return now - last_plan >= replan_s - 1e-9; }
};

/// The global route over `scenario`'s static boxes (the map a robot team would hold; moving boxes are left to the
/// policy): planner/route.h with cfg.planner.route, the footprint grown by cfg.planner.margin, from the object's pose
/// through the waypoints still ahead, every planner.route.replan_s, the first point (the start) dropped.
RouteGuide global_route_guide(const Config& cfg, const Scenario& scenario);

/// The route over what each trial's robots have seen, no map beforehand: a static box joins a trial's map once a
/// point of the height map (observation.HxW at h_res around the object, as the policy sees it) has fallen inside
/// it, and stays; the unseen is taken as free. Each re-plan is an A* (plan_route) over the trial's known boxes, so a
/// dead end is found by walking into it and seeing its walls.
RouteGuide explored_route_guide(const Config& cfg, const Scenario& scenario);

/// The guide `name` names: "global" or "explored"; UserError for any other name.
RouteGuide make_route_guide(const std::string& name, const Config& cfg, const Scenario& scenario);

/// `tandem eval --perception`: run the trials through the deploy pipeline with this perception and latency.
struct DeployEvalOptions {
  Perception perception;
  double latency_s;
};

/// Runs `trials` episodes of `scenario` (trial k seeds its env with seed + k: start jitter, sensor and
/// low-level noise), `threads` workers stepping the envs. With `deploy`, every trial's observation and applied
/// action come from its DeployedTrial (seeded seed + k) instead of the env's observation.
EvalResult evaluate(const Config& cfg, const Scenario& scenario, const BatchPolicy& policy, const std::string& method,
                    int trials, std::uint64_t seed, int threads,
                    const std::optional<DeployEvalOptions>& deploy = std::nullopt,
                    const std::optional<RouteGuide>& route = std::nullopt);

/// The object's shortest collision-free route through `scenario` (planner/route.h, cfg.planner.route, the system's
/// footprint grown by cfg.planner.margin, static boxes only): its length [m], NaN when there is none.
double scenario_shortest_route(const Config& cfg, const Scenario& scenario);

/// Runs `trials` planner trials of `scenario` (trial k: run_planner_trial(..., seed, k)) on one thread; method
/// is "planner_<map>_<n_samples>" with "_ll" appended for low-level execution.
EvalResult evaluate_planner(const Config& cfg, const Scenario& scenario, const PlannerTrialOptions& opt, int trials,
                            std::uint64_t seed);
/// The method name evaluate_planner gives these options.
std::string planner_method_name(const Config& cfg, const PlannerTrialOptions& opt);

/// Decisions per second of observation building plus `policy` at batch 1 on one core, on `scenario`.
double measure_decision_rate(const Config& cfg, const Scenario& scenario, const BatchPolicy& policy, int repeats);

/// The JSON object of an evaluation (the schema in docs/design.md), without per-step samples.
nlohmann::ordered_json eval_result_json(const EvalResult& r);
/// The same, as indented text.
std::string eval_json(const EvalResult& r);

}  // namespace tandem
