#!/usr/bin/env python3
"""Writes the FMI cross-check regression files of the FMU into crosscheck/:
RotorAirloads_in.csv (inputs), RotorAirloads_ref.opt (experiment), RotorAirloads_ref.csv
(7 key outputs). The case: the NASA Langley rotor at mu ~ 0.35 (case 3 of rotor-inflow.md 6.2)
with the collective raised from 12 to 13.5 deg, so that the retreating blade passes its static
stall angle. Regenerate after a deliberate change of the physics:

    tools/setup-venv.sh && cargo run --release -p fmu-pack && .venv/bin/python tools/make_crosscheck.py
"""
import os
import sys

import numpy as np
from fmpy import simulate_fmu

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
OUT = os.path.join(ROOT, "crosscheck")
FMU = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "target", "fmu", "RotorAirloads.fmu")
START, STOP, STEP, RELTOL = 0.0, 0.1, 2e-4, 1e-4
# Scalar outputs only: fmpy's read_csv splits header names on every comma, so structured names
# like CL[1,9] cannot appear in a cross-check CSV. The hub moments carry the retreating-side stall.
OUTPUTS = ["thrust", "CT", "torque", "power", "inflow_mean", "hub_roll_moment", "hub_pitch_moment"]


def inputs():
    t = np.array([0.0, 0.02, 0.06, STOP])
    coll = np.radians([12.0, 12.0, 13.5, 13.5])
    n = len(t)
    cols = [("time", t), ("collective", coll), ("cyclic_cos", np.full(n, np.radians(0.3))),
            ("cyclic_sin", np.full(n, np.radians(-6.8))), ("Omega", np.full(n, 221.27)),
            ("V_inf", np.full(n, 66.75)), ("shaft_angle", np.full(n, np.radians(-5.7)))]
    return np.array(list(zip(*[c for _, c in cols])), dtype=[(n_, float) for n_, _ in cols])


def main():
    os.makedirs(OUT, exist_ok=True)
    sig = inputs()
    with open(os.path.join(OUT, "RotorAirloads_in.csv"), "w") as f:
        f.write(",".join(f'"{n}"' for n in sig.dtype.names) + "\n")
        for row in sig:
            f.write(",".join(repr(float(x)) for x in row) + "\n")
    with open(os.path.join(OUT, "RotorAirloads_ref.opt"), "w") as f:
        f.write(f"StartTime,{START}\nStopTime,{STOP}\nStepSize,{STEP}\nRelTol,{RELTOL}\n")
    r = simulate_fmu(FMU, start_time=START, stop_time=STOP, output_interval=STEP, input=sig, output=OUTPUTS)
    with open(os.path.join(OUT, "RotorAirloads_ref.csv"), "w") as f:
        f.write(",".join(f'"{n}"' for n in r.dtype.names) + "\n")
        for row in r:
            f.write(",".join(repr(float(x)) for x in row) + "\n")
    print(f"wrote {OUT}/RotorAirloads_in.csv, _ref.opt, _ref.csv ({len(r)} rows)")


if __name__ == "__main__":
    main()
