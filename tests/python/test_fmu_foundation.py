"""The FMU driven by fmpy: static validation, hover against an independent blade-element /
momentum check, forward flight with time-varying inputs, and a second importer (ecos)."""
import glob
import os
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import bem


def test_validate_fmu_reports_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_fmpy_cli_validate(fmu_path):
    r = subprocess.run([os.path.join(os.path.dirname(os.sys.executable), "fmpy"), "validate", fmu_path],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def seg_names(md, qty):
    return [v.name for v in md.modelVariables if v.name.startswith(qty + "[")]


def test_hover_against_blade_element_momentum(md, starts, unzipped, slave):
    """Hover thrust of the default FMU (Peters-He, 15 states) within 3 % of an independent
    blade-element / annulus-momentum calculation built here from the FMU's own parameters and
    table (the issue's bound: Peters-He's radial inflow distribution is a finite expansion of the
    actuator-disk solution, annulus momentum a different closure of the same physics; they
    differ by about 1 %). Momentum theory for the FMU's own CT within 2 % (the radial expansion
    leaves 0.4-1.2 %, rotor-inflow.md 7.2). The dynamic uniform model against the uniform-inflow
    BEM is exact to quadrature round-off: asserted to 0.1 %."""
    theta0 = np.radians(8.0)
    n_seg, n_bl = int(starts["n_segments"]), int(starts["n_blades"])
    table = bem.read_table(os.path.join(unzipped, "resources", starts["airfoil_file"]))
    p = {k: starts[k] for k in ("radius", "chord", "root_cutout", "twist", "rho", "speed_of_sound", "Omega")}
    assert int(starts["inflow_model"]) == 2 and int(starts["inflow_states"]) == 15
    s = slave().init(collective=theta0)
    s.run(0.02, 1e-3)
    T, ct, lam = s.get("thrust", "CT", "inflow_mean")
    T_ann, _ = bem.hover_thrust_annular(p, theta0, table, n_seg, n_bl)
    err = T / T_ann - 1
    print(f"\nhover thrust: FMU (Peters-He 15) {T:.3f} N, annulus BEM {T_ann:.3f} N, error {100*err:+.3f} %")
    assert abs(err) < 0.03
    assert abs(lam / np.sqrt(ct / 2) - 1) < 0.02
    # The dynamic uniform model against the uniform-inflow BEM.
    u = slave(name="uniform")
    u.fmu.enterInitializationMode()
    u.fmu.setInteger([u.vr["inflow_model"]], [0])
    u.set(collective=theta0)
    u.fmu.exitInitializationMode()
    u.run(0.02, 1e-3)
    T_u, ct_u, lam_u = u.get("thrust", "CT", "inflow_mean")
    T_bem, lam_bem = bem.hover_thrust(p, theta0, table, n_seg, n_bl)
    print(f"hover thrust: FMU (uniform) {T_u:.3f} N, uniform BEM {T_bem:.3f} N, error {100*(T_u/T_bem-1):+.4f} %")
    assert abs(T_u / T_bem - 1) < 1e-3
    assert abs(lam_u / lam_bem - 1) < 1e-3
    # thrust = sum over blades and segments of f_normal[q,j] dr[j]
    f = s.get(*seg_names(md, "f_normal"))
    dr = s.get(*[f"dr[{j}]" for j in range(1, n_seg + 1)])
    assert abs(np.sum(f.reshape(n_bl, n_seg) * dr) / T - 1) < 1e-12
    s.close()


def test_forward_flight_collective_ramp_raises_thrust(fmu_path, starts):
    """Forward flight (mu ~ 0.23, case 2 of rotor-inflow.md 6.2) with a collective ramp from
    6 to 10 deg: the revolution-averaged thrust must rise, and torque (power) with it."""
    om = starts["Omega"]
    rev = 2 * np.pi / om
    t_end = 12 * rev
    sig = np.array([(0.0, np.radians(6.0)), (4 * rev, np.radians(6.0)), (8 * rev, np.radians(10.0)),
                    (t_end, np.radians(10.0))], dtype=[("time", float), ("collective", float)])
    r = simulate_fmu(fmu_path, stop_time=t_end, output_interval=rev / 90, input=sig,
                     start_values={"V_inf": 43.86, "shaft_angle": np.radians(-3.04),
                                   "cyclic_cos": np.radians(1.52), "cyclic_sin": np.radians(-4.13)},
                     output=["thrust", "power", "CT", "inflow_mean"])
    t = r["time"]
    first = (t > rev) & (t <= 3 * rev)
    last = (t > 10 * rev)
    assert r["thrust"][last].mean() > 1.3 * r["thrust"][first].mean()
    assert r["power"][last].mean() > r["power"][first].mean()
    assert np.all(np.isfinite(r["thrust"]))
    # Forward flight: Glauert's lambda_i = CT/(2 sqrt(mu^2 + lambda^2)) for the mean inflow at
    # equilibrium. Default Peters-He with the test cyclic: lambda_0 also responds to the pitch
    # moment of the rigid rotor (the skewed-wake coupling, rotor-inflow.md 3.6); at mu 0.23 that
    # is small (the moment-trimmed comparison is tests/rotor_inflow.rs): 5 %.
    mu = 43.86 * np.cos(np.radians(-3.04)) / (om * starts["radius"])
    lf = -43.86 * np.sin(np.radians(-3.04)) / (om * starts["radius"])
    li, ct = r["inflow_mean"][last].mean(), r["CT"][last].mean()
    glauert = ct / (2 * np.sqrt(mu ** 2 + (lf + li) ** 2))
    assert abs(li / glauert - 1) < 0.05, (li, glauert)


def test_time_varying_free_stream(fmu_path):
    """V_inf ramp from hover to 40 m/s: everything stays finite and the mean inflow falls, as
    momentum theory says (the mass flow grows with mu)."""
    sig = np.array([(0.0, 0.0), (0.1, 40.0), (0.2, 40.0)], dtype=[("time", float), ("V_inf", float)])
    r = simulate_fmu(fmu_path, stop_time=0.2, output_interval=5e-4, input=sig,
                     output=["thrust", "inflow_mean"])
    assert np.all(np.isfinite(r["thrust"]))
    assert r["inflow_mean"][-1] < 0.6 * r["inflow_mean"][0]


def split_outside_brackets(line):
    """ecos writes names like instance::CL[1,2][REAL]: split on commas outside brackets."""
    out, cur, depth = [], "", 0
    for ch in line.strip():
        depth += ch == "["
        depth -= ch == "]"
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += ch
    return out + [cur.strip()]


def test_second_importer_ecos(fmu_path, tmp_path):
    """ecos (ecospy), an independent C++ importer, runs the FMU with its defaults."""
    import ecospy
    bindir = os.path.join(os.path.dirname(ecospy.__file__), "binaries")
    exe = os.path.join(bindir, "ecos")
    for f in glob.glob(os.path.join(bindir, "*")):
        os.chmod(f, 0o755)
    r = subprocess.run([exe, "simulate", "--path", fmu_path, "--stopTime", "0.05", "--stepSize", "0.001",
                        "--noParallel"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    csv = os.path.join(tmp_path, "RotorAirloads.csv")
    assert os.path.exists(csv)
    with open(csv) as f:
        header = split_outside_brackets(f.readline())
    data = np.genfromtxt(csv, delimiter=",", skip_header=1)
    assert data.shape[1] == len(header)
    col = header.index("instance::thrust[REAL]")
    thrust = data[:, col]
    assert len(thrust) >= 50 and np.all(np.isfinite(thrust))
    # defaults: hover at 8 deg collective, steady thrust of a few hundred newtons
    assert 200 < thrust[-1] < 2000 and np.ptp(thrust[1:]) < 1e-6 * thrust[-1]


def test_packaging_is_byte_identical(fmu_path, tmp_path):
    """fmu-pack with the same inputs gives the same bytes (entry order, timestamps, permissions
    and generation date are fixed)."""
    from conftest import ROOT
    out = tmp_path / "again.fmu"
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--", "--out", str(out)],
                   cwd=ROOT, check=True, capture_output=True)
    assert out.read_bytes() == open(fmu_path, "rb").read()
