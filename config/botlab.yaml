# botlab parameters. Every value here is the compiled-in default (tests/config checks that they
# agree); copy this file, change what you need and pass it with --config FILE. Flags override it:
# --<key>, dotted for nested sections (e.g. --action.k1 0.03). Print the effective values of any
# program with --dump-config. Unknown keys and wrong types are errors that name the key.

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
    motor_time_constant: 0.03
    left_motor_wiring: 1
    right_motor_wiring: 1
    left_encoder_wiring: 1
    right_encoder_wiring: 1
    left_radius_scale: 1
    right_radius_scale: 1
    track_scale: 1
    slip_per_wheel_accel: 0.002
    max_slip: 0.5
    imu_rate_hz: 2e+02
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
  true_pose_hz: 1e+02
  timesync_hz: 1
  start_utime: 1700000000000000
  seed: 1
lidar:
  rotation_hz: 7
  sample_rate: 8e+03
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
    turn_in_place_angle_deg: 6e+01
    position_tolerance: 0.03
    heading_tolerance_deg: 5
    align_final_heading: true
  command_rate_hz: 25
  slam_pose_timeout_s: 0.5
