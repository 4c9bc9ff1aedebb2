#!/usr/bin/env bash
# Installs botlab's Debian packages (only those missing), then configures and builds botlab
# (Release, out of tree in build/). Works as root on a fresh Debian 12 machine and with sudo on a
# robot. Usage: scripts/setup.sh [--build-dir DIR] [--sanitize] [--no-build] [--target T]
# (--target: build only T, e.g. botlab_unit_tests: what `ctest -L unit` runs)
# Environment: BOTLAB_WERROR=ON configures the build with -Werror (CI does; OFF turns it off again).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="$ROOT/build"
SANITIZE=OFF
DO_BUILD=1
TARGET=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) BUILD_DIR="$2"; shift 2 ;;
    --sanitize) SANITIZE=ON; shift ;;
    --no-build) DO_BUILD=0; shift ;;
    --target) TARGET=(--target "$2"); shift 2 ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

PACKAGES=(
  build-essential cmake ninja-build pkg-config python3
  liblcm-dev liblcm-bin
  libeigen3-dev libopencv-dev liburdfdom-dev libceres-dev
  libgtest-dev libbenchmark-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  shellcheck
  systemd  # systemd-analyze: the install test verifies the units
  libwebsocketpp-dev libasio-dev zlib1g-dev chromium python3-websockets
  libapriltag-dev  # mbot_vision and the simulated camera: tagCustom48h12
  # Not installed, optional: python3-torch python3-numpy python3-opencv, only for retraining the
  # detector with tools/train_detector.py (src/vision/README.md); the build and tests never need them.
  # The RP2040 cross build (scripts/rp2040_build.sh); qemu-user's qemu-arm counts its cycles.
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-user
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "botlab setup: installing ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "botlab setup: all ${#PACKAGES[@]} packages present"
fi

[ "$DO_BUILD" -eq 1 ] || exit 0

GENERATOR=()
if command -v ninja >/dev/null 2>&1; then GENERATOR=(-G Ninja); fi
OPTIONS=(-DBOTLAB_SANITIZE="$SANITIZE")
if [ -n "${BOTLAB_WERROR:-}" ]; then OPTIONS+=(-DBOTLAB_WERROR="$BOTLAB_WERROR"); fi
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release "${OPTIONS[@]}"
else
  cmake -S "$ROOT" -B "$BUILD_DIR" "${OPTIONS[@]}" >/dev/null
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)" "${TARGET[@]}"
