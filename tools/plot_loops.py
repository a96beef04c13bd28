#!/usr/bin/env python3
"""Loop plots of the model against the shared measured loops (docs/figures/*.png), with the
section CLI and the identified parameter files. Usage (from the repository root, after
`cargo build --release`): .venv/bin/python tools/plot_loops.py"""
import json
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


def loop_figure(name, title, a0, a1, k, mach, airfoil, params, loops, cols=("cl", "cm"), what="fit"):
    """Measured vs model for one loop: one panel per column; `loops` maps column -> file."""
    m = model(a0, a1, k, mach, airfoil, params)
    r = np.radians(m["alpha_deg"])
    m["cn"] = m["CL"] * np.cos(r) + m["CD"] * np.sin(r)
    key = {"cl": "CL", "cm": "CM", "cn": "cn"}
    fig, ax = plt.subplots(1, len(cols), figsize=(5.5 * len(cols), 4.2))
    for a, c in zip(np.atleast_1d(ax), cols):
        panel(a, m, key[c], measured(loops[c], c), f"{title} ({what})", c.upper() + (" (c/4)" if c == "cm" else ""))
        if c == "cl":
            a.plot(m["alpha_deg"], m["CL_static"], ":", color="gray", label="static table")
        if c == "cm":
            a.plot(m["alpha_deg"], m["CM_static"], ":", color="gray", label="static table")
        a.legend(fontsize=8)
    np.atleast_1d(ax)[-1].text(0.02, 0.02, os.path.relpath(params, ROOT), transform=np.atleast_1d(ax)[-1].transAxes, fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, name), dpi=100)
    plt.close(fig)


def main():
    os.makedirs(OUT, exist_ok=True)
    res = os.path.join(ROOT, "resources")
    fits = os.path.join(ROOT, "docs", "fits")
    # The ten NACA 0012 frames of the shipped set's calibration (the identify case file), each
    # with the shipped set: McAlister 10022 and the k and Mach sweeps at 15 +- 10 deg.
    frames = os.path.join(D, "mcalister-1982-frames")
    for c in json.load(open(os.path.join(frames, "naca0012_frames.json"))):
        rel = lambda q: os.path.normpath(os.path.join(frames, q))
        loop_figure(f"mcalister_{c['label']}.png",
                    f"NACA 0012, McAlister {c['label']}: {c['alpha_mean_deg']} + {c['alpha_amp_deg']} sin, k {c['k']}, M {c['mach']}",
                    c["alpha_mean_deg"], c["alpha_amp_deg"], c["k"], c["mach"], rel(c["airfoil"]),
                    os.path.join(res, "naca0012_stall.json"),
                    {"cl": rel(c["loops"][0]), "cm": rel(c["loops"][1])}, what="shipped set")
    g = os.path.join(D, "glasgow-0501")
    s = os.path.join(D, "osu-s809")
    ls = os.path.join(D, "osu-ls417")
    lsm = os.path.join(ls, "C10m100AM14_l417_measured.csv")
    mc = os.path.join(D, "mcalister-10022")
    # Every single loop twice: the whole-model fit (--whole-model) and the default single-loop
    # fit (r0, e2, lev_gain from the shipped set carried to the loop's table).
    singles = [
        ("glasgow_05014061", "Glasgow 05014061: 20 + 9.7 sin, k 0.077", 20.035, 9.665, 0.077, 0.119,
         os.path.join(g, "static_polar.csv"),
         {"cl": os.path.join(g, "05014061_measured.csv"), "cm": os.path.join(g, "05014061_measured.csv")}),
        ("osu_s809_C10l100AM20", "OSU S809 C10l100AM20: 18.8 + 10.7 sin, k 0.025", 18.812, 10.686, 0.0254, 0.101,
         os.path.join(s, "S809_AD15_static.csv"),
         {"cl": os.path.join(s, "C10l100AM20_s809_measured.csv"), "cm": os.path.join(s, "C10l100AM20_s809_measured.csv")}),
        ("osu_ls417_C10m100AM14", "OSU LS417 C10m100AM14: 14.2 + 10.9 sin, k 0.053", 14.1777, 10.8836, 0.0527, 0.0958,
         os.path.join(ls, "L417_C100_AD15_static.csv"), {"cl": lsm, "cm": lsm}),
    ]
    for name, title, a0, a1, k, mach, airfoil, files in singles:
        loop_figure(f"{name}.png", title, a0, a1, k, mach, airfoil, os.path.join(fits, f"{name}.json"), files,
                    what="whole-model fit")
        loop_figure(f"{name}_single_loop.png", title, a0, a1, k, mach, airfoil,
                    os.path.join(fits, f"{name}_single_loop.json"), files, what="single-loop fit")
    loop_figure("mcalister_10022_single_loop.png", "NACA 0012, McAlister 10022: 12 + 9.9 sin, k 0.098, M 0.301",
                12.0, 9.9, 0.098, 0.301, os.path.join(res, "naca0012.csv"),
                os.path.join(fits, "mcalister_10022_single_loop.json"),
                {"cl": os.path.join(mc, "frame10022_cl.csv"), "cm": os.path.join(mc, "frame10022_cm.csv")},
                what="single-loop fit")
    # The same parameters with the Re 1.5e6 polar (the well-posedness case of docs/model.md;
    # measured points are the Re 1.0e6 loop, for orientation only).
    loop_figure("osu_ls417_C10m100AM14_re15polar.png", "LS417 loop motion, Re 1.5e6 polar", 14.1777, 10.8836, 0.0527, 0.0958,
                os.path.join(ls, "L417_C150_AD15_static.csv"), os.path.join(fits, "osu_ls417_C10m100AM14.json"),
                {"cl": lsm, "cm": lsm}, what="Re 1.0e6 fit, Re 1.5e6 table")
    t = os.path.join(ROOT, "tools/data/naca23012_glasgow_ramp.csv")
    gd = os.path.join(D, "glasgow-naca23012")
    for case, a0, a1, k, mach in [("02010351", 10.26, 10.17, 0.174, 0.117), ("02010151", 10.37, 5.96, 0.125, 0.116)]:
        other = "02010151" if case == "02010351" else "02010351"
        files = {"cn": os.path.join(gd, f"{case}_cn.csv"), "cm": os.path.join(gd, f"{case}_cm.csv")}
        loop_figure(f"glasgow_23012_{case}.png", f"NACA 23012A {case}: {a0} + {a1} sin, k {k}", a0, a1, k, mach, t,
                    os.path.join(fits, f"glasgow_23012_{case}.json"), files, cols=("cn", "cm"))
        loop_figure(f"glasgow_23012_{case}_predicted.png", f"NACA 23012A {case}: {a0} + {a1} sin, k {k}", a0, a1, k, mach, t,
                    os.path.join(fits, f"glasgow_23012_{other}.json"), files, cols=("cn", "cm"), what=f"prediction from {other}")
        # The default single-loop fit on the loop, and its prediction of the sibling loop.
        loop_figure(f"glasgow_23012_{case}_single_loop.png", f"NACA 23012A {case}: {a0} + {a1} sin, k {k}", a0, a1, k, mach, t,
                    os.path.join(fits, f"glasgow_23012_{case}_single_loop.json"), files, cols=("cn", "cm"),
                    what="single-loop fit")
        loop_figure(f"glasgow_23012_{case}_single_loop_predicted.png", f"NACA 23012A {case}: {a0} + {a1} sin, k {k}", a0, a1, k,
                    mach, t, os.path.join(fits, f"glasgow_23012_{other}_single_loop.json"), files, cols=("cn", "cm"),
                    what=f"single-loop, from {other}")
        # One parameter set for both loops (identify --cases, tools/fit_all.sh).
        loop_figure(f"glasgow_23012_{case}_multi.png", f"NACA 23012A {case}: {a0} + {a1} sin, k {k}", a0, a1, k, mach, t,
                    os.path.join(fits, "multi_naca23012.json"), files, cols=("cn", "cm"), what="joint fit of both loops")
    print("wrote", ", ".join(sorted(os.listdir(OUT))))


if __name__ == "__main__":
    main()
