#pragma once
// A global route for the whole carrying system: A* over a configuration-space grid (object x, y and object yaw
// in bins over [0, pi), both bases aligned with object x, psi = 0) through a scenario's waypoints in order, then
// shortcut to a few collision-checked points. It gives a policy waypoints around dead ends, and its length is the
// `shortest` of the SPL path-efficiency score (eval/metrics.h). For many routes over one static map (re-plans of an
// evaluation), RouteField computes the cost-to-go over the grid once and answers each route by a descent.
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "planner/footprint.h"
#include "planner/planner_config.h"
#include "terrain/terrain.h"

namespace tandem {

/// The grid, costs and budget of plan_route (defaults; the caller fills them from the config).
struct RouteOptions {
  double cell = 0.25;  ///< xy spacing of the grid [m]; a waypoint is reached when the object is within one cell of it
  /// Object-yaw bins over [0, pi): with psi = 0 the footprint repeats under a half turn (the bases swap places).
  int yaw_bins = 16;
  double yaw_weight = 0.5;  ///< cost [m] per rad of object yaw change
  double clearance = 0.15;  ///< every check grows the geometry's margin by this [m]
  /// A state free for the geometry grown by this is roomy; a move into a state that is not costs
  /// 1 + tight_weight times as much, so routes keep this clearance where a detour is cheap and pass tighter where
  /// they must (a costmap's inflation). Off when tight_weight is 0 or roomy_clearance <= clearance.
  double roomy_clearance = 0.0;
  double tight_weight = 0.0;
  double extent_margin = 4.0;  ///< the grid covers the bounding box of start, waypoints and boxes, grown by this [m]
  long max_states = 4000000;   ///< most grid states (x, y, yaw bin) the grid may have and the search may expand
  int start_search_cells = 4;  ///< a start that collides under the clearance looks this many cells out for a free state
  /// A waypoint that no free state lies within one cell of is passed within this instead, when it is wider [m]
  /// (a goal by a wall; the env reaches waypoints within R_wp).
  double waypoint_reach = 0.0;
};

/// The options of the config's planner.route section.
RouteOptions route_options(const PlannerConfig& cfg);

/// A route of the object frame from the start through every waypoint.
struct Route {
  bool found = false;  ///< false when the goal is unreachable or the budget ran out (then all but `expanded` is empty)
  std::vector<Vec2> points;         ///< object xy, the start first and the goal last: the simplified route
  std::vector<double> yaws;         ///< object yaw at each point [rad], continuous from the start's (not wrapped)
  std::vector<int> waypoint_index;  ///< per scenario waypoint, the index in points where it is passed (non-decreasing)
  double length = 0.0;              ///< xy length of the polyline `points` [m]
  std::vector<SE2> dense;  ///< the unsimplified grid path, the start first, waypoints placed (for checks and figures)
  /// The grid path's cost (xy steps + yaw_weight * yaw change) from its first grid state: the search's optimum.
  double cost = 0.0;
  long expanded = 0;  ///< states the search expanded (RouteField: the states of the descent)
};

/// A* over the grid (x, y, yaw bin) with 8-connected xy moves, +-1 yaw-bin moves and both combined; cost = xy
/// step + yaw_weight * yaw change, times 1 + tight_weight into a state that is not roomy; heuristic: the octile (free 8-connected grid) distance to the current waypoint
/// plus the remaining legs, each less the reach tolerance (admissible, and tighter than the Euclidean). The route
/// passes `waypoints` in order (each within one cell, any yaw) and ends at the last; every state and move is free
/// of `boxes` for `g` grown by o.clearance. The polyline is then shortcut (segments sampled every cell / 2 in xy
/// and half a bin in yaw, yaws interpolated), keeping a point at each waypoint (the waypoint itself where that is
/// free; a shortcut of a stretch whose poses are all roomy must stay roomy). found == false (no throw) when no route exists or the budget is exceeded; UserError for no waypoints,
/// non-finite input or options out of range.
Route plan_route(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& start,
                 const std::vector<Vec2>& waypoints, const RouteOptions& o = {});

/// The xy length of plan_route's simplified route with no roomy preference (tight_weight 0): the `shortest` of
/// SPL. NaN when there is no route.
double shortest_route_length(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& start,
                             const std::vector<Vec2>& waypoints, const RouteOptions& o = {});

/// A global route for a static map, computed once: per waypoint leg, the exact cost-to-go (backward Dijkstra with
/// plan_route's moves, costs and checks) over one grid anchored at `anchor` (e.g. the scenario's start pose), every
/// state's collision known up front. route_from is then a descent along the field: const and thread-safe.
/// Memory: a byte per grid state and a float per state per waypoint.
class RouteField {
 public:
  /// Builds the grid plan_route would build from `anchor` and the fields of every leg. A grid over o.max_states
  /// states leaves reachable() false; UserError for no waypoints, non-finite input or options out of range.
  RouteField(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& anchor,
             const std::vector<Vec2>& waypoints, const RouteOptions& o = {});
  ~RouteField();
  RouteField(RouteField&&) noexcept;
  RouteField& operator=(RouteField&&) noexcept;

  /// The route from `object` through waypoints[first...]: the same kind of Route as plan_route gives (start =
  /// object first, simplified, a point on every remaining waypoint; `expanded` = the grid states of the descent).
  /// The object joins the nearest grid state (x, y to the cell, yaw to the bin, modulo pi), or, when that has no
  /// finite cost or the straight motion to it collides for the un-grown system, the free state within
  /// o.start_search_cells minimising join length + cost; found = false when none. UserError for a non-finite
  /// object or `first` outside [0, waypoints.size()).
  Route route_from(const SE2& object, int first) const;
  /// True when route_from(anchor, 0) finds a route: the anchor reaches the last waypoint.
  bool reachable() const;

 private:
  class Impl;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace tandem
