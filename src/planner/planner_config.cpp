#include "planner/planner_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

PlannerConfig read_planner(const YamlMap& m) {
  PlannerConfig c;
  c.n_samples = m.integer("n_samples", Bound::closed(1, 1000000));
  c.k_neighbors = m.integer("k_neighbors", Bound::closed(1, 1000));
  c.interpolation_steps = m.integer("interpolation_steps", Bound::closed(0, 1000));
  c.max_edge = m.number("max_edge", Bound::left_open(0.0, 100.0));
  c.max_step = m.number("max_step", Bound::closed(0.01, 10.0));
  c.shortcut_iterations = m.integer("shortcut_iterations", Bound::closed(0, 100000));
  c.yaw_weight = m.number("yaw_weight", Bound::closed(0.0, 100.0));
  c.psi_weight = m.number("psi_weight", Bound::closed(0.0, 100.0));
  c.psi_max_deg = m.number("psi_max_deg", Bound{0.0, 180.0, true, false});
  c.margin = m.number("margin", Bound::closed(0.0, 2.0));
  c.goal_samples = m.integer("goal_samples", Bound::closed(1, 10000));
  c.plan_timeout_s = m.number("plan_timeout_s", Bound::left_open(0.0, 60.0));
  c.execute_distance = m.number("execute_distance", Bound::left_open(0.0, 100.0));
  c.min_progress = m.number("min_progress", Bound::closed(0.0, 100.0));
  c.max_stuck_plans = m.integer("max_stuck_plans", Bound::closed(1, 10000));
  c.max_plans = m.integer("max_plans", Bound::closed(1, 100000));
  c.trial_plan_budget_s = m.number("trial_plan_budget_s", Bound::left_open(0.0, 3600.0));
  c.track_lookahead = m.number("track_lookahead", Bound::left_open(0.0, 20.0));
  c.track_k_pos = m.number("track_k_pos", Bound::left_open(0.0, 100.0));
  c.track_k_yaw = m.number("track_k_yaw", Bound::closed(0.0, 100.0));
  c.track_k_psi = m.number("track_k_psi", Bound::closed(0.0, 100.0));
  c.max_duration_s = m.number("max_duration_s", Bound::closed(1.0, 3600.0));
  const YamlMap r = m.map("route");
  c.route.cell = r.number("cell", Bound::closed(0.05, 2.0));
  c.route.yaw_bins = r.integer("yaw_bins", Bound::closed(1, 180));
  c.route.yaw_weight = r.number("yaw_weight", Bound::closed(0.0, 100.0));
  c.route.clearance = r.number("clearance", Bound::closed(0.0, 2.0));
  c.route.extent_margin = r.number("extent_margin", Bound::closed(0.0, 50.0));
  c.route.max_states = r.integer("max_states", Bound::closed(1000, 50000000));
  c.route.replan_s = r.number("replan_s", Bound::left_open(0.0, 60.0));
  c.route.lookahead = r.number("lookahead", Bound::closed(0.0, 20.0));
  r.finish();
  m.finish();
  return c;
}

}  // namespace tandem
