#pragma once
// `tandem bench locomotion` and `tandem sysid`: the frozen locomotion policy on one full-body robot on flat
// ground (the locomotion task's world, no pushes or pulls), measured against its commands; with --relief, on
// relief tiles (terrain/relief.h) walking forward at a held speed.
//  * tracking: each command of a set is held for hold_s; the steady-state error is the RMS over the last
//    hold_s - settle_s seconds of |v_xy - v_cmd| [m/s] and |w_z - w_cmd| [rad/s], in the base frame;
//  * falls: fall_test_s simulated seconds of random commands (uniform in +-command_range, redrawn every
//    command_resample_s) with a count of falls (tilt, height or torso contact);
//  * step responses: a step of each axis from standing, recorded every policy step;
//  * system identification: those step responses fitted by the reduced-order model (first-order lag, rate
//    limit, tracking noise), the values that `locomotion:` of configs/paper.yaml should hold; the fit, and
//    StepResponse, are in sysid/sysid.h.
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/geometry.h"
#include "core/mlp.h"
#include "env/locomotion_env.h"
#include "sysid/sysid.h"

namespace tandem {

/// Protocol of the benchmark.
struct LocomotionBenchOptions {
  double command_range = 0.8;   ///< |v_x|, |v_y| [m/s], |w_z| [rad/s] of tested and random commands
  double hold_s = 5.0;          ///< each tracking command is held this long
  double settle_s = 2.0;        ///< and measured after this transient
  double fall_test_s = 1000.0;  ///< simulated seconds of random commands for the fall count
  double command_resample_s = 5.0;
  double step_s = 4.0;  ///< length of each recorded step response
  unsigned seed = 11;
};

/// Steady-state tracking of one held command.
struct CommandTracking {
  Twist2 command;
  Twist2 mean;                                        ///< mean measured base twist in the base frame
  double rms_lin = 0.0;                               ///< RMS of |v_xy - v_cmd| [m/s]
  double rms_ang = 0.0;                               ///< RMS of |w_z - w_cmd| [rad/s]
  double stride_rms_lin = 0.0, stride_rms_ang = 0.0;  ///< the same of velocities averaged over one stride
  bool fell = false;
};

struct LocomotionBenchResult {
  std::vector<CommandTracking> tracking;
  double rms_lin = 0.0, rms_ang = 0.0;                ///< over every steady-state sample of every command
  double stride_rms_lin = 0.0, stride_rms_ang = 0.0;  ///< the same after averaging over one stride (1 / f_0)
  double worst_rms_lin = 0.0, worst_rms_ang = 0.0;
  double fall_test_s = 0.0;
  int falls = 0;
  std::vector<StepResponse> steps;
  double policy_us = 0.0;            ///< one MlpPolicy::act, median
  double policy_steps_per_s = 0.0;   ///< policy steps (physics included) per second, one thread
  double bare_mj_steps_per_s = 0.0;  ///< bare mj_step of the same world, one thread
  int decimation = 0;                ///< physics steps per policy step
};

/// The walk of `tandem bench locomotion --relief` and `tandem sysid --relief`.
struct ReliefBenchOptions {
  double speed = 0.5;              ///< the command's speed [m/s]
  double seconds = 1000.0;         ///< simulated seconds of walking per tile
  double command_angle_deg = 0.0;  ///< the command's angle from base x (90: sideways) [deg]
  double slope_deg = 20.0;         ///< the slope tile's slope
  double stair_rise = 0.15;        ///< the stair tiles' rise [m]
  bool pulls = false;              ///< under the locomotion task's pushes and mount pulls (the bar's)
};

/// One case of `tandem bench locomotion --relief`: a relief tile every episode runs on.
struct ReliefCase {
  std::string name;
  FixedReliefTile tile;
};
/// The cases: flat ground, a `walk.slope_deg` slope (a bowl, walked up from its centre), stairs of
/// `walk.stair_rise` up (a pit) and down (a mound), 30 cm treads, eight steps (the defaults: 20 deg, 15 cm).
std::vector<ReliefCase> locomotion_relief_cases(const Config& cfg, const ReliefBenchOptions& walk = {});

/// What one relief case measured: the robot walks `walk.speed` from the tile's centre in a random heading, commanded
/// at `walk.command_angle_deg` from its base x (0: forward, 90: sideways to its left), until it nears the tile's edge,
/// falls, or the locomotion task's episode length passes; episodes repeat until `walk.seconds` of walking are
/// simulated.
struct ReliefTracking {
  std::string name;
  int episodes = 0, falls = 0;
  double walked_s = 0.0;
  double stride_rms_lin = 0.0;        ///< RMS of |stride-averaged v_xy - v_cmd| after settle_s [m/s]
  double rms_lin = 0.0;               ///< the same of every sample [m/s]
  double mean_climb = 0.0;            ///< mean over episodes of the largest change of ground height under the hips [m]
  double mean_speed = 0.0;            ///< mean base velocity along the command after settle_s [m/s]
  double leg_contact_fraction = 0.0;  ///< share of policy steps ending with a torso, thigh or shank contact
  double policy_steps_per_s = 0.0;    ///< policy steps (physics, policy and PD included) per second, one thread
};

/// Runs every case of `cases` with `policy` under `cfg` (seeded `seed`), walking as `walk` says (its speed, seconds,
/// command angle and pulls; the tiles are the cases'), measured after `settle_s`.
std::vector<ReliefTracking> bench_locomotion_relief(const Config& cfg, std::shared_ptr<const MlpPolicy> policy,
                                                    const std::vector<ReliefCase>& cases,
                                                    const ReliefBenchOptions& walk, double settle_s, unsigned seed);

/// The held commands of the tracking measurement: +-r and +-r/2 on each axis alone, standing, and four
/// combined commands.
std::vector<Twist2> locomotion_tracking_commands(double r);

/// Runs the benchmark with `policy` under `cfg` (quadruped, gait, locomotion_task), on flat ground whatever its
/// relief curriculum.
LocomotionBenchResult bench_locomotion(const Config& cfg, std::shared_ptr<const MlpPolicy> policy,
                                       const LocomotionBenchOptions& opt);

}  // namespace tandem
