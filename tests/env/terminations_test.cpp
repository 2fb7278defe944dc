#include "env/terminations.h"

#include <gtest/gtest.h>

#include "support/test_config.h"

namespace tandem {
namespace {

TEST(Terminations, TableOrderAndEachTerm) {
  const TerminationConfig cfg = testing::paper_config().terminations;  // gamma 0.7, T_h 0.15
  const auto& terms = termination_terms();
  ASSERT_EQ(terms.size(), 6u);
  EXPECT_STREQ(terms.front().name, "goal");
  EXPECT_TRUE(terms.back().time_out);
  TerminationState s;
  s.duration = 10.0;
  s.episode_time = 5.0;
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kNone);
  s.max_tilt = 0.71;
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kTilt);
  s.max_tilt = 0.7;  // at the limit: not yet
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kNone);
  s.min_base_height = 0.1;
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kHeight);
  s.min_base_height = 0.5;
  s.low_level_fell = true;  // the reduced order's relief tripped a base
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kFall);
  EXPECT_STREQ(end_reason_name(EndReason::kFall), "fall");
  s.low_level_fell = false;
  s.leaves_terrain = true;
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kOutOfBounds);
  s.leaves_terrain = false;
  s.episode_time = 10.0;
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kTimeOut);
  s.goal_reached = true;  // the goal wins over a time out in the same step
  EXPECT_EQ(check_terminations(s, cfg), EndReason::kGoal);
  EXPECT_STREQ(end_reason_name(EndReason::kTimeOut), "time_out");
}

}  // namespace
}  // namespace tandem
