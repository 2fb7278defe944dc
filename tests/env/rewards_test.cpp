#include "env/rewards.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_config.h"

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

class RewardsTest : public ::testing::Test {
 protected:
  RewardConfig cfg = testing::paper_config().rewards;
  RewardState s;
};

TEST_F(RewardsTest, TrackingCommandIsTheCosineToTheCommand) {
  s.c_obj = {1.0, 0.0};
  s.v_obj_in_obj = {0.3, 0.3, 0.0};  // 45 degrees off: cos = 0.7071
  EXPECT_NEAR(tracking_command(s, cfg), std::sqrt(0.5), 1e-12);
  s.v_obj_in_obj = {-0.5, 0.0, 0.0};
  EXPECT_NEAR(tracking_command(s, cfg), -1.0, 1e-12);
  // Below tracking_min_speed (0.05) the velocity is divided by 0.05, not by its own norm.
  s.v_obj_in_obj = {0.01, 0.0, 0.0};
  EXPECT_NEAR(tracking_command(s, cfg), 0.2, 1e-12);
}

TEST_F(RewardsTest, AlignObjectToCommandIsZeroAlongTheBar) {
  s.c_obj = {0.0, 1.0};
  EXPECT_NEAR(align_object_to_command(s, cfg), 0.0, 1e-12);
  s.c_obj = {0.0, -1.0};
  EXPECT_NEAR(align_object_to_command(s, cfg), 0.0, 1e-12);
  s.c_obj = {1.0, 0.0};  // (0 - pi/2)^2
  EXPECT_NEAR(align_object_to_command(s, cfg), kPi * kPi / 4.0, 1e-12);
  s.c_obj = {-1.0, 0.0};  // (pi - pi/2)^2: symmetric
  EXPECT_NEAR(align_object_to_command(s, cfg), kPi * kPi / 4.0, 1e-12);
  s.c_obj = {std::sqrt(0.5), std::sqrt(0.5)};  // (pi/4 - pi/2)^2
  EXPECT_NEAR(align_object_to_command(s, cfg), kPi * kPi / 16.0, 1e-12);
}

TEST_F(RewardsTest, DistanceFromObstaclesUsesEachFramesSafetyRadius) {
  // base1 at 0.6 (= d_s_base): exp(0) = 1; base2 at 1.0: exp(-10 * 0.4); object at 2.5 > delta: 0.
  s.d_min = {0.6, 1.0, 2.5};
  EXPECT_NEAR(distance_from_obstacles(s, cfg), 1.0 + std::exp(-4.0), 1e-12);
  // object at 0.2 (= d_s_obj): exp(0) = 1.
  s.d_min = {3.0, 3.0, 0.2};
  EXPECT_NEAR(distance_from_obstacles(s, cfg), 1.0, 1e-12);
  s.d_min = {2.0, 2.0, 2.0};  // at delta exactly: outside the strict inequality
  EXPECT_NEAR(distance_from_obstacles(s, cfg), 0.0, 1e-12);
  // Near a goal that admits few yaws the bases' radius shrinks: 0.6 - 0.3, so base1 at 0.6 pays exp(-10 * 0.3), base2
  // at 1.0 exp(-10 * 0.7); the object's radius stays.
  s.base_safety_shrink = 0.3;
  s.d_min = {0.6, 1.0, 0.2};
  EXPECT_NEAR(distance_from_obstacles(s, cfg), std::exp(-3.0) + std::exp(-7.0) + 1.0, 1e-12);
}

TEST_F(RewardsTest, InternalForcesReadsTheTwoLateralVelocities) {
  s.action = {0.1, 0.5, 0.0, 0.2, -0.3, 0.7};  // a_2 = 0.5, a_5 = -0.3
  EXPECT_NEAR(internal_forces(s, cfg), std::exp(0.8 - 1.0), 1e-12);
  s.action = {0.8, 0.2, 0.8, -0.8, 0.2, -0.8};
  EXPECT_NEAR(internal_forces(s, cfg), std::exp(-1.0), 1e-12);
}

TEST_F(RewardsTest, UndesiredContactsCountsOrSumsAboveThreshold) {
  s.contact_force = {0.5, 12.0, 3.0};  // threshold 1 N: two bodies
  EXPECT_NEAR(undesired_contacts(s, cfg), 2.0, 1e-12);
  cfg.contact_mode = ContactMode::kForce;
  EXPECT_NEAR(undesired_contacts(s, cfg), 15.0, 1e-12);
}

TEST_F(RewardsTest, StandInPlaceFiresOnlyWhenBothAxesAreBelowTau) {
  s.stand_history_full = true;
  s.stand_dx = 0.03;
  s.stand_dy = 0.04;  // sqrt = 0.05: exp(-15 * 0.05)
  EXPECT_NEAR(stand_in_place(s, cfg), std::exp(-0.75), 1e-12);
  s.stand_dx = 0.2;
  EXPECT_NEAR(stand_in_place(s, cfg), 0.0, 1e-12);
  s.stand_dx = 0.0;
  s.stand_dy = 0.0;
  EXPECT_NEAR(stand_in_place(s, cfg), 1.0, 1e-12);
  s.stand_history_full = false;
  EXPECT_NEAR(stand_in_place(s, cfg), 0.0, 1e-12);
}

TEST_F(RewardsTest, RegularizationTerms) {
  s.dt_hl = 0.05;
  s.v_obj_in_obj = {0.2, 0.1, 0.05};
  s.v_obj_in_obj_prev = {0.1, 0.1, 0.0};  // accelerations (2, 0, 1): 5
  EXPECT_NEAR(object_acceleration(s, cfg), 5.0, 1e-9);
  s.action = {0.3, 0.0, 0.0, 0.0, 0.4, 0.0};
  s.last_action = {};  // |(0.3, 0.4)| = 0.5
  EXPECT_NEAR(action_rate(s, cfg), 0.5, 1e-12);
  s.w_base1_z = 0.3;
  s.w_base2_z = -0.4;
  EXPECT_NEAR(base_angular_velocity(s, cfg), 0.25, 1e-12);
}

TEST_F(RewardsTest, SquaredActionRateAndActionMagnitude) {
  s.action = {0.3, 0.4, 0.0, -0.8, 0.0, 0.1};
  s.last_action = {0.0, 0.4, 0.0, 0.8, 0.0, 0.1};
  EXPECT_NEAR(action_rate_sq(s, cfg), 0.09 + 2.56, 1e-12);  // 0.3^2 + 1.6^2
  EXPECT_NEAR(action_l2(s, cfg), 0.09 + 0.16 + 0.64 + 0.01, 1e-12);
}

TEST_F(RewardsTest, ReliefSidewaysChargesSidewaysSpeedOnGroundNotLevelOnly) {
  RewardState s;
  s.sideways_speed = {0.5, -0.3};
  EXPECT_DOUBLE_EQ(relief_sideways(s, cfg), 0.0) << "both on level ground";
  s.on_relief = {true, false};
  EXPECT_NEAR(relief_sideways(s, cfg), 0.25, 1e-12);
  s.on_relief = {true, true};
  EXPECT_NEAR(relief_sideways(s, cfg), 0.25 + 0.09, 1e-12);
}

TEST_F(RewardsTest, AgentWalkIsTheBasesMeanSpeedAboveTheObjects) {
  // Turning in place: the object still, each base on a circle at 0.5 m/s.
  s.v_obj_in_obj = {0.0, 0.0, 0.5};
  s.speed_base1 = 0.5;
  s.speed_base2 = 0.5;
  EXPECT_NEAR(agent_walk(s, cfg), 0.5, 1e-12);
  // Abreast through a turn: the outer base at 0.6, the inner at 0.2, the object |(0.3, 0.4)| = 0.5 -> none.
  s.v_obj_in_obj = {0.3, 0.4, 0.2};
  s.speed_base1 = 0.6;
  s.speed_base2 = 0.2;
  EXPECT_NEAR(agent_walk(s, cfg), 0.0, 1e-12);
  // Swinging the bar while walking: (0.7 + 0.9) / 2 - 0.5 = 0.3.
  s.speed_base1 = 0.7;
  s.speed_base2 = 0.9;
  EXPECT_NEAR(agent_walk(s, cfg), 0.3, 1e-12);
  // Bases slower than the object (their offset from the mounts) is no reward: clipped at 0.
  s.speed_base1 = 0.1;
  s.speed_base2 = 0.1;
  EXPECT_DOUBLE_EQ(agent_walk(s, cfg), 0.0);
}

TEST_F(RewardsTest, GoalReachedPaysOnceOnTheStepThatReachesTheGoal) {
  RewardState s;
  EXPECT_DOUBLE_EQ(goal_reached(s, cfg), 0.0);
  s.goal_reached = true;
  EXPECT_DOUBLE_EQ(goal_reached(s, cfg), 1.0);
}

TEST_F(RewardsTest, AbreastNearGoalChargesTheBarsAngleOffAcrossTheCommandNearTheGoalOnly) {
  RewardState s;
  s.goal_distance = 1.5;  // within abreast_goal_radius (2 m)
  s.c_obj = {1.0, 0.0};   // the command straight ahead: abreast
  EXPECT_DOUBLE_EQ(abreast_near_goal(s, cfg), 0.0);
  s.c_obj = {-1.0, 0.0};  // straight behind: abreast too
  EXPECT_NEAR(abreast_near_goal(s, cfg), 0.0, 1e-12);
  s.c_obj = {0.0, 1.0};  // along the bar: single file, (pi/2)^2
  EXPECT_NEAR(abreast_near_goal(s, cfg), std::numbers::pi * std::numbers::pi / 4.0, 1e-12);
  s.c_obj = {1.0, 1.0};  // 45 deg: (pi/4)^2
  EXPECT_NEAR(abreast_near_goal(s, cfg), std::numbers::pi * std::numbers::pi / 16.0, 1e-12);
  s.goal_distance = 2.5;  // farther than the radius: nothing
  EXPECT_DOUBLE_EQ(abreast_near_goal(s, cfg), 0.0);
}

TEST_F(RewardsTest, GoalYawAlignmentChargesTheBarOffTheAskedYawModuloPiScaledByA) {
  RewardState s;
  s.goal_yaw_weight = 1.0;
  s.goal_yaw_error = 0.0;  // at the asked yaw
  EXPECT_DOUBLE_EQ(goal_yaw_alignment(s, cfg), 0.0);
  s.goal_yaw_error = std::numbers::pi;  // turned by pi: the same footprint
  EXPECT_NEAR(goal_yaw_alignment(s, cfg), 0.0, 1e-12);
  s.goal_yaw_error = std::numbers::pi / 2;  // across it: the most, 1
  EXPECT_NEAR(goal_yaw_alignment(s, cfg), 1.0, 1e-12);
  s.goal_yaw_error = -std::numbers::pi / 4;  // 45 deg either way: (1 - cos 90 deg) / 2 = 1/2
  EXPECT_NEAR(goal_yaw_alignment(s, cfg), 0.5, 1e-12);
  s.goal_yaw_weight = 0.25;  // a quarter of the way into the ramp
  EXPECT_NEAR(goal_yaw_alignment(s, cfg), 0.125, 1e-12);
  s.goal_yaw_weight = 0.0;  // no yaw asked for
  EXPECT_DOUBLE_EQ(goal_yaw_alignment(s, cfg), 0.0);
}

TEST_F(RewardsTest, TableHasThePapersNineTermsAndWeightsThenOurs) {
  const auto terms = make_reward_terms(cfg);
  ASSERT_EQ(terms.size(), 16u);
  EXPECT_EQ(terms[9].name, "action_rate_sq");
  EXPECT_EQ(terms[10].name, "action_l2");
  EXPECT_EQ(terms[11].name, "agent_walk");
  EXPECT_EQ(terms[12].name, "relief_sideways");
  EXPECT_EQ(terms[13].name, "goal_reached");
  EXPECT_DOUBLE_EQ(terms[13].weight, 0.0);
  EXPECT_EQ(terms[14].name, "abreast_near_goal");
  EXPECT_DOUBLE_EQ(terms[14].weight, 0.0);
  EXPECT_EQ(terms[15].name, "goal_yaw_alignment");
  EXPECT_DOUBLE_EQ(terms[15].weight, 0.0);
  EXPECT_DOUBLE_EQ(terms[11].weight, 0.0);  // off in the paper's recipe
  EXPECT_DOUBLE_EQ(terms[12].weight, 0.0);
  EXPECT_DOUBLE_EQ(terms[9].weight, 0.0);  // off in the paper's recipe
  const double w[9] = {0.5, -0.5, -7.5, -0.2, -2.5, -0.1, -0.001, -0.0005, -0.1};
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(terms[k].symbol, "w_" + std::to_string(k + 1));
    EXPECT_DOUBLE_EQ(terms[k].weight, w[k]) << terms[k].name;
  }
}

TEST_F(RewardsTest, EvaluateScalesByTheStepAndSumsTheTerms) {
  const auto terms = make_reward_terms(cfg);
  s.c_obj = {0.0, 1.0};
  s.v_obj_in_obj = {0.0, 0.4, 0.0};
  s.v_obj_in_obj_prev = s.v_obj_in_obj;
  s.d_min = {5.0, 5.0, 5.0};
  s.action = {0.0, 0.4, 0.0, 0.0, 0.4, 0.0};
  s.last_action = s.action;
  std::vector<double> out(terms.size());
  const double total = evaluate_rewards(terms, s, cfg, out.data());
  // tracking 0.5 * 1, internal forces -0.2 * exp(-1), everything else 0; times dt 0.05.
  EXPECT_NEAR(out[0], 0.5 * 0.05, 1e-12);
  EXPECT_NEAR(out[3], -0.2 * std::exp(-1.0) * 0.05, 1e-12);
  EXPECT_NEAR(total, (0.5 - 0.2 * std::exp(-1.0)) * 0.05, 1e-12);
  cfg.scale_by_dt = false;
  EXPECT_NEAR(evaluate_rewards(terms, s, cfg, out.data()), 0.5 - 0.2 * std::exp(-1.0), 1e-12);
}

}  // namespace
}  // namespace tandem
