#!/usr/bin/env python3
"""Loop plots of the model against the shared measured loops (docs/figures/*.png), with the
section CLI and the identified parameter files. Usage (from the repository root, after
`cargo build --release`): .venv/bin/python tools/plot_loops.py"""
import os
import subprocess
import tempfile

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
D = os.path.join(ROOT, "data")
SECTION = os.path.join(ROOT, "target", "release", "section")
OUT = os.path.join(ROOT, "docs", "figures")


def model(a0, a1, k, mach, airfoil, params, cycles=5, spc=720):
    f = tempfile.mktemp(suffix=".csv")
    subprocess.run([SECTION, "--alpha-mean-deg", str(a0), "--alpha-amp-deg", str(a1), "--k", str(k), "--mach", str(mach),
                    "--airfoil", airfoil, "--params", params, "--stall", "on", "--cycles", str(cycles),
                    "--steps-per-cycle", str(spc), "--out", f], check=True, capture_output=True)
    d = np.genfromtxt(f, delimiter=",", names=True)
    os.remove(f)
    last = d["t_over_T"] >= cycles - 1
    return {n: d[n][last] for n in d.dtype.names}


def measured(path, col):
    rows = [l.strip().split(",") for l in open(path) if l.strip() and not l.startswith("#")]
    h = [x.lower() for x in rows[0]]
    a, c = h.index("alpha_deg"), h.index(col)
    v = np.array([[float(r[a]), float(r[c])] for r in rows[1:] if r[c].strip()])
    return v[:, 0], v[:, 1]


def panel(ax, m, key, meas, title, ylabel):
    ax.plot(m["alpha_deg"], m[key], "-", lw=1.5, label="model")
    ax.plot(meas[0], meas[1], "o", ms=3, mfc="none", label="measured")
    ax.set_xlabel("alpha (deg)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def main():
    os.makedirs(OUT, exist_ok=True)
    res = os.path.join(ROOT, "resources")
    # McAlister 10022, shipped defaults.
    m = model(12, 9.9, 0.098, 0.301, os.path.join(res, "naca0012.csv"), os.path.join(res, "naca0012_stall.json"))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    panel(ax[0], m, "CL", measured(os.path.join(D, "mcalister-10022/frame10022_cl.csv"), "cl"), "NACA 0012, McAlister 10022: 12 + 9.9 sin, k = 0.098, M 0.3", "CL")
    ax[0].plot(m["alpha_deg"], m["CL_static"], ":", color="gray", label="static table")
    panel(ax[1], m, "CM", measured(os.path.join(D, "mcalister-10022/frame10022_cm.csv"), "cm"), "shipped defaults (resources/naca0012_stall.json)", "CM (c/4)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "mcalister_10022.png"), dpi=100)
    # Glasgow 05014061 with the fitted pulse.
    g = os.path.join(D, "glasgow-0501")
    m = model(20.035, 9.665, 0.077, 0.119, os.path.join(g, "static_polar.csv"), os.path.join(ROOT, "docs/fits/glasgow_05014061.json"))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    panel(ax[0], m, "CL", measured(os.path.join(g, "05014061_measured.csv"), "cl"), "Glasgow 05014061: 20 + 9.7 sin, k = 0.077 (fit, with secondary pulse)", "CL")
    panel(ax[1], m, "CM", measured(os.path.join(g, "05014061_measured.csv"), "cm"), "docs/fits/glasgow_05014061.json", "CM (c/4)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "glasgow_05014061.png"), dpi=100)
    # Glasgow NACA 23012A: fit on 02010351, prediction of 02010151 (normal force).
    t = os.path.join(ROOT, "tools/data/naca23012_glasgow_ramp.csv")
    p = os.path.join(ROOT, "docs/fits/glasgow_23012_02010351.json")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for a, (case, a0, a1, k, mach, what) in zip(ax, [("02010351", 10.26, 10.17, 0.174, 0.117, "fit"),
                                                    ("02010151", 10.37, 5.96, 0.125, 0.116, "prediction")]):
        m = model(a0, a1, k, mach, t, p)
        r = np.radians(m["alpha_deg"])
        m["cn"] = m["CL"] * np.cos(r) + m["CD"] * np.sin(r)
        panel(a, m, "cn", measured(os.path.join(D, f"glasgow-naca23012/{case}_cn.csv"), "cn"),
              f"NACA 23012A {case}: {a0} + {a1} sin, k = {k} ({what})", "cn")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "glasgow_23012.png"), dpi=100)
    print("wrote", ", ".join(sorted(os.listdir(OUT))))


if __name__ == "__main__":
    main()
