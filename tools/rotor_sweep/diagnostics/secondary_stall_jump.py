"""Reproduction: the rotor's periodic response jumps with the collective where a section's
secondary-stall pulse switches on (why 2 of 267 trims below the thrust limit do not converge to
the trim's 1e-6 on C_T: mu 0.2, shaft -3 deg, C_T/sigma 0.1; mu 0.35, shaft 0, C_T/sigma 0.09).

mu 0.2, shaft -3 deg, cyclics fixed at the failed trim's (theta_1c 1.7443, theta_1s -3.952 deg),
settled 6 revolutions at theta_75 8.9 deg, then from that one state theta_75 = 8.900 ... 9.028 deg
in 0.002 deg steps, 4 revolutions settled and 6 averaged each:

    .venv/bin/python tools/rotor_sweep/diagnostics/secondary_stall_jump.py [--fmu PATH]

prints the median change of C_T per step, the largest one, and how many points do not repeat
from one revolution to the next. Measured (issue-12b FMU): full model -> median 2.62e-6, largest
1.05e-5 (8.938 -> 8.940 deg: 3 steps' worth of extra thrust at once) and 3 points with
revolution-to-revolution spread up to 8.5e-6 (a cycle over about 5 revolutions);
secondary_stall off or dynamic_stall off -> largest step = the median (continuous), every point
periodic to 5e-12; radial_coupling 0 -> still a jump (7.3e-6).
Cause: StallParams::update_events_at (src/section/stall/events.rs): an upward crossing of alpha_ss with
rate >= q_crit starts a pulse of fixed force pulse_height (-0.362, i.e. +0.36 in CL for 6.3
semichords; pulse_gain 0), a crossing at a rate just below q_crit (0.0099) or a peak just short of
alpha_ss starts none, and a section re-arms only after dipping rearm_deg (2 deg) below alpha_ss.
On this rotor the retreating-side pitch rate is about alpha' c/2U ~ 0.01, right at q_crit.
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


def scan(fmu, params=None, mu=0.2, shaft_deg=-3.0, cyclics_deg=(1.7443, -3.952)):
    a = math.radians(shaft_deg)
    vals = {"V_inf": mu * 190.41434104 / math.cos(a), "shaft_angle": a}
    vals.update(params or {})
    with RotorFMU(fmu, vals) as r:
        vr = r.vrs(["CT"])
        r.set(collective=math.radians(8.9), cyclic_cos=math.radians(cyclics_deg[0]),
              cyclic_sin=math.radians(cyclics_deg[1]))
        r.run(6)
        s = r.save()
        th = np.arange(8.90, 9.03, 0.002)
        ct, spread = [], []
        for t in th:
            r.restore(s)
            r.set(collective=math.radians(t))
            r.run(4)
            v = [r.run(1, vr)[:, 0].mean() for _ in range(6)]
            ct.append(np.mean(v))
            spread.append(np.ptp(v))
        r.release(s)
    d = np.diff(ct)
    med = float(np.median(d))
    k = int(np.argmax(np.abs(d - med)))
    return med, float(d[k]), (th[k], th[k + 1]), int(np.sum(np.array(spread) > 1e-8)), max(spread)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=default_fmu())
    a = ap.parse_args(argv)
    for name, p in {"full model": {}, "secondary_stall off": {"secondary_stall": False},
                    "dynamic_stall off": {"dynamic_stall": False},
                    "radial_coupling 0": {"radial_coupling": 0}}.items():
        med, big, at, n, sp = scan(a.fmu, p)
        print(f"{name:20s} median dC_T {med:.3e}, largest {big:.3e} at theta_75 {at[0]:.3f} -> "
              f"{at[1]:.3f} deg; {n} non-periodic points (spread up to {sp:.1e})")


if __name__ == "__main__":
    main()
