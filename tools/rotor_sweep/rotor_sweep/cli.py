"""Command line (a contract; add flags, do not rename):

    python -m rotor_sweep CASES.csv --out DIR [--workers N] [--scheduler ADDRESS] [--revs N]
                          [--fmu PATH] [--plots]
    python -m rotor_sweep --example DIR

writes DIR/results.csv (one row per case) and DIR/cases/ (one file per finished case).
"""
from __future__ import annotations

import argparse
import math
import os
import sys

from .sweep import SweepOptions, read_cases, sweep


def default_fmu() -> str | None:
    p = os.environ.get("ROTOR_AIRLOADS_FMU")
    if p:
        return p
    here = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", "target",
                                        "fmu", "RotorAirloads.fmu"))
    return here if os.path.exists(here) else None


#: The example grid: advance ratio x thrust coefficient over solidity on the default rotor.
#: The top level stays below the model's moment-trimmed thrust limit at mu 0.35, C_T/sigma =
#: 0.0979 at this shaft angle (0.108 at mu 0.3, 0.119 at mu 0.25; README "Trim and sweeps",
#: measured by diagnostics/thrust_limit.py), so that every point of the example trims.
EXAMPLE_MU = (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35)
EXAMPLE_CT_SIGMA = (0.05, 0.075, 0.095)
#: Shaft angle of the example: propulsive trim of a fuselage with equivalent flat-plate area
#: f = 0.01 A, alpha_s = -atan(f/A mu^2 / (2 C_T)) (the rotor's force tilted forward to
#: balance the drag; the NASA Langley cases of the model document have -3 to -5.7 deg).
EXAMPLE_F_OVER_A = 0.01


def example_cases(path: str, fmu_path: str, mus=EXAMPLE_MU, levels=EXAMPLE_CT_SIGMA):
    from .fmu import RotorFMU
    with RotorFMU(fmu_path) as r:
        ref = r.reference()
    tip, sigma = ref["tip_speed"], ref["sigma"]
    lines = ["case,V_inf,shaft_angle,CT_target"]
    for level in levels:
        ct = level * sigma
        for mu in mus:
            a_s = -math.atan(EXAMPLE_F_OVER_A * mu * mu / (2 * ct))
            v = mu * tip / math.cos(a_s)
            lines.append(f"mu{mu:.2f}_cts{level:.3f},{v:.6g},{a_s:.6g},{ct:.6g}")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="?", help="case file (CSV: a 'case' column, FMU input/parameter "
                    "columns, optional CT_target)")
    ap.add_argument("--out", help="output folder")
    ap.add_argument("--example", metavar="DIR", help="write DIR/cases.csv (a mu x CT/sigma grid "
                    "on the default rotor) and run it with --plots")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                    help="LocalCluster worker processes (0: serial in this process)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://HOST:PORT)")
    ap.add_argument("--revs", type=int, default=4, help="recorded revolutions per case")
    ap.add_argument("--fmu", default=default_fmu(), help="the FMU (default: $ROTOR_AIRLOADS_FMU "
                    "or target/fmu/RotorAirloads.fmu)")
    ap.add_argument("--plots", action="store_true", help="performance, stall and disk maps")
    # added flags
    ap.add_argument("--settle-revs", type=int, default=4, help="revolutions before recording")
    ap.add_argument("--samples-per-rev", type=int, default=72)
    ap.add_argument("--history", action="store_true", help="time histories DIR/history/*.parquet")
    ap.add_argument("--disk-case", help="case id of the CL-over-the-disk plot")
    ap.add_argument("--retry-failed", action="store_true",
                    help="run again the finished cases whose row has an error")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)
    if a.example:
        a.out = a.out or a.example
        os.makedirs(a.out, exist_ok=True)
        a.cases = example_cases(os.path.join(a.example, "cases.csv"), a.fmu)
        a.plots = True
    if not a.cases or not a.out:
        ap.error("CASES.csv and --out DIR are required (or --example DIR)")
    if not a.fmu or not os.path.exists(a.fmu):
        ap.error(f"FMU not found ({a.fmu}); give --fmu PATH")
    opts = SweepOptions(revs=a.revs, settle_revs=a.settle_revs, samples_per_rev=a.samples_per_rev,
                        history=a.history)
    try:
        cases = read_cases(a.cases)
        rep = sweep(cases, a.out, a.fmu, opts, workers=a.workers, scheduler=a.scheduler,
                    progress=not a.no_progress, retry_failed=a.retry_failed)
    except ValueError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    print(f"{rep.total} cases: {rep.computed} run, {rep.skipped} already done, "
          f"{rep.failed} with an error; {rep.wall_s:.1f} s -> {rep.results_csv}")
    if a.plots:
        from .plots import make_plots
        for p in make_plots(rep.results_csv, a.fmu, a.out, cases=cases, disk_case=a.disk_case,
                            samples_per_rev=a.samples_per_rev, settle_revs=a.settle_revs):
            print(p)
    return 0
