# resolved from configs/goal_bay.yaml
system:
  L: 2.0
  bar_radius: 0.03
  bar_mass: 3.0
  bar_height: 0.85
  base_length: 0.9
  base_width: 0.5
  base_height: 0.5
  base_thickness: 0.3
  base_mass: 45.0
terrain:
  layout: passages
  N_C: 50
  D_max: 0.15
  H_obs: 1.0
  s_min: 1.0
  s_max: 1.5
  sub_terrain_size: 10.0
  rows: 4
  border: 3.0
  grid_resolution: 0.1
  dense_prob: 0.35
  dense_first_level: 20
  dense_D: [0.12, 0.15]
  relief:
    prob: 0.0
    first_level: 5
    max_step: 0.2
    mound_prob: 0.5
    flight_prob: 0.0
    replace_gate_prob: 0.0
    level_scaled: false
    rise: [0.05, 0.18]
    run: [0.25, 0.35]
    steps: [2.0, 5.0]
    slope_deg: [5.0, 25.0]
    top: [0.2, 0.6]
    width: [3.0, 5.0]
    platform: [1.0, 2.5]
  passages:
    first_level: 5
    gap_max: 3.5
    gap_min: 1.9
    wall_length: [1.0, 3.0]
    approach: [2.0, 4.0]
    exit: [2.0, 4.0]
    approach_angle_deg: 20.0
    lateral_offset: 0.5
    centre_jitter: 1.0
    gate_waypoint_prob: 0.5
    turn_prob: 0.5
    turn_deg: [30.0, 90.0]
    lane_clearance: 1.5
    lanes_per_gate: 8
    chain_prob: 0.5
    chain_first_level: 20
    chain_spacing: [2.5, 3.5]
    chain_offset: [0.5, 1.5]
    chain_turn_deg: 30.0
    elbow_prob: 0.25
    elbow_first_level: 10
    elbow_width: [2.4, 3.2]
    elbow_leg: [3.0, 4.5]
    elbow_start_min: 2.0
    elbow_lateral_offset: 0.2
    narrow_prob: 0.35
    narrow_first_level: 20
    narrow_gap: [1.7, 1.9]
    narrow_approach_angle_deg: 20.0
    bay_prob: 0.5
    bay_first_level: 20
    bay_width: [3.1, 3.8]
    bay_depth: [1.6, 2.6]
    bay_goal_depth: [0.55, 0.9]
    bay_approach: [3.0, 7.0]
paths:
  n_p: 2000
  d_s_wp: 0.75
  N_P: 1500
  l_min: 5.0
  l_max: 12.0
  R_wp: 0.5
  connect_radius: 3.5
  paths_per_source: 4
  tight_goal_prob: 0.3
  tight_goal_clearance: 0.3
  tight_goal_reach: 3.0
  tight_goal_ahead_prob: 0.5
  tight_goal_start_prob: 0.5
  bay_path_prob: 0.3
  bay_start_prob: 0.5
  bay_start_reach: [1.0, 4.0]
  bay_start_yaw_deg: 15.0
observation:
  HxW: [4.0, 6.0]
  h_res: 0.3
  relief: cliffs
  noise:
    lin_vel: 0.05
    ang_vel: 0.05
    yaw: 0.02
    height: 0.02
    height_outlier_prob: 0.005
    bar_artifact_prob: 0.05
    bar_artifact_height: 0.9
  motion:
    enabled: true
    delay_s: 1.0
  waypoint_distance:
    enabled: true
    max: 2.0
  turn:
    enabled: true
    hysteresis: 0.6
  goal_yaw:
    enabled: true
    radius: 3.5
    ramp: 1.5
    fit_clearance: 0.05
    max_fit_fraction: 0.5
    yaw_samples: 36
action:
  v_min: -0.8
  v_max: 0.8
rewards:
  w_1: 0.5
  w_2: 0.0
  w_3: -7.5
  w_4: -0.2
  w_5: -2.5
  w_6: -0.1
  w_7: -0.001
  w_8: -0.0005
  w_9: -0.1
  w_action_rate_sq: -0.1
  w_action_l2: -0.02
  w_walk: -2.0
  w_relief_sideways: 0.0
  w_goal: 40.0
  w_abreast: 0.0
  abreast_goal_radius: 2.0
  w_goal_yaw: -4.0
  goal_yaw_safety_shrink: 0.3
  relief_level_tol: 0.03
  relief_probe: 0.45
  d_min_obj: bar
  alpha: 10.0
  d_s_base: 0.6
  d_s_obj: 0.2
  distance_penalty_cap: 5.0
  delta: 2.0
  beta: 15.0
  T_stand: 10
  tau: 0.15
  contact_threshold: 1.0
  contact_mode: count
  tracking_min_speed: 0.05
  scale_by_dt: true
terminations:
  gamma: 0.7
  T_h: 0.15
  episode_length_s: 40.0
sim:
  dt: 0.01
  hl_rate_hz: 20.0
  box_slots: 10
  near_field_radius: 3.0
  contact_friction: 0.5
locomotion:
  model: reduced_order
  policy: models/locomotion.mlp
  command_filter_tau: 0.3
  command_filter_acc_lin: 2.0
  command_filter_acc_ang: 3.0
  lag_tau_lin: 0.07
  lag_tau_ang: 0.01
  acc_limit_lin: 1.0
  acc_limit_ang: 1.0
  kv_lin: 1500.0
  kv_ang: 150.0
  force_limit: 300.0
  torque_limit: 120.0
  cmd_noise_lin: 0.021
  cmd_noise_ang: 0.023
  randomization:
    enabled: true
    lag_tau_lin: [0.05, 0.35]
    lag_tau_ang: [0.01, 0.35]
    acc_limit_lin: [0.8, 3.0]
    acc_limit_ang: [0.8, 4.0]
    cmd_noise_scale: [0.5, 2.0]
    latency_s: [0.0, 0.1]
  relief:
    enabled: false
    probe: 0.35
    riser_min: 0.048
    slope_min_deg: 5.0
    slope_gain: [1.0, 1.0]
    slope_fall_per_m: [0.0, 0.0]
    stairs_gain: [1.0, 1.0, 1.0, 1.0]
    stairs_fall_per_m: [0.0, 0.0, 0.0, 0.0]
  governor:
    enabled: false
    slope_command_max: [1.0, 1.0, 1.0]
    stairs_command_max: [1.0, 1.0, 1.0]
    coupled: false
    align_gain: 0.0
quadruped:
  stand_height: 0.56
  torso_mass: 30.0
  torso_size: [0.75, 0.30, 0.20]
  hip_x: 0.30
  hip_y: 0.12
  hip_offset: 0.08
  thigh_length: 0.29
  shank_length: 0.33
  hip_mass: 2.0
  thigh_mass: 1.6
  shank_mass: 0.5
  link_radius: 0.04
  shank_radius: 0.03
  foot_radius: 0.03
  foot_friction: 1.0
  haa_range: 0.7
  hfe_range: [-1.2, 2.0]
  kfe_range: [-2.6, -0.3]
  armature: 0.05
  joint_damping: 0.5
  kp: 250.0
  kd: 5.0
  torque_limit: 80.0
  mount_mass: 1.0
  mount_roll_pitch_limit: 0.5
  mount_damping: 0.5
  height_scan:
    enabled: false
    x: [-0.45, 0.75]
    nx: 9
    y: [-0.3, 0.3]
    ny: 5
    clip: 1.0
    scale: 5.0
gait:
  frequency: 2.5
  swing_height: 0.08
  terrain_following: false
  terrain_offset_max: 0.25
  phase_offsets: [0.0, 3.14159265358979, 3.14159265358979, 0.0]
  step_gain: 1.0
  feedback_gain: 0.1
  feedback_limit: 0.1
  residual_scale: 0.3
  frequency_scale: 1.0
  policy_dt: 0.02
locomotion_task:
  physics_dt: 0.005
  episode_length_s: 20.0
  command_resample_s: 1.0
  command_max: [1.0, 1.0, 1.0]
  zero_command_prob: 0.1
  push_interval_s: 8.0
  push_velocity: 0.5
  pull_force_max: 80.0
  payload: 2.5
  friction_range: [0.6, 1.2]
  noise:
    lin_vel: 0.1
    ang_vel: 0.2
    gravity: 0.05
    dof_pos: 0.01
    dof_vel: 1.5
    height_scan: 0.02
  rewards:
    tracking_lin_vel: 1.0
    tracking_ang_vel: 0.5
    tracking_sigma: 0.25
    lin_vel_z: -0.5
    ang_vel_xy: -0.01
    orientation: -2.0
    base_height: -10.0
    torques: -2.0e-6
    dof_acc: -5.0e-8
    action_rate: -0.005
    collision: -1.0
    termination: -5.0
    only_positive_rewards: true
  relief:
    enabled: false
    levels: 10
    init_level_max: 3
    tile_size: 8.0
    slope_deg: [5.0, 25.0]
    stair_rise: [0.05, 0.18]
    stair_run: [0.25, 0.35]
    stair_steps: 8
    rough_height: [0.02, 0.08]
    rough_blocks: 24
    rough_block_size: 0.8
    type_weights: [0.1, 0.15, 0.25, 0.25, 0.25]
    promote_tracking: 0.5
    demote_tracking: 0.25
    heading_command_prob: 0.0
    heading_speed: [0.3, 0.8]
    heading_gain: 1.0
    heading_demote_fraction: 0.5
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
    learning_rate: 3.0e-4
    schedule: fixed
    desired_kl: 0.01
    lr_min: 1.0e-5
    lr_max: 1.0e-2
    max_grad_norm: 1.0
    critic_warmup_iterations: 0
    action_distribution: clipped
    init_noise_std: 0.3
    min_log_std: -5.0
    max_log_std: 0.0
    actor_hidden_dims: [256, 128, 64]
    critic_hidden_dims: [256, 128, 64]
    activation: elu
    normalize_observations: true
    value_normalization: false
    value_normalization_beta: 0.99999
    symmetry_augmentation: false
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
  init_max_level: 49
  promote_fraction: 0.5
  demote_fraction: 0.25
  moving_boxes:
    first_level: 10
    prob: 0.5
    max_boxes: 2
    speed: [0.1, 0.6]
    size: [1.0, 1.5]
    head_on_prob: 0.3
    head_on_speed_max: 0.35
    crossing_angle_deg: 30.0
    path_fraction: [0.3, 0.8]
    nominal_speed: 0.5
    start_clearance: 3.0
    approach_max: 4.0
    free_courses: true
    course_clearance: 0.5
    course_attempts: 10
spawn:
  yaw_range_deg: 180.0
  attempts: 16
  pos_jitter: 0.1
  yaw_jitter_deg: 5.0
scripted:
  speed: 0.5
  k_align: 1.0
  align_bar: true
  k_psi: 1.0
  repulsion_gain: 0.4
  influence_radius: 1.5
  obstacle_height: 0.3
ppo:
  num_steps_per_env: 24
  num_learning_epochs: 5
  num_mini_batches: 4
  clip_param: 0.2
  gamma: 0.99
  lam: 0.95
  value_loss_coef: 1.0
  use_clipped_value_loss: true
  entropy_coef: 0.0
  learning_rate: 2.0e-4
  schedule: fixed
  desired_kl: 0.01
  lr_min: 1.0e-5
  lr_max: 1.0e-2
  max_grad_norm: 1.0
  critic_warmup_iterations: 0
  action_distribution: clipped
  init_noise_std: 0.5
  min_log_std: -5.0
  max_log_std: -1.2
  actor_hidden_dims: [128, 128, 128]
  critic_hidden_dims: [128, 128, 128]
  activation: elu
  normalize_observations: true
  value_normalization: false
  value_normalization_beta: 0.99999
  symmetry_augmentation: true
  mirror_loss_coef: 0.0
  distill_coef: 1.0
  bound_loss_coef: 0.0
  bound_loss_limit: 2.0
  distill_only: false
  num_threads: 1
planner:
  n_samples: 1500
  k_neighbors: 5
  interpolation_steps: 5
  max_edge: 1.5
  max_step: 0.1
  shortcut_iterations: 100
  yaw_weight: 0.5
  psi_weight: 0.25
  psi_max_deg: 60.0
  margin: 0.05
  goal_samples: 16
  plan_timeout_s: 10.0
  execute_distance: 1.0
  min_progress: 0.05
  max_stuck_plans: 10
  max_plans: 300
  trial_plan_budget_s: 30.0
  track_lookahead: 0.4
  track_k_pos: 1.5
  track_k_yaw: 1.5
  track_k_psi: 1.5
  max_duration_s: 300.0
  route:
    cell: 0.25
    yaw_bins: 16
    yaw_weight: 0.5
    clearance: 0.15
    roomy_clearance: 0.45
    tight_weight: 2.0
    extent_margin: 4.0
    max_states: 8000000
    waypoint_reach: 0.45
    replan_s: 1.0
    lookahead: 1.5
deploy:
  watchdog_max_age_s: 0.15
  watchdog_max_map_age_s: 0.5
  watchdog_latency_allowance_s: 0.0
  latency_compensation: true
  map:
    size: 8.0
    resolution: 0.04
    max_filter_radius: 0.6
    unknown_height: 0.0
    update_rate_hz: 5.0
  joystick:
    deadzone: 0.2
  sensing:
    latency_s: 0.1
    range: 3.5
    ray_spacing: 0.1
    camera_height: 0.6
    noise_height: 0.02
    robot_height: 0.65
    pose_drift_xy: 0.01
    pose_drift_yaw: 0.003
    pose_noise_xy: 0.005
    pose_noise_yaw: 0.005
    twist_noise_lin: 0.05
    twist_noise_ang: 0.05
train:
  max_iterations: 2000
  save_interval: 50
  distributed_timeout_s: 30.0
  teacher_moving_radius: 4.0
  teacher_near_obstacles_only: true
  teacher_obstacle_radius: 1.5
  teacher_goal_radius: 1.5
  teacher_goal_yaw_off: true
render:
  width: 640
  height: 360
  fps: 30.0
  crf: 30
  camera_distance: 7.0
  camera_elevation_deg: -30.0
  camera_azimuth_deg: 30.0
  camera_lookat_height: 0.5
  camera_tau: 0.5
  axis_length: 0.6
  waypoint_height: 1.2
  box_rgba: [0.55, 0.45, 0.35, 1.0]
  waypoint_rgba: [0.1, 0.75, 0.2, 0.8]
  reached_waypoint_rgba: [0.6, 0.6, 0.6, 0.5]
seed: 3
num_envs: 512
num_threads: 1
