#include "env/terminations.h"

namespace tandem {

const char* end_reason_name(EndReason r) {
  switch (r) {
    case EndReason::kNone: return "none";
    case EndReason::kGoal: return "goal";
    case EndReason::kTimeOut: return "time_out";
    case EndReason::kTilt: return "tilt";
    case EndReason::kHeight: return "height";
    case EndReason::kOutOfBounds: return "out_of_bounds";
    case EndReason::kInvalidAction: return "invalid_action";
    case EndReason::kDiverged: return "diverged";
    case EndReason::kFall: return "fall";
  }
  return "unknown";
}

namespace {

/// Slack [s] so that an episode of duration D ends after exactly D / dt steps despite round-off.
constexpr double kTimeSlack = 1e-9;

bool goal(const TerminationState& s, const TerminationConfig&) { return s.goal_reached; }
bool tilt(const TerminationState& s, const TerminationConfig& c) { return s.max_tilt > c.gamma; }
bool height(const TerminationState& s, const TerminationConfig& c) { return s.min_base_height < c.T_h; }
bool fall(const TerminationState& s, const TerminationConfig&) { return s.low_level_fell; }
bool out_of_bounds(const TerminationState& s, const TerminationConfig&) { return s.leaves_terrain; }
bool time_out(const TerminationState& s, const TerminationConfig&) { return s.episode_time >= s.duration - kTimeSlack; }

}  // namespace

const std::vector<TerminationTerm>& termination_terms() {
  static const std::vector<TerminationTerm> terms = {
      {"goal", EndReason::kGoal, false, &goal},
      {"tilt", EndReason::kTilt, false, &tilt},
      {"height", EndReason::kHeight, false, &height},
      {"fall", EndReason::kFall, false, &fall},
      {"out_of_bounds", EndReason::kOutOfBounds, false, &out_of_bounds},
      {"time_out", EndReason::kTimeOut, true, &time_out},
  };
  return terms;
}

EndReason check_terminations(const TerminationState& s, const TerminationConfig& cfg) {
  for (const TerminationTerm& t : termination_terms())
    if (t.fires(s, cfg)) return t.reason;
  return EndReason::kNone;
}

}  // namespace tandem
