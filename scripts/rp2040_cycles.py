#!/usr/bin/env python3
"""Cycles per control tick of the RP2040 firmware, from the executed instructions.

Runs the qemu build of the test image (firmware/rp2040/test_image.cpp + qemu_start.cpp, the same
firmware objects as the RP2040 image) under qemu-arm with a per-instruction trace
(-singlestep -d exec,nochain: one "Trace" line per executed instruction), streamed through a FIFO
so that no trace file is written. Between the two botlab_mark() calls it follows every call of
rp2040::ControlLoop::tick (from its entry to the return address of the call) and inside it the
calls into the simulated board (SimBoard::*, which stand in for the PWM/PIO/I2C/USB drivers and
are reported apart). Each executed instruction is weighted with the Cortex-M0+ timings (ARM
Cortex-M0+ Technical Reference Manual, table 3-1): 1 cycle for data processing; MULS 1 (the
RP2040 has the single-cycle multiplier); loads and stores 2; LDM/STM/PUSH/POP 1+N, POP with PC
3+N; taken branches 2, not taken 1; BL 3; BX/BLX 2; writes to the PC 2; DMB/DSB/ISB/MSR/MRS 3.
The instruction count is exact for this run; the cycle figure assumes zero-wait-state memory
(code in SRAM or hitting the XIP cache) and libgcc's soft-float routines.

usage: rp2040_cycles.py --elf QEMU_ELF --disassembly DIS --ticks N [--period-hz 220] [--mhz 125]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import threading
from collections import Counter


def reg_count(operands):
    m = re.search(r"\{([^}]*)\}", operands)
    if not m:
        return 1
    n = 0
    for part in m.group(1).split(","):
        part = part.strip()
        if "-" in part:
            a, b = (x.strip() for x in part.split("-"))
            n += int(b[1:]) - int(a[1:]) + 1
        elif part:
            n += 1
    return n


BRANCH_COND = {"b" + c for c in ("eq", "ne", "cs", "cc", "hs", "lo", "mi", "pl", "vs", "vc", "hi", "ls",
                                   "ge", "lt", "gt", "le", "al")}


def cycles(mnemonic, operands, taken):
    m = mnemonic.split(".")[0]
    if m in ("ldr", "ldrb", "ldrh", "ldrsb", "ldrsh", "str", "strb", "strh"):
        return 2
    if m in ("ldm", "ldmia", "stm", "stmia", "push"):
        return 1 + reg_count(operands)
    if m == "pop":
        return 3 + reg_count(operands) - 1 if "pc" in operands else 1 + reg_count(operands)
    if m == "bl":
        return 3
    if m in ("bx", "blx"):
        return 2
    if m == "b":
        return 2
    if m in BRANCH_COND:
        return 2 if taken else 1
    if m in ("dmb", "dsb", "isb", "msr", "mrs"):
        return 3
    if m in ("mov", "add") and operands.split(",")[0].strip() == "pc":
        return 2
    return 1


def writes_pc(mnemonic, operands):
    m = mnemonic.split(".")[0]
    if m in ("b", "bl", "bx", "blx", "svc", "udf", "bkpt") or m in BRANCH_COND:
        return True
    if m == "pop":
        return "pc" in operands
    return operands.split(",")[0].strip() == "pc"


def load_disassembly(path):
    insns, func_of, entry_of = {}, {}, {}
    current = "?"
    order = []
    for line in open(path):
        h = re.match(r"^([0-9a-f]+) <(.+)>:", line)
        if h:
            current = h.group(2)
            entry_of.setdefault(current, int(h.group(1), 16))
            continue
        m = re.match(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if m:
            addr = int(m.group(1), 16)
            insns[addr] = [m.group(2), m.group(3).split(";")[0].split("@")[0].strip(), 2]
            func_of[addr] = current
            order.append(addr)
    for a, b in zip(order, order[1:]):
        if b - a == 4:
            insns[a][2] = 4  # BL, MSR, MRS, DMB, DSB, ISB
    return insns, func_of, entry_of


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--elf", required=True)
    ap.add_argument("--disassembly", required=True)
    ap.add_argument("--ticks", type=int, required=True)
    ap.add_argument("--period-hz", type=float, default=220.0)
    ap.add_argument("--mhz", type=float, default=125.0)
    args = ap.parse_args()

    insns, func_of, entry_of = load_disassembly(args.disassembly)
    def entry(pred, what):
        found = [a for name, a in entry_of.items() if pred(name)]
        if len(found) != 1:
            sys.exit(f"rp2040_cycles.py: expected one {what} in the disassembly, found {len(found)}")
        return found[0]
    mark = entry(lambda n: n == "botlab_mark", "botlab_mark")
    tick_entry = entry(lambda n: n.startswith("_ZN6botlab8firmware6rp204011ControlLoop4tick"), "ControlLoop::tick")
    board_entries = {a for name, a in entry_of.items() if "8SimBoard" in name}

    tmp = tempfile.mkdtemp(prefix="rp2040_trace_")
    fifo = os.path.join(tmp, "trace")
    os.mkfifo(fifo)
    qemu = subprocess.Popen(["qemu-arm", "-cpu", "max", "-singlestep", "-d", "exec,nochain", "-D", fifo, args.elf],
                            stdout=subprocess.DEVNULL)

    def unblock_reader():  # if qemu dies before it opens the FIFO, the open() below must not hang
        qemu.wait()
        try:
            os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        except OSError:
            pass  # no reader any more
    threading.Thread(target=unblock_reader, daemon=True).start()
    marks = 0
    executed = 0
    tick_ret = board_ret = None
    prev_pc = None
    ticks = []          # per measured tick: [instructions, cycles, board instructions, board cycles]
    per_func = Counter()
    gaps = [0]
    pending = None      # the previous instruction inside a tick, weighed once its successor is known
    def weigh(pc, nxt, in_board):
        ins = insns.get(pc)
        if ins is None:
            c = 1
            name = "?"
        else:
            taken = nxt != pc + ins[2]
            c = cycles(ins[0], ins[1], taken)
            name = func_of[pc]
            if taken and not writes_pc(ins[0], ins[1]):
                gaps[0] += 1  # the trace skipped instructions: the counts would be wrong
        t = ticks[-1]
        t[0] += 1
        t[1] += c
        if in_board:
            t[2] += 1
            t[3] += c
        else:
            per_func[name] += c
    with open(fifo) as f:
        for line in f:
            if not line.startswith("Trace "):
                continue
            executed += 1
            pc = int(line.split("[", 1)[1].split("/", 2)[1], 16)
            if pending is not None:
                weigh(pending[0], pc, pending[1])
                pending = None
            if pc == mark:
                marks += 1
                if marks == 2:
                    break
            elif marks == 1:
                if tick_ret is None:
                    if pc == tick_entry:
                        size = insns[prev_pc][2] if prev_pc in insns else 2
                        tick_ret = prev_pc + size
                        ticks.append([0, 0, 0, 0])
                elif pc == tick_ret:
                    tick_ret = None
                else:
                    if board_ret is None and pc in board_entries:
                        board_ret = prev_pc + (insns[prev_pc][2] if prev_pc in insns else 2)
                    elif board_ret is not None and pc == board_ret:
                        board_ret = None
                if tick_ret is not None:
                    pending = (pc, board_ret is not None)
            prev_pc = pc
        for _ in f:  # drain, so that qemu can finish
            pass
    rc = qemu.wait()
    os.unlink(fifo)
    os.rmdir(tmp)
    if rc != 0:
        sys.exit(f"rp2040_cycles.py: the test image failed under qemu-arm (exit {rc})")
    if marks < 2 or len(ticks) != args.ticks:
        sys.exit(f"rp2040_cycles.py: found {marks} markers and {len(ticks)} ticks, expected 2 and {args.ticks}")

    if gaps[0]:
        sys.exit(f"rp2040_cycles.py: {gaps[0]} traced instructions were not followed by their successor: "
                 "the trace is not one line per instruction")

    n = len(ticks)
    insn = sum(t[0] for t in ticks) / n
    cyc = sum(t[1] for t in ticks) / n
    b_insn = sum(t[2] for t in ticks) / n
    b_cyc = sum(t[3] for t in ticks) / n
    fw_cycles = [t[1] - t[3] for t in ticks]
    fw = sum(fw_cycles) / n
    period_cycles = args.mhz * 1e6 / args.period_hz
    print(f"traced {executed} instructions in all (every one followed by its successor or a branch); "
          f"{n} control ticks measured (ControlLoop::tick)")
    print(f"cycles per control tick: {cyc:.0f} ({insn:.0f} instructions), of which the simulated board "
          f"(stand-in for the drivers) {b_cyc:.0f} ({b_insn:.0f} instructions)")
    print(f"firmware cycles per control tick: mean {fw:.0f}, min {min(fw_cycles)}, max {max(fw_cycles)} "
          f"= {fw / args.mhz:.1f} us at {args.mhz:.0f} MHz = {100 * fw / period_cycles:.2f} % of the "
          f"{1e6 / args.period_hz:.0f} us control period ({args.period_hz:.0f} Hz); worst tick "
          f"{100 * max(fw_cycles) / period_cycles:.2f} %")
    print("firmware cycles of each measured tick: " + " ".join(str(c) for c in fw_cycles))
    total = sum(per_func.values())
    most = per_func.most_common(8)
    names = subprocess.run(["arm-none-eabi-c++filt", "-p"], input="\n".join(n for n, _ in most), capture_output=True,
                           text=True).stdout.split("\n")
    top = ", ".join(f"{name} {100 * c / total:.0f}%" for name, (_, c) in zip(names, most))
    print(f"where the firmware's cycles go: {top}")


if __name__ == "__main__":
    main()
