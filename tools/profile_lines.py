#!/usr/bin/env python3
"""Where the rotor's internal step goes, by line of our source: instructions per step (callgrind)
or wall-time samples (perf), with standard-library code inlined into ours counted at the line of
ours that it was inlined into (so a bounds check or an iterator adapter is charged to the loop
that uses it, which `tools/profile_phases.py`, by file, cannot do).

Runs the profiling driver of `benches/kernel.rs` (UH-60A size, 4 x 20, FMU defaults, 4 deg
steps; `ROTOR_KERNEL_SEGMENTS`, `ROTOR_KERNEL_PATH=fmu` and a trailing `moving` as the driver
takes them):

    CARGO_PROFILE_BENCH_DEBUG=line-tables-only CARGO_PROFILE_BENCH_STRIP=none \\
        cargo bench --bench kernel --no-run
    tools/profile_lines.py target/release/deps/kernel-<hash>            # callgrind, instructions
    tools/profile_lines.py --perf target/release/deps/kernel-<hash>     # perf, wall time
    tools/profile_lines.py --show rotor/stall_layer.rs:98 BIN           # that line's instructions

The callgrind mode takes the difference of 1000 and 3000 communication steps, so that building
the rotor and its initial state drop out. Needs valgrind, perf and objdump on the PATH.
"""

import argparse
import collections
import os
import re
import subprocess
import tempfile


def source_lines(binary):
    """Address -> the innermost line of our source in its inlining chain (objdump --inlines)."""
    dis = subprocess.run(
        ["objdump", "-d", "-l", "--inlines", "--no-show-raw-insn", binary],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    where, chain, fresh = {}, [], False
    for line in dis.split("\n"):
        m = re.match(r"^\s+([0-9a-f]+):\t", line)
        if m:
            ours = next((c for c in chain if not c.startswith("/rustc")), chain[0] if chain else "?")
            where[int(m.group(1), 16)] = ours
            fresh = True
            continue
        m = re.match(r"^(inlined by )?(/\S+:\d+)", line)
        if m:
            if fresh:
                # A chain that starts with "inlined by" has the previous innermost line still
                # innermost (objdump prints a line only where it changes).
                chain = chain[:1] if m.group(1) else []
                fresh = False
            chain.append(re.sub(r"^.*?/src/", "", m.group(2)) if "/rustc" not in m.group(2) else m.group(2))
    return where


def callgrind(binary, steps, extra):
    """Self instructions per address, and the object and function of each address."""
    with tempfile.NamedTemporaryFile(suffix=".callgrind") as out:
        subprocess.run(
            ["valgrind", "--tool=callgrind", "--dump-instr=yes", f"--callgrind-out-file={out.name}",
             binary, str(steps)] + extra,
            capture_output=True,
            check=True,
        )
        counts, owner = collections.Counter(), {}
        names = {"ob": {}, "fn": {}}
        ob = fn = ""
        addr, after_call = 0, False

        def name(kind, rest):
            # "(id) name" defines the id, "(id)" refers to it.
            m = re.match(r"\((\d+)\)(?: (.*))?", rest)
            if not m:
                return rest
            if m.group(2):
                names[kind][m.group(1)] = m.group(2)
            return names[kind].get(m.group(1), "")

        for line in open(out.name):
            if line.startswith("ob="):
                ob = name("ob", line[3:].strip())
                continue
            if line.startswith("fn="):
                fn = name("fn", line[3:].strip())
                continue
            if line.startswith(("cob=", "cfn=")):
                # A callee's object or function: only its id's name is recorded.
                name("ob" if line.startswith("cob=") else "fn", line[4:].strip())
                continue
            if line.startswith("calls="):
                after_call = True
                continue
            m = re.match(r"^(0x[0-9a-f]+|[+-]\d+|\*)\s+(\S+)(?:\s+(\d+))?", line)
            if not m:
                continue
            a = m.group(1)
            if a.startswith("0x"):
                addr = int(a, 16)
            elif a != "*":
                addr += int(a)
            if after_call:
                # The cost line after `calls=` is the callee's inclusive cost.
                after_call = False
                continue
            if m.group(3):
                counts[addr] += int(m.group(3))
                owner[addr] = (ob, fn)
    return counts, owner


def perf_samples(binary, steps, extra, where):
    with tempfile.NamedTemporaryFile(suffix=".perf") as out:
        subprocess.run(["perf", "record", "-F", "20000", "-o", out.name, binary, str(steps)] + extra,
                       capture_output=True, check=True)
        script = subprocess.run(
            ["perf", "script", "--no-demangle", "-i", out.name, "-F", "ip,sym,symoff,dso"],
            capture_output=True, text=True, check=True,
        ).stdout
    syms = {}
    for line in subprocess.run(["nm", binary], capture_output=True, text=True).stdout.split("\n"):
        q = line.split()
        if len(q) == 3:
            syms[q[2]] = int(q[0], 16)
    per, n = collections.Counter(), 0
    for line in script.split("\n"):
        m = re.match(r"\s*[0-9a-f]+ (\S+)\+0x([0-9a-f]+) \((.*)\)", line)
        if not m:
            continue
        n += 1
        sym, off, dso = m.group(1), int(m.group(2), 16), m.group(3)
        if os.path.basename(binary) in dso and sym in syms:
            per[where.get(syms[sym] + off, "?")] += 1
        else:
            per[os.path.basename(dso) + " " + sym[:50]] += 1
    return per, n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("binary")
    ap.add_argument("--perf", action="store_true", help="wall-time samples instead of instructions")
    ap.add_argument("--top", type=int, default=40)
    ap.add_argument("--show", help="list the instructions of one line (file:line)")
    ap.add_argument("--moving", action="store_true", help="the collective changes every step")
    a = ap.parse_args()
    extra = ["moving"] if a.moving else []
    where = source_lines(a.binary)
    if a.perf:
        per, n = perf_samples(a.binary, 150000, extra, where)
        print(f"{n} samples")
        for k, v in per.most_common(a.top):
            print(f"{100 * v / n:6.2f} %  {k}")
        return
    (c1, _), (c3, _) = callgrind(a.binary, 1000, extra), callgrind(a.binary, 3000, extra)
    per = collections.Counter()
    for addr, v in c3.items():
        per[where.get(addr, "(outside the binary: libc, libm)")] += (v - c1.get(addr, 0)) / 2000
    print(f"{sum(per.values()):.0f} instructions per step")
    if a.show:
        for addr in sorted(x for x, w in where.items() if w == a.show):
            v = (c3.get(addr, 0) - c1.get(addr, 0)) / 2000
            if v:
                print(f"{v:7.0f}  {addr:x}")
        return
    for k, v in per.most_common(a.top):
        print(f"{v:7.0f}  {k}")


if __name__ == "__main__":
    main()
