#!/usr/bin/env bash
# The main job: replay logs/drive_maze.log (a simulated drive through an obstacle maze, with exact
# ground truth) through full SLAM with 500 particles, print the accuracy report against TRUE_POSE
# and the ground-truth map, and write the pictures (the report's Figs. 4-6 and error over time).
# Output: out/run/ (or $BOTLAB_OUT). Needs a built build/ (./botlab run does that first).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${BOTLAB_OUT:-$ROOT/out/run}"
mkdir -p "$OUT"
exec "$ROOT/src/slam/tools/main_job.sh" "$OUT"
