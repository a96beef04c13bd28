"""The example UH-60A-like blade (resources/blades/uh60a_like.csv: two airfoil tables, nonlinear
twist, tip taper, 20 deg swept tip) in hover against an independent blade-element / momentum
calculation (tests/python/bem.py, no code shared with the FMU) that reads the blade file and the
tables itself."""
import os

import numpy as np

import bem

BLADE = "blades/uh60a_like.csv"
UH60 = {"radius": 8.18, "Omega": 27.0}


def _fmu(slave, md, inflow_model, theta0):
    s = slave(name=f"blade{inflow_model}")
    s.fmu.enterInitializationMode()
    s.fmu.setString([s.vr["blade_file"]], [BLADE])
    s.fmu.setInteger([s.vr["inflow_model"]], [inflow_model])
    s.set(collective=theta0, **UH60)
    s.fmu.exitInitializationMode()
    h = np.radians(4.0) / UH60["Omega"]
    s.run(90 * h, h)
    return s


def test_example_blade_hover_against_blade_element_momentum(md, starts, unzipped, slave):
    """Hover of the example blade (8 deg at 0.75 R, R 8.18 m, 27 rad/s, tip Mach 0.65). The
    same tolerance logic as the default rotor's hover test: the dynamic uniform inflow against
    the uniform-momentum BEM is the same quadrature of the same section model (swept tip by the
    independence principle, each segment's own table), so it agrees to round-off and the
    bisection: 0.1 % in thrust and power. Peters-He (15 states) against annulus momentum: two
    closures of the actuator disk whose radial inflow distributions differ by about 1 % in
    thrust (rotor-inflow.md 7.2), so 2 %; power, which weighs the induced angle at every
    station, 3 %."""
    theta0 = np.radians(8.0)
    n_seg, n_bl = int(starts["n_segments"]), int(starts["n_blades"])
    res = os.path.join(unzipped, "resources")
    stations = bem.read_blade(os.path.join(res, BLADE))
    tables = {n: bem.read_table_any(os.path.join(res, n)) for n in {s["airfoil"] for s in stations}}
    assert len(tables) == 2
    p = {"rho": starts["rho"], "speed_of_sound": starts["speed_of_sound"], **UH60}
    u = _fmu(slave, md, 0, theta0)
    T_u, P_u = u.get("thrust", "power")
    T_ub, P_ub = bem.blade_hover(p, theta0, tables, stations, n_seg, n_bl, annular=False)
    print(f"\nexample blade, uniform inflow: FMU T {T_u:.1f} N P {P_u:.1f} W; BEM T {T_ub:.1f} N P {P_ub:.1f} W;"
          f" {100*(T_u/T_ub-1):+.4f} % / {100*(P_u/P_ub-1):+.4f} %")
    assert abs(T_u / T_ub - 1) < 1e-3
    assert abs(P_u / P_ub - 1) < 1e-3
    s = _fmu(slave, md, 2, theta0)
    T, P = s.get("thrust", "power")
    T_b, P_b = bem.blade_hover(p, theta0, tables, stations, n_seg, n_bl, annular=True)
    print(f"example blade, Peters-He 15: FMU T {T:.1f} N P {P:.1f} W; annulus BEM T {T_b:.1f} N P {P_b:.1f} W;"
          f" {100*(T/T_b-1):+.3f} % / {100*(P/P_b-1):+.3f} %")
    assert abs(T / T_b - 1) < 0.02
    assert abs(P / P_b - 1) < 0.03
    # The two tables matter here: the same blade with NACA 0012 everywhere is far off.
    one = {n: tables["naca0012.csv"] for n in tables}
    T_one, _ = bem.blade_hover(p, theta0, one, stations, n_seg, n_bl, annular=False)
    assert abs(T_one / T_ub - 1) > 0.05
