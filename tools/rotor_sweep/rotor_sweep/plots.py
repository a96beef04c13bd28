"""Maps of a sweep: performance (C_P against mu per C_T/sigma), stall (retreating-side alpha_max
against mu and C_T/sigma, the static stall angle marked) and CL over the disk for one case."""
from __future__ import annotations

import csv
import math
import os

import numpy as np


def _groups(df):
    """C_T/sigma of each row: the trim target when there is one, else the flown value."""
    sig = df["sigma"]
    if "CT_target" in df:
        level = (df["CT_target"].astype(float) / sig).where(df["CT_target"].notna(), df["CT_sigma"])
    else:
        level = df["CT_sigma"]
    return level.round(3)


def _ok(df):
    ok = df["error"].isna() | (df["error"].astype(str) == "")
    return ok & df["CP"].notna()


def static_stall_angle(fmu_path: str, mach: float = 0.3) -> tuple[float, float]:
    """Angle (deg) of the static CL maximum of the FMU's airfoil table in 0..30 deg, at the
    tabulated Mach number nearest `mach`; returns (angle, that Mach)."""
    from .fmu import _unpacked
    d, md = _unpacked(fmu_path)
    name = next(v.start for v in md.modelVariables if v.name == "airfoil_file")
    with open(os.path.join(d, "resources", name)) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    key = {k.lower(): k for k in rows[0]}
    by_mach: dict[float, list] = {}
    for r in rows:
        m = float(r[key["mach"]]) if "mach" in key else 0.0
        if r[key["cl"]].strip():
            by_mach.setdefault(m, []).append((float(r[key["alpha_deg"]]), float(r[key["cl"]])))
    m = min(by_mach, key=lambda x: abs(x - mach))
    pts = [(a, c) for a, c in by_mach[m] if 0 <= a <= 30]
    return max(pts, key=lambda p: p[1])[0], m


def performance_map(ax, df):
    ok = _ok(df)
    lv = _groups(df)
    for level in sorted(lv[ok].unique()):
        s = df[ok & (lv == level)].sort_values("mu")
        ax.plot(s["mu"], s["CP"] * 1e4, "o-", ms=4, label=f"{level:.3f}")
    bad = ~ok & df["CP"].notna()
    if bad.any():  # flown but not trimmed (the row's error says why): at their last iterate
        ax.plot(df.loc[bad, "mu"], df.loc[bad, "CP"] * 1e4, "kx", ms=8, label="not trimmed")
    ax.set_xlabel("advance ratio μ")
    ax.set_ylabel("power coefficient C_P × 10⁴")
    ax.set_title("Performance map (trimmed)")
    ax.legend(title="C_T/σ", fontsize=8)
    ax.grid(alpha=0.3)


def stall_map(ax, df, stall_deg=None, stall_mach=None):
    ok = _ok(df)
    lv = _groups(df)
    col = "alpha_max_retreating"
    for level in sorted(lv[ok].unique()):
        s = df[ok & (lv == level)].sort_values("mu")
        ax.plot(s["mu"], s[col], "o-", ms=4, label=f"{level:.3f}")
    bad = ~ok & df[col].notna()
    if bad.any():
        ax.plot(df.loc[bad, "mu"], df.loc[bad, col], "kx", ms=8, label="not trimmed")
    if stall_deg is not None:
        ax.axhline(stall_deg, color="k", ls="--", lw=1)
        ax.text(0.01, stall_deg + 0.2, f"static stall {stall_deg:g}° (M {stall_mach:g})",
                transform=ax.get_yaxis_transform(), fontsize=8)
    ax.set_xlabel("advance ratio μ")
    ax.set_ylabel("retreating-side α_max (deg)")
    ax.set_title("Stall map")
    ax.legend(title="C_T/σ", fontsize=8)
    ax.grid(alpha=0.3)


def disk_map(ax, fig, history: dict, n_blades: int, n_segments: int, r_over_R, title):
    """CL of blade 1 over its last revolution, top view, nose up, psi = 0 aft, advancing right."""
    psi = np.asarray(history["azimuth"]) % (2 * math.pi)
    n = len(psi)
    cl = np.array([history[f"CL[1,{j}]"] for j in range(1, n_segments + 1)]).T  # (n, J)
    per_rev = n  # the caller passes exactly one revolution
    order = np.argsort(psi[-per_rev:])
    p = psi[-per_rev:][order]
    c = cl[-per_rev:][order]
    p = np.concatenate([p, p[:1] + 2 * math.pi])
    c = np.concatenate([c, c[:1]])
    rr = np.asarray(r_over_R)
    P, Rr = np.meshgrid(p, rr, indexing="ij")
    x, y = Rr * np.sin(P), -Rr * np.cos(P)
    m = ax.pcolormesh(x, y, c, shading="gouraud", cmap="viridis")
    fig.colorbar(m, ax=ax, label="CL (blade 1)")
    ax.set_aspect("equal")
    ax.set_xlim(-1.05, 1.05)
    ax.set_ylim(-1.15, 1.15)
    ax.text(0, 1.01, "ψ = 180°", ha="center", va="bottom", fontsize=8)
    ax.text(1.0, 0, "90°", ha="left", va="center", fontsize=8)
    ax.text(0, -1.01, "ψ = 0 (aft)", ha="center", va="top", fontsize=8)
    ax.annotate("flight", xy=(-0.95, 0.9), xytext=(-0.95, 0.55), ha="center", fontsize=8,
                arrowprops={"arrowstyle": "->"})
    ax.set_title(title, fontsize=10)
    ax.set_xticks([])
    ax.set_yticks([])


def make_plots(results_csv: str, fmu_path: str, out_dir: str, cases=None, disk_case=None,
               samples_per_rev: int = 72, settle_revs: int = 4):
    """Writes OUT/performance_map.png, stall_map.png, disk_CL.png and sweep_maps.png (all three).
    The disk case (default: the converged case with the largest retreating-side alpha_max) is
    flown again here, trimmed to the controls of its row, to record its CL history."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    from .fmu import RotorFMU
    from .sweep import CASE_ID, CT_TARGET

    df = pd.read_csv(results_csv, keep_default_na=True)
    stall_deg, stall_m = static_stall_angle(fmu_path)
    ok = _ok(df)
    if disk_case is None and ok.any():
        disk_case = str(df.loc[df[ok]["alpha_max_retreating"].idxmax(), CASE_ID])
    history = None
    if disk_case is not None:
        row = df[df[CASE_ID].astype(str) == str(disk_case)].iloc[0]
        case = next(c for c in (cases or []) if str(c[CASE_ID]) == str(disk_case)) if cases else {}
        values = {k: v for k, v in case.items() if k not in (CASE_ID, CT_TARGET)}
        values.update({c: float(row[c]) for c in RotorFMU.CONTROLS})  # the flown controls
        with RotorFMU(fmu_path, values, samples_per_rev=samples_per_rev) as rotor:
            rotor.run(settle_revs)
            names = ["azimuth"] + rotor.names("CL")
            x = rotor.run(1, rotor.vrs(names))
            history = {n: x[:, i] for i, n in enumerate(names)}
            q_n, j_n = rotor.n_blades, rotor.n_segments
            r_over_R = [rotor.get(f"r[{j}]") / rotor.get("radius") for j in range(1, j_n + 1)]
        title = (f"CL over the disk, case {disk_case}\n"
                 f"μ {row['mu']:.3f}, C_T/σ {row['CT_sigma']:.3f}")

    paths = []
    for name, draw in (("performance_map", lambda f, a: performance_map(a, df)),
                       ("stall_map", lambda f, a: stall_map(a, df, stall_deg, stall_m)),
                       ("disk_CL", (lambda f, a: disk_map(a, f, history, q_n, j_n, r_over_R, title))
                        if history is not None else None)):
        if draw is None:
            continue
        fig, ax = plt.subplots(figsize=(5.5, 4.5))
        draw(fig, ax)
        fig.tight_layout()
        p = os.path.join(out_dir, name + ".png")
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)
    fig, axs = plt.subplots(1, 3 if history is not None else 2, figsize=(16, 4.8))
    performance_map(axs[0], df)
    stall_map(axs[1], df, stall_deg, stall_m)
    if history is not None:
        disk_map(axs[2], fig, history, q_n, j_n, r_over_R, title)
    fig.tight_layout()
    p = os.path.join(out_dir, "sweep_maps.png")
    fig.savefig(p, dpi=100)
    plt.close(fig)
    paths.append(p)
    return paths
