#!/usr/bin/env python3
"""Per-phase split of the rotor's internal step from a callgrind profile (instruction counts,
which the shared, noisy machine does not disturb).

Runs the profiling driver of `benches/kernel.rs` (UH-60A size, 4 x 20, FMU defaults, 4 deg steps)
under callgrind for 1000 and 3000 communication steps and takes the difference, so that building
the rotor and its initial state drop out; attributes every source line to a phase by its file
(inlined code keeps its own file in the line tables) and prints instructions per internal step.

Needs a bench build with line tables and symbols, e.g.

    CARGO_PROFILE_BENCH_DEBUG=line-tables-only CARGO_PROFILE_BENCH_STRIP=none \\
        cargo bench --bench kernel --no-run
    tools/profile_phases.py target/release/deps/kernel-<hash>

(`valgrind` and `callgrind_annotate` on the PATH). The driver's environment passes through:
`ROTOR_KERNEL_PATH=fmu tools/profile_phases.py ...` splits the step as the FMU makes it (no
Rust-API evaluation cache compare), `ROTOR_KERNEL_SEGMENTS=K` at K segments a blade.
"""

import collections
import re
import subprocess
import sys
import tempfile


def profile(binary, steps):
    with tempfile.NamedTemporaryFile(suffix=".callgrind") as out:
        subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out.name}", binary, str(steps)],
            capture_output=True,
            check=True,
        )
        text = subprocess.run(
            ["callgrind_annotate", "--threshold=100", out.name],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    counts = collections.Counter()
    for line in text.split("\n"):
        m = re.match(r"\s*([\d,]+) \([ \d.]+%\)\s+(\S+?):(.*)", line)
        if m and m.group(2) != "PROGRAM":
            counts[(m.group(2), m.group(3).split(" [")[0])] += int(m.group(1).replace(",", ""))
    return counts


def phase(path, function):
    """The phase of one (source file, function) pair."""
    if "memmove" in path or "memcpy" in function or "memset" in path:
        return "copies (outputs, state, cache key)"
    if "libm" in path or "/math/" in path or "ieee754" in path:
        return "libm (exp, sin/cos of the filter transition)"
    if path.startswith("/rustc/") or "/.cargo/" in path:
        # Standard-library code inlined into a function of ours: its phase is the caller's.
        if "eval_sections" in function:
            return "kernel loop (indexing, iteration)"
        if "advance_exact" in function or "stall_layer" in function or "stall_passes" in function:
            return "stall layer"
        if "peters_he" in function or "forcing" in function or "inflow" in function:
            return "inflow (Peters-He forcing, solve)"
        if "EvalKey" in function or "PartialEq" in function or "cmp" in function:
            return "evaluation cache (compare)"
        if "grid" in function or "airfoil" in function:
            return "table look-up"
        return "integrator and other"
    if "lane_math" in path:
        return "lane exp, sin/cos (batched filter transitions)"
    if "rotor/kinematics" in path or "fast_math" in path or "section/kinematics" in path:
        return "kinematics (incl. atan2)"
    if "airfoil" in path:
        return "table look-up"
    if "stall" in path:
        return "stall layer"
    if "/section/" in path:
        return "unsteady attached-flow terms"
    if "inflow" in path or "forcing" in path:
        return "inflow (Peters-He forcing, solve)"
    if "loads.rs" in path:
        return "loads and totals"
    if "kernel.rs" in path or "rotor/lanes.rs" in path:
        # lanes.rs: the run's record and results columns the kernel writes.
        return "kernel loop (indexing, iteration)"
    if "workspace" in path:
        return "evaluation cache (compare)"
    return "integrator and other"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    a, b = profile(binary, 1000), profile(binary, 3000)
    split = collections.Counter()
    for key, value in b.items():
        split[phase(*key)] += (value - a.get(key, 0)) / 2000
    total = sum(split.values())
    print(f"{'phase':<46} {'instr/step':>10} {'share':>7}")
    for name, value in split.most_common():
        print(f"{name:<46} {value:>10.0f} {100 * value / total:>6.1f} %")
    print(f"{'total':<46} {total:>10.0f}")


if __name__ == "__main__":
    main()
