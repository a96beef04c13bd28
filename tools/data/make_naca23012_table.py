#!/usr/bin/env python3
"""Builds a static NACA 23012A table for the stall identification from the Glasgow quasi-steady
ramp 02000101 (k = 0.001, cn only, data/glasgow-naca23012/), because the data set has no
static polar. Construction (documented in docs/model.md):
  * -1.2..29.7 deg: the measured upstroke cn; the chordwise force is not given, so the table puts
    the whole force normal to the chord: CL = cn cos(a), CD = cn sin(a). The model's normal force
    CL cos(a) + CD sin(a) then equals the measured cn exactly.
  * beyond: a flat plate, cn = cn_end sin(a)/sin(a_end) above the ramp; below -10 deg
    cn = 2 sin(a) (symmetric flat plate), bridged linearly to the first measured point.
  * CM: not measured statically; 0 up to the cn break (static stall), then the centre-of-pressure
    law CM = -cn (0.25 - 0.175 (1 - 2|a|/pi)) of airloads-2d.md 8, faded in over 4 deg.
Usage: python3 tools/data/make_naca23012_table.py data/glasgow-naca23012/02000101_cn.csv > tools/data/naca23012_glasgow_ramp.csv
"""
import math
import sys

src = sys.argv[1]
pts = []
for line in open(src):
    line = line.strip()
    if not line or line.startswith("#") or line.startswith("alpha"):
        continue
    a, cn = map(float, line.split(","))
    pts.append((a, cn))
imax = max(range(len(pts)), key=lambda i: pts[i][0])
up = []
for a, cn in pts[: imax + 1]:
    if not up or a > up[-1][0] + 1e-9:
        up.append((a, cn))
a_end, cn_end = up[-1]
# static stall: the first cn maximum of the ramp
i_st = next(i for i in range(1, len(up) - 1) if up[i][1] >= up[i - 1][1] and up[i][1] > up[i + 1][1] and up[i][0] > 8)
a_st = up[i_st][0]


def cm_of(a, cn):
    w = min(max((abs(a) - a_st) / 4.0, 0.0), 1.0)
    return -w * cn * (0.25 - 0.175 * (1 - 2 * abs(math.radians(a)) / math.pi))


rows = []
for a in range(-180, -10, 5):
    rows.append((float(a), 2 * math.sin(math.radians(a))))
rows.append((-10.0, 2 * math.sin(math.radians(-10.0))))
rows += up
a = math.floor(a_end) + 1
while a <= 180:
    rows.append((float(a), cn_end * math.sin(math.radians(a)) / math.sin(math.radians(a_end))))
    a += 5 if a >= 40 else 1
print("# NACA 23012A static table built from the Glasgow quasi-steady ramp 02000101 (k = 0.001), see tools/data/make_naca23012_table.py")
print("# Data: University of Glasgow dynamic-stall database (DOI 10.5525/gla.researchdata.464), as packaged in github.com/luizpancini/AeroBeams.jl (MIT).")
print(f"# Static stall (first cn maximum) at {a_st} deg; chordwise force not measured: CL = cn cos(a), CD = cn sin(a).")
print("alpha_deg,CL,CD,CM")
for a, cn in rows:
    r = math.radians(a)
    print(f"{a:.4f},{cn * math.cos(r):.6f},{cn * math.sin(r):.6f},{cm_of(a, cn):.6f}")
