# mbot_slam settings for mit-csail.clf: as carmen.yaml (tuned on the Intel subset) but with a narrower
# proposal, because this log has every scan (4.7 Hz, a few cm between scans).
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
    min_sigma_rot: 0.02
    sigma_xy: 0.03
  sensor:
    sigma_hit: 0.1
    ray_stride: 2
    likelihood_scale: 1.0
  filter:
    resample_threshold: 1.0
  scan_match:
    odometry: false  # measured: the Intel relation error grows from 0.04 m to 0.3 m with it
