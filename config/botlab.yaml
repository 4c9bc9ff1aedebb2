# botlab parameters. Every value here is the compiled-in default (tests/config checks that they
# agree); copy this file, change what you need and pass it with --config FILE. Flags override it:
# --<key>, dotted for nested sections (e.g. --action.k1 0.03). Print the effective values of any
# program with --dump-config. Unknown keys and wrong types are errors that name the key.

# A* planner (report eqs. 33-39; src/planning/astar.hpp SearchParams).
planning:
  min_distance_to_obstacle: 0.1   # m, robot radius: cells this close to an obstacle are invalid
  max_distance_with_cost: 1.0     # m, 10x the radius: closer cells pay (d_max - d)^alpha
  distance_cost_exponent: 1.0     # alpha
  unknown_is_obstacle: true       # unknown cells (log-odds 0) and the map's outside are obstacles
  start_escape_radius: 0.0        # m, > 0: a start too close to an obstacle escapes to clearance first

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
