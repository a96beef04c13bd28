#!/usr/bin/env python3
"""Per-phase split of the rotor's internal step from a callgrind profile (instruction counts,
which the shared, noisy machine does not disturb).

Runs the profiling driver of `benches/kernel.rs` (UH-60A size, 4 x 20, FMU defaults, 4 deg steps)
under callgrind for 1000 and 3000 communication steps and takes the difference, so that building
the rotor and its initial state drop out; charges every instruction to the innermost line of our
source in its inlining chain (objdump's `--inlines`, as `tools/profile_lines.py` does: a bounds
check or an iterator adapter of the standard library counts where our code uses it, not as
"other"), attributes that line to a phase by its file (in the section kernel's file by the pass
it lies in or calls) and prints instructions per internal step.
Instructions outside the binary go to the copies (memmove, memcpy, memset) or to libm.

Needs a bench build with line tables and symbols, e.g.

    CARGO_PROFILE_BENCH_DEBUG=line-tables-only CARGO_PROFILE_BENCH_STRIP=none \\
        cargo bench --bench kernel --no-run
    tools/profile_phases.py target/release/deps/kernel-<hash>

(`valgrind` and `objdump` on the PATH). The driver's environment passes through:
`ROTOR_KERNEL_PATH=fmu tools/profile_phases.py ...` splits the step as the FMU makes it (no
Rust-API evaluation cache compare), `ROTOR_KERNEL_SEGMENTS=K` at K segments a blade. A trailing
`moving` changes the collective at every communication point.
"""

import collections
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from profile_lines import callgrind, source_lines  # noqa: E402


# The section kernel's passes live in one file; each is charged to the phase it computes.
KERNEL_PASSES = {
    "induced_lanes": "inflow (Peters-He forcing, solve)",
    "kinematics_lanes": "kinematics (incl. atan2)",
    "blend_lanes": "kinematics (incl. atan2)",
    "table_slot_lanes": "table look-up",
    "lookup_lanes": "table look-up",
    "angle_lanes": "stall layer",
    "coefficient_lanes": "stall layer",
    "unsteady_increments": "unsteady attached-flow terms",
}


def kernel_functions():
    """Line -> the function of src/rotor/kernel.rs that the line lies in (by its `fn` lines)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "rotor", "kernel.rs")
    at, current = {}, ""
    for number, text in enumerate(open(path), start=1):
        m = re.match(r"\s*(?:pub(?:\(super\))? )?fn (\w+)", text)
        if m:
            current = m.group(1)
        # A pass's call site counts as the pass (code inlined there is charged to that line).
        call = re.search(r"self\.(\w+)(?:::<\w+>)?\(", text)
        at[number] = call.group(1) if call and call.group(1) in KERNEL_PASSES else current
    return at


KERNEL_AT = kernel_functions()


def phase(path, line=0):
    """The phase of one line of our source (its path below src/ and its number)."""
    if path == "rotor/kernel.rs" and KERNEL_AT.get(line) in KERNEL_PASSES:
        return KERNEL_PASSES[KERNEL_AT[line]]
    if path.startswith("airfoil/"):
        return "table look-up"
    if "lane_math" in path:
        return "lane exp, sin/cos (batched filter transitions)"
    if path.startswith(("rotor/kinematics", "rotor/fast_math", "section/kinematics")):
        return "kinematics (incl. atan2)"
    if "stall" in path:
        return "stall layer"
    if path.startswith("section/"):
        return "unsteady attached-flow terms"
    if "inflow" in path or "forcing" in path:
        return "inflow (Peters-He forcing, solve)"
    if "loads.rs" in path:
        return "loads and totals"
    if "kernel.rs" in path or "rotor/lanes.rs" in path:
        # lanes.rs: the run's record and results columns the kernel writes.
        return "kernel loop (runs, totals, the run's columns recorded)"
    if "workspace" in path:
        return "evaluation cache (compare)"
    if path.startswith(("rotor/stepping", "rotor/state")):
        return "integrator, finiteness scans, outputs"
    return "other"


def outside(ob, fn):
    """The phase of an instruction outside the binary (or without a line of ours)."""
    if re.search(r"mem(move|cpy|set)", fn):
        return "copies (memmove, memcpy, memset)"
    if "libm" in ob:
        return "libm (exp, sin/cos of the filter transition)"
    return "other"


def main():
    args = [a for a in sys.argv[1:] if a != "moving"]
    if len(args) != 1:
        sys.exit(__doc__)
    binary = args[0]
    extra = ["moving"] if "moving" in sys.argv[1:] else []
    where = source_lines(binary)
    (c1, _), (c3, owner) = callgrind(binary, 1000, extra), callgrind(binary, 3000, extra)
    split = collections.Counter()
    for addr, value in c3.items():
        line = where.get(addr)
        if line and not line.startswith("/rustc"):
            path, _, number = line.partition(":")
            key = phase(path, int(number or 0))
        else:
            key = outside(*owner.get(addr, ("", "")))
        split[key] += (value - c1.get(addr, 0)) / 2000
    total = sum(split.values())
    print(f"{'phase':<50} {'instr/step':>10} {'share':>7}")
    for name, value in split.most_common():
        print(f"{name:<50} {value:>10.0f} {100 * value / total:>6.1f} %")
    print(f"{'total':<50} {total:>10.0f}")


if __name__ == "__main__":
    main()
