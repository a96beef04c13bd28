"""Minimal reproduction of the non-finite fmi2DoStep of the hinged rotor in deep stall (issue 12:
"mu 0.35 hinged, theta_75 = 19 deg: the solution became non-finite near t = 0.033 s (state 1)").

The FMU initialised at its defaults with hinged_flap, V_inf 66.75 m/s, shaft -5.7 deg (mu 0.35),
then the collective set to 19 deg and flown at 72 communication points per revolution:

    .venv/bin/python tools/rotor_sweep/diagnostics/nonfinite_hinged.py [--fmu PATH]

prints, for the default and for single changes, whether 4 revolutions complete, and for the
default the step-to-step chatter of the worst section before the blow-up. Measured on the
issue-12b FMU (4 x 10): default -> non-finite at t = 0.04299 s (1.51 revolutions; 'state 1'
is the first Peters-He inflow state, merely the first index the finiteness check meets);
max_azimuth_step 2 deg or 1 deg, dynamic_stall off, inflow_model 0 or 1 -> completes;
unsteady_sections off -> still non-finite (t = 0.069 s). Before it blows up, deep-stall sections
(alpha 25-70 deg) alternate their CL by 2-10 from one 5 deg step to the next (e.g. blade 4,
r/R 0.96, psi 355 -> 10 deg: CL 5.0, -6.9, -6.4, 11.6, -58.8) while the static table there is a
plateau |CL| < 1.3; the flap rate picks the chatter up (blade 2 flaps to 155 deg), then CT and the
inflow overflow. See README.md here for the cause and the fix to apply in src/rotor/mod.rs.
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
    """(completed, message, rows of [CT, azimuth, CL[q,j]...]) for the case with `changes`."""
    vals = dict(CASE)
    vals.update(changes or {})
    secs = [(q, j) for q in range(1, 5) for j in range(1, 11)]
    with RotorFMU(fmu, vals, samples_per_rev=samples_per_rev) as r:
        r.set(collective=math.radians(theta_deg))
        vr = r.vrs(["CT", "azimuth"] + [f"CL[{q},{j}]" for q, j in secs])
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
    cases = {"default": {}, "max_azimuth_step 2 deg": {"max_azimuth_step": math.radians(2)},
             "max_azimuth_step 1 deg": {"max_azimuth_step": math.radians(1)},
             "dynamic_stall off": {"dynamic_stall": False},
             "inflow_model 0": {"inflow_model": 0}, "inflow_model 1": {"inflow_model": 1},
             "unsteady_sections off": {"unsteady_sections": False}}
    for name, ch in cases.items():
        ok, msg, rows, secs = fly(a.fmu, ch)
        print(f"{name:24s} {'4 revolutions' if ok else 'FAILED'}: {msg}")
        if name == "default" and not ok and len(rows) > 12:
            cl = rows[:, 2:]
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
