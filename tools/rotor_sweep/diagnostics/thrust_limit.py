"""The moment-trimmed thrust limit C_T,max(mu) of the rigid rotor through the FMU (can the rotor
trim to C_T/sigma 0.1 at mu 0.35?), and the comparisons that tell physics from a defect.

At each collective theta_75 the two cyclics are trimmed by Newton (difference Jacobian from one
settled state) to given revolution-averaged hub moments (zero by default), 3 revolutions settled
+ 1 averaged (the response is periodic to 1e-9 in C_T after 2 revolutions at fixed controls).
C_T(theta_75) along that family is the thrust the trim can reach; its first maximum from below is
the limit reachable by a trim started below stall (the default start), the later rise at
theta_75 > 17 deg is the deep-stall branch (retreating side fully separated).

    .venv/bin/python tools/rotor_sweep/diagnostics/thrust_limit.py [--fmu PATH] [what ...]

what: variants (mu 0.35 with dynamic_stall / secondary_stall / radial_coupling / inflow_model /
unsteady_sections changed), mu (the limit against mu at the example's propulsive shaft angle),
shaft (mu 0.35 at shaft angles -10..+4 deg), offset (mu 0.35 with the roll moment held at a
lift offset instead of zero), hinged (the articulated rotor trimmed to zero first-harmonic
flapping), oracle (the FMU's quasi-static uniform-inflow reduction against
qs_bem.py). Default: all. CPU: about 2 s per curve.
"""
from __future__ import annotations

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rotor_sweep.fmu import RotorFMU  # noqa: E402
from rotor_sweep.cli import default_fmu  # noqa: E402

SIGMA = 4 * 0.066 / (math.pi * 0.860552)


def condition(mu, shaft_deg, tip=190.41434104):
    a = math.radians(shaft_deg)
    return {"V_inf": mu * tip / math.cos(a), "shaft_angle": a}


def moment_trimmed_curve(fmu, mu, shaft_deg, thetas_deg, params=None, cm_target=(0.0, 0.0),
                         settle=3, tol=1e-8):
    """[(theta_75 deg, C_T, C_T/sigma, theta_1c deg, theta_1s deg, converged)] along the family
    of moment-trimmed states, continuing from each collective to the next."""
    vals = condition(mu, shaft_deg)
    vals.update(params or {})
    target = np.asarray(cm_target, float)
    hinged = bool(vals.get("hinged_flap", False))
    out = []
    with RotorFMU(fmu, vals) as r:
        m = r.reference()["moment_ref"]
        vr = r.vrs(["CT", "hub_roll_moment", "hub_pitch_moment", "azimuth", "flap_angle[1]"])

        def ev(u):
            r.set(collective=u[0], cyclic_cos=u[1], cyclic_sin=u[2])
            r.run(settle)
            x = r.run(1, vr)
            if hinged:  # zero first-harmonic flapping of blade 1 (rad), the articulated trim
                psi, beta = x[:, 3], x[:, 4]
                return np.array([x[:, 0].mean(), 2 * np.mean(beta * np.cos(psi)) - target[0],
                                 2 * np.mean(beta * np.sin(psi)) - target[1]])
            return np.array([x[:, 0].mean(), x[:, 1].mean() / m - target[0],
                             x[:, 2].mean() / m - target[1]])

        c = np.zeros(2)
        for th in np.radians(thetas_deg):
            ok = False
            for _ in range(12):
                s = r.save()
                f = ev([th, *c])
                after = r.save()
                if np.all(np.abs(f[1:]) < tol):
                    ok = True
                else:
                    jac = np.empty((2, 2))
                    for k in range(2):
                        r.restore(s)
                        cp = c.copy()
                        cp[k] += 1e-3
                        jac[:, k] = (ev([th, *cp])[1:] - f[1:]) / 1e-3
                    r.restore(after)
                r.release(s)
                r.release(after)
                if ok:
                    break
                d = -np.linalg.solve(jac, f[1:])
                big = np.abs(d).max()
                if big > math.radians(3):
                    d *= math.radians(3) / big
                c = c + d
            out.append((math.degrees(th), f[0], f[0] / SIGMA, *np.degrees(c), ok))
    return out


def first_peak(rows):
    k = 0
    while k + 1 < len(rows) and rows[k + 1][1] >= rows[k][1]:
        k += 1
    return rows[k]


def line(rows, every=1):
    return " ".join(f"{r[0]:.1f}:{r[2]:.4f}{'' if r[-1] else '!'}" for r in rows[::every])


VARIANTS = {
    "default (full model)": {},
    "dynamic_stall off": {"dynamic_stall": False},
    "secondary_stall off": {"secondary_stall": False},
    "radial_coupling 0": {"radial_coupling": 0},
    "inflow_model 0 (uniform)": {"inflow_model": 0},
    "inflow_model 1 (Pitt-Peters)": {"inflow_model": 1},
    "unsteady_sections off": {"unsteady_sections": False},
    "dynamic_stall + unsteady off": {"dynamic_stall": False, "unsteady_sections": False},
}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=default_fmu())
    ap.add_argument("what", nargs="*", default=["variants", "mu", "shaft", "offset", "hinged", "oracle"])
    a = ap.parse_args(argv)
    th = np.arange(9, 16.01, 0.5)
    if "variants" in a.what:
        print("mu 0.35, shaft -5.7 deg (NASA): first maximum of the moment-trimmed C_T/sigma")
        for name, p in VARIANTS.items():
            rows = moment_trimmed_curve(a.fmu, 0.35, -5.7, th, p)
            b = first_peak(rows)
            print(f"  {name:30s} {b[2]:.4f} at theta_75 {b[0]:.1f} | {line(rows, 2)}", flush=True)
    if "mu" in a.what:
        print("limit against mu, shaft angle -atan(0.01 mu^2 / (2 C_T)) at C_T = 0.0095")
        for mu in (0.0, 0.1, 0.2, 0.25, 0.3, 0.35, 0.4):
            sh = -math.degrees(math.atan(0.01 * mu * mu / (2 * 0.0095)))
            rows = moment_trimmed_curve(a.fmu, mu, sh, np.arange(8, 20.01, 0.5))
            b = first_peak(rows)
            print(f"  mu {mu:.2f} shaft {sh:6.2f}: {b[2]:.4f} at theta_75 {b[0]:.1f}"
                  f"{' (still rising at 20 deg)' if b is rows[-1] else ''}", flush=True)
    if "shaft" in a.what:
        print("mu 0.35 against shaft angle (first maximum; deep-stall branch at 17-18 deg)")
        for sh in (-10, -8, -5.7, -3, 0, 2, 4):
            rows = moment_trimmed_curve(a.fmu, 0.35, sh, np.arange(6, 18.01, 0.5))
            b = first_peak(rows)
            print(f"  shaft {sh:5.1f}: {b[2]:.4f} at theta_75 {b[0]:.1f} | {line(rows, 4)}",
                  flush=True)
    if "offset" in a.what:
        print("mu 0.35, shaft -5.7: roll moment held at C_Mx = LOS * C_T_ref instead of zero")
        for cmx in (0.0, 2e-4, 4e-4, 8e-4):
            rows = moment_trimmed_curve(a.fmu, 0.35, -5.7, th, cm_target=(cmx, 0.0))
            b = first_peak(rows)
            print(f"  C_Mx {cmx:.0e} (lift offset ~{cmx / 0.0095:.2f} R): {b[2]:.4f} at "
                  f"theta_75 {b[0]:.1f}", flush=True)
    if "hinged" in a.what:
        print("hinged_flap, zero first-harmonic flapping (settle 4 revolutions)")
        for mu, sh in ((0.3, -2.71), (0.35, -5.7), (0.35, -3.69)):
            rows = moment_trimmed_curve(a.fmu, mu, sh, th, {"hinged_flap": True}, settle=4,
                                        tol=1e-6)
            b = first_peak(rows)
            print(f"  mu {mu} shaft {sh}: {b[2]:.4f} at theta_75 {b[0]:.1f} | {line(rows, 2)}",
                  flush=True)
    if "oracle" in a.what:
        from qs_bem import trimmed_curve
        qs = {"inflow_model": 0, "dynamic_stall": False, "unsteady_sections": False}
        for mu, sh in ((0.35, -5.7), (0.25, -1.88)):
            f = moment_trimmed_curve(a.fmu, mu, sh, th, qs)
            o = trimmed_curve(mu, sh, th)
            bf, bo = first_peak(f), first_peak(o)
            dev = max(abs(x[2] - y[2]) / y[2] for x, y in zip(f, o) if x[0] <= bo[0])
            print(f"quasi-static uniform inflow, mu {mu} shaft {sh}: FMU {bf[2]:.4f} at "
                  f"{bf[0]:.1f}, qs_bem {bo[2]:.4f} at {bo[0]:.1f}; largest difference up to "
                  f"the peak {100 * dev:.2f} %\n  FMU    {line(f, 2)}\n  qs_bem {line(o, 2)}",
                  flush=True)


if __name__ == "__main__":
    main()
