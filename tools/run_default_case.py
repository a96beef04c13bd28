#!/usr/bin/env python3
"""The embedded default case: the NASA Langley model rotor in forward flight at mu ~ 0.3 with a
collective high enough for retreating-blade stall, a few revolutions, run through the FMU with
fmpy. Writes a CSV of the key outputs and a PNG with the thrust history, CL against azimuth for a
few segments of blade 1, CL over the rotor disk, and CL-alpha loops of three segments.

Usage: tools/run_default_case.py --fmu target/fmu/RotorAirloads.fmu --out out
"""
import argparse
import os
import sys

import numpy as np

CASE = {
    # mu = V cos(alpha_s) / (Omega R) = 57.1 / 190.4 ~ 0.30
    "V_inf": 57.1,
    "shaft_angle": np.radians(-6.0),
    "collective": np.radians(15.0),
    "cyclic_cos": np.radians(1.0),
    "cyclic_sin": np.radians(-4.0),
    "Omega": 221.27,
}
REVS = 6


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default="target/fmu/RotorAirloads.fmu")
    ap.add_argument("--out", default="out")
    ap.add_argument("--revs", type=int, default=REVS)
    a = ap.parse_args()

    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(a.fmu)
    n_seg = next(int(v.start) for v in md.modelVariables if v.name == "n_segments")
    segs = list(range(1, n_seg + 1))
    period = 2 * np.pi / CASE["Omega"]
    stop = a.revs * period
    outputs = ["thrust", "CT", "torque", "power", "inflow_mean", "azimuth"]
    outputs += [f"CL[1,{j}]" for j in segs] + [f"alpha[1,{j}]" for j in segs]
    res = simulate_fmu(
        a.fmu,
        start_time=0.0,
        stop_time=stop,
        output_interval=period / 180,  # 2 deg of azimuth per communication step
        start_values=CASE,
        output=outputs,
    )
    os.makedirs(a.out, exist_ok=True)
    csv = os.path.join(a.out, "default_case.csv")
    names = res.dtype.names
    np.savetxt(csv, np.column_stack([res[n] for n in names]), delimiter=",",
               header=",".join(names), comments="", fmt="%.9g")

    start = {v.name: v.start for v in md.modelVariables}
    R, r0 = float(start["radius"]), float(start["root_cutout"])
    # segment centres (the r[j] calculated parameters; equal widths from the root cutout)
    r = R * (r0 + (np.arange(n_seg) + 0.5) * (1 - r0) / n_seg)
    mu = CASE["V_inf"] * np.cos(CASE["shaft_angle"]) / (CASE["Omega"] * R)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res["time"]
    last = t >= stop - period - 1e-12
    psi = np.degrees(res["azimuth"][last])
    order = np.argsort(psi)
    fig = plt.figure(figsize=(20, 4.8))
    ax1 = fig.add_subplot(1, 4, 1)
    ax1.plot(t * 1e3, res["thrust"], lw=1)
    ax1.set_xlabel("time (ms)")
    ax1.set_ylabel("thrust (N)")
    ax1.set_title(f"Thrust, mu = {mu:.2f} (mean CT = {res['CT'][last].mean():.4f})")
    ax1.grid(alpha=0.3)
    ax2 = fig.add_subplot(1, 4, 2)
    for j in sorted(set([1, max(1, n_seg // 2), max(1, (4 * n_seg) // 5), n_seg])):
        ax2.plot(psi[order], res[f"CL[1,{j}]"][last][order], label=f"segment {j} (r = {r[j-1]:.3f} m)")
    ax2.set_xlabel("azimuth of blade 1 (deg; 90 = advancing, 270 = retreating)")
    ax2.set_ylabel("CL")
    ax2.set_xlim(0, 360)
    ax2.set_xticks(range(0, 361, 90))
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    ax2.set_title("Section lift over the last revolution")
    ax3 = fig.add_subplot(1, 4, 3, projection="polar")
    cl = np.array([res[f"CL[1,{j}]"][last][order] for j in segs])
    ax3.set_theta_zero_location("S")  # psi = 0 downstream (tail) at the bottom
    ax3.set_theta_direction(1)
    pc = ax3.pcolormesh(np.radians(psi[order]), r / R, cl, shading="nearest", cmap="viridis")
    fig.colorbar(pc, ax=ax3, label="CL", shrink=0.8)
    ax3.set_title("CL over the disk (flight direction up)")
    ax3.set_yticklabels([])
    ax4 = fig.add_subplot(1, 4, 4)
    for j in sorted(set([max(1, n_seg // 2), max(1, (7 * n_seg) // 10), max(1, (9 * n_seg) // 10)])):
        ax4.plot(np.degrees(res[f"alpha[1,{j}]"][last]), res[f"CL[1,{j}]"][last], label=f"segment {j}")
    ax4.set_xlabel("alpha (deg)")
    ax4.set_ylabel("CL")
    ax4.set_title("CL-alpha loops over the last revolution (dynamic stall)")
    ax4.grid(alpha=0.3)
    ax4.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(a.out, "default_case.png")
    fig.savefig(png, dpi=110)
    print(f"wrote {csv} and {png}")
    print(f"mean thrust over the last revolution: {res['thrust'][last].mean():.1f} N, "
          f"CT = {res['CT'][last].mean():.5f}, power = {res['power'][last].mean():.0f} W")
    return 0


if __name__ == "__main__":
    sys.exit(main())
