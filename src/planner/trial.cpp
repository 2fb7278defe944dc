#include "planner/trial.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "env/carry_env.h"
#include "env/episode_source.h"
#include "env/scripted.h"

namespace tandem {
namespace {

/// The trial's end when it may plan no more ("max_plans", "plan_budget"), nullptr while it may.
const char* planning_limit(const PlannerTrial& out, const PlannerConfig& pc) {
  if (out.plans >= pc.max_plans) return "max_plans";
  if (out.plan_wall_s >= pc.trial_plan_budget_s) return "plan_budget";
  return nullptr;
}

/// The region a plan may use and the obstacles it knows, for the map mode.
struct Knowledge {
  OrientedRect region;
  std::vector<Box> obstacles;
};

/// The whole scenario (start, waypoints, boxes) grown by the terrain border: the full map's region.
OrientedRect full_region(const Scenario& sc, const EpisodeSpec& ep, double border) {
  double lo_x = ep.start.x, hi_x = ep.start.x, lo_y = ep.start.y, hi_y = ep.start.y;
  const auto grow = [&](double x, double y, double r) {
    lo_x = std::min(lo_x, x - r);
    hi_x = std::max(hi_x, x + r);
    lo_y = std::min(lo_y, y - r);
    hi_y = std::max(hi_y, y + r);
  };
  for (const Vec2& p : ep.path) grow(p.x(), p.y(), 0.0);
  for (const Box& b : sc.obstacles) grow(b.x, b.y, 0.5 * std::hypot(b.size_x, b.size_y));
  return OrientedRect{
      {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)}, 0.5 * (hi_x - lo_x) + border, 0.5 * (hi_y - lo_y) + border, 0.0};
}

Knowledge knowledge(const Config& cfg, MapMode map, const Scenario& sc, const OrientedRect& full, const SE2& object) {
  if (map == MapMode::kFull) return {full, sc.obstacles};
  const double H = cfg.observation.H, W = cfg.observation.W;
  return {height_map_area(object, H, W), crop_to_height_map(sc.obstacles, object, H, W)};
}

/// One plan from `q` toward `target` on what `map` lets the planner know, counted in `out` (plans, planning
/// time, and the first plan's roadmap and path).
Plan plan_once(ConfigurationPlanner& planner, const Config& cfg, MapMode map, const Scenario& sc,
               const OrientedRect& full, const SystemConfiguration& q, const Vec2& target, PlannerTrial& out) {
  const Knowledge k = knowledge(cfg, map, sc, full, q.object);
  const Plan plan = planner.plan({q, target, cfg.paths.R_wp, k.obstacles, k.region, map == MapMode::kLocal});
  ++out.plans;
  out.plan_wall_s += plan.plan_s;
  if (out.plans == 1) {
    out.first_roadmap = planner.last_roadmap();
    out.first_path = plan.path;
  }
  return plan;
}

/// Time [s] the system needs between two configurations when no base point moves faster than v_max and no
/// base turns faster than v_max rad/s (the action bound).
double step_time(const SystemConfiguration& a, const SystemConfiguration& b, double L, double v_max) {
  const auto ba = base_poses(a, L), bb = base_poses(b, L);
  double longest = (b.object.position() - a.object.position()).norm();
  for (int i = 0; i < 2; ++i) {
    longest = std::max(longest, (bb[i].position() - ba[i].position()).norm());
    longest = std::max(longest, std::abs(wrap_angle(bb[i].yaw - ba[i].yaw)));
  }
  return longest / v_max;
}

RolloutSample sample_of(const SystemConfiguration& q, double L, double t, int next_waypoint) {
  RolloutSample s;
  s.t = t;
  s.object = q.object;
  const auto b = base_poses(q, L);
  s.base1 = b[0];
  s.base2 = b[1];
  s.next_waypoint = next_waypoint;
  return s;
}

SystemConfiguration measured_configuration(const World& w) {
  const SE2 object = w.object_pose();
  return {object, wrap_angle(w.base_pose(0).yaw - object.yaw), wrap_angle(w.base_pose(1).yaw - object.yaw)};
}

PlannerTrial run_kinematic(const Config& cfg, const Scenario& sc, const PlannerTrialOptions& opt, std::uint64_t seed,
                           int trial) {
  const ScenarioSource source(cfg, sc);
  std::mt19937 rng(static_cast<std::uint32_t>(seed + trial));
  const EpisodeSpec ep = source.sample(0, rng);
  const double L = sc.bar_length.value_or(cfg.system.L);
  const SystemGeometry plan_geometry = SystemGeometry::from_config(cfg.system, L, cfg.planner.margin);
  const SystemGeometry exact = SystemGeometry::from_config(cfg.system, L, 0.0);
  ConfigurationPlanner planner(cfg.planner, plan_geometry, opt.n_samples, seed + trial);
  const OrientedRect full = full_region(sc, ep, cfg.terrain.border);
  const int n = static_cast<int>(ep.path.size());

  PlannerTrial out;
  SystemConfiguration q{ep.start, 0.0, 0.0};
  int next = 1;
  double t = 0.0;
  bool collided = false;
  int stuck = 0;
  out.rollout.samples.push_back(sample_of(q, L, t, next));
  while (next < n && (ep.path[next] - q.object.position()).norm() <= cfg.paths.R_wp) ++next;
  while (next < n) {
    if (const char* limit = planning_limit(out, cfg.planner)) {
      out.end = limit;
      break;
    }
    const Plan plan = plan_once(planner, cfg, opt.map, sc, full, q, ep.path[next], out);
    if (plan.status == PlanStatus::kNoPath) {
      if (++stuck >= cfg.planner.max_stuck_plans) {
        out.end = "stuck";
        break;
      }
      continue;
    }
    stuck = 0;
    double travelled = 0.0;
    for (std::size_t j = 1; j < plan.path.size(); ++j) {
      const SystemConfiguration prev = q;
      q = plan.path[j];
      t += step_time(prev, q, L, cfg.action.v_max);
      travelled += (q.object.position() - prev.object.position()).norm();
      collided = collided || system_collides(q, exact, sc.obstacles);
      const int before = next;
      while (next < n && (ep.path[next] - q.object.position()).norm() <= cfg.paths.R_wp) ++next;
      out.rollout.samples.push_back(sample_of(q, L, t, next));
      if (next != before) break;  // a waypoint reached: plan toward the next one
      if (opt.map == MapMode::kLocal && travelled >= cfg.planner.execute_distance) break;
    }
  }
  RolloutResult& r = out.rollout;
  r.success = next >= n;
  if (r.success) out.end = "goal";
  r.reason = r.success ? EndReason::kGoal : EndReason::kTimeOut;
  r.collision_free = r.success && !collided;
  r.obstacle_free = r.collision_free;  // the kinematic plan never touches the ground
  r.time_s = t;
  measure_path_lengths(r);
  return out;
}

/// Index of the path configuration nearest to the object among `window` ones from `from`.
std::size_t nearest_ahead(const std::vector<SystemConfiguration>& path, std::size_t from, const Vec2& p,
                          std::size_t window) {
  std::size_t best = from;
  double best_d = (path[from].object.position() - p).norm();
  for (std::size_t k = from + 1; k < path.size() && k <= from + window; ++k) {
    const double d = (path[k].object.position() - p).norm();
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

PlannerTrial run_low_level(const Config& cfg, Scenario sc, const PlannerTrialOptions& opt, std::uint64_t seed,
                           int trial) {
  const PlannerConfig& pc = cfg.planner;
  sc.duration_s = pc.max_duration_s;
  auto source = std::make_shared<const ScenarioSource>(cfg, sc);
  CarryEnv env(cfg, source, compile_world_model(source->world_spec(cfg)), trial, seed);
  env.set_auto_reset(false);
  std::vector<float> obs(env.obs_dim());
  env.reset(obs.data());
  RolloutRecorder rec(env);
  const EpisodeSpec& ep = env.episode();
  const double L = sc.bar_length.value_or(cfg.system.L);
  ConfigurationPlanner planner(pc, SystemGeometry::from_config(cfg.system, L, pc.margin), opt.n_samples, seed + trial);
  const OrientedRect full = full_region(sc, ep, cfg.terrain.border);
  // Configurations the tracker may skip ahead per step when looking for the nearest one.
  const std::size_t window = static_cast<std::size_t>(std::ceil(2.0 * pc.track_lookahead / pc.max_step)) + 2;

  PlannerTrial out;
  std::vector<SystemConfiguration> path;
  std::size_t at = 0;
  int planned_for = -1, stuck = 0;
  Vec2 planned_from{0.0, 0.0};
  for (;;) {
    const SystemConfiguration q = measured_configuration(env.world());
    const int next = env.next_waypoint();
    const bool local = opt.map == MapMode::kLocal;
    const bool replan = path.empty() || at + 1 >= path.size() || next != planned_for ||
                        (local && (q.object.position() - planned_from).norm() >= pc.execute_distance);
    if (replan) {
      if (const char* limit = planning_limit(out, pc)) {
        out.end = limit;
        break;
      }
      const Plan plan = plan_once(planner, cfg, opt.map, sc, full, q, ep.path[next], out);
      if (plan.status == PlanStatus::kNoPath) {
        if (++stuck >= pc.max_stuck_plans) {
          out.end = "stuck";
          break;
        }
        path.clear();
        continue;  // the simulation waits while the planner tries a new roadmap
      }
      stuck = 0;
      path = plan.path;
      at = 0;
      planned_for = next;
      planned_from = q.object.position();
    }
    // Track the configuration track_lookahead ahead of the nearest one.
    at = nearest_ahead(path, at, q.object.position(), window);
    std::size_t target = at;
    double ahead = 0.0;
    while (target + 1 < path.size() && ahead < pc.track_lookahead) {
      ahead += (path[target + 1].object.position() - path[target].object.position()).norm();
      ++target;
    }
    const SystemConfiguration& goal = path[target];
    const Vec2 v_world = pc.track_k_pos * (goal.object.position() - q.object.position());
    const Vec2 v_obj = rotate(v_world, -q.object.yaw);
    const Twist2 twist{v_obj.x(), v_obj.y(), pc.track_k_yaw * wrap_angle(goal.object.yaw - q.object.yaw)};
    const std::array<double, 6> a6 =
        rigid_body_action(twist, L, wrap_angle(q.psi_obj_base1 - goal.psi_obj_base1),
                          wrap_angle(q.psi_obj_base2 - goal.psi_obj_base2), pc.track_k_psi);
    std::array<float, 6> a;
    for (int j = 0; j < 6; ++j) a[j] = static_cast<float>(std::clamp(a6[j], cfg.action.v_min, cfg.action.v_max));
    const StepResult r = env.step(a.data(), obs.data());
    rec.record(env, r.reward);
    if (r.done()) {
      out.rollout = rec.finish(env, *env.take_finished_episode());
      out.end = out.rollout.success ? "goal" : end_reason_name(out.rollout.reason);
      return out;
    }
  }
  EpisodeLog log;
  log.reason = EndReason::kTimeOut;
  out.rollout = rec.finish(env, log);
  return out;
}

}  // namespace

MapMode parse_map_mode(const std::string& s) {
  if (s == "local") return MapMode::kLocal;
  if (s == "full") return MapMode::kFull;
  throw UserError("map mode '" + s + "' is not local or full");
}

PlanExecution parse_plan_execution(const std::string& s) {
  if (s == "kinematic") return PlanExecution::kKinematic;
  if (s == "low_level") return PlanExecution::kLowLevel;
  throw UserError("plan execution '" + s + "' is not kinematic or low_level");
}

const char* map_mode_name(MapMode m) { return m == MapMode::kLocal ? "local" : "full"; }
const char* plan_execution_name(PlanExecution e) { return e == PlanExecution::kKinematic ? "kinematic" : "low_level"; }

PlannerTrial run_planner_trial(const Config& cfg, const Scenario& scenario, const PlannerTrialOptions& opt,
                               std::uint64_t seed, int trial) {
  TANDEM_CHECK(trial >= 0, "trial index must be >= 0");
  return opt.execution == PlanExecution::kKinematic ? run_kinematic(cfg, scenario, opt, seed, trial)
                                                    : run_low_level(cfg, scenario, opt, seed, trial);
}

}  // namespace tandem
