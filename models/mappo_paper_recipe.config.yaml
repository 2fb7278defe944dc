# tandem: the paper's appendix table (names as printed) plus what the paper leaves out.
# Units: metres, seconds, radians unless a key says _deg. Every key is required; unknown keys are errors.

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
  N_C: 50                # number of curriculum levels (paper: N_C)
  D_max: 0.1             # occupied area fraction at the hardest level (paper: D_max)
  H_obs: 1.0             # box height (paper: H_obs)
  s_min: 1.0             # smallest box side (paper: s_min)
  s_max: 1.5             # largest box side (paper: s_max)
  sub_terrain_size: 10.0 # side of one square sub-terrain (ours)
  rows: 4                # independent sub-terrains per level, stacked along world y (ours)
  border: 3.0            # obstacle-free margin around the terrain; leaving it ends the episode (ours)
  grid_resolution: 0.1   # cell size of the height grid and distance field (ours)

paths:
  n_p: 2000              # free points sampled over the terrain (paper: n_p)
  d_s_wp: 0.75           # clearance of every point and edge from obstacles (paper: d_s,wp)
  N_P: 1500              # paths kept (paper: N_P)
  l_min: 5.0             # shortest path kept (paper: l_min)
  l_max: 12.0            # longest path kept (paper: l_max)
  R_wp: 0.5              # a waypoint is reached within this radius of the object frame (paper: R_wp)
  connect_radius: 3.5    # graph edge between free points closer than this; 3.5 gives every level paths (ours)
  paths_per_source: 4    # Dijkstra targets kept per source node, for variety (ours)

observation:
  HxW: [4.0, 6.0]        # height-map extent along object x and object y (paper: HxW)
  h_res: 0.3             # height-map resolution: 14 x 21 points (paper: h_res)
  noise:                 # augmentation (paper: hardware section; magnitudes ours)
    lin_vel: 0.05        # std on linear velocities, m/s
    ang_vel: 0.05        # std on angular velocities, rad/s
    yaw: 0.02            # std on relative yaws
    height: 0.02         # std on each height cell
    height_outlier_prob: 0.005  # chance a cell reads a random height in [0, H_obs]
    bar_artifact_prob: 0.05     # chance per step that the bar is seen as an obstacle (paper's artefact)
    bar_artifact_height: 0.9    # height the bar artefact reads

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
  alpha: 10.0            # distance penalty decay (paper: alpha)
  d_s_base: 0.6          # safety radius of each base (paper: d_s_base_i)
  d_s_obj: 0.2           # safety radius of the object frame (paper: d_s_obj)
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
  episode_length_s: 40.0 # training episode length (ours; scenarios set their own duration)

sim:
  dt: 0.01               # physics step (ours)
  hl_rate_hz: 20.0       # high-level policy rate (paper: 20 Hz): 5 physics steps per decision
  box_slots: 8           # box geoms per world, streamed with the obstacles nearest the system; each costs physics time (ours)
  near_field_radius: 3.0 # obstacles within this of the object get a slot: >= 1.4 m ahead of any part of the system (ours)
  contact_friction: 0.5  # sliding friction between the system and the boxes (ours)

locomotion:
  model: reduced_order   # planar base with velocity tracking (DESIGN.md section 3)
  lag_tau_lin: 0.3       # first-order lag of the tracked linear command (measured trot: ~0.3 s)
  lag_tau_ang: 0.3       # first-order lag of the tracked yaw-rate command
  acc_limit_lin: 2.0     # limit on the tracked command's rate of change, m/s^2
  acc_limit_ang: 3.0     # rad/s^2
  kv_lin: 1500.0         # velocity-tracking gain, N/(m/s)
  kv_ang: 150.0          # N m/(rad/s)
  force_limit: 300.0     # largest planar force a robot applies, N
  torque_limit: 120.0    # largest yaw torque, N m
  cmd_noise_lin: 0.03    # std of tracking noise, redrawn every high-level step, m/s
  cmd_noise_ang: 0.03    # rad/s

curriculum:
  init_max_level: 4      # envs start uniformly on levels 0..4 ("low-difficulty paths")
  promote_fraction: 0.5  # more than half the path covered: one level up (paper)
  demote_fraction: 0.25  # less than a quarter covered: one level down (paper)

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
  action_distribution: clipped  # clipped: Gaussian in action units around the scaled-tanh mean, clipped for the
                         # env (legged_gym); squashed: tanh of a Gaussian (SAC). See README "PPO".
  init_noise_std: 0.5    # initial std of the Gaussian, m/s and rad/s (pre-squash units if squashed)
  min_log_std: -5.0      # clamp of the learned log-std (never NaN, never negative std)
  max_log_std: 0.0       # std <= 1 m/s: wider only saturates the range
  actor_hidden_dims: [128, 128, 128]   # paper
  critic_hidden_dims: [128, 128, 128]  # paper
  activation: elu        # paper
  normalize_observations: true  # running mean/std, stored in checkpoints
  value_normalization: false    # MAPPO's ValueNorm of the critic's targets; `train --method mappo` turns it on
  value_normalization_beta: 0.99999  # ValueNorm's EMA weight per update (MAPPO's default)
  num_threads: 2         # torch intra-op threads

planner:                 # the sampling-based baseline (paper: "Optimization-based baseline"), a PRM on OMPL
  n_samples: 1500        # roadmap configurations (paper: n_samples, 100 and 1500; `--samples` overrides)
  k_neighbors: 5         # neighbours tried per configuration (paper: 5)
  interpolation_steps: 5 # collision checks inside each roadmap edge (paper: 5)
  max_edge: 1.5          # longest roadmap edge in the configuration metric (ours)
  max_step: 0.1          # bound on the distance between successive executed configurations (paper; value ours)
  shortcut_iterations: 100  # random shortcuts tried on each roadmap path, checked at max_step (ours; 0: raw path)
  yaw_weight: 0.5        # m per rad of object yaw in the metric (ours)
  psi_weight: 0.25       # m per rad of the relative yaws in the metric (ours)
  psi_max_deg: 60.0      # |relative yaw of a base to the bar| of sampled configurations (ours)
  margin: 0.05           # footprint inflation for collision checks, m (ours)
  goal_samples: 16       # configurations tried at a visible waypoint as goal milestones (ours)
  plan_timeout_s: 10.0   # a roadmap stops growing after this many seconds, short of n_samples if need be (ours)
  execute_distance: 1.0  # local map: object travel along a plan before re-planning, m (ours)
  min_progress: 0.05     # a local plan must bring the object this much closer to the waypoint, m (ours)
  max_stuck_plans: 10    # consecutive plans without progress before a trial fails (ours)
  max_plans: 300         # plans per trial before it fails; the paper runs without a time limit (ours)
  track_lookahead: 0.4   # low-level execution: target configuration this far ahead on the path, m (ours)
  track_k_pos: 1.5       # low-level execution: position gain, 1/s (ours)
  track_k_yaw: 1.5       # low-level execution: object yaw gain, 1/s (ours)
  track_k_psi: 1.5       # low-level execution: relative-yaw gain, 1/s (ours)
  max_duration_s: 300.0  # low-level execution: simulated time limit of a trial, s (ours)

train:
  max_iterations: 2000   # PPO iterations of num_envs x num_steps_per_env transitions (~50 min here)
  save_interval: 50      # checkpoint every this many iterations and at the end

seed: 1                  # base seed; env i uses seed + i
num_envs: 512            # vectorized envs for training and benchmarks
num_threads: 2           # worker threads stepping the envs (one per core)
