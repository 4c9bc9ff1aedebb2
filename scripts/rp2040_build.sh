#!/usr/bin/env bash
# Cross-compiles the portable firmware (firmware/control, firmware/protocol) and the board layer
# (firmware/rp2040) for the RP2040's Cortex-M0+ with Debian's bare-metal toolchain: -Os, no
# exceptions, no RTTI, no heap. Then:
#   1. links an image for the RP2040 memory map (firmware/rp2040/rp2040.ld) and prints
#      arm-none-eabi-size's text/data/bss;
#   2. proves there is no heap and no exception/RTTI machinery: the image is linked without any
#      sbrk (so anything that pulls in malloc fails to link) and its symbol table must not contain
#      an allocator, operator new/delete, the exception runtime or typeinfo; a negative control
#      (the same link plus one `new`) must be caught, so the check cannot pass vacuously;
#   3. when qemu-arm is installed (Debian package qemu-user): runs the same firmware objects under
#      qemu-arm's per-instruction trace and estimates Cortex-M0+ cycles per control tick
#      (scripts/rp2040_cycles.py).
# Prints "rp2040_build: OK" at the end only when every step passed; exits non-zero otherwise.
#
# Needs: gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib, liblcm-bin
# (lcm-gen), python3; optional: qemu-user (cycle estimate). scripts/setup.sh installs them all.
# Usage: scripts/rp2040_build.sh [--install] [--require-cycles] [OUTDIR]   (default build-rp2040)
#   --install          apt-get the toolchain first
#   --require-cycles   fail (instead of skipping the estimate) when qemu-arm is missing
# Exit 77 when the toolchain is missing (ctest then reports the test as skipped).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$ROOT/build-rp2040"
INSTALL=0
REQUIRE_CYCLES=0
while [ $# -gt 0 ]; do
  case "$1" in
    --install) INSTALL=1; shift ;;
    --require-cycles) REQUIRE_CYCLES=1; shift ;;
    -*) echo "rp2040_build.sh: unknown option $1" >&2; exit 2 ;;
    *) OUT="$1"; shift ;;
  esac
done
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"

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
command -v lcm-gen >/dev/null 2>&1 || { echo "rp2040_build.sh: lcm-gen not found (liblcm-bin)" >&2; exit 77; }

# The machine may be shared with a long build: compile at the lowest priority, one file at a time.
CXX=(nice -n 19 arm-none-eabi-g++)
mkdir -p "$OUT/gen" "$OUT/include" "$OUT/obj"
# The message types the firmware uses (fixed-size fields only), generated like the host build does.
lcm-gen --cpp --cpp-hpath "$OUT/gen" "$ROOT"/lcmtypes/*.lcm >/dev/null
# Only LCM's header-only core types (lcm_coretypes.h), not the host's whole /usr/include.
coretypes="$(echo '#include <lcm/lcm_coretypes.h>' | cpp -H -o /dev/null 2>&1 | awk '/lcm_coretypes.h/ && !found {print $2; found = 1}')"
[ -f "$coretypes" ] || { echo "rp2040_build.sh: lcm/lcm_coretypes.h not found (liblcm-dev)" >&2; exit 1; }
rm -rf "$OUT/include/lcm"
mkdir -p "$OUT/include/lcm"
cp "$coretypes" "$OUT/include/lcm/"

ARCH=(-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft)
CXXFLAGS=("${ARCH[@]}" -std=c++20 -Os -g -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti
          -fno-threadsafe-statics -fno-unwind-tables -fno-asynchronous-unwind-tables
          -Wall -Wextra -Werror -Wno-psabi -I"$ROOT" -isystem "$OUT/gen" -isystem "$OUT/include")
# The portable firmware (control + protocol codec + firmware link) and the board layer.
SOURCES=(firmware/control/kinematics.cpp firmware/control/pid.cpp firmware/control/calibration.cpp
         firmware/control/line_fit.cpp firmware/control/wheel_controller.cpp firmware/control/odometry.cpp
         firmware/control/firmware.cpp firmware/protocol/frame.cpp firmware/protocol/messages.cpp
         firmware/protocol/firmware_link.cpp firmware/rp2040/board.cpp
         firmware/rp2040/libc_support.cpp)  # heap-free snprintf, trapping libstdc++ error paths
LIBS=("-Wl,--start-group" -lstdc++ -lc -lm -lgcc "-Wl,--end-group")

t0=$(date +%s)
OBJS=()
for src in "${SOURCES[@]}"; do
  obj="$OUT/obj/${src//\//_}.o"
  "${CXX[@]}" "${CXXFLAGS[@]}" -c "$ROOT/$src" -o "$obj"
  OBJS+=("$obj")
done
"${CXX[@]}" "${CXXFLAGS[@]}" -c "$ROOT/firmware/rp2040/startup.cpp" -o "$OUT/obj/startup.o"
"${CXX[@]}" "${CXXFLAGS[@]}" -c "$ROOT/firmware/rp2040/test_image.cpp" -o "$OUT/obj/test_image.o"

# 1. The image for the RP2040's memory map: our start-up, newlib-nano, no system calls (no
# nosys.specs: there is no _sbrk, so a heap cannot be linked), garbage-collected sections.
link_image() {  # output extra-objects...
  local elf="$1"; shift
  "${CXX[@]}" "${ARCH[@]}" -nostartfiles --specs=nano.specs -Wl,--gc-sections -Wl,-Map="${elf%.elf}.map" \
    -T "$ROOT/firmware/rp2040/rp2040.ld" "$OUT/obj/startup.o" "$OUT/obj/test_image.o" "${OBJS[@]}" "$@" \
    "${LIBS[@]}" -o "$elf"
}
ELF="$OUT/rp2040_firmware.elf"
link_image "$ELF"
echo "== RP2040 image (Cortex-M0+, -Os, -fno-exceptions -fno-rtti, newlib-nano): $ELF"
arm-none-eabi-size "$ELF"
read -r text data bss _ < <(arm-none-eabi-size "$ELF" | awk 'NR==2')
echo "rp2040 size: text=$text data=$data bss=$bss bytes (flash $((text + data)) of 2097152, static RAM $((data + bss)) of 270336)"
section() { arm-none-eabi-size -A "$ELF" | awk -v s="$1" '$1 == s {print $2; found = 1} END {if (!found) print 0}'; }
echo "  sections: .text $(section .text) + .ARM.exidx $(section .ARM.exidx) (flash), .data $(section .data)," \
     ".bss $(section .bss) + .stack $(section .stack) (the fixed main stack, counted in bss)"
arm-none-eabi-nm -C -S -t d --size-sort "$ELF" | awk '$3 ~ /^[tT]$/' | tail -n 6 | sort -k2,2nr |
  awk '{sub(/\(.*/, "", $4); s = s sprintf("%s%s %d", NR > 1 ? ", " : "", $4, $2)} END {print "largest functions (bytes): " s}'

# 2. No heap, no exceptions, no RTTI in the linked image.
forbidden='^(malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|_sbrk|_sbrk_r|sbrk|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_allocate_exception|__cxa_throw|__cxa_begin_catch|__cxa_rethrow|__gxx_personality_v0|_Unwind_Resume|_Unwind_RaiseException|__dynamic_cast|_ZTI.*|_ZTS.*)$'
check_symbols() {  # elf -> prints the forbidden symbols it defines or references, if any
  arm-none-eabi-nm "$1" | awk '{print $NF}' | grep -E "$forbidden" || true
}
bad="$(check_symbols "$ELF")"
if [ -n "$bad" ]; then
  echo "FAIL: the image links an allocator, exception or RTTI support: ${bad//$'\n'/ }" >&2
  exit 1
fi
# Negative control: one object that calls operator new must fail to link (no _sbrk) or be caught.
printf 'int* botlab_leak() { return new int(1); }\n' > "$OUT/obj/heap_probe.cpp"
"${CXX[@]}" "${CXXFLAGS[@]}" -c "$OUT/obj/heap_probe.cpp" -o "$OUT/obj/heap_probe.o"
if link_image "$OUT/heap_probe.elf" -Wl,--undefined=_Z11botlab_leakv "$OUT/obj/heap_probe.o" >"$OUT/heap_probe.log" 2>&1; then
  [ -n "$(check_symbols "$OUT/heap_probe.elf")" ] || {
    echo "FAIL: the heap check missed a deliberate operator new (negative control)" >&2; exit 1; }
  probe="linked but caught by the symbol check"
else
  grep -q "sbrk" "$OUT/heap_probe.log" || {
    echo "FAIL: the negative control failed to link for another reason:" >&2; cat "$OUT/heap_probe.log" >&2; exit 1; }
  probe="fails to link: undefined _sbrk"
fi
echo "no heap: none of malloc/free/sbrk, operator new/delete, __cxa_throw, unwinder or typeinfo in the image" \
     "(negative control with one 'new int': $probe)"

# 3. Cycle estimate under qemu-arm.
if command -v qemu-arm >/dev/null 2>&1; then
  "${CXX[@]}" "${CXXFLAGS[@]}" -DBOTLAB_QEMU_USER -c "$ROOT/firmware/rp2040/test_image.cpp" -o "$OUT/obj/test_image_qemu.o"
  "${CXX[@]}" "${CXXFLAGS[@]}" -c "$ROOT/firmware/rp2040/qemu_start.cpp" -o "$OUT/obj/qemu_start.o"
  QELF="$OUT/rp2040_qemu.elf"
  "${CXX[@]}" "${ARCH[@]}" -nostartfiles --specs=nano.specs -static -Wl,--gc-sections "$OUT/obj/qemu_start.o" \
    "$OUT/obj/test_image_qemu.o" "${OBJS[@]}" "${LIBS[@]}" -o "$QELF"
  echo "== the same firmware objects under qemu-arm (Linux user mode, ARMv6-M Thumb code):"
  qemu-arm -cpu max "$QELF"  # the test image's own checks; non-zero exit = a check failed
  arm-none-eabi-objdump -d --no-show-raw-insn "$QELF" > "$OUT/rp2040_qemu.dis"
  ticks=$(grep -oE 'kMeasuredTicks = [0-9]+' "$ROOT/firmware/rp2040/test_image.cpp" | awk '{print $3}')
  python3 "$ROOT/scripts/rp2040_cycles.py" --elf "$QELF" --disassembly "$OUT/rp2040_qemu.dis" --ticks "$ticks"
elif [ "$REQUIRE_CYCLES" -eq 1 ]; then
  echo "FAIL: qemu-arm not found (apt-get install qemu-user) and --require-cycles was given" >&2
  exit 1
else
  echo "cycle estimate: skipped (qemu-arm not installed; apt-get install qemu-user)"
fi
echo "rp2040 build: $(( $(date +%s) - t0 )) s"
echo "rp2040_build: OK"
