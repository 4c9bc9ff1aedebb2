# The closed-loop settings: scripts/explore_sim.sh passes this file with --config to mbot_slam,
# exploration and mbot_motion_controller (each reads its own sections; everything not named here
# keeps its default from config/botlab.yaml). The reasons, found in runs of that script (TRUE_POSE
# against SLAM_POSE, collisions counted by mbot_sim):

# SLAM: the defaults, as offline. (An untempered likelihood, 1, used to be set here; since full
# SLAM draws its particles around a scan match and anchors the map on its first scan, the default
# tempering of 0.01 measures better in closed loop too: speed run SLAM error 1.1-1.8 cm RMS
# against 6-10 cm with 1, on the same logs.)

# Planning (exploration's planner): a clearance of exactly the robot radius (0.1 m; the footprint
# is 0.1025 m) leaves no room for localisation and control error: the robot touched posts.
# 0.15 m keeps a margin.
planning:
  min_distance_to_obstacle: 0.15

# Motion: a 0.25 m carrot cuts the inside of corners by several cm, right where paths bend around
# posts and wall ends; 0.12 m follows the planned path closely. Its 3 cm position tolerance, on
# top of the SLAM error, left the robot 3.2-3.9 cm from the true home (with exploration's 5 cm
# home tolerance on SLAM_POSE); 1.5 cm leaves room for the SLAM error.
motion:
  carrot:
    lookahead: 0.12
    position_tolerance: 0.015

# Exploration: scan_time_s stays the report's 10 s (explore_sim.sh --scan-time changes it).
