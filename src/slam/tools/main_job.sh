#!/usr/bin/env bash
# The SLAM main job: full SLAM on logs/drive_maze.log (500 particles), then the accuracy report
# against TRUE_POSE and the ground-truth map, with the pictures (Figs. 4-6, error over time).
# Usage: src/slam/tools/main_job.sh [OUT_DIR]   (needs a built build/)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
BIN="$ROOT/build/bin"
OUT="${1:-$ROOT/out/run/slam}"
mkdir -p "$OUT"
"$BIN/mbot_slam" --replay "$ROOT/logs/drive_maze.log" --num-particles 500 --initial-pose-from-truth \
  --particles-every 20 --output-dir "$OUT"
"$BIN/slam_eval" --log "$ROOT/logs/drive_maze.log" --estimate "$OUT/trajectory.tum" --align none \
  --map "$OUT/map.map" --truth-map "$ROOT/logs/drive_maze.map" --particles "$OUT/particles.txt" --output-dir "$OUT"
echo "pictures and eval.json in $OUT"
