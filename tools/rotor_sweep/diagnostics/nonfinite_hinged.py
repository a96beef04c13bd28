"""Minimal reproduction of the non-finite fmi2DoStep of the hinged rotor in deep stall, and its
regression check.

The FMU initialised at its defaults with hinged_flap, V_inf 66.75 m/s, shaft -5.7 deg (mu 0.35),
then the collective set to 19 deg and flown at 72 communication points per revolution:

    .venv/bin/python tools/rotor_sweep/diagnostics/nonfinite_hinged.py [--fmu PATH]

prints, for the default and for single changes, whether 4 revolutions complete, the last
revolution's C_T, the largest |CL| on sections at 0.3 of the fastest section's speed or more,
the default's C_T against the 1 deg step and, should the default fail, the step-to-step chatter
of the worst section before the blow-up.

Fixed (README.md here, section 2): the internal step is bounded by the stall filters' turn over a
step and the deficiency is held where the filter is fast. With the fix the default completes
with C_T within 0.5 % of the 1 deg step (measured: README.md). Before the fix (issue-12b FMU):
non-finite at t = 0.04299 s after 1.51 revolutions, deep-stall sections (alpha 25-70 deg)
alternating their CL by 2-10 from one step to the next (blade 4, r/R 0.96: CL 5.0, -6.9, -6.4,
11.6, -58.8, where the static table stays below 1.3); on the later FMU it completed with C_T
0.0552 against 0.0150 at 1 deg and |CL| up to 4 469.
"""
from __future__ import annotations

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rotor_sweep.cli import default_fmu  # noqa: E402
from rotor_sweep.fmu import FMUError, RotorFMU  # noqa: E402

CASE = {"V_inf": 66.75, "shaft_angle": math.radians(-5.7), "hinged_flap": True}


def fly(fmu, changes=None, revs=4, samples_per_rev=72, theta_deg=19.0):
    """(completed, message, rows of [CT, azimuth, CL[q,j]..., mach[q,j]...]) for the case with
    `changes`."""
    vals = dict(CASE)
    vals.update(changes or {})
    secs = [(q, j) for q in range(1, 5) for j in range(1, 11)]
    with RotorFMU(fmu, vals, samples_per_rev=samples_per_rev) as r:
        r.set(collective=math.radians(theta_deg))
        vr = r.vrs(["CT", "azimuth"] + [f"CL[{q},{j}]" for q, j in secs]
                   + [f"mach[{q},{j}]" for q, j in secs])
        om = r.get("Omega")
        h = 2 * math.pi / om / samples_per_rev
        rows = []
        try:
            for _ in range(revs * samples_per_rev):
                r._call(r.fmu.doStep, currentCommunicationPoint=r.t, communicationStepSize=h)
                r.t += h
                rows.append(r.get_reals(vr))
            return True, "completed", np.array(rows), secs
        except FMUError as e:
            return False, str(e), np.array(rows), secs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=default_fmu())
    a = ap.parse_args(argv)
    default_ct = None
    cases = {"default": {}, "max_azimuth_step 2 deg": {"max_azimuth_step": math.radians(2)},
             "max_azimuth_step 1 deg": {"max_azimuth_step": math.radians(1)},
             "dynamic_stall off": {"dynamic_stall": False},
             "inflow_model 0": {"inflow_model": 0}, "inflow_model 1": {"inflow_model": 1},
             "unsteady_sections off": {"unsteady_sections": False}}
    ref = None
    for name, ch in cases.items():
        ok, msg, rows, secs = fly(a.fmu, ch)
        n = len(secs)
        summary = ""
        if len(rows) >= 72:
            ct = rows[-72:, 0].mean()
            cl, mach = rows[:, 2:2 + n], rows[:, 2 + n:]
            fast = mach >= 0.3 * mach.max(axis=1, keepdims=True)
            summary = f"; last revolution C_T {ct:.6f}, max |CL| {np.abs(cl[fast]).max():.2f}"
            if name == "max_azimuth_step 1 deg":
                ref = ct
        print(f"{name:24s} {'4 revolutions' if ok else 'FAILED'}: {msg}{summary}")
        if name == "max_azimuth_step 1 deg" and ref is not None and default_ct is not None:
            print(f"{'':24s} default (4 deg) against 1 deg: C_T {100 * (default_ct / ref - 1):+.3f} %")
        if name == "default":
            default_ct = rows[-72:, 0].mean() if ok else None
        if name == "default" and not ok and len(rows) > 12:
            cl = rows[:, 2:2 + n]
            # the onset: 30 to 16 steps before the failure (the last steps are already overflowing)
            for i in range(max(1, len(rows) - 30), len(rows) - 15):
                d2 = np.abs(cl[i + 1] - 2 * cl[i] + cl[i - 1])
                k = int(np.argmax(d2))
                q, j = secs[k]
                psi = (math.degrees(rows[i, 1]) + 90 * (q - 1)) % 360
                print(f"    step {i}: CT {rows[i, 0]:9.4f}; sharpest CL chatter at blade {q} "
                      f"segment {j} (psi {psi:5.1f}): CL {cl[i - 1, k]:7.2f} {cl[i, k]:7.2f} "
                      f"{cl[i + 1, k]:7.2f}")


if __name__ == "__main__":
    main()
