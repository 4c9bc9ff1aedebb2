#!/usr/bin/env bash
# Every SLAM evaluation figure, from the shipped logs and the CARMEN data, into OUT_DIR
# (default out/slam_eval). Needs a built build/. Prints each figure; eval.json and the pictures
# of each run are in OUT_DIR/<run>/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
BIN="$ROOT/build/bin"
OUT="${1:-$ROOT/out/slam_eval}"
LOGS="$ROOT/logs"
CARMEN="$ROOT/data/carmen"
CARMEN_PROFILE="$ROOT/config/sensors/carmen.yaml"
mkdir -p "$OUT"
replay() { local name=$1 log=$2; shift 2; "$BIN/mbot_slam" --replay "$log" --quiet --output-dir "$OUT/$name" "$@"; }
evaluate() { local name=$1; shift; echo "== $name"; "$BIN/slam_eval" --estimate "$OUT/$name/trajectory.tum" --output-dir "$OUT/$name" "$@"; }

replay mapping_only "$LOGS/drive_maze.log" --mapping-only --pose-channel TRUE_POSE
evaluate mapping_only --map "$OUT/mapping_only/map.map" --truth-map "$LOGS/drive_maze.map"
replay localization "$LOGS/drive_maze.log" --localization-only --map "$LOGS/drive_maze.map" --initial-pose-from-truth
evaluate localization --log "$LOGS/drive_maze.log" --align none
replay full_slam "$LOGS/drive_maze.log" --num-particles 500 --initial-pose-from-truth --particles-every 20
evaluate full_slam --log "$LOGS/drive_maze.log" --align none --map "$OUT/full_slam/map.map" \
  --truth-map "$LOGS/drive_maze.map" --particles "$OUT/full_slam/particles.txt"
replay full_slam_full_rays "$LOGS/drive_maze_full_rays.log" --num-particles 500 --initial-pose-from-truth
evaluate full_slam_full_rays --log "$LOGS/drive_maze_full_rays.log" --align none --map "$OUT/full_slam_full_rays/map.map" \
  --truth-map "$LOGS/drive_maze_full_rays.map"
replay drive_square "$LOGS/drive_square.log" --num-particles 300 --initial-pose-from-truth --particles-every 10
evaluate drive_square --log "$LOGS/drive_square.log" --align none --map "$OUT/drive_square/map.map" \
  --particles "$OUT/drive_square/particles.txt"

echo "== relocalization: 20 seeded random starts on drive_maze"
good=0
for k in $(seq 1 20); do
  skip=$(( k * 73 % 300 )); skip="$((skip / 10)).$((skip % 10))"
  replay "reloc_$k" "$LOGS/drive_maze.log" --localization-only --map "$LOGS/drive_maze.map" --random-initial-pos \
    --skip-seconds "$skip" --filter.seed "$k"
  line=$(python3 - "$OUT/reloc_$k/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["relocalization"]
ok = r["converged"] and r["error_m"] <= 0.05 and r["error_deg"] <= 3 and r["seconds_of_log"] <= 10
print(int(ok), "converged" if r["converged"] else "not converged", "%.4f m %.2f deg after %.2f s of log" % (r.get("error_m", -1), r.get("error_deg", -1), r["seconds_of_log"]))
PY
)
  echo "seed $k (start +$skip s): ${line#* }"
  good=$((good + ${line%% *}))
done
echo "relocalization: $good/20 within 5 cm, 3 deg and 10 s of log time"

"$BIN/carmen2lcm" "$CARMEN/intel_gfs_rawodom_910.json.gz" "$OUT/intel.lcm" --truth "$CARMEN/intel_corrected_log_910.json.gz"
replay intel "$OUT/intel.lcm" --num-particles 500 --config "$CARMEN_PROFILE"
evaluate intel --log "$OUT/intel.lcm" --relations "$CARMEN/intel.relations" --map "$OUT/intel/map.map"
"$BIN/carmen2lcm" "$CARMEN/mit-csail.clf.gz" "$OUT/csail.lcm" --truth "$CARMEN/csail.corrected.log.gz"
replay csail "$OUT/csail.lcm" --num-particles 500 --config "$CARMEN_PROFILE"
evaluate csail --log "$OUT/csail.lcm" --map "$OUT/csail/map.map"
