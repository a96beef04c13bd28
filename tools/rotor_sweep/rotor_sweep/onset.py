"""The rotor's loads across a stall onset, as a function of the collective at fixed time.

The case: mu 0.35, shaft -5.7 deg, cyclics fixed at the C_T/sigma 0.095 trim's (theta_1c
1.4396, theta_1s -8.0510 deg), settled 10 revolutions at theta_0 0.19975 rad, where blade 2
segment 9 first crosses the stall onset. From that one state each collective is flown for 4
revolutions and the 5th is returned (revolution-mean C_T, that section's C_L at the last
point). A step of C_T is bisected by ten to 1e-9 rad: a jump keeps its size as the step
shrinks, a continuous response does not (tools/rotor_sweep/diagnostics/README.md section 5).
"""
from __future__ import annotations

import math
from contextlib import contextmanager

import numpy as np

from .fmu import RotorFMU

CYCLICS = {"cyclic_cos": 0.025125044727393058, "cyclic_sin": -0.14051672070501084}
THETA0 = 0.1997483817511016
START_VALUES = {"V_inf": 66.75, "shaft_angle": math.radians(-5.7)}


@contextmanager
def settled_loads(fmu, params=None):
    """Yields loads(theta) -> (revolution-mean C_T, C_L[2,9] at the last point), each flown
    from the same settled state."""
    vals = dict(START_VALUES)
    vals.update(params or {})
    with RotorFMU(fmu, vals) as r:
        vr = r.vrs(["CT", "CL[2,9]"])
        r.set(collective=THETA0, **CYCLICS)
        r.run(10)
        settled = r.save()

        def loads(theta):
            r.restore(settled)
            r.set(collective=float(theta))
            r.run(4)
            x = r.run(1, vr)
            return x[:, 0].mean(), x[-1, 1]

        try:
            yield loads
        finally:
            r.release(settled)


def bisect_step(loads, lo, hi, rounds=3):
    """Narrows [lo, hi] `rounds` times by ten to its largest step of C_T; returns the last
    interval and the (C_T, C_L) change over it."""
    for _ in range(rounds):
        t = np.linspace(lo, hi, 11)
        d = np.diff(np.array([loads(x) for x in t]), axis=0)
        j = int(np.argmax(np.abs(d[:, 0])))
        lo, hi = t[j], t[j + 1]
    return lo, hi, d[j]
