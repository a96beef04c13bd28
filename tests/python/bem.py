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


def read_blade(path):
    """A blade definition CSV (r_R, chord, twist_deg, airfoil, stall_params[, sweep_offset,
    droop_offset]) -> list of station dicts, read with the csv module."""
    import csv
    with open(path) as f:
        rows = list(csv.DictReader(l for l in f if l.strip() and not l.startswith("#")))
    out = []
    for row in rows:
        row = {k.strip(): v.strip() for k, v in row.items()}
        out.append({"r": float(row["r_R"]), "chord": float(row["chord"]),
                    "twist": np.radians(float(row["twist_deg"])), "airfoil": row["airfoil"],
                    "x": float(row.get("sweep_offset", 0.0) or 0.0)})
    return out


def read_table_any(path):
    """read_table, also for a table without a mach column (one Mach number, held)."""
    import csv
    with open(path) as f:
        head = next(csv.reader(l for l in f if not l.startswith("#")))
    if "mach" in [h.strip().lower() for h in head]:
        return read_table(path)
    import io
    lines = [l for l in open(path) if not l.startswith("#")]
    text = lines[0].rstrip("\n") + ",mach\n" + "".join(l.rstrip("\n") + ",0.0\n" for l in lines[1:] if l.strip())
    tmp = io.StringIO(text)
    rows = list(csv.DictReader(tmp))
    key = {k.lower(): k for k in rows[0]}
    d = {}
    for row in rows:
        for c in ("cl", "cd", "cm"):
            if row[key[c]].strip():
                d.setdefault(c, ([], []))
                d[c][0].append(np.radians(float(row[key["alpha_deg"]])))
                d[c][1].append(float(row[key[c]]))
    t = {c: (np.array(x), np.array(y)) for c, (x, y) in d.items()}
    return {0.0: t, 1.0e3: t}


def blade_segments(stations, n_seg, radius):
    """Segment centres (r/R), widths (m), chord, twist relative to 0.75 R, geometric sweep,
    quarter-chord offset and airfoil name of n_seg equal segments from the first station to the
    tip: chord, twist and offset linear between stations, the airfoil of the nearest station
    (ties inboard), the sweep from the offset's slope in the interval."""
    rs = np.array([s["r"] for s in stations])
    r0 = rs[0]
    rb = r0 + (np.arange(n_seg) + 0.5) * (1 - r0) / n_seg
    dr = radius * (1 - r0) / n_seg
    col = lambda k: np.array([s[k] for s in stations])
    twist = np.interp(rb, rs, col("twist")) - np.interp(0.75, rs, col("twist"))
    chord, x = np.interp(rb, rs, col("chord")), np.interp(rb, rs, col("x"))
    sweep, names = [], []
    for r in rb:
        i = max(0, min(np.searchsorted(rs, r, side="right") - 1, len(rs) - 2))
        sweep.append(np.arctan((stations[i + 1]["x"] - stations[i]["x"]) / ((rs[i + 1] - rs[i]) * radius)))
        names.append(stations[i]["airfoil"] if r - rs[i] <= rs[i + 1] - r else stations[i + 1]["airfoil"])
    return rb, dr, chord, twist, np.array(sweep), x, names


def swept_section_forces(table, theta, ut, up, rho, c, a, lam):
    """(disk-normal force, tangential force opposing the motion, radial force) per unit radius
    of a section swept by lam (independence principle): the flow normal to the swept span,
    ut cos lam, with the lift and drag of the table in that plane; the streamwise chord c."""
    utn = ut * np.cos(lam)
    phi = np.arctan2(up, utn)
    u2 = utn ** 2 + up ** 2
    m = np.sqrt(ut ** 2 + up ** 2) / a
    al = np.atleast_1d(theta - phi)
    cl, cd = coeff(table, "cl", al, m)[0], coeff(table, "cd", al, m)[0]
    q = 0.5 * rho * c * u2
    fn = q * (cl * np.cos(phi) - cd * np.sin(phi))
    fi = q * (cl * np.sin(phi) + cd * np.cos(phi))
    return fn, fi * np.cos(lam), -fi * np.sin(lam)


def blade_hover(p, theta0, tables, stations, n_seg, n_blades, annular=True):
    """Hover thrust (N) and power (W) of a blade definition: blade elements with each segment's
    own table and sweep, and annulus momentum per segment (annular) or one uniform momentum
    inflow lambda = sqrt(CT/2) (no tip loss, no swirl), solved by bisection."""
    R, rho, a, om = p["radius"], p["rho"], p["speed_of_sound"], p["Omega"]
    rb, dr, chord, twist, sweep, x, names = blade_segments(stations, n_seg, R)
    tip = om * R

    def seg(k, v):
        return swept_section_forces(tables[names[k]], theta0 + twist[k], om * rb[k] * R, v, rho,
                                    chord[k], a, sweep[k])

    def totals(vs):
        t = q = 0.0
        for k in range(n_seg):
            fn, ft, fr = seg(k, vs[k])
            t += n_blades * fn * dr
            q += n_blades * (ft * rb[k] * R - x[k] * fr) * dr
        return t, q * om

    if annular:
        vs = []
        for k in range(n_seg):
            r = rb[k] * R
            vs.append(bisect(lambda v: 4 * np.pi * rho * r * v * abs(v) - n_blades * seg(k, v)[0],
                             -0.3 * tip, 0.3 * tip))
        return totals(vs)

    def g(lam):
        ct = totals([lam * tip] * n_seg)[0] / (rho * np.pi * R ** 2 * tip ** 2)
        return lam - np.sqrt(max(ct, 0.0) / 2)
    lam = bisect(g, 1e-6, 0.3)
    return totals([lam * tip] * n_seg)
