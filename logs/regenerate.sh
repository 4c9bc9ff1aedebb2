#!/usr/bin/env bash
# Regenerates every simulated log in this directory from its fixed seeds (sim/scenarios.cpp):
# <name>.log plus its ground-truth <name>.map and <name>.png. Same build, same bytes.
# Usage: logs/regenerate.sh [--build-dir DIR] [scenario ...]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="$ROOT/build"
if [ "${1:-}" = "--build-dir" ]; then BUILD_DIR="$2"; shift 2; fi
cmake --build "$BUILD_DIR" --target make_logs >/dev/null
ARGS=()
for name in "$@"; do ARGS+=(--only "$name"); done
exec "$BUILD_DIR/bin/make_logs" --out "$ROOT/logs" "${ARGS[@]}"
