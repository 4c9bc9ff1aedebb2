#!/usr/bin/env bash
# Static checks of botlab's shell scripts: shellcheck on scripts/, .ci/ and the other tracked
# scripts (./botlab, logs/, src/*/tools/). Exits non-zero on any finding.
# Usage: scripts/lint.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
if ! command -v shellcheck >/dev/null 2>&1; then
  echo "lint.sh: shellcheck is not installed (scripts/setup.sh installs it)" >&2
  exit 2
fi
scripts=(scripts/*.sh .ci/run botlab logs/*.sh src/*/tools/*.sh)
shellcheck --shell=bash --external-sources "${scripts[@]}"
echo "lint.sh: shellcheck clean on ${#scripts[@]} scripts"
