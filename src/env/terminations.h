#pragma once
// The episode's terminations (paper III-G) as a table, like the reward terms: each a named pure function of the
// step's state and the config, checked in table order; the first that fires ends the episode with its reason.
#include <vector>

#include "config/config.h"

namespace tandem {

/// Why an episode ended.
/// kFall: the reduced-order low level tripped a base on relief (locomotion.relief); the full body falls by tilt or height.
enum class EndReason { kNone, kGoal, kTimeOut, kTilt, kHeight, kOutOfBounds, kInvalidAction, kDiverged, kFall };
/// Short lowercase name of a reason ("goal", "time_out", ...).
const char* end_reason_name(EndReason r);

/// What the termination terms read after a step.
struct TerminationState {
  bool goal_reached = false;     ///< the last waypoint is within R_wp
  double max_tilt = 0.0;         ///< largest base tilt from the world's z [rad]
  double min_base_height = 1.0;  ///< lowest base height [m]
  bool low_level_fell = false;   ///< the reduced-order low level tripped a base on relief
  bool leaves_terrain = false;   ///< the object left the curriculum terrain (curriculum only)
  double episode_time = 0.0;     ///< [s]
  double duration = 0.0;         ///< the episode's length [s]
};

/// One row of the termination table; `time_out` rows end the episode without a terminal value (bootstrapped).
struct TerminationTerm {
  const char* name;
  EndReason reason;
  bool time_out;
  bool (*fires)(const TerminationState&, const TerminationConfig&);
};

/// The paper's terminations plus ours, in the order they are checked: goal, tilt (gamma), height (T_h), a fall of
/// the reduced-order low level, leaving the terrain, time out.
const std::vector<TerminationTerm>& termination_terms();

/// The reason of the first term that fires, or kNone.
EndReason check_terminations(const TerminationState& s, const TerminationConfig& cfg);

}  // namespace tandem
