#!/usr/bin/env bash
# The closed loop: the whole stack as separate processes explores a seeded maze world
# until EXPLORATION_STATUS COMPLETED (or FAILED, or the deadline), then the run is evaluated.
#
#   mbot_sim (emulated Pico on a pty, LIDAR, TRUE_POSE) <-pty-> mbot_lcm_serial (the real bridge)
#   mbot_slam (full SLAM)   exploration   mbot_motion_controller   lcm-logger (the run's log)
#
# Usage: scripts/explore_sim.sh --out DIR [--seed N] [--columns C] [--rows R] [--openings K]
#          [--timeout S] [--scan-time S (exploration's pause per target, default 10 s)]
#          [--lcm-url URL] [--sim-seed N] [--lidar-seed N] [--bin DIR] [--config FILE]
#          [--sim-args "..."] [--slam-args "..."] [--exploration-args "..."] [--motion-args "..."]
#          (--config: the closed-loop settings for mbot_slam, exploration and mbot_motion_controller,
#          default config/closed_loop.yaml; the *-args are extra flags for mbot_sim, mbot_slam,
#          exploration, mbot_motion_controller, applied on top of the file)
# Writes DIR/world.{world,map,png} (ground truth), DIR/run.lcm (LCM log), DIR/<process>.log,
# DIR/report.json and DIR/map.png (explore_eval). Exit 0 when the run COMPLETED and met the targets
# (explored >= 95 % of the reachable free space, final TRUE_POSE within 5 cm of home), 1 when not,
# 2 on a usage or start-up error, 3 when the deadline passed. Every process started here is
# stopped on exit (SIGTERM to its process group, SIGKILL after 5 s), also on Ctrl-C.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="$ROOT/build/bin"
OUT=""
SEED=1
COLUMNS=7
ROWS=5
OPENINGS=""
TIMEOUT=1800
URL="udpm://239.255.76.67:7799?ttl=0"
SIM_SEED=1
LIDAR_SEED=1
# The closed-loop settings (and why) are in config/closed_loop.yaml.
CONFIG="$ROOT/config/closed_loop.yaml"
SIM_ARGS=""
SLAM_ARGS=""
EXPLORATION_ARGS=""
MOTION_ARGS=""
SCAN_TIME=""

usage() { sed -n '2,19p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --columns) COLUMNS="$2"; shift 2 ;;
    --rows) ROWS="$2"; shift 2 ;;
    --openings) OPENINGS="$2"; shift 2 ;;
    --timeout) TIMEOUT="$2"; shift 2 ;;
    --lcm-url) URL="$2"; shift 2 ;;
    --sim-seed) SIM_SEED="$2"; shift 2 ;;
    --lidar-seed) LIDAR_SEED="$2"; shift 2 ;;
    --bin) BIN="$2"; shift 2 ;;
    --config) CONFIG="$2"; shift 2 ;;
    --sim-args) SIM_ARGS="$2"; shift 2 ;;
    --slam-args) SLAM_ARGS="$2"; shift 2 ;;
    --exploration-args) EXPLORATION_ARGS="$2"; shift 2 ;;
    --scan-time) SCAN_TIME="$2"; shift 2 ;;
    --motion-args) MOTION_ARGS="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "explore_sim.sh: unknown option $1" >&2; usage ;;
  esac
done
[ -n "$SCAN_TIME" ] && EXPLORATION_ARGS="$EXPLORATION_ARGS --scan_time_s $SCAN_TIME"
[ -n "$OUT" ] || { echo "explore_sim.sh: --out DIR is required" >&2; exit 2; }
[ -f "$CONFIG" ] || { echo "explore_sim.sh: config file $CONFIG missing" >&2; exit 2; }
CONFIG="$(cd "$(dirname "$CONFIG")" && pwd)/$(basename "$CONFIG")"
case "$URL" in *ttl=0*) ;; *) echo "explore_sim.sh: the LCM URL must have ttl=0 ($URL)" >&2; exit 2 ;; esac
for prog in mbot_sim mbot_lcm_serial mbot_slam exploration mbot_motion_controller sim_world_tool explore_eval; do
  [ -x "$BIN/$prog" ] || { echo "explore_sim.sh: $BIN/$prog missing (build first: scripts/setup.sh)" >&2; exit 2; }
done
command -v lcm-logger >/dev/null || { echo "explore_sim.sh: lcm-logger missing (Debian package liblcm-bin)" >&2; exit 2; }
# Large messages (SLAM_MAP is 640 kB at the default 20 m x 20 m, 2.5 cm grid) arrive as many UDP
# fragments: with the kernel's default receive buffer (~200 kB) whole maps are lost, at the logger
# first. Ask for the largest buffer the kernel allows (net.core.rmem_max).
case "$URL" in
  *recv_buf_size=*) ;;
  *) RMEM=$(cat /proc/sys/net/core/rmem_max 2>/dev/null || echo 4194304)
     [ "$RMEM" -gt 16777216 ] && RMEM=16777216
     URL="$URL&recv_buf_size=$RMEM" ;;
esac
mkdir -p "$OUT" || exit 2
OUT="$(cd "$OUT" && pwd)"
rm -f "$OUT/run.lcm" "$OUT/report.json" "$OUT/map.png" "$OUT/mbot_lcm"

say() { echo "explore_sim: $*" >&2; }

# --- processes: each in its own process group (job control), stopped on any exit --------------
set -m
declare -A PIDS=()
ORDER=()
start() {  # start NAME CMD...: runs CMD in the background, output to $OUT/NAME.log
  local name="$1"; shift
  "$@" >"$OUT/$name.log" 2>&1 &
  PIDS[$name]=$!
  ORDER+=("$name")
}
stop_one() {  # stop_one NAME: SIGTERM to the group, wait up to 5 s, then SIGKILL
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
  unset "PIDS[$name]"
}
stop_all() {  # in reverse start order: the logger (started first) records the others stopping
  local i
  set +m  # no job-control notices ("Terminated") for the processes stopped here
  for ((i = ${#ORDER[@]} - 1; i >= 0; i--)); do stop_one "${ORDER[$i]}"; done
}
on_signal() { say "interrupted"; stop_all; exit 130; }
trap stop_all EXIT
trap on_signal INT TERM HUP

# --- the world ---------------------------------------------------------------------------------
MAZE=(--sim.maze.seed "$SEED" --sim.maze.columns "$COLUMNS" --sim.maze.rows "$ROWS")
[ -n "$OPENINGS" ] && MAZE+=(--sim.maze.extra_openings "$OPENINGS")
"$BIN/sim_world_tool" --maze "${MAZE[@]}" --out "$OUT/world" >"$OUT/world_tool.log" 2>&1 || {
  say "sim_world_tool failed:"; cat "$OUT/world_tool.log" >&2; exit 2; }
say "maze seed $SEED, $COLUMNS x $ROWS tiles; LCM $URL; output in $OUT"

# --- the stack ---------------------------------------------------------------------------------
T0=$SECONDS
start logger lcm-logger --quiet --lcm-url="$URL" --invert-channels \
  --channel='(SLAM_PARTICLES|MBOT_IMU|MBOT_ENCODERS|MBOT_MOTOR_VEL|MBOT_MOTOR_PWM|MBOT_ANALOG_IN|MBOT_VEL)' "$OUT/run.lcm"
# shellcheck disable=SC2086  # the *_ARGS are word lists on purpose
start sim "$BIN/mbot_sim" --lcm-url "$URL" --pty-link "$OUT/mbot_lcm" --sim.world "$OUT/world.world" \
  --sim.seed "$SIM_SEED" --lidar.seed "$LIDAR_SEED" $SIM_ARGS
deadline=$((SECONDS + 20))
until [ -e "$OUT/mbot_lcm" ]; do  # the pty exists once mbot_sim has made its symlink
  if ! kill -0 "${PIDS[sim]}" 2>/dev/null || [ $SECONDS -ge $deadline ]; then
    say "mbot_sim did not create its pty:"; tail -5 "$OUT/sim.log" >&2; exit 2
  fi
  sleep 0.05
done
start bridge "$BIN/mbot_lcm_serial" --device "$OUT/mbot_lcm" --lcm-url "$URL"
# shellcheck disable=SC2086
start slam "$BIN/mbot_slam" --lcm-url "$URL" --config "$CONFIG" $SLAM_ARGS
# shellcheck disable=SC2086
start motion "$BIN/mbot_motion_controller" --lcm-url "$URL" --config "$CONFIG" $MOTION_ARGS
# exploration exits by itself once it has published COMPLETED (0) or FAILED (1).
# shellcheck disable=SC2086
start exploration "$BIN/exploration" --lcm-url "$URL" --config "$CONFIG" $EXPLORATION_ARGS
start deadline sleep "$TIMEOUT"

# --- wait: for exploration to finish, any other process to die, or the deadline ---------------
RESULT=""
while [ -z "$RESULT" ]; do
  finished=""
  wait -n -p finished "${PIDS[@]}"
  status=$?
  for name in "${!PIDS[@]}"; do
    if [ "${PIDS[$name]}" = "$finished" ]; then
      unset "PIDS[$name]"
      case "$name" in
        exploration) RESULT="exploration exited with $status"; EXPLORATION_STATUS=$status ;;
        deadline) RESULT="deadline of $TIMEOUT s passed"; EXPLORATION_STATUS=124 ;;
        *) RESULT="$name exited early with $status (see $OUT/$name.log)"; EXPLORATION_STATUS=125 ;;
      esac
    fi
  done
  [ -n "$finished" ] || { RESULT="wait failed"; EXPLORATION_STATUS=125; }
done
ELAPSED=$((SECONDS - T0))
say "$RESULT after $ELAPSED s; stopping the stack"
stop_all
trap - EXIT

# --- evaluation ---------------------------------------------------------------------------------
"$BIN/explore_eval" --log "$OUT/run.lcm" --truth "$OUT/world.map" --out "$OUT"
EVAL=$?
say "report: $OUT/report.json, picture: $OUT/map.png"
case "$EXPLORATION_STATUS" in
  124) exit 3 ;;
  0) [ $EVAL -eq 0 ] && exit 0 || exit 1 ;;
  *) [ $EVAL -eq 2 ] && exit 2 || exit 1 ;;
esac
