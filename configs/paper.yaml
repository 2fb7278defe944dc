# tandem: the paper's appendix table (names as printed) plus what the paper leaves out.
# Units: metres, seconds, radians unless a key says _deg. Every key is required; unknown keys are errors.
# Reading rules, here, in overlays, scenarios and --set: a key given twice in one mapping is an error; a quoted
# scalar is a string (`"yes"` and `"3"` are no bool and no number); booleans are true or false; numbers are
# decimal (a leading 0 or 0x is refused); --set names one value (not a section) and each key once.
# Lower bounds of the physical quantities: sizes, heights and lengths are bounded below by each key's reader
# (box sides s_min >= 0.2 m, H_obs >= 0.05 m); durations are at least 1 s (terminations.episode_length_s,
# locomotion_task.episode_length_s, planner.max_duration_s). Scenario files (src/scenarios/scenario.cpp): box
# sides >= 0.05 m, box heights >= 0.05 m, duration_s (and `eval`/`rollout --duration`) in [1, 1800] s,
# coordinates within +-100 m. num_envs (and `eval --trials`) must also fit the memory this machine has
# available: each env's MuJoCo world (about 1 MiB allocated) and the rollout buffer are counted up front.

system:
  L: 2.0                 # bar length between the two spherical joints (paper: L)
  bar_radius: 0.03       # bar capsule radius (ours)
  bar_mass: 3.0          # bar mass, kg (ours)
  bar_height: 0.85       # bar axis above ground; above the bases, below H_obs, so the bar can hit boxes (ours)
  base_length: 0.9       # robot collision footprint along base x (ANYmal-class, ours)
  base_width: 0.5        # robot collision footprint along base y (ours)
  base_height: 0.5       # height of the base centre (ours)
  base_thickness: 0.3    # vertical size of the base collision box (ours)
  base_mass: 45.0        # per robot, kg (ANYmal C, public)

terrain:
  layout: random_boxes   # random_boxes: the paper's terrain; passages: plus gates of facing boxes (below; ours)
  N_C: 50                # number of curriculum levels (paper: N_C)
  D_max: 0.1             # occupied area fraction at the hardest level (paper: D_max)
  H_obs: 1.0             # box height (paper: H_obs)
  s_min: 1.0             # smallest box side (paper: s_min)
  s_max: 1.5             # largest box side (paper: s_max)
  sub_terrain_size: 10.0 # side of one square sub-terrain (ours)
  rows: 4                # independent sub-terrains per level, stacked along world y (ours)
  border: 3.0            # obstacle-free margin around the terrain; leaving it ends the episode (ours)
  grid_resolution: 0.1   # cell size of the height grid and distance field (ours)
  dense_prob: 0.0        # chance a sub-terrain from dense_first_level on is filled to an occupancy from dense_D (ours)
  dense_first_level: 20
  dense_D: [0.12, 0.15]  # never below the level's own D_l
  relief:                # patches of traversable relief the high level walks over (ours; configs/relief_carry.yaml)
    prob: 0.0            # chance a sub-terrain from first_level on holds one beside its gate, where it fits (0: none)
    first_level: 5
    max_step: 0.2        # a relief edge higher than this between neighbouring cells is a cliff: an obstacle, m
    mound_prob: 0.5      # a patch is a mound of stairs on all four sides, else a ridge (cliffs on its long sides)
    flight_prob: 0.0     # a ridge is a stair ridge (risers up, a platform, risers down), else a ramp ridge
    replace_gate_prob: 0.0  # a sub-terrain holds a patch in place of its gate; a ridge there has lanes along it
    level_scaled: false  # the ranges of rise, steps, slope_deg, top widen upward with the level, else whole at each
    rise: [0.05, 0.18]   # a mound's or stair ridge's step height, m
    run: [0.25, 0.35]    # its tread depth, m
    steps: [2.0, 5.0]    # a mound's steps per side, a stair ridge's risers each way (drawn, rounded)
    slope_deg: [5.0, 25.0]  # a ramp ridge's ramps, deg
    top: [0.2, 0.6]      # a ramp ridge's platform height, m
    width: [3.0, 5.0]    # a ridge's width, m
    platform: [1.0, 2.5] # a mound's top side and a ridge's platform length, m
  passages:              # layout passages only (ours): a gate per sub-terrain and paths through it
    first_level: 5       # levels below are the paper's terrain alone (learn to track in free space first)
    gap_max: 3.5         # gap between the gate's two facing boxes at first_level, m
    gap_min: 1.9         # ... at the last level (linear in between): 2.5 m from about level 31 on
    wall_length: [1.0, 3.0]  # side of each gate box along the gate line, m (across it: [s_min, s_max])
    approach: [2.0, 4.0] # a lane starts this far before the gap, m
    exit: [2.0, 4.0]     # and ends this far past it (and the leg after a turn), m
    approach_angle_deg: 20.0  # lane direction within +-this of the gate normal (gaps at angles)
    lateral_offset: 0.5  # start offset across the lane, +-m
    centre_jitter: 1.0   # gate centre within +-this of the sub-terrain centre, m
    gate_waypoint_prob: 0.5  # chance the gap centre is a waypoint (Boxes has one, Corridor has none)
    turn_prob: 0.5       # chance a lane turns after the gap
    turn_deg: [30.0, 90.0]   # turn angle, either side
    lane_clearance: 1.5  # random boxes keep this far from every lane, m (the system's half length + margin)
    lanes_per_gate: 8    # paths through each gate (both directions), beside the paper's Dijkstra paths
    chain_prob: 0.0      # chance a gate from chain_first_level on has a second gate behind it (ours; configs/generality.yaml)
    chain_first_level: 20
    chain_spacing: [2.5, 3.5]  # gate line to gate line, m
    chain_offset: [0.5, 1.5]   # the second opening shifted this far along the gate line, either side, m
    chain_turn_deg: 30.0 # the second gate line turned within +-this of the first
    elbow_prob: 0.0      # chance a sub-terrain from elbow_first_level on holds an L corridor, not a gate (ours)
    elbow_first_level: 10
    elbow_width: [2.4, 3.2]  # corridor width between the walls, m
    elbow_leg: [3.0, 4.5]    # each leg's centre line up to the bend point, m
    elbow_start_min: 2.0     # a lane starts and ends at least this far into a leg (or past the mouth), m
    elbow_lateral_offset: 0.2  # a lane's start off the leg's centre line, +-m
    narrow_prob: 0.0     # chance a gate from narrow_first_level on takes a gap from narrow_gap, not its level's (ours)
    narrow_first_level: 20
    narrow_gap: [1.7, 1.9]     # narrower than the pair abreast: it passes in single file, m
    narrow_approach_angle_deg: 20.0  # a narrow gate's lanes within +-this of its normal (approach_angle_deg's 20 deg)
    bay_prob: 0.0        # chance a sub-terrain from bay_first_level on holds a bay, not a gate (ours; configs/goal_bay.yaml)
    bay_first_level: 20
    bay_width: [3.1, 3.8]      # between the side walls: the pair abreast (2.5 m across, 3.03 m as system_clearance's discs) fits, m
    bay_depth: [1.6, 2.6]      # mouth to back wall, m
    bay_goal_depth: [0.55, 0.9]  # the lanes' goal this far out from the back wall: the pair in single file (2.9 m long) cannot reach it, m
    bay_approach: [3.0, 7.0]   # a bay lane starts this far out from the mouth, m

paths:
  n_p: 2000              # free points sampled over the terrain (paper: n_p)
  d_s_wp: 0.75           # clearance of every point and edge from obstacles (paper: d_s,wp)
  N_P: 1500              # paths kept (paper: N_P)
  l_min: 5.0             # shortest path kept (paper: l_min)
  l_max: 12.0            # longest path kept (paper: l_max)
  R_wp: 0.5              # a waypoint is reached within this radius of the object frame (paper: R_wp)
  connect_radius: 3.5    # graph edge between free points closer than this; 3.5 gives every level paths (ours)
  paths_per_source: 4    # Dijkstra targets kept per source node, for variety (ours)
  tight_goal_prob: 0.0   # share of episodes whose path ends by an obstacle: a last waypoint closer than d_s_wp (ours; configs/goal_wall.yaml)
  tight_goal_clearance: 0.3  # its clearance lies in [this, d_s_wp), and some yaw of the system fits there
  tight_goal_reach: 3.0  # it lies 2 R_wp to this far from the path's last waypoint, on a straight line clear by tight_goal_clearance
  tight_goal_ahead_prob: 0.0  # share of them whose obstacle lies ahead of the approach (a goal before a wall), not beside it
  tight_goal_start_prob: 0.0  # share of those episodes that start at the path's last waypoint, at any yaw (the goal maybe behind)
  bay_path_prob: 0.0     # share of the episodes on a level with bays that walk a bay's lane to its goal (ours; configs/goal_bay.yaml)
  bay_start_prob: 0.0    # share of those that start abreast on the lane, near the goal (a reverse curriculum, ours)
  bay_start_reach: [1.0, 4.0]  # that start this far before the goal along the lane, m
  bay_start_yaw_deg: 15.0  # its object yaw within +-this of the lane's heading (the bar across the lane)

observation:
  HxW: [4.0, 6.0]        # height-map extent along object x and object y (paper: HxW)
  h_res: 0.3             # height-map resolution: 14 x 21 points (paper: h_res)
  relief: cliffs         # relief's cliffs as obstacles, walkable relief as floor (ours; heights: relative heights, none)
  noise:                 # augmentation (paper: hardware section; magnitudes ours)
    lin_vel: 0.05        # std on linear velocities, m/s
    ang_vel: 0.05        # std on angular velocities, rad/s
    yaw: 0.02            # std on relative yaws
    height: 0.02         # std on each height cell
    height_outlier_prob: 0.005  # chance a cell reads a random height in [0, H_obs]
    bar_artifact_prob: 0.05     # chance per step that the bar is seen as an obstacle (paper's artefact)
    bar_artifact_height: 0.9    # height the bar artefact reads
  motion:                # a second map dz = z(t) - z(t - delay_s) from world-fixed maps: moving boxes leave a +/- band (ours; configs/generality.yaml)
    enabled: false
    delay_s: 1.0         # at h_res 0.3 m a box at 0.3 m/s moves one cell in 1 s
  waypoint_distance:     # d_wp, the next waypoint's distance, one entry after the maps: a goal before a wall, not beyond it (ours; configs/goal_wall.yaml)
    enabled: false
    max: 2.0             # d_wp = min(distance, max): farther than this every waypoint reads the same
  turn:                  # the task turned by pi, agents swapped, while the command lies behind the object frame (ours)
    enabled: false
    hysteresis: 0.3      # turned below c_x = -0.3, back above +0.3: a command along the bar keeps its frame
  goal_yaw:              # the yaw the next waypoint leaves room for, two entries after d_wp (ours; configs/goal_yaw.yaml)
    enabled: false
    radius: 3.5          # a = 1 within this of the waypoint along the command (d_wp), m
    ramp: 1.5            # ... down to a = 0 this much farther out, m
    fit_clearance: 0.05  # a yaw fits at the waypoint when the system keeps this clearance there, m
    max_fit_fraction: 0.5  # a yaw is asked for only where at most half the yaws fit (and one does); else a = 0
    yaw_samples: 36      # object yaws tried over [0, pi): 5 deg apart

action:
  v_min: -0.8            # scaled-tanh lower bound, m/s and rad/s (paper: v_min)
  v_max: 0.8             # scaled-tanh upper bound (paper: v_max)

rewards:
  # Sign convention: a term's function returns its magnitude; a positive weight pays, a negative one
  # charges. The paper prints w_1 = -0.5 for "Tracking Command", which it calls a reward: we use +0.5 so
  # that tracking pays. w_2 stays -0.5: the squared misalignment is charged, which rewards alignment.
  w_1: 0.5               # tracking_command: c . v_obj_xy / |v_obj_xy|
  w_2: -0.5              # align_object_to_command: (|atan2(c_y, c_x)| - pi/2)^2
  w_3: -7.5              # distance_from_obstacles: exp(-alpha (d_min_i - d_s_i)) if d_min_i < delta
  w_4: -0.2              # internal_forces: exp(|a_2 - a_5| - 1)
  w_5: -2.5              # undesired_contacts: see contact_mode
  w_6: -0.1              # stand_in_place: exp(-beta sqrt(Dx^2 + Dy^2)) if Dx < tau and Dy < tau
  w_7: -0.001            # object_acceleration: |dv_obj/dt|^2
  w_8: -0.0005           # action_rate: |a_t-1 - a_t|
  w_9: -0.1              # base_angular_velocity: w_base1_z^2 + w_base2_z^2
  w_action_rate_sq: 0.0  # action_rate_sq: |a_t-1 - a_t|^2 (ours; configs/ours.yaml)
  w_action_l2: 0.0       # action_l2: |a_t|^2 (ours; configs/ours.yaml)
  w_walk: 0.0            # agent_walk: max(0, (|v_base1| + |v_base2|) / 2 - |v_obj|) (ours; configs/walk.yaml)
  w_relief_sideways: 0.0 # relief_sideways: sum over bases on ground not level of (sideways speed)^2 (ours)
  w_goal: 0.0            # goal_reached: 1 on the step that reaches the last waypoint, x dt: 40 pays 2 once (ours; configs/goal_wall.yaml)
  w_abreast: 0.0         # abreast_near_goal: min(|theta|, pi - |theta|)^2 of the command's angle theta in the object frame, near the goal (ours)
  abreast_goal_radius: 2.0  # ... with the object this near its last waypoint, m
  w_goal_yaw: 0.0        # goal_yaw_alignment: a (1 - cos 2 dpsi) / 2, the bar off the yaw observation.goal_yaw asks for (ours)
  goal_yaw_safety_shrink: 0.0  # w_3's d_s_base lowered by observation.goal_yaw's a times this, m (ours)
  relief_level_tol: 0.03 # ground is not level under a base when it spans more than this within relief_probe, m
  relief_probe: 0.45     # half the base's length: the ground is sampled this far ahead, behind, beside, m
  d_min_obj: centre      # d_min of the object: centre (paper: the object frame) or bar (nearest point of the bar, ours)
  alpha: 10.0            # distance penalty decay (paper: alpha)
  d_s_base: 0.6          # safety radius of each base (paper: d_s_base_i)
  d_s_obj: 0.2           # safety radius of the object frame (paper: d_s_obj)
  distance_penalty_cap: 1.0e6  # each body's distance penalty saturates here (ours; the paper's term never exceeds exp(alpha d_s) = 403)
  delta: 2.0             # distance threshold (paper: delta)
  beta: 15.0             # stand-in-place decay (paper: beta)
  T_stand: 10            # history length of stand-in-place, in high-level steps (paper: T_stand)
  tau: 0.15              # stand-in-place displacement threshold (paper: tau)
  contact_threshold: 1.0 # a body is in contact above this force, N (paper)
  contact_mode: count    # count: bodies in contact, as Isaac Lab's undesired_contacts; force: sum of |F| in N
  tracking_min_speed: 0.05  # velocity normalised by max(|v|, this) so a standing system earns ~0 (ours)
  scale_by_dt: true      # each term is multiplied by the 0.05 s high-level step, as Isaac Lab's manager does

terminations:
  gamma: 0.7             # base tilt limit (paper: gamma); never fires on the planar reduced-order model
  T_h: 0.15              # base height limit (paper: T_h); never fires on the planar reduced-order model
  episode_length_s: 40.0 # training episode length, s, in [1, 3600] (ours; scenarios set their own duration)

sim:
  dt: 0.01               # physics step (ours)
  hl_rate_hz: 20.0       # high-level policy rate (paper: 20 Hz): 5 physics steps per decision
  box_slots: 8           # box geoms per world, streamed with the obstacles nearest the system; each costs physics time (ours)
  near_field_radius: 3.0 # obstacles within this of the object get a slot: >= 1.4 m ahead of any part of the system (ours)
  contact_friction: 0.5  # sliding friction between the system and the boxes (ours)

locomotion:
  model: reduced_order   # reduced_order: planar bases with velocity tracking; full_body: two legged robots (docs/design.md)
  policy: models/locomotion.mlp  # full_body: the frozen locomotion actor (`tandem train --task locomotion` writes it)
  command_filter_tau: 0.3        # full_body: first-order lag of the high level's commands before the locomotion policy, s
  command_filter_acc_lin: 2.0    # full_body: and their rate limits, m/s^2 (the reduced-order model the policy was trained on)
  command_filter_acc_ang: 3.0    # rad/s^2
  lag_tau_lin: 0.07      # first-order lag of the tracked linear command (`tandem sysid` on the full-body robot; was 0.3)
  lag_tau_ang: 0.01      # first-order lag of the tracked yaw-rate command (sysid; was 0.3)
  acc_limit_lin: 1.0     # limit on the tracked command's rate of change, m/s^2 (sysid; was 2.0)
  acc_limit_ang: 1.0     # rad/s^2 (sysid; was 3.0)
  kv_lin: 1500.0         # velocity-tracking gain, N/(m/s)
  kv_ang: 150.0          # N m/(rad/s)
  force_limit: 300.0     # largest planar force a robot applies, N
  torque_limit: 120.0    # largest yaw torque, N m
  cmd_noise_lin: 0.021   # std of tracking noise, redrawn every high-level step, m/s (sysid; was 0.03)
  cmd_noise_ang: 0.023   # rad/s (sysid; was 0.03)
  randomization:         # per-episode draws of the reduced-order low level (ours; on in configs/ours.yaml)
    enabled: false
    lag_tau_lin: [0.05, 0.35]    # s: covers sysid's 0.07 and the first model's 0.3
    lag_tau_ang: [0.01, 0.35]    # s
    acc_limit_lin: [0.8, 3.0]    # m/s^2: covers sysid's 1.0 and the first model's 2.0
    acc_limit_ang: [0.8, 4.0]    # rad/s^2: covers 1.0 and 3.0
    cmd_noise_scale: [0.5, 2.0]  # times cmd_noise_lin / cmd_noise_ang
    latency_s: [0.0, 0.1]        # command latency, s (the hardware's 100 ms, paper: hardware setup)
  relief:                # what relief does to the reduced-order bases (ours; fitted by `tandem sysid --relief`, on in configs/relief_limits.yaml)
    enabled: false
    probe: 0.35                  # the ground is read along each base axis this far each way, m
    riser_min: 0.048             # a jump between neighbouring ground cells above this is a riser, m (a 25 deg ramp rises 0.047 a 0.1 m cell)
    slope_min_deg: 5.0           # riser-free ground steeper than this is a slope, deg
    slope_gain: [1.0, 1.0]       # speed reached per speed commanded on slopes, [head-on, sideways]
    slope_fall_per_m: [0.0, 0.0] # falls per metre of commanded travel on slopes, [head-on, sideways]
    stairs_gain: [1.0, 1.0, 1.0, 1.0]        # on stairs, [up head-on, up sideways, down head-on, down sideways]
    stairs_fall_per_m: [0.0, 0.0, 0.0, 0.0]  # falls per metre on stairs, the same four
  governor:              # clips each base's command on relief before the low level, both fidelities (ours; configs/relief_governor.yaml)
    enabled: false
    slope_command_max: [1.0, 1.0, 1.0]   # |v_x|, |v_y| m/s, |w_z| rad/s sent to a base on a slope
    stairs_command_max: [1.0, 1.0, 1.0]  # the same on stairs
    coupled: false       # both bases get the tighter of their two envelopes (the bar couples them)
    align_gain: 0.0      # on stairs w_z = this x the yaw error to the nearer of uphill and downhill, 1/s (0: the high level's w_z)


quadruped:               # the full-body robot (ours, ANYmal-class; docs/design.md); 47 kg in all
  stand_height: 0.56     # nominal height of the base origin (the HAA joints), m (knees at ~-0.9 rad)
  torso_mass: 30.0       # kg
  torso_size: [0.75, 0.30, 0.20]  # torso box along base x, y, z, m
  hip_x: 0.30            # HAA joints at (+-hip_x, +-hip_y, 0) in the base frame, m
  hip_y: 0.12
  hip_offset: 0.08       # HFE outboard of the HAA, m
  thigh_length: 0.29     # m (issue: ~0.29)
  shank_length: 0.33     # m (issue: ~0.33), to the foot centre
  hip_mass: 2.0          # kg per leg
  thigh_mass: 1.6
  shank_mass: 0.5        # foot included
  link_radius: 0.04      # thigh capsules, m
  shank_radius: 0.03     # shank capsules, m, from the knee down to the top of the foot sphere
  foot_radius: 0.03      # m
  foot_friction: 1.0     # foot-ground sliding friction (training randomises it, locomotion_task.friction_range)
  haa_range: 0.7         # |HAA| limit, rad
  hfe_range: [-1.2, 2.0] # HFE limits, rad (+: thigh swings back)
  kfe_range: [-2.6, -0.3]  # KFE limits, rad (knees bend backward)
  armature: 0.05         # reflected rotor inertia, kg m^2
  joint_damping: 0.5     # passive joint damping, N m s/rad
  kp: 250.0              # joint PD gains: stiff enough to stand without the policy (sag ~2 cm; 80 collapses)
  kd: 5.0
  torque_limit: 80.0     # |tau| per joint, N m
  mount_mass: 1.0        # the post from the torso to the bar's spherical joint, kg
  mount_roll_pitch_limit: 0.5  # |roll|, |pitch| of the spherical joint relative to the base, rad (yaw is free)
  mount_damping: 0.5     # damping of the spherical joint's roll and pitch, N m s/rad
  height_scan:           # the locomotion policy's height scan (ours; off: blind, as every shipped locomotion policy; on in configs/relief_scan.yaml)
    enabled: false
    x: [-0.45, 0.75]     # m along the base heading: behind the hind hips to a stride past the front ones (hips at +-0.30)
    nx: 9                # every 0.15 m: at least two points on each 0.25-0.35 m tread
    y: [-0.3, 0.3]       # m across: the feet's lines (hips at +-0.20 with the HFE offset)
    ny: 5                # every 0.15 m
    clip: 1.0            # each height is clipped to +-1 m,
    scale: 5.0           # then scaled by 5 (legged_gym's obs_scales.height_measurements): a 12 cm riser reads -0.6

gait:                    # the foot-trajectory generator under the locomotion policy
  frequency: 2.5         # nominal stride frequency f_0, Hz (open-loop TG: stable trot at 2.5, falls within ~6 s at 1.8)
  swing_height: 0.08     # apex of the cubic swing-height curve, m
  terrain_following: false  # ours, relief: each foot of the TG aims at the ground under its landing point relative to
                         # the ground under the hips (read from the relief, as the height scan reads it), and a swing
                         # clears the highest ground on its path by swing_height; off: the TG's feet walk a flat floor
  terrain_offset_max: 0.25  # bound of a foot's terrain offset and of a swing's extra apex, m
  phase_offsets: [0.0, 3.14159265358979, 3.14159265358979, 0.0]  # LF, RF, LH, RH: a trot
  step_gain: 1.0         # step length = gain x commanded foot velocity x stance time (feed-forward, ours)
  feedback_gain: 0.1     # Raibert foot placement: a swing foot lands gain x (v - v_cmd) further, s
  feedback_limit: 0.1    # bound of that offset per axis, m
  residual_scale: 0.3    # joint-position residual per unit action, rad
  frequency_scale: 1.0   # per-leg frequency offset per unit action, Hz
  policy_dt: 0.02        # locomotion policy period, s (50 Hz)

locomotion_task:         # `tandem train --task locomotion`: one robot, flat ground, random commands
  physics_dt: 0.005      # s (200 Hz physics, 4 steps per policy step)
  episode_length_s: 20.0 # s, in [1, 3600]
  command_resample_s: 1.0  # the high level changes commands at 20 Hz: a 5 s schedule (stage 1, iterations 1-260) left falls under it
  command_max: [1.0, 1.0, 1.0]  # |v_x|, |v_y| m/s, |w_z| rad/s of uniform commands (issue: covers +-0.8)
  zero_command_prob: 0.1 # chance a command is zero (standing)
  push_interval_s: 8.0   # a random base velocity kick this often
  push_velocity: 0.5     # largest horizontal kick, m/s
  pull_force_max: 80.0   # largest horizontal pull at the mount (stands for the bar), redrawn with each command, N (stage 1: 40)
  payload: 2.5           # mass at the mount: half the bar and the joint, kg
  friction_range: [0.6, 1.2]  # foot friction drawn per episode
  noise:                 # additive uniform observation noise half-widths (legged_gym's)
    lin_vel: 0.1
    ang_vel: 0.2
    gravity: 0.05
    dof_pos: 0.01
    dof_vel: 1.5
    height_scan: 0.02    # each reading of quadruped.height_scan, m
  rewards:               # legged_gym names; every term x policy_dt
    tracking_lin_vel: 1.0
    tracking_ang_vel: 0.5
    tracking_sigma: 0.25 # exp(-error^2 / sigma)
    lin_vel_z: -0.5       # (legged_gym: -2; at that scale the penalties out-weighed tracking and the clip at 0 hid it)
    ang_vel_xy: -0.01
    orientation: -2.0    # |projected gravity_xy|^2
    base_height: -10.0   # (h - system.base_height)^2
    torques: -2.0e-6     # our stiff PD (kp 250) makes larger torques than legged_gym's ANYmal
    dof_acc: -5.0e-8
    action_rate: -0.005
    collision: -1.0      # torso, thigh or shank touching the ground
    termination: -5.0    # tilt (terminations.gamma) or height (terminations.T_h) or torso contact
    only_positive_rewards: true  # the other terms' step sum is clipped at 0 (legged_gym): dying early never pays
  relief:                # a terrain curriculum of relief tiles after legged_gym's (ours; configs/relief.yaml)
    enabled: false       # the paper's robots walk on flat ground
    levels: 10           # level l sets each range below at l / (levels - 1) between its ends
    init_level_max: 3    # an env starts at a level in [0, 3]
    tile_size: 8.0       # an episode's square tile, m; nearing its edge ends the episode as a time-out
    slope_deg: [5.0, 25.0]     # slope tiles: a bowl rising outward, deg
    stair_rise: [0.05, 0.18]   # stairs tiles: step height, m
    stair_run: [0.25, 0.35]    # tread depth, drawn per tile, m
    stair_steps: 8       # treads from the centre outward (stairs up: a pit; stairs down: a mound)
    rough_height: [0.02, 0.08] # rough tiles: highest block, m
    rough_blocks: 24     # flat blocks on a rough tile
    rough_block_size: 0.8  # their largest side, m
    type_weights: [0.1, 0.15, 0.25, 0.25, 0.25]  # flat, rough, slope, stairs up, stairs down
    promote_tracking: 0.5  # no fall and a mean raw tracking_lin_vel term >= this: a level up
    demote_tracking: 0.25  # a fall or a mean below this: a level down
    heading_command_prob: 0.0  # episodes commanded one world heading out across the tile (configs/relief_heading.yaml)
    heading_speed: [0.3, 0.8]  # their forward speed, drawn per episode, m/s
    heading_gain: 1.0    # their yaw-rate command per rad of heading error, 1/s (legged_gym: 0.5)
    heading_demote_fraction: 0.5  # the tile's edge reached: a level up; a fall or < this x speed x time walked out: down
  ppo:
    num_steps_per_env: 24
    num_learning_epochs: 5
    num_mini_batches: 4
    clip_param: 0.2
    gamma: 0.99
    lam: 0.95
    value_loss_coef: 1.0
    use_clipped_value_loss: true
    entropy_coef: 0.005
    learning_rate: 3.0e-4  # fixed: the adaptive schedule sat at lr_min (KL ~0.02 even at 1e-5) and learning stalled
    schedule: fixed
    desired_kl: 0.01
    lr_min: 1.0e-5
    lr_max: 1.0e-2
    max_grad_norm: 1.0
    critic_warmup_iterations: 0
    action_distribution: clipped
    init_noise_std: 0.3  # actions are in [-1, 1]: 0.09 rad of residual, 0.3 Hz of frequency
    min_log_std: -5.0
    max_log_std: 0.0
    actor_hidden_dims: [256, 128, 64]
    critic_hidden_dims: [256, 128, 64]
    activation: elu
    normalize_observations: true
    value_normalization: false
    value_normalization_beta: 0.99999
    symmetry_augmentation: false  # the locomotion task has no reflection maps
    mirror_loss_coef: 0.0
    distill_coef: 0.0
    bound_loss_coef: 0.0
    bound_loss_limit: 2.0
    distill_only: false
    num_threads: 2
  num_envs: 512
  max_iterations: 1000
  save_interval: 100

curriculum:
  init_max_level: 4      # envs start uniformly on levels 0..4 ("low-difficulty paths")
  promote_fraction: 0.5  # more than half the path covered: one level up (paper)
  demote_fraction: 0.25  # less than a quarter covered: one level down (paper)
  moving_boxes:          # boxes that cross or meet the training paths (ours; off here, on in configs/generality.yaml)
    first_level: 10      # levels below have none
    prob: 0.0            # chance an episode from first_level on holds moving boxes
    max_boxes: 2         # 1..this per such episode (each takes a box slot: below sim.box_slots)
    speed: [0.1, 0.6]    # top speed at first_level and at the last level (linear in between), m/s; each box draws from [speed[0], top]
    size: [1.0, 1.5]     # side of a moving box, m
    head_on_prob: 0.3    # chance a box comes along the path against the system instead of across it
    head_on_speed_max: 0.35  # a head-on box is seen only H/2 = 2 m ahead of the bar: slower, so that it can be dodged
    crossing_angle_deg: 30.0  # a crossing box's course within +-this of the path normal
    path_fraction: [0.3, 0.8] # where along the path the box meets it
    nominal_speed: 0.5   # the system's speed assumed for the meeting time (jittered x[0.7, 1.3]), m/s
    start_clearance: 3.0 # a box starts at least this far from the object's start, m
    approach_max: 1000.0  # a box starts at most this far before the meeting point and waits there until it must leave, m
    free_courses: false  # true: a box's whole course keeps course_clearance beside its footprint from every static box
    course_clearance: 1.0  # free room beside a moving box's lane, m: it never drives through a gate or wall
    course_attempts: 10  # draws per box before the episode goes without it

spawn:
  yaw_range_deg: 180.0   # object yaw at the path start, drawn around the first segment's heading
  attempts: 16           # spawn yaws tried before taking the one with the most clearance
  pos_jitter: 0.1        # scenario start position jitter per trial (issue: +-0.1 m)
  yaw_jitter_deg: 5.0    # scenario start yaw jitter per trial (issue: +-5 deg)

scripted:                # the demo controller of `tandem rollout` (not the paper's policy)
  speed: 0.5             # object speed toward the next waypoint, m/s
  k_align: 1.0           # yaw-rate gain turning the bar along the command, 1/s
  align_bar: true        # turn the bar along the command, as R_a pays for
  k_psi: 1.0             # gain turning each base back to face object +x, 1/s
  repulsion_gain: 0.4    # potential-field gain, m^2/s
  influence_radius: 1.5  # height-map cells closer than this repel, m
  obstacle_height: 0.3   # a cell above this height is an obstacle, m

ppo:                     # PPO (rsl_rl names; values from rsl_rl / Isaac Lab defaults unless said)
  num_steps_per_env: 24  # transitions per env per iteration
  num_learning_epochs: 5
  num_mini_batches: 4
  clip_param: 0.2
  gamma: 0.99
  lam: 0.95
  value_loss_coef: 1.0
  use_clipped_value_loss: true
  entropy_coef: 0.005    # Isaac Lab rough-terrain value
  learning_rate: 1.0e-3
  schedule: adaptive     # KL-driven: /1.5 above 2 desired_kl, x1.5 below desired_kl / 2
  desired_kl: 0.01
  lr_min: 1.0e-5
  lr_max: 1.0e-2
  max_grad_norm: 1.0
  critic_warmup_iterations: 0  # the first this many iterations train the critic alone, the actor frozen (ours: fine-tunes)
  action_distribution: clipped  # clipped: Gaussian in action units around the scaled-tanh mean, clipped for the
                         # env (legged_gym); squashed: tanh of a Gaussian (SAC). See docs/design.md.
  init_noise_std: 0.5    # initial std of the Gaussian, m/s and rad/s (pre-squash units if squashed)
  min_log_std: -5.0      # clamp of the learned log-std (never NaN, never negative std)
  max_log_std: 0.0       # std <= 1 m/s: wider only saturates the range
  actor_hidden_dims: [128, 128, 128]   # paper
  critic_hidden_dims: [128, 128, 128]  # paper
  activation: elu        # paper
  normalize_observations: true  # running mean/std, stored in checkpoints
  value_normalization: false    # MAPPO's ValueNorm of the critic's targets; `train --method mappo` turns it on
  value_normalization_beta: 0.99999  # ValueNorm's EMA weight per update (MAPPO's default)
  symmetry_augmentation: false  # mirror every mini-batch about the object's x-axis (agents swap; rsl_rl's symmetry)
  mirror_loss_coef: 0.0  # weight of |mu(M_o o) - M_a mu(o)|^2 (0: off)
  distill_coef: 0.0      # weight of the teachers' action loss (ours: train --teacher; 0: off)
  bound_loss_coef: 0.0   # weight of sum_k relu(|y_k| - bound_loss_limit)^2 on the pre-tanh outputs (ours; 0: off)
  bound_loss_limit: 2.0  # tanh(2) = 0.96: a command up to 0.77 m/s (rad/s) of the 0.8 bound costs nothing
  distill_only: false    # true: the actor learns from the teachers alone (DAgger), the critic still learns
  num_threads: 2         # torch intra-op threads

planner:                 # the sampling-based baseline (paper: "Optimization-based baseline"), a PRM on OMPL
  n_samples: 1500        # roadmap configurations (paper: n_samples, 100 and 1500; `--samples` overrides)
  k_neighbors: 5         # neighbours tried per configuration (paper: 5)
  interpolation_steps: 5 # collision checks inside each roadmap edge (paper: 5)
  max_edge: 1.5          # longest roadmap edge in the configuration metric (ours)
  max_step: 0.1          # bound on the distance between successive executed configurations, in [0.01, 10] (paper; value ours)
  shortcut_iterations: 100  # random shortcuts tried on each roadmap path, checked at max_step (ours; 0: raw path)
  yaw_weight: 0.5        # m per rad of object yaw in the metric (ours)
  psi_weight: 0.25       # m per rad of the relative yaws in the metric (ours)
  psi_max_deg: 60.0      # |relative yaw of a base to the bar| of sampled configurations (ours)
  margin: 0.05           # footprint inflation for collision checks, m (ours)
  goal_samples: 16       # configurations tried at a visible waypoint as goal milestones (ours)
  plan_timeout_s: 10.0   # a plan samples (roadmap 80 %, goal milestones, shortcuts) for at most this many seconds, short of n_samples if need be (ours)
  execute_distance: 1.0  # local map: object travel along a plan before re-planning, m (ours)
  min_progress: 0.05     # a local plan must bring the object this much closer to the waypoint, m (ours)
  max_stuck_plans: 10    # consecutive plans without progress before a trial fails (ours)
  max_plans: 300         # plans per trial before it fails; the paper runs without a time limit (ours)
  trial_plan_budget_s: 30.0  # wall-clock a trial may plan for in all, s: no plan starts past it (ours; max_plans of 1,500-sample plans take 24 s here)
  track_lookahead: 0.4   # low-level execution: target configuration this far ahead on the path, m (ours)
  track_k_pos: 1.5       # low-level execution: position gain, 1/s (ours)
  track_k_yaw: 1.5       # low-level execution: object yaw gain, 1/s (ours)
  track_k_psi: 1.5       # low-level execution: relative-yaw gain, 1/s (ours)
  max_duration_s: 300.0  # low-level execution: simulated time limit of a trial, s, in [1, 3600] (ours)
  route:                 # the global route above the learned policy, `eval --route global` (ours; planner/route.h)
    cell: 0.25           # xy cell of the (x, y, object yaw) grid, m
    yaw_bins: 16         # object-yaw bins over a half turn (the footprint repeats after pi): 11.25 deg
    yaw_weight: 0.5      # cost of turning the bar, m per rad
    clearance: 0.15      # footprints grown by this, m
    roomy_clearance: 0.45  # states free with footprints grown by this are roomy, m (0: off; hard benchmark, clutter: 77.5 % CF off, 99.0 % on)
    tight_weight: 2.0    # a move into a state that is not roomy costs 1 + this times its length (0: off)
    extent_margin: 4.0   # the grid covers start, waypoints and boxes grown by this, m
    max_states: 8000000  # grid states at most (cells x yaw bins)
    waypoint_reach: 0.45 # a waypoint no free state lies within a cell of (a goal by a wall) is passed within this, m (< R_wp)
    replan_s: 1.0        # re-planned from the current configuration every second (the policy runs at 20 Hz)
    lookahead: 1.5       # the command points at the first route point this far ahead, m

deploy:                  # the paper's hardware pipeline (Sec. V; src/deploy): object frame, maps, 20 Hz loop
  watchdog_max_age_s: 0.15     # a pose or command older than this commands zero velocity, s (ours; paper's delay 0.1 s)
  watchdog_max_map_age_s: 0.5  # the same for each robot's map, which updates at map.update_rate_hz, s (ours)
  watchdog_latency_allowance_s: 0.0  # the inputs' known transport delay, added to both limits above, s (ours; 0.1 on robots with the paper's delay)
  latency_compensation: true   # carry each robot's pose estimate forward to the decision time at its own twist (ours; Corridor collision-free onboard at 100 ms: 87 % off, 97 % on)
  map:
    size: 8.0                  # each robot's elevation map, square, centred on the robot, m (paper: 8 x 8 m)
    resolution: 0.04           # its cells, m (paper: 4 cm)
    max_filter_radius: 0.6     # the paper's max filter: an empty cell takes the highest height within this, m (radius ours)
    unknown_height: 0.0        # cells still empty after the filter read this, m (ours: the ground)
    update_rate_hz: 5.0        # elevation-map updates (paper: 5 Hz)
  joystick:
    deadzone: 0.2              # stick deflection below this norm keeps the last direction (ours)
  sensing:                     # simulated onboard sensing, `tandem eval --perception onboard` (magnitudes ours)
    latency_s: 0.1             # end to end, every input (paper: 25 ms map transfer + 50 ms at 20 Hz + 25 ms back)
    range: 3.5                 # depth range from the camera, m
    ray_spacing: 0.1           # the depth rays aim at a ground grid of this spacing, m
    camera_height: 0.6         # camera above the ground, m (below the bar, so the bar is not seen)
    noise_height: 0.02         # std of each sensed height, m
    robot_height: 0.65         # top of a robot's body as the other robot's rays see it, m
    pose_drift_xy: 0.01        # odometry position random walk, m / sqrt(s)
    pose_drift_yaw: 0.003      # odometry yaw random walk, rad / sqrt(s)
    pose_noise_xy: 0.005       # white noise on each position estimate, m
    pose_noise_yaw: 0.005      # white noise on each yaw estimate, rad
    twist_noise_lin: 0.05      # white noise on each linear velocity estimate, m/s (= observation.noise.lin_vel)
    twist_noise_ang: 0.05      # white noise on each yaw-rate estimate, rad/s (= observation.noise.ang_vel)

train:
  max_iterations: 2000   # PPO iterations of num_envs x num_steps_per_env transitions (~50 min here)
  save_interval: 50      # checkpoint every this many iterations and at the end
  distributed_timeout_s: 30.0  # `train --distributed`: limit of the rendezvous and of every collective (a dead rank), s
  teacher_moving_radius: 4.0   # `train --teacher-moving`: its teacher labels states with a moving box this near the object, m
  teacher_near_obstacles_only: false  # `train --teacher`: true labels only the states near an obstacle (configs/walk.yaml)
  teacher_obstacle_radius: 2.5 # with teacher_near_obstacles_only: a body of the system within this of an obstacle, m
  teacher_goal_radius: 0.0     # no label with the object this near its last waypoint, m (0: off; configs/goal_wall.yaml)
  teacher_goal_yaw_off: false  # no label where observation.goal_yaw asks for a yaw (configs/goal_bay.yaml)

render:                  # `tandem render`: MuJoCo's renderer offscreen (EGL), frames piped to ffmpeg (ours)
  width: 640             # default frame width, px (--width)
  height: 360            # default frame height, px (--height)
  fps: 30.0              # default frame rate, 1/s (--fps)
  crf: 30                # libx264 constant rate factor: 0 lossless .. 51 smallest
  camera_distance: 7.0   # tracking camera distance from the object frame, m
  camera_elevation_deg: -30.0  # its elevation (negative looks down), deg
  camera_azimuth_deg: 30.0     # its azimuth in the world frame (0 looks along +x; 30: from behind the start, to the right), deg
  camera_lookat_height: 0.5    # the point it looks at, above the object frame's xy, m
  camera_tau: 0.5        # time constant of its low-pass follow of the object, s (0: rigid)
  axis_length: 0.6       # object frame axes (x red, y green, z blue) drawn this long, m
  waypoint_height: 1.2   # waypoint marker post height, m
  box_rgba: [0.55, 0.45, 0.35, 1.0]              # obstacles (the world's box colour)
  waypoint_rgba: [0.1, 0.75, 0.2, 0.8]           # a waypoint still to reach
  reached_waypoint_rgba: [0.6, 0.6, 0.6, 0.5]    # a waypoint passed

seed: 1                  # base seed; env i uses seed + i
num_envs: 512            # vectorized envs for training and benchmarks
num_threads: 2           # worker threads stepping the envs (one per core)
