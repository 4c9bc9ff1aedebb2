#!/usr/bin/env bash
# The main job. Until SLAM lands (issue 5) this runs the simulator-free part that exists: the
# self-check of the foundation (robot model, course maps, LCM bus), writing its pictures to out/run/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${BOTLAB_OUT:-$ROOT/out/run}"
mkdir -p "$OUT"
exec "$ROOT/build/bin/botlab_selfcheck" --maps "$ROOT/../shared/data/botlab_maps" --output-dir "$OUT" "$@"
