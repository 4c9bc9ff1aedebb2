#!/usr/bin/env python3
"""Cycles of the RP2040 test image's measured control ticks, from qemu-arm's per-instruction
trace (-singlestep -d exec,nochain: one "Trace" line per executed instruction) and the image's
disassembly, with the Cortex-M0+ timings (ARM Cortex-M0+ Technical Reference Manual, 3.3):
1 cycle for most instructions; loads and stores 2; LDM/STM/PUSH 1+N; POP 1+N, 3+N with PC;
taken branches 2 (not taken 1); BL 3; BX/BLX 2; the RP2040's single-cycle multiplier. Flash
wait states (execute-in-place cache misses) are not counted: the figure assumes code in cache
or SRAM.
usage: rp2040_cycles.py TRACE DISASSEMBLY MARK_ADDRESS_HEX TICKS"""
import re
import sys
from collections import Counter


def regs(operands):
    m = re.search(r"\{([^}]*)\}", operands)
    if not m:
        return 1
    n = 0
    for part in m.group(1).split(","):
        part = part.strip()
        if "-" in part:
            a, b = part.split("-")
            n += int(b.strip()[1:]) - int(a.strip()[1:]) + 1
        elif part:
            n += 1
    return n


def cycles(mnemonic, operands, taken):
    m = mnemonic.split(".")[0]
    if m in ("ldr", "ldrb", "ldrh", "ldrsb", "ldrsh", "str", "strb", "strh"):
        return 2
    if m in ("ldmia", "ldm", "stmia", "stm", "push"):
        return 1 + regs(operands)
    if m == "pop":
        return (3 if "pc" in operands else 1) + regs(operands)
    if m == "bl":
        return 3
    if m in ("bx", "blx"):
        return 2
    if m == "b" or (m.startswith("b") and len(m) == 3 and m not in ("bic", "bkpt")):
        return 2 if taken else 1
    if m in ("dmb", "dsb", "isb", "msr", "mrs"):
        return 3
    if m in ("mov", "add") and operands.startswith("pc"):
        return 2  # writes the PC: a branch
    return 1


def main():
    trace, dis, mark, ticks = sys.argv[1], sys.argv[2], int(sys.argv[3], 16), int(sys.argv[4])
    insns, func_of, current = {}, {}, "?"
    for line in open(dis):
        h = re.match(r"^([0-9a-f]+) <(.+)>:", line)
        if h:
            current = h.group(2)
            continue
        m = re.match(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if m:
            addr = int(m.group(1), 16)
            insns[addr] = (m.group(2), m.group(3).split(";")[0].strip())
            func_of[addr] = current
    pcs = []
    recording = False
    marks = 0
    pat = re.compile(r"^Trace \S+: \S+ \[[0-9a-f]+/([0-9a-f]+)/")
    with open(trace) as f:
        for line in f:
            m = pat.match(line)
            if not m:
                continue
            pc = int(m.group(1), 16)
            if pc == mark:
                marks += 1
                recording = marks == 1
                if marks == 2:
                    break
                continue
            if recording:
                pcs.append(pc)
    if marks < 2 or not pcs:
        sys.exit("rp2040_cycles.py: markers not found in the trace")
    total, unknown = 0, 0
    per_func = Counter()
    for i, pc in enumerate(pcs):
        if pc not in insns:
            unknown += 1
            total += 1
            continue
        mnemonic, operands = insns[pc]
        nxt = pcs[i + 1] if i + 1 < len(pcs) else None
        size = 4 if mnemonic in ("bl",) or mnemonic.endswith(".w") else 2
        taken = nxt is not None and nxt != pc + size
        c = cycles(mnemonic, operands, taken)
        total += c
        per_func[func_of.get(pc, "?")] += c
    n = len(pcs)
    per_tick_insn, per_tick = n / ticks, total / ticks
    print(f"per control tick: {per_tick_insn:.0f} instructions, about {per_tick:.0f} Cortex-M0+ cycles "
          f"= {per_tick / 125:.0f} us at 125 MHz ({100 * per_tick / 125e6 * 220:.1f} % of the CPU at 220 Hz)"
          + (f"; {unknown} instructions outside the disassembly" if unknown else ""))
    top = ", ".join(f"{name.split('(')[0]} {100 * c / total:.0f}%" for name, c in per_func.most_common(6))
    print(f"where the cycles go: {top}")


if __name__ == "__main__":
    main()
