# botlab parameters. Every value here is the compiled-in default (tests/config checks that they
# agree); copy this file, change what you need and pass it with --config FILE. Flags override it:
# --<key>, dotted for nested sections (e.g. --action.k1 0.03). Print the effective values of any
# program with --dump-config. Unknown keys and wrong types are errors that name the key.

# Firmware: the Pico's control logic (control), the emulated motors/encoders/IMU (plant),
# mbot_firmware_emu (emulator), mbot_lcm_serial (bridge), mbot_calibrate (calibration).
firmware:
  control:
    wheel:
      kp_left: 0.11
      ki_left: 0.1
      kd_left: 0.001
      kp_right: 0.12
      ki_right: 0.09
      kd_right: 0.001
      feedback_limit: 0.25
      pwm_slew_per_tick: 0.05
      speed_filter_hz: 25
    body:
      kp_linear: 0
      ki_linear: 0
      kd_linear: 0
      kp_angular: 0.12
      ki_angular: 0
      kd_angular: 0
      linear_correction_limit: 0.2
      angular_correction_limit: 1
    odometry:
      use_gyrodometry: true
      gyrodometry_threshold: 0.0002
    timesync_timeout_s: 1
    timesync_grace_s: 0.015
    command_timeout_s: 0.5
    max_wheel_speed: 20
  plant:
    wheel_radius: 0.04185
    track_width: 0.15572
    ticks_per_rev: 3744
    left_slope_pos: 0.071
    left_itrcpt_pos: 0.065
    left_slope_neg: 0.066
    left_itrcpt_neg: -0.07
    right_slope_pos: 0.065
    right_itrcpt_pos: 0.071
    right_slope_neg: 0.067
    right_itrcpt_neg: -0.07
    motor_time_constant: 0.025
    left_motor_wiring: 1
    right_motor_wiring: 1
    left_encoder_wiring: 1
    right_encoder_wiring: 1
    left_radius_scale: 1
    right_radius_scale: 1
    track_scale: 1
    slip_per_wheel_accel: 0.002
    max_slip: 0.5
    imu_rate_hz: 200
    gyro_noise_std: 0.003
    gyro_bias_initial: 0.002
    gyro_bias_walk: 0.0005
    accel_noise_std: 0.05
    battery_volts: 11.1
    substep_s: 0.0005
  emulator:
    rate_hz: 220
    seed: 1
    garbage_bytes_per_s: 0
  bridge:
    timesync_period_s: 1
    publish_timesync: true
    reopen_period_s: 1
    plausible:
      max_position: 10000
      max_speed: 5
      max_turn_rate: 30
  calibration:
    levels: 20
    min_duty: 0.15
    max_duty: 0.9
    settle_s: 0.25
    measure_s: 0.35
    polarity_duty: 0.35
    polarity_s: 0.5
    pause_s: 0.3
    min_speed: 0.3
    ticks_per_rev: 3744

# Simulator (sim/sim_params.hpp; sim.plant = firmware/plant PlantParams) and lidar model (sim/lidar.hpp).
sim:
  world: maze
  maze:
    columns: 7
    rows: 5
    tile_size: 0.61
    extra_openings: 8
    obstacles: 4
    obstacle_size: 0.1
    seed: 1
  plant:
    wheel_radius: 0.04185
    track_width: 0.15572
    ticks_per_rev: 3744
    left_slope_pos: 0.071
    left_itrcpt_pos: 0.065
    left_slope_neg: 0.066
    left_itrcpt_neg: -0.07
    right_slope_pos: 0.065
    right_itrcpt_pos: 0.071
    right_slope_neg: 0.067
    right_itrcpt_neg: -0.07
    motor_time_constant: 0.025
    left_motor_wiring: 1
    right_motor_wiring: 1
    left_encoder_wiring: 1
    right_encoder_wiring: 1
    left_radius_scale: 1
    right_radius_scale: 1
    track_scale: 1
    slip_per_wheel_accel: 0.002
    max_slip: 0.5
    imu_rate_hz: 200
    gyro_noise_std: 0.003
    gyro_bias_initial: 0.002
    gyro_bias_walk: 0.0005
    accel_noise_std: 0.05
    battery_volts: 11.1
    substep_s: 0.0005
  start_x: 0
  start_y: 0
  start_theta: 0
  step_hz: 220
  true_pose_hz: 100
  timesync_hz: 1
  start_utime: 1700000000000000
  seed: 1
lidar:
  rotation_hz: 7
  sample_rate: 8000
  keep_every: 4
  full_rays: false
  min_range: 0.15
  max_range: 12
  range_noise_std: 0.005
  range_noise_fraction: 0.005
  range_resolution: 0.00025
  dropout_probability: 0.01
  seed: 7

# Carrot-following motion controller (src/motion/motion_node.hpp, report II.B).
motion:
  carrot:
    lookahead: 0.25
    max_speed: 0.4
    max_angular_speed: 3
    kp: 4
    k_alpha: 5.5
    k_beta: 0
    turn_in_place_angle_deg: 60
    position_tolerance: 0.03
    heading_tolerance_deg: 5
    align_final_heading: true
  command_rate_hz: 25
  slam_pose_timeout_s: 0.5
  plausible:
    max_position: 10000
    max_speed: 5
    max_turn_rate: 30
  # LIDAR safety layer (src/motion/safety_layer.hpp): every command is capped so the robot stops
  # stop_margin short of anything in the band its footprint sweeps.
  safety:
    enabled: true
    max_deceleration: 1.5         # m/s^2
    reaction_time_s: 0.1          # s before braking starts
    stop_margin: 0.06             # m beyond the footprint (the lidar is blind within 0.15 m of its centre)
    slowdown_distance: 0.0        # m, reported slow-down zone beyond the stopping distance
    side_margin: 0.02             # m, swept band = footprint widened by this each side
    max_scan_age_s: 0.5           # s, older scans are stale
    stale_scan_stops: false       # stale or missing scan: pass the command (reported) or stop
    max_arc_angle_deg: 180        # deg along a turning arc
    # Close points of recent scans, kept in the odometry frame, stand in for what enters the
    # lidar's blind ring (src/motion/blind_ring_memory.hpp).
    blind_ring:
      enabled: true
      blind_range: 0.15           # m, the lidar's minimum range
      remember_within: 0.4        # m from the lidar
      keep_s: 3                   # s
  # Stuck detection (src/motion/stuck_detector.hpp): odometry moves, gyro and LIDAR do not.
  stuck:
    enabled: true
    window_s: 1.5
    min_odometry_distance: 0.15   # m
    min_odometry_rotation: 0.6    # rad
    inlier_distance: 0.03         # m, a new scan point this near an old one fits
    min_still_inliers: 0.8        # share of the scan fitting "did not move"
    min_evidence: 0.25            # ... minus the share fitting "moved as the odometry says"
    max_gyro_fraction: 0.25
    hold_s: 2.0                   # s stopped after a detection

# A* planner (report eqs. 33-39; src/planning/astar.hpp SearchParams).
planning:
  min_distance_to_obstacle: 0.1   # m, robot radius: cells this close to an obstacle are invalid
  max_distance_with_cost: 1.0     # m, 10x the radius: closer cells pay (d_max - d)^alpha
  distance_cost_exponent: 1.0     # alpha
  unknown_is_obstacle: true       # unknown cells (log-odds 0) and the map's outside are obstacles
  start_escape_radius: 0.0        # m, > 0: a start too close to an obstacle escapes to clearance first
  plausible:                      # SLAM_POSE and goals outside are refused (motion_planning_server, exploration)
    max_position: 10000
    max_speed: 5
    max_turn_rate: 30

# Frontier exploration (report II.E.1; src/planning/exploration.hpp ExplorationParams).
exploration:
  scan_time_s: 10.0               # pause to scan at each frontier target
  target_tolerance: 0.1           # m, a frontier target is reached within this
  home_tolerance: 0.05            # m, home is reached within this
  resend_period_s: 1.0            # re-send an unconfirmed CONTROLLER_PATH this often
  status_period_s: 1.0            # EXPLORATION_STATUS period
  min_frontier_cells: 4           # smaller frontier clusters are ignored
  max_target_to_frontier: 1.0     # m, frontiers farther from every reachable cell are unreachable
  revisit_radius: 0.25            # m, frontiers whose target is this near a scanned one are exhausted
  drive_timeout_s: 120.0          # give up a target (home: re-plan) after driving this long
  stall_time_s: 10.0              # a confirmed path without progress this long has stalled
  stall_distance: 0.02            # m, moving less than this is no progress
  max_home_attempts: 5            # plans home before FAILED
  start_escape_radius: 0.3        # m, exploration lets the robot escape to clearance from this close
  home_dwell_s: 1.0               # s still within home_tolerance before COMPLETED
  home_still_distance: 0.015      # m, moving less than this during the dwell is still
  home_still_heading_deg: 3.0     # deg, turning less than this during the dwell is still

# SLAM (src/slam/slam_params.hpp): mbot_slam. Mapping (report Alg. 1), action model (eqs. 21-29, Table I),
# sensor model (eqs. 30-31), particle filter (Alg. 2), relocalization. The CARMEN laser logs'
# sensor profile: config/sensors/carmen.yaml.
slam:
  mapping:
    width_m: 20
    height_m: 20
    meters_per_cell: 0.025
    origin_x: -10
    origin_y: -10
    grow: true
    grow_step_m: 5
    max_size_m: 200
    hit_odds: 3
    miss_odds: 2
    max_laser_distance: 12
    min_laser_distance: 0.1
    clear_beyond_max: true
    update_once_per_scan: true
    anchor_first_scan: true
  action:
    k1: 0.02
    k2: 0.005
    min_dist: 0.01
    min_theta: 0.01
    min_sigma_trans: 0.002
    min_sigma_rot: 0.005
    sigma_xy: 0
  sensor:
    sigma_hit: 0.05
    occupied_threshold: 20
    search_range: 10
    far_distance: 0.3
    ray_stride: 1
    likelihood_scale: 0.01
    localization_likelihood_scale: 1
  filter:
    num_particles: 1000
    seed: 1
    quality_threshold: 0.15
    quality_hit_distance: 0.1
    reinvigorate_fraction: 0.1
    reinvigorate_in_slam: false
    estimate_radius: 0.3
    resample_threshold: 0.5
  relocalization:
    num_particles: 10000
    converged_spread: 0.05
    converged_heading_spread: 0.1
    sigma_scale: 4
    jitter_xy: 0.02
    jitter_theta: 0.02
    min_updates: 5
    likelihood_scale: 0.01
  scan_match:
    odometry: true
    proposal: false
    window_xy: 0.3
    window_theta: 0.35
    sigma: 0.05
    levels: 4
    min_score: 0.3
    refine_iterations: 10
    min_information_ratio: 0.02
    jump_margin: 0.05
    occupied_threshold: 9
    draw_sigma_xy: 0.002
    draw_sigma_theta: 0.002
    proposal_sigma_xy: 0.01
    proposal_sigma_theta: 0.005
    max_correction_xy: 0.02
    free_correction_gain: 0.05
  # Pose graph with loop closure (slam/loop_closure.hpp); off: measured worse on the MBot logs.
  pose_graph:
    enabled: false
    chain_submap_nodes: 10
    chain_window_xy: 0.1
    chain_window_theta: 0.05
    chain_sigma_xy: 0.01
    chain_sigma_theta: 0.005
    loop_every: 5
    loop_search_radius: 3
    loop_min_path: 10
    loop_submap_nodes: 10
    loop_candidates: 2
    loop_window_xy: 0.5
    loop_window_theta: 0.15
    loop_min_score: 0.55
    loop_sigma_xy: 0.03
    loop_sigma_theta: 0.01
    huber_scale: 1
    rerender_shift: 0.01
  lidar_offset_x: 0
  lidar_offset_y: 0
  lidar_offset_yaw: 0
  map_publish_period: 1
  max_odometry_gap: 1
  max_clock_jump: 5
  clock_jump_confirmations: 3
  plausible:
    max_position: 10000
    max_speed: 5
    max_turn_rate: 30

# rplidar_driver: the SLAMTEC RPLidar A1 on /dev/rplidar -> LIDAR (src/rplidar/assembler.hpp).
rplidar:
  keep_every: 1
  order: time
  angle_offset: 0
  min_nodes: 30
  max_nodes: 8192
  response_timeout_s: 1
  no_data_timeout_s: 2
  reconnect_interval_s: 1
  reset_wait_s: 2
  motor_control: true

# Live web viewer and MBot Bridge server (src/viewer/viewer_params.hpp, botlab_viewer).
viewer:
  port: 5005
  address: 0.0.0.0
  deadman_timeout_s: 0.5
  tile_size: 32
  max_client_buffer_kb: 8192

# Vision (src/vision/vision_pipeline.hpp: mbot_vision, vision_eval; mbot_sim --camera and sim_camera_dataset
# use the camera section). Intrinsics are the MBot camera's at its native size, scaled to width x height.
vision:
  camera:
    native_width: 1280
    native_height: 720
    fx: 1729
    fy: 1729
    cx: 668
    cy: 317
    width: 640
    height: 360
    fps: 20
    jpeg_quality: 90
  detector:
    model: ""
    input_width: 320
    input_height: 192
    score_threshold: 0.3
    nms_iou: 0.45
  tags:
    tag_size: 0.0324
    decimate: 1
    max_hamming: 1
    min_margin: 20
  detect_tags: true
