#!/usr/bin/env bash
# SLAM on the CARMEN logs with drifting odometry: each corrected log is turned into LCM logs whose
# odometry drifts (carmen_drift: 5 % translation noise, 2 % scale bias, 2.5 deg/m heading noise,
# 0.25 deg/m bias; noise seeds NOISE_SEEDS), replayed with full SLAM for each filter seed
# (FILTER_SEEDS), and scored by slam_eval against the corrected poses after a rigid least-squares
# fit. Also the Intel 910-scan subset with its own raw odometry (Kuemmerle relation error) and
# mit-csail raw against its corrected log. Prints one line per run and, per log, the worst run.
# Usage: CARMEN_DIR=/path/to/carmen src/slam/tools/carmen_eval.sh [OUT_DIR] [-- extra mbot_slam args]
#   env: CONFIG (default config/sensors/carmen.yaml), PARTICLES (500), NOISE_SEEDS ("1 2 3"),
#        FILTER_SEEDS ("1 2 3"), LOGS ("intel csail intel910 mitcsail"), BIN (build/bin),
#        TRAJECTORY (trajectory.tum, the online poses; graph_trajectory.tum: the pose graph's final nodes)
# Exit 77 (skipped) when CARMEN_DIR is not set or the data is missing.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
BIN="${BIN:-$ROOT/${BUILD:-build}/bin}"
OUT="$ROOT/out/carmen_eval"
if [ $# -gt 0 ] && [ "$1" != "--" ]; then OUT="$1"; shift; fi
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
EXTRA=("$@")
CONFIG="${CONFIG:-$ROOT/config/sensors/carmen.yaml}"
PARTICLES="${PARTICLES:-500}"
NOISE_SEEDS="${NOISE_SEEDS:-1 2 3}"
FILTER_SEEDS="${FILTER_SEEDS:-1 2 3}"
LOGS="${LOGS:-intel csail intel910 mitcsail}"
TRAJECTORY="${TRAJECTORY:-trajectory.tum}"
C="${CARMEN_DIR:-}"
if [ -z "$C" ] || [ ! -f "$C/csail.corrected.log" ]; then
  echo "carmen_eval: set CARMEN_DIR to the directory with the CARMEN logs (csail.corrected.log, ...)" >&2
  exit 77
fi
mkdir -p "$OUT"
SUMMARY="$OUT/summary.tsv"
echo -e "log\tnoise_seed\tfilter_seed\trms_m\trot_rms_deg\trelation_m\todometry_rms_m" > "$SUMMARY"

run() {  # name lcm noise_seed relations?
  local name=$1 lcm=$2 ns=$3 rel=${4:-}
  for fs in $FILTER_SEEDS; do
    local d="$OUT/$name/n${ns}_f${fs}"
    nice -n 5 "$BIN/mbot_slam" --replay "$lcm" --quiet --output-dir "$d" --num-particles "$PARTICLES" \
      --config "$CONFIG" --filter.seed "$fs" "${EXTRA[@]}"
    local ev=(--estimate "$d/$TRAJECTORY" --log "$lcm" --align ls --output-dir "$d")
    [ -n "$rel" ] && ev+=(--relations "$rel")
    "$BIN/slam_eval" "${ev[@]}" > "$d/eval.txt"
    python3 - "$d/eval.json" "$name" "$ns" "$fs" >> "$SUMMARY" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
rel = j.get("relation_error", {}).get("translation_m", {}).get("mean", float("nan"))
print("%s\t%s\t%s\t%.4f\t%.3f\t%.4f\t%.3f" % (sys.argv[2], sys.argv[3], sys.argv[4], j["pose_error"]["translation_m"]["rms"],
      j["pose_error"]["rotation_deg"]["rms"], rel, j.get("odometry_pose_error", {}).get("translation_m", {}).get("rms", float("nan"))))
PY
    tail -1 "$SUMMARY"
  done
}

for log in $LOGS; do
  case $log in
    intel|csail)
      src="$C/intel-corrected.log.gz"; [ "$log" = csail ] && src="$C/csail.corrected.log"
      for ns in $NOISE_SEEDS; do
        lcm="$OUT/data/${log}_n${ns}.lcm"; mkdir -p "$OUT/data"
        times=(); [ "$log" = csail ] && times=(--times-from "$C/mit-csail.clf")
        [ -f "$lcm" ] || "$BIN/carmen_drift" "$src" "$lcm" --seed "$ns" "${times[@]}" > /dev/null
        run "$log" "$lcm" "$ns"
      done ;;
    intel910)
      lcm="$OUT/data/intel910_raw.lcm"; mkdir -p "$OUT/data"
      [ -f "$lcm" ] || "$BIN/carmen2lcm" "$C/intel_gfs_rawodom_910.json" "$lcm" --truth "$C/intel_corrected_log_910.json" > /dev/null
      run intel910 "$lcm" raw "$C/intel.relations" ;;
    mitcsail)
      lcm="$OUT/data/mitcsail_raw.lcm"; mkdir -p "$OUT/data"
      [ -f "$lcm" ] || "$BIN/carmen2lcm" "$C/mit-csail.clf" "$lcm" --truth "$C/csail.corrected.log" > /dev/null
      run mitcsail "$lcm" raw ;;
    *) echo "carmen_eval: unknown log $log" >&2; exit 2 ;;
  esac
done

echo "== worst run per log (translation RMS after least-squares alignment; relation error mean)"
python3 - "$SUMMARY" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
for log in dict.fromkeys(r["log"] for r in rows):
    rs = [r for r in rows if r["log"] == log]
    worst = max(rs, key=lambda r: float(r["rms_m"]))
    rel = max(float(r["relation_m"]) for r in rs)
    print("%-9s runs %2d  worst RMS %.4f m (noise %s, filter %s)  median RMS %.4f m  worst relation %.4f m" % (
        log, len(rs), float(worst["rms_m"]), worst["noise_seed"], worst["filter_seed"],
        sorted(float(r["rms_m"]) for r in rs)[len(rs) // 2], rel))
PY
