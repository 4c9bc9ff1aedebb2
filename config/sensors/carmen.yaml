# The sensor profile of every CARMEN laser log (SICK LMS, 180°, up to ~80 m; buildings of tens of
# metres; scans far apart: the Intel subset moves ~0.7 m and ~23° between scans), one file for
# all of them (measured on the Intel subset and on mit-csail: csail's own tuning, a narrower
# proposal, scored the same, 0.287 m against 0.288 m RMS). Pass with --config. Against the MBot
# defaults: a coarser grid (it grows from the default start as every map does); rays used up to
# 20 m and no-return readings (81.9 m) not traced; one hit above the occupancy threshold (the scans
# are too sparse for 7 hits of 3); a broad proposal, because raw odometry errs by centimetres and
# degrees per step and the laser is off the rotation centre.
slam:
  mapping:
    meters_per_cell: 0.05
    max_laser_distance: 20.0
    clear_beyond_max: false
    # Every ray updates the cells it crosses (not once per scan): with hits of 30 a wrong hit must
    # be cleared by the many rays crossing it (measured on mit-csail: 0.77 m RMS per ray, 10.5 m
    # once per scan).
    update_once_per_scan: false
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
