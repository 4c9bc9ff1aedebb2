# mbot_slam settings for the CARMEN laser logs (SICK LMS, 180°, up to ~80 m; buildings of tens of
# metres; scans far apart: the Intel subset moves ~0.7 m and ~23° between scans). Pass with
# --config. Against the MBot defaults: a bigger, coarser grid; rays used up to 20 m and
# no-return readings (81.9 m) not traced; one hit above the occupancy threshold (the scans are
# too sparse for 7 hits of 3); a broad proposal, because raw odometry errs by centimetres and
# degrees per step and the laser is off the rotation centre.
slam:
  mapping:
    width_m: 120.0
    height_m: 120.0
    meters_per_cell: 0.05
    origin_x: -60.0
    origin_y: -60.0
    max_laser_distance: 20.0
    clear_beyond_max: false
    hit_odds: 30
    miss_odds: 5
  action:
    k1: 0.1
    k2: 0.1
    min_sigma_trans: 0.01
    min_sigma_rot: 0.05
    sigma_xy: 0.1
  sensor:
    sigma_hit: 0.1
    ray_stride: 2
    likelihood_scale: 1.0
  filter:
    resample_threshold: 1.0
  scan_match:
    odometry: false  # measured: the Intel relation error grows from 0.04 m to 0.3 m with it
