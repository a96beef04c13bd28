"""An independent blade-element / momentum calculation (no code shared with the FMU): uniform
momentum inflow in hover, section loads from the same static table read with numpy."""
import numpy as np


def read_table(path):
    """CSV airfoil table with a mach column -> {mach: {coef: (alpha_rad, value)}}."""
    import csv
    with open(path) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    key = {k.lower(): k for k in rows[0]}
    out = {}
    for row in rows:
        m = float(row[key["mach"]])
        for c in ("cl", "cd", "cm"):
            if row[key[c]].strip():
                out.setdefault(m, {}).setdefault(c, ([], []))
                out[m][c][0].append(np.radians(float(row[key["alpha_deg"]])))
                out[m][c][1].append(float(row[key[c]]))
    return {m: {c: (np.array(x), np.array(y)) for c, (x, y) in d.items()} for m, d in out.items()}


def coeff(table, c, alpha, mach):
    """Linear in alpha, linear in Mach, held constant outside the tabulated Mach range."""
    ms = sorted(table)
    a = (np.asarray(alpha) + np.pi) % (2 * np.pi) - np.pi

    def at(m):
        x, y = table[m][c]
        return np.interp(a, x, y)
    mach = np.clip(mach, ms[0], ms[-1])
    out = np.empty_like(np.asarray(a, dtype=float))
    for k in np.ndindex(out.shape):
        mk = float(np.asarray(mach)[k]) if np.ndim(mach) else float(mach)
        i = max(0, min(np.searchsorted(ms, mk) - 1, len(ms) - 2))
        w = (mk - ms[i]) / (ms[i + 1] - ms[i])
        w = min(max(w, 0.0), 1.0)
        out[k] = (1 - w) * at(ms[i])[k] + w * at(ms[i + 1])[k]
    return out


def bisect(g, lo, hi, n=100):
    """Root of g on [lo, hi] (g(lo) <= 0 <= g(hi)) by bisection."""
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        if g(mid) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def section_normal_force(table, theta, ut, up, rho, c, a):
    """Disk-normal force per span (N/m) of a section: table lift and drag at the inflow angle."""
    phi = np.arctan2(up, ut)
    u2 = ut ** 2 + up ** 2
    m = np.sqrt(u2) / a
    al = np.atleast_1d(theta - phi)
    cl, cd = coeff(table, "cl", al, m), coeff(table, "cd", al, m)
    return 0.5 * rho * c * u2 * (cl * np.cos(phi) - cd * np.sin(phi))


def hover_thrust(p, theta0, table, n_seg, n_blades):
    """Hover thrust (N) and inflow ratio of Q blades of n_seg equal segments with uniform
    momentum inflow lambda = sqrt(CT/2), solved by bisection."""
    R, c, r0, tw = p["radius"], p["chord"], p["root_cutout"], p["twist"]
    rho, a, om = p["rho"], p["speed_of_sound"], p["Omega"]
    rb = r0 + (np.arange(n_seg) + 0.5) * (1 - r0) / n_seg
    dr = R * (1 - r0) / n_seg
    theta = theta0 + tw * (rb - 0.75)
    tip = om * R

    def thrust(lam):
        return n_blades * np.sum(section_normal_force(table, theta, om * R * rb, lam * tip, rho, c, a) * dr)

    def g(lam):
        ct = thrust(lam) / (rho * np.pi * R ** 2 * tip ** 2)
        return lam - np.sqrt(max(ct, 0.0) / 2)
    lam = bisect(g, 1e-6, 0.3)
    return thrust(lam), lam


def hover_thrust_annular(p, theta0, table, n_seg, n_blades):
    """Hover thrust (N) of the classical blade-element / annulus-momentum theory: each annulus
    carries its own induced velocity v(r) from dT = 4 pi rho r v^2 dr = Q (1/2) rho c U^2
    (cl cos phi - cd sin phi) dr, solved per annulus by bisection (no tip loss, no swirl).
    Returns the thrust and the area-mean inflow ratio of the annuli."""
    R, c, r0, tw = p["radius"], p["chord"], p["root_cutout"], p["twist"]
    rho, a, om = p["rho"], p["speed_of_sound"], p["Omega"]
    rb = r0 + (np.arange(n_seg) + 0.5) * (1 - r0) / n_seg
    dr = R * (1 - r0) / n_seg
    theta = theta0 + tw * (rb - 0.75)
    tip = om * R
    total, lam_area = 0.0, 0.0
    for k in range(n_seg):
        r = rb[k] * R

        def blade(v):
            return n_blades * section_normal_force(table, theta[k], om * r, v, rho, c, a)[0]

        def g(v):
            return 4 * np.pi * rho * r * v * abs(v) - blade(v)
        v = bisect(g, -0.3 * tip, 0.3 * tip)
        total += blade(v) * dr
        lam_area += v / tip * 2 * rb[k] * (1 - r0) / n_seg
    return total, lam_area / (1 - r0 ** 2)
