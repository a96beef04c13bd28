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
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rotor_sweep.cli import default_fmu  # noqa: E402
from rotor_sweep.fmu import RotorFMU  # noqa: E402

CYCLICS = {"cyclic_cos": 0.025125044727393058, "cyclic_sin": -0.14051672070501084}
THETA0 = 0.1997483817511016


def scan(fmu, params=None):
    vals = {"V_inf": 66.75, "shaft_angle": math.radians(-5.7)}
    vals.update(params or {})
    out = []
    with RotorFMU(fmu, vals) as r:
        vr = r.vrs(["CT", "CL[2,9]"])
        r.set(collective=THETA0, **CYCLICS)
        r.run(10)
        s = r.save()

        def loads(theta):
            r.restore(s)
            r.set(collective=float(theta))
            r.run(4)
            x = r.run(1, vr)
            return x[:, 0].mean(), x[-1, 1]

        th = np.linspace(THETA0 - 4e-5, THETA0 + 4e-5, 81)
        ct = np.array([loads(t)[0] for t in th])
        d = np.diff(ct)
        med = float(np.median(d))
        for k in [k for k in np.argsort(-np.abs(d - med)) if abs(d[k] - med) > 1e-9][:6]:
            lo, hi = th[k], th[k + 1]
            for _ in range(3):
                t = np.linspace(lo, hi, 11)
                w = np.array([loads(x) for x in t])
                dd = np.diff(w, axis=0)
                j = int(np.argmax(np.abs(dd[:, 0])))
                lo, hi = t[j], t[j + 1]
            out.append((th[k], hi - lo, dd[j, 0], dd[j, 1]))
        r.release(s)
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
