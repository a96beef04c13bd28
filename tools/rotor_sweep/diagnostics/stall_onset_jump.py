"""Reproduction: does the rotor's response jump with the collective where a section's stall
crossing first appears (a leading-edge vortex starting there)?

mu 0.35, shaft -5.7 deg, cyclics fixed at the C_T/sigma 0.095 trim's (theta_1c 1.4396,
theta_1s -8.0510 deg), settled 10 revolutions at theta_0 0.19975 rad; then from that one state
theta_0 over +-4e-5 rad in 1e-6 rad steps, 4 revolutions settled and the 5th averaged. Every
step of C_T that is off the median step by more than 1e-9 is bisected three times by ten, to
1e-9 rad: a jump keeps its size as the step shrinks, a continuous response does not.

    .venv/bin/python tools/rotor_sweep/diagnostics/stall_onset_jump.py [--fmu PATH]

prints, for each such step, the change of C_T and of blade 2 segment 9's C_L at the last point
over the final 1e-9 rad, and the regular change. Measured (README section 5): with a vortex
started at full strength lev_gain q* 8.3e-7 in C_T and 2.7e-5 in C_L over 1e-9 rad (the regular
step 8.2e-11); with its forcing gathered over the first lev_onset_deg of excess 8.2e-11 (the
regular step: continuous).
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rotor_sweep.cli import default_fmu  # noqa: E402
from rotor_sweep.onset import THETA0, bisect_step, settled_loads  # noqa: E402

def scan(fmu, params=None):
    """The regular step of C_T per 1e-6 rad and, for each step off it by more than 1e-9 (at
    most six), (theta_0, final interval, dC_T, dC_L) bisected to 1e-9 rad."""
    out = []
    with settled_loads(fmu, params) as loads:
        th = np.linspace(THETA0 - 4e-5, THETA0 + 4e-5, 81)
        d = np.diff([loads(t)[0] for t in th])
        med = float(np.median(d))
        for k in [k for k in np.argsort(-np.abs(d - med)) if abs(d[k] - med) > 1e-9][:6]:
            lo, hi, (dct, dcl) = bisect_step(loads, th[k], th[k + 1])
            out.append((th[k], hi - lo, dct, dcl))
    return med, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=default_fmu())
    a = ap.parse_args(argv)
    med, out = scan(a.fmu)
    print(f"regular dC_T {med:.3e} per 1e-6 rad")
    for th, h, dct, dcl in out:
        print(f"step at theta_0 {th:.9f}: over {h:.0e} rad dC_T {dct:.3e} "
              f"(regular {med * h / 1e-6:.3e}), dC_L {dcl:.3e}")


if __name__ == "__main__":
    main()
