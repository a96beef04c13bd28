#!/usr/bin/env python3
"""Writes resources/naca0012_rotor_stall.json, the FMU's default stall parameters: the primary
constants of resources/naca0012_stall.json (McAlister 10022) with the secondary-pulse constants of
docs/fits/glasgow_05014061.json (Glasgow 05014061), kappa_ms = 0. Run after tools/fit_all.sh;
then check it on McAlister 10022 with

    identify --airfoil resources/naca0012.csv --loop data/mcalister-10022/frame10022_cl.csv \
      --loop data/mcalister-10022/frame10022_cm.csv --column CL --column CM \
      --alpha-mean-deg 12 --alpha-amp-deg 9.9 --k 0.098 --mach 0.301 --cycles 5 --steps-per-cycle 720 \
      --start resources/naca0012_rotor_stall.json --evaluate-only
"""
import json
import os

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PULSE = ("pulse_height", "pulse_gain", "pulse_length", "pulse_delay", "pulse_omega", "pulse_zeta", "q_crit")


def main():
    a = json.load(open(os.path.join(ROOT, "resources", "naca0012_stall.json")))
    g = json.load(open(os.path.join(ROOT, "docs", "fits", "glasgow_05014061.json")))
    c = dict(a)
    for k in PULSE:
        c[k] = g[k]
    c["kappa_ms"] = 0.0
    c["provenance"] = {
        "what": ("Rotor default: the primary lift and moment constants of resources/naca0012_stall.json "
                 "(identified on McAlister 10022, NACA 0012, M 0.301) with the secondary-stall pulse constants "
                 "(" + ", ".join(PULSE) + ") of docs/fits/glasgow_05014061.json (identified on Glasgow 05014061, "
                 "a symmetric 'Unit NACA' section, M 0.119), the only measured loop here with a second lift peak "
                 "(McAlister 10022 identifies no pulse: height 0). kappa_ms (the pulse's share in the moment) is 0: "
                 "the Glasgow value -0.70 raises the McAlister 10022 CM error from 0.113 to 0.160. Evaluated on "
                 "McAlister 10022 (identify --evaluate-only, 5 cycles, 720 steps): CL 0.0693 (primary-only fit "
                 "0.0745), CM 0.1135 (0.1135). A transfer between airfoils, not an identification; docs/model.md. "
                 "Written by tools/data/make_rotor_stall.py."),
        "evaluation_mcalister_10022": {"cl": 0.0693, "cm": 0.1135},
        "primary": a["provenance"],
        "secondary": g["provenance"],
    }
    with open(os.path.join(ROOT, "resources", "naca0012_rotor_stall.json"), "w") as f:
        json.dump(c, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
