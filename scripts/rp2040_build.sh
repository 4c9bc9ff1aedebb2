#!/usr/bin/env bash
# Cross-compiles the portable firmware (firmware/control, firmware/protocol, firmware/rp2040) for
# the RP2040's Cortex-M0+ with Debian's bare-metal toolchain: no exceptions, no RTTI, no heap.
# Links a test image for the RP2040 memory map, prints its code and RAM size, checks that nothing
# in it can allocate, and - when qemu-arm is installed - runs its code under qemu-arm's
# instruction trace and estimates the cycles of one control tick from the executed instructions.
#
# Needs: gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib (about 410 MB to
# download, 2.3 GB installed), liblcm-bin (lcm-gen); optional: qemu-user (cycle estimate).
# Usage: scripts/rp2040_build.sh [--out DIR] [--install]   (--install: apt-get the toolchain)
# Exit 77 when the toolchain is missing (ctest reports the test as skipped).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$ROOT/build-rp2040"
INSTALL=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT="$2"; shift 2 ;;
    --install) INSTALL=1; shift ;;
    *) echo "rp2040_build.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
TOOLCHAIN=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib)
if [ "$INSTALL" -eq 1 ] && ! command -v arm-none-eabi-g++ >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${TOOLCHAIN[@]}"
fi
if ! command -v arm-none-eabi-g++ >/dev/null 2>&1; then
  echo "rp2040_build.sh: arm-none-eabi-g++ not found; install ${TOOLCHAIN[*]} (or pass --install)" >&2
  exit 77
fi
command -v lcm-gen >/dev/null || { echo "rp2040_build.sh: lcm-gen not found (liblcm-bin)" >&2; exit 77; }

CXX=arm-none-eabi-g++
mkdir -p "$OUT/gen" "$OUT/include" "$OUT/obj"
# The message types the firmware uses (fixed-size fields only), generated like the host build does.
lcm-gen --cpp --cpp-hpath "$OUT/gen" "$ROOT"/lcmtypes/*.lcm >/dev/null
# Only LCM's header-only core types, not the host's whole /usr/include.
ln -sfn "$(dirname "$(echo '#include <lcm/lcm_coretypes.h>' | cpp -H -o /dev/null 2>&1 | awk '/lcm_coretypes.h/{print $2; exit}')")" "$OUT/include/lcm"

ARCH=(-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft)
# -Wno-format: int32_t is long here; calibration.cpp prints int32_t fields with %d (harmless: both
# are 32 bits on the RP2040; fix the format in the firmware to drop this).
CXXFLAGS=("${ARCH[@]}" -std=c++20 -O2 -g -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti
          -fno-threadsafe-statics -fno-unwind-tables -fno-asynchronous-unwind-tables
          -Wall -Wextra -Wno-psabi -Wno-format -I"$ROOT" -isystem "$OUT/gen" -isystem "$OUT/include")
SOURCES=(firmware/control/kinematics.cpp firmware/control/pid.cpp firmware/control/calibration.cpp
         firmware/control/line_fit.cpp firmware/control/wheel_controller.cpp firmware/control/odometry.cpp
         firmware/control/firmware.cpp firmware/protocol/frame.cpp firmware/protocol/messages.cpp
         firmware/protocol/firmware_link.cpp firmware/rp2040/board.cpp firmware/rp2040/test_image.cpp)
SUPPORT=firmware/rp2040/libc_support.cpp  # heap-free snprintf, trapping libstdc++ error paths

compile() {  # variant extra-flags...
  local variant="$1"; shift
  local objs=()
  for src in "${SOURCES[@]}"; do
    local obj="$OUT/obj/$variant/${src//\//_}.o"
    mkdir -p "$(dirname "$obj")"
    "$CXX" "${CXXFLAGS[@]}" "$@" -c "$ROOT/$src" -o "$obj"
    objs+=("$obj")
  done
  echo "${objs[@]}"
}

t0=$(date +%s)
# 1. The image for the RP2040's memory map: our start-up, newlib-nano, no system calls, no heap.
read -r -a OBJS <<<"$(compile image)"
"$CXX" "${CXXFLAGS[@]}" -c "$ROOT/firmware/rp2040/startup.cpp" -o "$OUT/obj/image/startup.o"
"$CXX" "${CXXFLAGS[@]}" -c "$ROOT/$SUPPORT" -o "$OUT/obj/image/support.o"
"$CXX" "${ARCH[@]}" -nostartfiles --specs=nano.specs -Wl,--gc-sections -Wl,-Map="$OUT/rp2040_test_image.map" \
  -T "$ROOT/firmware/rp2040/rp2040.ld" "$OUT/obj/image/startup.o" "$OUT/obj/image/support.o" "${OBJS[@]}" -Wl,--start-group -lstdc++ -lc -lm -lgcc -Wl,--end-group \
  -o "$OUT/rp2040_test_image.elf"
echo "== RP2040 test image (Cortex-M0+, -O2, newlib-nano): $OUT/rp2040_test_image.elf"
python3 - "$OUT/rp2040_test_image.elf" <<'PY'
import subprocess, sys
elf = sys.argv[1]
sec = {}
for line in subprocess.run(["arm-none-eabi-size", "-A", elf], capture_output=True, text=True).stdout.splitlines():
    f = line.split()
    if len(f) >= 2 and f[0].startswith(".") and f[1].isdigit():
        sec[f[0]] = int(f[1])
code = sec.get(".text", 0) + sec.get(".ARM.exidx", 0) + sec.get(".data", 0)
ram = sec.get(".data", 0) + sec.get(".bss", 0)
print(f"code (flash): {code} bytes of 2 MB   RAM: {ram} bytes of 264 KB (.data {sec.get('.data', 0)} + .bss {sec.get('.bss', 0)}) + {sec.get('.stack', 0)} stack")
syms = []
for line in subprocess.run(["arm-none-eabi-nm", "-C", "-S", "--size-sort", elf], capture_output=True, text=True).stdout.splitlines():
    f = line.split(maxsplit=3)
    if len(f) == 4 and f[2] in "tTbBdD":
        syms.append((int(f[1], 16), f[2], f[3]))
print("largest code:", ", ".join(f"{n} ({sz})" for sz, t, n in sorted([s for s in syms if s[1] in 'tT'], reverse=True)[:6]))
print("largest RAM: ", ", ".join(f"{n} ({sz})" for sz, t, n in sorted([s for s in syms if s[1] in 'bBdD'], reverse=True)[:4]))
PY

# 2. Nothing may allocate: no allocator and no exception machinery may be linked in.
forbidden='^(malloc|_malloc_r|calloc|realloc|_sbrk|_sbrk_r|__cxa_allocate_exception|__cxa_throw|__gxx_personality_v0)$'
if arm-none-eabi-nm "$OUT/rp2040_test_image.elf" | awk '{print $NF}' | grep -E "$forbidden"; then
  echo "FAIL: the image links an allocator or exception support (above)" >&2
  exit 1
fi
echo "no heap: no allocator (malloc, sbrk) or exception support linked; operator new is a counting trap"

# 3. Cycle estimate: the same objects under qemu-arm's per-instruction trace. (qemu 7.2's Cortex-M
# models abort in Linux user mode, so the ARMv6-M code runs on its "max" CPU, which executes it
# unchanged; the timing comes from the Cortex-M0+ cycle table in scripts/rp2040_cycles.py.)
if command -v qemu-arm >/dev/null 2>&1; then
  read -r -a QOBJS <<<"$(compile qemu -DBOTLAB_QEMU_USER)"
  "$CXX" "${CXXFLAGS[@]}" -c "$ROOT/firmware/rp2040/qemu_start.cpp" -o "$OUT/obj/qemu/start.o"
  "$CXX" "${CXXFLAGS[@]}" -c "$ROOT/$SUPPORT" -o "$OUT/obj/qemu/support.o"
  "$CXX" "${ARCH[@]}" -nostartfiles --specs=nano.specs -static -Wl,--gc-sections "$OUT/obj/qemu/start.o" \
    "$OUT/obj/qemu/support.o" "${QOBJS[@]}" -Wl,--start-group -lstdc++ -lc -lm -lgcc -Wl,--end-group -o "$OUT/rp2040_qemu.elf"
  echo "== the same code under qemu-arm (Linux user mode, ARMv6-M Thumb instructions):"
  qemu-arm -cpu max "$OUT/rp2040_qemu.elf"
  qemu-arm -cpu max -singlestep -d exec,nochain -D "$OUT/trace.log" "$OUT/rp2040_qemu.elf" >/dev/null
  arm-none-eabi-objdump -d --no-show-raw-insn "$OUT/rp2040_qemu.elf" > "$OUT/rp2040_qemu.dis"
  mark=$(arm-none-eabi-nm "$OUT/rp2040_qemu.elf" | awk '$3=="botlab_mark"{print $1}')
  ticks=$(grep -oE 'kMeasuredTicks = [0-9]+' "$ROOT/firmware/rp2040/test_image.cpp" | awk '{print $3}')
  python3 "$ROOT/scripts/rp2040_cycles.py" "$OUT/trace.log" "$OUT/rp2040_qemu.dis" "$mark" "$ticks"
  rm -f "$OUT/trace.log"
else
  echo "cycle estimate: skipped (qemu-arm not installed; apt-get install qemu-user)"
fi
echo "rp2040 build: $(( $(date +%s) - t0 )) s"
