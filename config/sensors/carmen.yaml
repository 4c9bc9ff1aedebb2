# The sensor profile of every CARMEN laser log (SICK LMS, 180°, up to ~80 m; buildings of tens of
# metres; scans far apart: the Intel subset moves ~0.7 m and ~23° between scans), one file for
# all of them. Pass with --config. Everything not set here is the MBot default, scan matching
# included (the scan-matched proposal). Against the MBot defaults:
# - a coarser grid (it grows from the default start as every map does); rays used up to 20 m and
#   no-return readings (81.9 m) not traced;
# - one hit above both occupancy thresholds (the scans are too sparse for the MBot's hits of 3:
#   with them the matcher finds no obstacles and rejects 880 of 909 scans on the Intel log);
# - every ray updates the cells it crosses (not once per scan): with hits of 30 a wrong hit must
#   be cleared by the many rays crossing it (measured on mit-csail: 0.77 m RMS per ray, 10.5 m
#   once per scan, before scan matching);
# - the odometry's noise: raw CARMEN odometry errs by centimetres and degrees per step. The action
#   model only moves the particles when a scan finds no match; measured identical with and
#   without these values on all four logs, kept so that a log whose matches fail is followed.
# Measured with src/slam/tools/carmen_eval.sh (500 particles, drifting odometry noise seeds 1-3 x
# filter seeds 1-3, least-squares aligned): worst / median RMS Intel 0.183 / 0.098 m, csail
# 0.196 / 0.161 m, mit-csail raw 0.096 / 0.096 m, Intel 910 subset relation error 0.0225 m. With
# the previous profile (no scan matching): 0.38 m and 0.77 m for seed 1 of Intel and csail.
# - no limit on how far a match moves the prediction: the MBot's limit (2 cm per update unless
#   the match scores 0.05 better) trusts wheel odometry that errs by millimetres per scan; on
#   these logs, 0.7 m and 23 deg apart, it made the worst Intel run 0.88 m, csail 0.22 m and
#   mit-csail 0.12 m.
# Also measured and not taken: the sensor model's sigma_hit 0.1 and every 2nd ray (worst 0.23,
# 0.18, 0.49 m).
slam:
  mapping:
    meters_per_cell: 0.05
    max_laser_distance: 20.0
    clear_beyond_max: false
    update_once_per_scan: false
    hit_odds: 30
    miss_odds: 5
  action:
    k1: 0.1
    k2: 0.1
    min_sigma_trans: 0.01
    min_sigma_rot: 0.05
    sigma_xy: 0.1
  scan_match:
    max_correction_xy: 0
