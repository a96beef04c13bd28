"""An independent quasi-static blade-element model of the rigid rotor (numpy only, no code shared
with the FMU): the oracle for the moment-trimmed thrust limit of `thrust_limit.py`.

Rigid untwisting blades without flap, the static NACA 0012 table of resources/naca0012.csv
(linear in alpha on each coefficient's own grid, linear in Mach, held outside M 0.2-0.9), uniform
inflow from Glauert's momentum theory lambda_i = C_T / (2 sqrt(mu^2 + lambda^2)) (Johnson,
Helicopter Theory, 4-1), U_T = r + mu sin psi, U_P = lambda (over Omega R), alpha = theta -
atan2(U_P, U_T) (reverse flow included), lift and drag on the normal-plane dynamic pressure
(independence principle), loads dT = q c (C_L cos phi - C_D sin phi) dr. The cyclics are trimmed
by Newton to zero revolution-averaged hub roll and pitch moments at a given collective.

This is the textbook model the FMU reduces to with inflow_model 0 (dynamic uniform inflow, whose
steady state is Glauert's), dynamic_stall and unsteady_sections off: the two must agree on the
trimmed C_T(theta_75) curve, which shows whether the thrust limit comes from the rotor assembly or
from the section data and the trim constraint.
"""
from __future__ import annotations

import csv
import math
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.normpath(os.path.join(HERE, "..", "..", "..", "resources", "naca0012.csv"))


class StaticTable:
    def __init__(self, path=TABLE):
        rows = [r for r in csv.reader(line for line in open(path) if not line.startswith("#"))]
        hdr, body = rows[0], rows[1:]
        ia, im = hdr.index("alpha_deg"), hdr.index("mach")
        self.mach = sorted({float(r[im]) for r in body})
        self.curves = {}
        for name in ("CL", "CD", "CM"):
            k = hdr.index(name)
            per = []
            for m in self.mach:
                pts = sorted((float(r[ia]), float(r[k])) for r in body
                             if float(r[im]) == m and r[k].strip() != "")
                per.append((np.radians([p[0] for p in pts]), np.array([p[1] for p in pts])))
            self.curves[name] = per

    def __call__(self, name, alpha, mach):
        """Coefficient at alpha (rad, any shape) and mach (same shape), bilinear."""
        alpha = np.asarray(alpha, float)
        mach = np.clip(np.asarray(mach, float), self.mach[0], self.mach[-1])
        ms = np.array(self.mach)
        j = np.clip(np.searchsorted(ms, mach, side="right") - 1, 0, len(ms) - 2)
        w = (mach - ms[j]) / (ms[j + 1] - ms[j])
        out = np.zeros_like(alpha)
        for jj in np.unique(j):
            sel = j == jj
            a0, c0 = self.curves[name][jj]
            a1, c1 = self.curves[name][jj + 1]
            out[sel] = ((1 - w[sel]) * np.interp(alpha[sel], a0, c0)
                        + w[sel] * np.interp(alpha[sel], a1, c1))
        return out


class QuasiStaticRotor:
    """The FMU's default rotor (NASA Langley 4-bladed rotor: R 0.860552 m, c 0.066 m, twist
    -8 deg/R zero at 0.75 R, root cutout 0.2 R, 10 equal segments, 2113 rpm, a 340.3 m/s)."""

    def __init__(self, mu, shaft_deg, n_blades=4, chord=0.066, radius=0.860552, cutout=0.2,
                 twist_deg=-8.0, n_seg=10, n_psi=144, tip_mach=190.41434104 / 340.3,
                 normal_mach=False, table=None):
        self.q, self.c, self.R = n_blades, chord, radius
        self.sigma = n_blades * chord / (math.pi * radius)
        edges = np.linspace(cutout, 1.0, n_seg + 1)
        self.r = 0.5 * (edges[1:] + edges[:-1])
        self.dr = np.diff(edges)
        self.twist = math.radians(twist_deg) * (self.r - 0.75)
        self.psi = np.arange(n_psi) * 2 * math.pi / n_psi
        a_s = math.radians(shaft_deg)
        # mu = V cos(alpha_s)/(Omega R) given; the free stream through the disk (down):
        self.mu, self.lam_f = mu, -mu * math.tan(a_s)
        self.tip_mach, self.normal_mach = tip_mach, normal_mach
        self.table = table or StaticTable()
        self.lam_i = 0.05

    def loads(self, theta0, th1c, th1s, lam_i):
        psi, r = self.psi[:, None], self.r[None, :]
        ut = r + self.mu * np.sin(psi)
        up = (self.lam_f + lam_i) * np.ones_like(ut)
        ur = self.mu * np.cos(psi) * np.ones_like(ut)
        theta = theta0 + self.twist[None, :] + th1c * np.cos(psi) + th1s * np.sin(psi)
        phi = np.arctan2(up, ut)
        alpha = (theta - phi + math.pi) % (2 * math.pi) - math.pi
        u2 = ut * ut + up * up
        mach = self.tip_mach * np.sqrt(u2 if self.normal_mach else u2 + ur * ur)
        cl, cd = self.table("CL", alpha, mach), self.table("CD", alpha, mach)
        # dC_T per unit r (over rho pi R^2 (Omega R)^2, per blade): (c/R)/(2 pi) u^2 (...)
        fn = u2 * (cl * np.cos(phi) - cd * np.sin(phi)) * (self.c / self.R) / (2 * math.pi)
        w = self.q * self.dr[None, :] / len(self.psi)
        ct = float(np.sum(fn * w))
        cmx = float(np.sum(fn * r * np.sin(psi) * w))
        cmy = float(-np.sum(fn * r * np.cos(psi) * w))
        return ct, cmx, cmy, alpha, cl, mach

    def steady(self, u):
        """C_T, C_Mx, C_My with the uniform inflow converged (Glauert)."""
        li = self.lam_i
        for _ in range(200):
            ct = self.loads(*u, li)[0]
            lam = self.lam_f + li
            new = ct / (2 * math.hypot(self.mu, lam)) if ct > 0 else 0.0
            if abs(new - li) < 1e-12:
                break
            li = 0.5 * li + 0.5 * new
        self.lam_i = li
        return np.array(self.loads(*u, li)[:3])

    def trim_cyclics(self, theta0, start=(0.0, 0.0)):
        c = np.array(start, float)
        for _ in range(30):
            f = self.steady([theta0, *c])
            if np.all(np.abs(f[1:]) < 1e-9):
                return f[0], c, True
            J = np.empty((2, 2))
            for k in range(2):
                cp = c.copy()
                cp[k] += 1e-4
                J[:, k] = (self.steady([theta0, *cp])[1:] - f[1:]) / 1e-4
            d = -np.linalg.solve(J, f[1:])
            big = np.abs(d).max()
            if big > math.radians(3):
                d *= math.radians(3) / big
            c = c + d
        return f[0], c, False


def trimmed_curve(mu, shaft_deg, thetas_deg, **kw):
    rot = QuasiStaticRotor(mu, shaft_deg, **kw)
    c, out = (0.0, 0.0), []
    for th in thetas_deg:
        ct, c, ok = rot.trim_cyclics(math.radians(th), c)
        out.append((th, ct, ct / rot.sigma, *np.degrees(c), ok))
    return out


if __name__ == "__main__":
    import sys
    mu = float(sys.argv[1]) if len(sys.argv) > 1 else 0.35
    shaft = float(sys.argv[2]) if len(sys.argv) > 2 else -5.7
    for normal in (False, True):
        rows = trimmed_curve(mu, shaft, np.arange(8, 16.01, 0.5), normal_mach=normal)
        best = max(rows, key=lambda r: r[1])
        print(f"Mach {'normal-plane' if normal else 'total (FMU)'}: C_T/sigma max {best[2]:.4f} "
              f"at theta_75 {best[0]:.1f} deg |",
              " ".join(f"{r[0]:.1f}:{r[2]:.4f}{'' if r[-1] else '!'}" for r in rows))
