#!/usr/bin/env bash
# The competition's two tasks in simulation, the whole stack as separate processes (as
# scripts/explore_sim.sh runs it), scored from the ground truth by competition_eval:
#
#   scripts/competition.sh speed-run     --out DIR [--seed N] [--maze-seed M] [--speed V] [--loops K]
#   scripts/competition.sh maze-explorer --out DIR [--seed N] [--columns C --rows R]
#   maze-explorer: [--reloc-seed N] [--no-relocalization]
#   common: [--openings K] [--timeout S] [--lcm-url URL] [--sim-seed N] [--lidar-seed N] [--bin DIR] [--config FILE]
#           [--sim-args "..."] [--slam-args "..."] [--motion-args "..."] [--exploration-args "..."]
#
# speed-run: mbot_sim, mbot_lcm_serial, mbot_slam (full SLAM), mbot_motion_controller with the
#   speed cap of config/speed_run.yaml (or --config FILE, or --speed V), and drive_maze --loops K
#   (default 2) around the circuit of the drive_maze world (maze seed 5, 7 x 5, as logs/drive_maze;
#   --maze-seed M, --columns, --rows for others); --seed N seeds the simulator's robot and lidar
#   noise. The run ends when the controller reports the path done.
# maze-explorer: --seed N is the maze's seed (the simulator seeds are --sim-seed, --lidar-seed).
# maze-explorer: the same stack with exploration instead of drive_maze (scripts/explore_sim.sh's
#   closed-loop settings) until exploration reports COMPLETED at home. Then the second part: SLAM
#   is switched to localization on the map it built (slam_reset, MBOT_SYSTEM_RESET), the simulator
#   moves the robot to a random free pose (sim_teleport, seed --reloc-seed, default the --seed; the
#   robot is not told), SLAM relocalizes globally (slam_reset without --retain-pose; mbot_slam
#   runs with --relocalize-on-reset) and `exploration --return-home` drives home again.
#   --no-relocalization skips the second part (score.json then reports it missing).
# Writes DIR/world.{world,map,png} (ground truth), DIR/run.lcm, DIR/<process>.log, DIR/score.json
# and DIR/map.png. Exit 0 when the task's targets were met, 1 when not, 2 on a usage or start-up
# error, 3 when the deadline passed (scored all the same).
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="$ROOT/build/bin"
usage() { sed -n '2,26p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
TASK="${1:-}"
case "$TASK" in
  speed-run|maze-explorer) shift ;;
  -h|--help) usage ;;
  *) echo "competition.sh: the first argument is the task: speed-run or maze-explorer" >&2; usage ;;
esac
OUT=""
SEED=1
MAZE_SEED=""
COLUMNS=7
ROWS=5
OPENINGS=""
LOOPS=2
SPEED=""
TIMEOUT=""
URL="udpm://239.255.76.67:7800?ttl=0"
SIM_SEED=1
LIDAR_SEED=1
CONFIG=""
SIM_ARGS=""
RELOCALIZE=1
RELOC_SEED=""
# The closed-loop settings of scripts/explore_sim.sh (reasons there): SLAM at its defaults, as
# offline, 0.15 m planning clearance, 0.12 m carrot, 1.5 cm position tolerance; for the maze explorer also
# a 2 deg final heading tolerance (home within 5 deg of the truth needs margin for the SLAM heading).
SLAM_ARGS=""
EXPLORATION_ARGS="--planning.min_distance_to_obstacle 0.15"
MOTION_ARGS=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --maze-seed) MAZE_SEED="$2"; shift 2 ;;
    --columns) COLUMNS="$2"; shift 2 ;;
    --rows) ROWS="$2"; shift 2 ;;
    --openings) OPENINGS="$2"; shift 2 ;;
    --loops) LOOPS="$2"; shift 2 ;;
    --speed) SPEED="$2"; shift 2 ;;
    --timeout) TIMEOUT="$2"; shift 2 ;;
    --lcm-url) URL="$2"; shift 2 ;;
    --sim-seed) SIM_SEED="$2"; shift 2 ;;
    --lidar-seed) LIDAR_SEED="$2"; shift 2 ;;
    --bin) BIN="$2"; shift 2 ;;
    --config) CONFIG="$2"; shift 2 ;;
    --sim-args) SIM_ARGS="$2"; shift 2 ;;
    --reloc-seed) RELOC_SEED="$2"; shift 2 ;;
    --no-relocalization) RELOCALIZE=0; shift ;;
    --slam-args) SLAM_ARGS="$2"; shift 2 ;;
    --motion-args) MOTION_ARGS="$2"; shift 2 ;;
    --exploration-args) EXPLORATION_ARGS="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "competition.sh: unknown option $1" >&2; usage ;;
  esac
done
[ -n "$OUT" ] || { echo "competition.sh: --out DIR is required" >&2; exit 2; }
case "$URL" in *ttl=0*) ;; *) echo "competition.sh: the LCM URL must have ttl=0 ($URL)" >&2; exit 2 ;; esac
if [ "$TASK" = speed-run ]; then
  [ -n "$MAZE_SEED" ] || MAZE_SEED=5
  SIM_SEED="$SEED"; LIDAR_SEED="$SEED"
  [ -n "$CONFIG" ] || CONFIG="$ROOT/config/speed_run.yaml"
  [ -n "$TIMEOUT" ] || TIMEOUT=300
  MOTION_ARGS="--config $CONFIG $MOTION_ARGS"
  [ -n "$SPEED" ] && MOTION_ARGS="$MOTION_ARGS --carrot.max_speed $SPEED"
  PROGS="mbot_sim mbot_lcm_serial mbot_slam mbot_motion_controller drive_maze sim_world_tool competition_eval"
else
  MAZE_SEED="$SEED"
  [ -n "$TIMEOUT" ] || TIMEOUT=1800
  [ -n "$CONFIG" ] && MOTION_ARGS="--config $CONFIG $MOTION_ARGS"
  MOTION_ARGS="--carrot.lookahead 0.12 --carrot.position_tolerance 0.015 --carrot.heading_tolerance_deg 2 $MOTION_ARGS"
  PROGS="mbot_sim mbot_lcm_serial mbot_slam mbot_motion_controller exploration sim_world_tool competition_eval"
  PROGS="$PROGS slam_reset sim_teleport"
  [ -n "$RELOC_SEED" ] || RELOC_SEED="$SEED"
  SLAM_ARGS="--relocalize-on-reset --relocalization-output $OUT/relocalized_pose.txt $SLAM_ARGS"
fi
for prog in $PROGS; do
  [ -x "$BIN/$prog" ] || { echo "competition.sh: $BIN/$prog missing (build first: scripts/setup.sh)" >&2; exit 2; }
done
command -v lcm-logger >/dev/null || { echo "competition.sh: lcm-logger missing (Debian package liblcm-bin)" >&2; exit 2; }
case "$URL" in  # whole SLAM_MAPs need a large UDP receive buffer (see scripts/explore_sim.sh)
  *recv_buf_size=*) ;;
  *) RMEM=$(cat /proc/sys/net/core/rmem_max 2>/dev/null || echo 4194304)
     [ "$RMEM" -gt 16777216 ] && RMEM=16777216
     URL="$URL&recv_buf_size=$RMEM" ;;
esac
mkdir -p "$OUT" || exit 2
OUT="$(cd "$OUT" && pwd)"
rm -f "$OUT/run.lcm" "$OUT/score.json" "$OUT/map.png" "$OUT/mbot_lcm"
say() { echo "competition: $*" >&2; }

# --- processes: each in its own process group, stopped on any exit; exit statuses kept ----------
set -m
declare -A PIDS=() STATUS=()
ORDER=()
start() {  # start NAME CMD...
  local name="$1"; shift
  "$@" >"$OUT/$name.log" 2>&1 &
  PIDS[$name]=$!
  ORDER+=("$name")
}
stop_one() {  # SIGTERM to the group, SIGKILL after 5 s; records the exit status
  local name="$1" pid="${PIDS[$1]:-}"
  [ -n "$pid" ] || return 0
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM -- "-$pid" 2>/dev/null
    local deadline=$((SECONDS + 5))
    while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.05; done
    if kill -0 "$pid" 2>/dev/null; then
      say "$name did not stop on SIGTERM: SIGKILL"
      kill -KILL -- "-$pid" 2>/dev/null
    fi
  fi
  wait "$pid" 2>/dev/null
  STATUS[$name]=$?
  unset "PIDS[$name]"
}
stop_all() {
  local i
  set +m
  for ((i = ${#ORDER[@]} - 1; i >= 0; i--)); do stop_one "${ORDER[$i]}"; done
}
# shellcheck disable=SC2317  # called by the trap below
on_signal() { say "interrupted"; stop_all; exit 130; }
trap stop_all EXIT
trap on_signal INT TERM HUP

# --- the world ----------------------------------------------------------------------------------
MAZE=(--sim.maze.seed "$MAZE_SEED" --sim.maze.columns "$COLUMNS" --sim.maze.rows "$ROWS")
DRIVE_MAZE=(--maze.seed "$MAZE_SEED" --maze.columns "$COLUMNS" --maze.rows "$ROWS")  # drive_maze's flags
EVAL_MAZE=(--seed "$SEED" --maze-seed "$MAZE_SEED" --columns "$COLUMNS" --rows "$ROWS")
if [ -n "$OPENINGS" ]; then
  MAZE+=(--sim.maze.extra_openings "$OPENINGS"); DRIVE_MAZE+=(--maze.extra_openings "$OPENINGS")
  EVAL_MAZE+=(--openings "$OPENINGS")
fi
"$BIN/sim_world_tool" --maze "${MAZE[@]}" --out "$OUT/world" >"$OUT/world_tool.log" 2>&1 || {
  say "sim_world_tool failed:"; cat "$OUT/world_tool.log" >&2; exit 2; }
say "$TASK: seed $SEED, maze seed $MAZE_SEED, $COLUMNS x $ROWS tiles; LCM $URL; output in $OUT"

# --- the stack ----------------------------------------------------------------------------------
start logger lcm-logger --quiet --lcm-url="$URL" --invert-channels \
  --channel='(SLAM_PARTICLES|MBOT_IMU|MBOT_ENCODERS|MBOT_MOTOR_VEL|MBOT_MOTOR_PWM|MBOT_ANALOG_IN|MBOT_VEL)' "$OUT/run.lcm"
# shellcheck disable=SC2086  # the *_ARGS are word lists on purpose
start sim "$BIN/mbot_sim" --lcm-url "$URL" --pty-link "$OUT/mbot_lcm" --sim.world "$OUT/world.world" \
  --sim.seed "$SIM_SEED" --lidar.seed "$LIDAR_SEED" $SIM_ARGS
deadline=$((SECONDS + 20))
until [ -e "$OUT/mbot_lcm" ]; do
  if ! kill -0 "${PIDS[sim]}" 2>/dev/null || [ $SECONDS -ge $deadline ]; then
    say "mbot_sim did not create its pty:"; tail -5 "$OUT/sim.log" >&2; exit 2
  fi
  sleep 0.05
done
start bridge "$BIN/mbot_lcm_serial" --device "$OUT/mbot_lcm" --lcm-url "$URL"
# shellcheck disable=SC2086
start slam "$BIN/mbot_slam" --lcm-url "$URL" $SLAM_ARGS
# shellcheck disable=SC2086
start motion "$BIN/mbot_motion_controller" --lcm-url "$URL" $MOTION_ARGS
T0=$SECONDS
RESULT=""
RUN_STATUS=0
if [ "$TASK" = speed-run ]; then
  # drive_maze waits for a pose, sends the path and exits once the controller acknowledged it.
  "$BIN/drive_maze" --lcm-url "$URL" --loops "$LOOPS" "${DRIVE_MAZE[@]}" --timeout 30 >"$OUT/drive_maze.log" 2>&1
  STATUS[drive_maze]=$?
  if [ "${STATUS[drive_maze]}" -ne 0 ]; then
    RESULT="drive_maze failed (${STATUS[drive_maze]}, see $OUT/drive_maze.log)"; RUN_STATUS=2
  fi
  while [ -z "$RESULT" ]; do
    if grep -q "path done" "$OUT/motion.log" 2>/dev/null; then RESULT="path done"; break; fi
    for name in sim bridge slam motion logger; do
      kill -0 "${PIDS[$name]}" 2>/dev/null || { RESULT="$name exited early (see $OUT/$name.log)"; RUN_STATUS=1; }
    done
    [ $((SECONDS - T0)) -ge "$TIMEOUT" ] && { RESULT="deadline of $TIMEOUT s passed"; RUN_STATUS=3; }
    sleep 0.2
  done
  sleep 1  # the robot standing at the end, in the log
else
  start deadline sleep "$TIMEOUT"
  # wait_for NAME: until process NAME exits (RESULT says how), another exits early or the deadline.
  wait_for() {
    local want="$1" finished status name
    RESULT=""
    while [ -z "$RESULT" ]; do
      finished=""
      wait -n -p finished "${PIDS[@]}"
      status=$?
      for name in "${!PIDS[@]}"; do
        if [ "${PIDS[$name]}" = "$finished" ]; then
          unset "PIDS[$name]"
          STATUS[$name]=$status
          case "$name" in
            "$want") RESULT="$want exited with $status" ;;
            deadline) RESULT="deadline of $TIMEOUT s passed"; RUN_STATUS=3 ;;
            *) RESULT="$name exited early with $status (see $OUT/$name.log)"; RUN_STATUS=1 ;;
          esac
        fi
      done
      [ -n "$finished" ] || { RESULT="wait failed"; RUN_STATUS=1; }
    done
  }
  # shellcheck disable=SC2086
  start exploration "$BIN/exploration" --lcm-url "$URL" $EXPLORATION_ARGS
  wait_for exploration
  if [ "$RELOCALIZE" -eq 1 ] && [ "$RUN_STATUS" -eq 0 ] && [ "${STATUS[exploration]}" -eq 0 ]; then
    say "explored and home after $((SECONDS - T0)) s: freezing the map, moving the robot, relocalizing"
    RESULT=""
    if ! "$BIN/slam_reset" --lcm-url "$URL" --mode localization_only --retain-pose >"$OUT/slam_reset.log" 2>&1; then
      RESULT="slam_reset (freeze the map) failed, see $OUT/slam_reset.log"; RUN_STATUS=1
    elif ! POSE=$("$BIN/sim_teleport" --lcm-url "$URL" --random --seed "$RELOC_SEED" --sim.world "$OUT/world.world" \
                  2>"$OUT/sim_teleport.log"); then
      RESULT="sim_teleport failed, see $OUT/sim_teleport.log"; RUN_STATUS=1
    else
      say "robot moved to $POSE (x y theta)"
      RELOCALIZED_BEFORE=$(grep -c "relocalized at" "$OUT/slam.log")
      if ! "$BIN/slam_reset" --lcm-url "$URL" --mode localization_only >>"$OUT/slam_reset.log" 2>&1; then
        RESULT="slam_reset (relocalize) failed, see $OUT/slam_reset.log"; RUN_STATUS=1
      fi
      while [ -z "$RESULT" ] && [ "$(grep -c "relocalized at" "$OUT/slam.log")" -le "$RELOCALIZED_BEFORE" ]; do
        [ $((SECONDS - T0)) -ge "$TIMEOUT" ] && { RESULT="deadline of $TIMEOUT s passed while relocalizing"; RUN_STATUS=3; }
        kill -0 "${PIDS[slam]}" 2>/dev/null || { RESULT="slam exited while relocalizing"; RUN_STATUS=1; }
        sleep 0.1
      done
    fi
    if [ -z "$RESULT" ]; then
      say "$(grep "relocalized at" "$OUT/slam.log" | tail -1 | sed 's/^.*mbot_slam: //'); driving home"
      # shellcheck disable=SC2086
      start home "$BIN/exploration" --lcm-url "$URL" --return-home $EXPLORATION_ARGS
      wait_for home
    fi
  fi
fi
say "$RESULT after $((SECONDS - T0)) s; stopping the stack"
stop_all
trap - EXIT
unset "STATUS[deadline]"

# --- score --------------------------------------------------------------------------------------
COLLISIONS=$(sed -n 's/.* \([0-9][0-9]*\) collisions.*/\1/p' "$OUT/sim.log" | tail -1)
[ -n "$COLLISIONS" ] || COLLISIONS=-1
EXITS=()
for name in "${!STATUS[@]}"; do EXITS+=(--status "$name=${STATUS[$name]}"); done
"$BIN/competition_eval" --task "$TASK" --log "$OUT/run.lcm" --truth "$OUT/world.map" --out "$OUT" \
  "${EVAL_MAZE[@]}" --loops "$LOOPS" --collisions "$COLLISIONS" "${EXITS[@]}" \
  | tee "$OUT/score.txt"
EVAL=${PIPESTATUS[0]}
say "score: $OUT/score.json, picture: $OUT/map.png"
[ "$RUN_STATUS" -eq 2 ] && exit 2
[ "$RUN_STATUS" -eq 3 ] && exit 3
[ "$EVAL" -eq 2 ] && exit 2
[ "$RUN_STATUS" -eq 0 ] && [ "$EVAL" -eq 0 ] && exit 0
exit 1
