"""rotor_sweep (tools/rotor_sweep): trim against independent oracles (annulus blade-element /
momentum for the hover collective, momentum theory plus profile power for the hover power) and
the sweep's guarantees (serial = 2-worker LocalCluster bitwise, a killed worker costs no case and
duplicates none, reruns skip finished cases, a failing case is reported in its row).

Kept short for CI: each case is at most a few dozen revolutions of the 4 x 10 default FMU
(about 1 ms per revolution), and one LocalCluster of two workers serves the Dask tests."""
import math
import os
import signal

import numpy as np
import pandas as pd
import pytest

import bem
from rotor_sweep import RotorFMU, SweepOptions, TrimFailed, run_case, sweep, trim
from rotor_sweep.onset import THETA0, bisect_step, settled_loads
from rotor_sweep.sweep import RESULT_COLUMNS

CT = 0.0064
# The NASA Langley laser-velocimeter cases (rotor-inflow.md 6.2): mu, V_inf (m/s), shaft (deg)
FORWARD = [(0.15, 28.50, -3.00), (0.23, 43.86, -3.04), (0.35, 66.75, -5.70)]


def trim_cases():
    rows = [{"case": "hover", "V_inf": "0", "CT_target": str(CT)}]
    for mu, v, a in FORWARD:
        rows.append({"case": f"mu{mu}", "V_inf": str(v), "shaft_angle": repr(math.radians(a)),
                     "CT_target": str(CT)})
    rows.append({"case": "hinged_mu0.23", "V_inf": "43.86", "shaft_angle": repr(math.radians(-3.04)),
                 "CT_target": str(CT), "hinged_flap": "true"})
    return rows


def mixed_cases():
    """Trimmed, flown (given controls, Pitt-Peters inflow, another radius) and one that fails
    (V_inf above its declared maximum of 200 m/s)."""
    return trim_cases()[1:3] + [
        {"case": "flown", "V_inf": "43.86", "collective": "0.15", "cyclic_sin": "-0.05",
         "inflow_model": "1", "radius": "0.9"},
        {"case": "too_fast", "V_inf": "250", "CT_target": str(CT)},
    ]


@pytest.fixture(scope="module")
def trimmed(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("trimmed")
    rep = sweep(trim_cases(), str(out), fmu_path, workers=0, progress=False)
    df = pd.read_csv(rep.results_csv).set_index("case")
    print("\n" + df[["CT", "CMx", "CMy", "beta_1c", "beta_1s", "collective", "cyclic_cos",
                     "cyclic_sin", "trim_iterations", "trim_revolutions"]].to_string())
    return df


def test_results_have_the_contract_columns(trimmed):
    for c in RESULT_COLUMNS:
        assert c in trimmed.columns or c == "case"
    assert list(trimmed.index) == ["hover", "mu0.15", "mu0.23", "mu0.35", "hinged_mu0.23"]


def test_forward_flight_trim_meets_the_targets(trimmed):
    """mu 0.15 / 0.23 / 0.35 (and hover): recorded over 4 revolutions after the trim and 4
    settling revolutions, |C_T - target| < 1e-5 and both hub moment coefficients < 1e-6 (the
    trim's own tolerances are 1e-6 and 1e-7, so the margin is what the record may drift)."""
    for case in ["hover", "mu0.15", "mu0.23", "mu0.35"]:
        r = trimmed.loc[case]
        assert bool(r["trim_converged"]), case
        assert abs(r["CT"] - CT) < 1e-5, (case, r["CT"])
        assert abs(r["CMx"]) < 1e-6 and abs(r["CMy"]) < 1e-6, (case, r["CMx"], r["CMy"])
        assert r["trim_iterations"] <= 8
    # the hub-moment trim needs cyclic in forward flight: aft/lateral stick grows with mu
    assert abs(trimmed.loc["mu0.35", "cyclic_sin"]) > abs(trimmed.loc["mu0.15", "cyclic_sin"])


def test_hinged_flap_trim_zero_first_harmonic_flapping(trimmed):
    """hinged_flap: collective and cyclic to C_T with beta_1c = beta_1s = 0 within 0.01 deg
    (blade 1's flap angle over the 4 recorded revolutions); the blade cones (beta_0 > 0)."""
    r = trimmed.loc["hinged_mu0.23"]
    assert bool(r["trim_converged"])
    assert abs(r["CT"] - CT) < 1e-5
    assert abs(r["beta_1c"]) < 0.01 and abs(r["beta_1s"]) < 0.01, (r["beta_1c"], r["beta_1s"])
    # Coning from the Lock number 8: beta_0 = gamma/8 (theta_75 - 4/3 lambda) ~ 3-4 deg
    assert 1.0 < r["beta_0"] < 8.0


def _bem_collective(p, table, n_seg, n_bl, ct_target):
    """Collective of the annulus BEM for C_T = target (secant on the BEM thrust) and the BEM's
    dC_T/dtheta there."""
    ref = p["rho"] * math.pi * p["radius"] ** 2 * (p["Omega"] * p["radius"]) ** 2

    def ct(th):
        return bem.hover_thrust_annular(p, th, table, n_seg, n_bl)[0] / ref
    a, b = math.radians(7.0), math.radians(9.0)
    fa, fb = ct(a) - ct_target, ct(b) - ct_target
    for _ in range(20):
        c = b - fb * (b - a) / (fb - fa)
        a, fa, b, fb = b, fb, c, ct(c) - ct_target
        if abs(fb) < 1e-9:
            break
    h = 1e-3
    return b, (ct(b + h) - ct(b - h)) / (2 * h)


def test_hover_trim_collective_against_annulus_bem(trimmed, unzipped, starts):
    """The trimmed hover collective against the independent annulus blade-element / momentum
    theory of bem.py at the same C_T. The BEM's own agreement with the FMU is 3 % in thrust at a
    given collective (test_fmu_foundation: Peters-He's finite radial expansion against annulus
    momentum, measured 0.6 %); through the BEM's slope dC_T/dtheta that is a collective
    tolerance of 0.03 C_T / (dC_T/dtheta)."""
    n_seg, n_bl = int(starts["n_segments"]), int(starts["n_blades"])
    table = bem.read_table(os.path.join(unzipped, "resources", starts["airfoil_file"]))
    p = {k: starts[k] for k in ("radius", "chord", "root_cutout", "twist", "rho", "speed_of_sound",
                                "Omega")}
    theta_bem, slope = _bem_collective(p, table, n_seg, n_bl, CT)
    theta = trimmed.loc["hover", "collective"]
    tol = 0.03 * CT / slope
    print(f"\nhover trim: collective {math.degrees(theta):.4f} deg, annulus BEM "
          f"{math.degrees(theta_bem):.4f} deg, difference {math.degrees(theta - theta_bem):+.4f} "
          f"deg (tolerance {math.degrees(tol):.3f} deg)")
    assert abs(theta - theta_bem) < tol


def test_hover_power_against_momentum_plus_profile(trimmed, unzipped, starts):
    """Trimmed hover C_P = kappa C_T^1.5/sqrt(2) + sigma C_d0/8 (Leishman, Principles of
    Helicopter Aerodynamics, 3.4). kappa in [1.0, 1.15]: 1 is ideal uniform inflow; the
    Peters-He radial inflow of this twisted blade is near uniform (lambda_m/sqrt(C_T/2) = 1.003)
    and the model has no tip loss, which is most of the usual 1.15. C_d0 from the FMU's own
    table: from CD at alpha = 0 (lowest over the blade's Mach range) to CD at the largest
    angle of attack of the case (highest over the Mach range): the blade's sections run between
    the two."""
    r = trimmed.loc["hover"]
    table = bem.read_table(os.path.join(unzipped, "resources", starts["airfoil_file"]))
    tip_mach = starts["Omega"] * starts["radius"] / starts["speed_of_sound"]
    machs = [m for m in table if m <= tip_mach + 0.1]
    cd_lo = min(bem.coeff(table, "cd", np.array([0.0]), m)[0] for m in machs)
    cd_hi = max(bem.coeff(table, "cd", np.array([math.radians(r["alpha_max"])]), m)[0] for m in machs)
    sigma = r["sigma"]
    lo = 1.0 * r["CT"] ** 1.5 / math.sqrt(2) + sigma * cd_lo / 8
    hi = 1.15 * r["CT"] ** 1.5 / math.sqrt(2) + sigma * cd_hi / 8
    kappa = (r["CP"] - sigma * 0.5 * (cd_lo + cd_hi) / 8) / (r["CT"] ** 1.5 / math.sqrt(2))
    print(f"\nhover power: C_P {r['CP']:.6f}, momentum + profile [{lo:.6f}, {hi:.6f}] "
          f"(C_d0 {cd_lo:.4f}..{cd_hi:.4f}); kappa at the mid C_d0 {kappa:.3f}")
    assert lo < r["CP"] < hi


#: The model's moment-trimmed thrust limit at mu 0.35, NASA shaft angle -5.7 deg (measured by
#: tools/rotor_sweep/diagnostics/thrust_limit.py: the first maximum of C_T over theta_75 with the
#: cyclics trimmed to zero hub moments, C_T 0.009539 at theta_75 = 12.25 deg on a 0.25 deg grid).
CT_SIGMA_LIMIT_MU035 = 0.0977


def test_trim_fails_clearly_beyond_the_thrust_limit(fmu_path):
    """mu 0.35 at C_T/sigma 0.1 with zero hub moments on the rigid rotor is beyond its
    trimmable thrust in this model (moment-trimmed C_T/sigma tops out at 0.0977 at the NASA shaft
    angle, retreating-side stall): TrimFailed with the residuals, not a silent best effort."""
    with RotorFMU(fmu_path, {"V_inf": 66.75, "shaft_angle": math.radians(-5.7)}) as rotor:
        sigma = rotor.reference()["sigma"]
        with pytest.raises(TrimFailed) as e:
            trim(rotor, 0.1 * sigma, max_iter=6)
    assert "did not converge in 6 iterations" in str(e.value)
    # the stall note: the thrust per collective at held moments fell from 0.065 at the start
    # to -0.0035 near the top of the C_T(theta) curve (measured; the note's rule: below a
    # quarter), and the shortfall stays at 1.2e-4 to 1.4e-4 over the last iterations
    assert "thrust no longer rises with collective" in str(e.value)
    # the shortfall is the distance to the limit: C_T 0.00977 wanted, at most 0.00954 reachable
    assert not e.value.result.converged and e.value.result.residuals["CT_error"] < -1e-4


def test_trim_stopped_early_below_the_limit_has_no_stall_note(fmu_path):
    """The stall note is not a blanket label: a reachable target (C_T/sigma 0.075 at mu 0.35)
    stopped after 2 iterations fails with its residuals but without the note (its held thrust
    slope is still close to the start's)."""
    with RotorFMU(fmu_path, {"V_inf": 66.75, "shaft_angle": math.radians(-5.7)}) as rotor:
        sigma = rotor.reference()["sigma"]
        with pytest.raises(TrimFailed) as e:
            trim(rotor, 0.075 * sigma, max_iter=2)
    assert "did not converge in 2 iterations" in str(e.value)
    assert "stall" not in str(e.value)


@pytest.mark.parametrize("ct_sigma", [0.095, 0.096])
def test_trim_converges_just_below_the_thrust_limit(fmu_path, ct_sigma):
    """1.7 % below the measured limit (C_T/sigma 0.096 against 0.0977 with the default stall set,
    diagnostics/thrust_limit.py) and at 0.095 the trim from the default start meets the
    forward-flight targets at its default tolerances: the trim is not what limits the thrust.
    At 0.095 the root lies where one tip section (blade 2, segment 9 of 10, psi about 240 deg)
    first crosses the stall onset; the leading-edge vortex that starts there gathers its forcing
    as alpha_eff passes alpha_ss (src/section/stall/vortex.rs), so the response is continuous
    there (test_loads_continuous_across_a_stall_onset). Measured: 7 iterations at both."""
    with RotorFMU(fmu_path, {"V_inf": 66.75, "shaft_angle": math.radians(-5.7)}) as rotor:
        sigma = rotor.reference()["sigma"]
        res = trim(rotor, ct_sigma * sigma)
    assert res.converged
    # the trim's own default tolerances: 1e-6 on C_T, 1e-7 on the hub moments
    assert abs(res.residuals["CT_error"]) < 1e-6
    assert abs(res.residuals["CMx"]) < 1e-7 and abs(res.residuals["CMy"]) < 1e-7
    # just below the limit, the collective approaches the limit's 12.25 deg
    assert 11.0 < math.degrees(res.controls["collective"]) < 12.25


def test_loads_continuous_across_a_stall_onset(fmu_path):
    """Every load is a continuous function of the inputs at fixed time, also where a section
    first crosses the stall onset. mu 0.35, shaft -5.7 deg, cyclics fixed at the C_T/sigma 0.095
    trim's: from one settled state, the collective is set and 5 revolutions flown; the 5th
    revolution's mean C_T and blade 2 segment 9's C_L at its last point are scanned over
    theta_0 +-1e-4 rad around 0.19975 rad, where that section's first stall crossing (and its
    leading-edge vortex) appears. The window holds the onset: the step of C_T changes there by
    more than 1e-9 (measured 2.3e-8 against a regular 8.2e-8 per 1e-6 rad, whose neighbours agree
    to 1e-12). The largest step is bisected to 1e-9 rad: a jump keeps its size there (measured
    8.3e-7 in C_T and 2.7e-5 in C_L with a vortex started at full strength lev_gain q*), a
    continuous response shrinks with the step. Bound: 5 times the regular slope, i.e.
    |dC_T| < 4e-10 and |dC_L| < 2.5e-8 over 1e-9 rad (the slope near the onset changes by
    less than a factor 2: measured 8.2e-11 and 4.8e-9)."""
    with settled_loads(fmu_path) as loads:
        thetas = np.linspace(THETA0 - 1e-4, THETA0 + 1e-4, 201)
        step = np.diff([loads(t)[0] for t in thetas])
        regular = float(np.median(step))
        k = int(np.argmax(np.abs(step - regular)))
        assert abs(step[k] - regular) > 1e-9, "the scan window no longer holds the stall onset"
        lo, hi, change = bisect_step(loads, thetas[k], thetas[k + 1])
    d_ct, d_cl = np.abs(change)
    slope = regular / (thetas[1] - thetas[0])
    print(f"onset near theta_0 {lo:.9f}: dC_T {d_ct:.2e}, dC_L {d_cl:.2e} over {hi - lo:.0e} rad;"
          f" regular dC_T {slope * (hi - lo):.2e}")
    assert hi - lo < 1.5e-9
    assert d_ct < 5 * abs(slope) * (hi - lo)
    assert d_cl < 2.5e-8


@pytest.mark.parametrize("mu, shaft_deg, ct_sigma", [(0.2, -3.0, 0.1), (0.35, 0.0, 0.09)])
def test_trim_converges_across_a_secondary_stall_threshold(fmu_path, mu, shaft_deg, ct_sigma):
    """mu 0.2, shaft -3 deg, C_T/sigma 0.1 is far below the thrust limit (0.131): the retreating
    side's pitch rate there sits at the secondary-stall pulse's q_crit, and a pulse that started at
    full height made C_T jump by ~1e-5 with the collective (the iterates cycled between theta_75
    8.963 and 8.969 deg with C_T residuals -4.0e-6 / +8.6e-6). The pulse starts in proportion to the
    rate's and the angle's excess over their thresholds (src/section/stall/pulse.rs), so the response is
    continuous to well under the trim's 1e-6 and the trim converges at its default tolerances
    (measured: 4 iterations, C_T residual 1.6e-8; tools/rotor_sweep/diagnostics/README.md
    section 3). Likewise mu 0.35, shaft 0 deg, C_T/sigma 0.09 (5 iterations)."""
    a = math.radians(shaft_deg)
    with RotorFMU(fmu_path, {"V_inf": mu * 190.41434104 / math.cos(a), "shaft_angle": a}) as r:
        res = trim(r, ct_sigma * r.reference()["sigma"], raise_on_failure=False)
    assert res.converged
    # the trim's own default tolerances: 1e-6 on C_T, 1e-7 on the hub moments
    assert abs(res.residuals["CT_error"]) < 1e-6
    assert abs(res.residuals["CMx"]) < 1e-7 and abs(res.residuals["CMy"]) < 1e-7


def test_thrust_limit_is_the_quasi_static_rotor_limit(fmu_path):
    """The thrust limit is the rotor's, not an artefact of the FMU: reduced to quasi-static
    sections and uniform inflow (inflow_model 0, dynamic_stall and unsteady_sections off), the
    FMU's moment-trimmed C_T(theta_75) at mu 0.35 matches an independent blade-element model
    with Glauert inflow and the same static table (diagnostics/qs_bem.py, no shared code), and
    both peak below C_T/sigma 0.1 at theta_75 = 12 deg. Tolerance 0.3 %: the two share segments
    and table, what differs is the FMU's time integration (0.03 % on C_T in stall for a halved
    step) and its 72-sample revolution average against 144 azimuths; measured 0.06 %."""
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools", "rotor_sweep",
                                    "diagnostics"))
    from qs_bem import trimmed_curve
    from thrust_limit import moment_trimmed_curve
    thetas = [11.0, 12.0, 13.0]
    quasi_static = {"inflow_model": 0, "dynamic_stall": False, "unsteady_sections": False}
    fmu = moment_trimmed_curve(fmu_path, 0.35, -5.7, thetas, quasi_static)
    oracle = trimmed_curve(0.35, -5.7, thetas)
    for f, o in zip(fmu, oracle):
        print(f"theta_75 {f[0]:.0f}: C_T/sigma FMU {f[2]:.5f}, blade element {o[2]:.5f}")
        assert f[-1] and o[-1]
        assert abs(f[1] - o[1]) < 3e-3 * o[1]
    for curve in (fmu, oracle):
        assert curve[1][2] > max(curve[0][2], curve[2][2])  # the maximum is at 12 deg
        assert curve[1][2] < 0.1


# ---------------------------------------------------------------------------------------------
# the sweep on Dask distributed
# ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster
    lc = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(lc)
    yield client
    client.close()
    lc.close()


def _results(path):
    return pd.read_csv(path, keep_default_na=False).drop(columns=["wall_s"])


@pytest.fixture(scope="module")
def serial_mixed(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    rep = sweep(mixed_cases(), str(out), fmu_path, workers=0, progress=False)
    return out, rep


def test_failing_case_reported_in_its_row(serial_mixed):
    """V_inf = 250 m/s is outside the FMU's declared range: its row carries the FMU's message
    (naming the variable and the range) and the other cases are complete."""
    _, rep = serial_mixed
    df = pd.read_csv(rep.results_csv, keep_default_na=False).set_index("case")
    assert rep.failed == 1
    msg = df.loc["too_fast", "error"]
    assert "V_inf" in msg and "outside its declared range" in msg, msg
    for c in ["mu0.15", "mu0.23", "flown"]:
        assert df.loc[c, "error"] == "", df.loc[c, "error"]
        assert np.isfinite(float(df.loc[c, "CT"]))
    # the flown case keeps its given controls and is not trimmed
    assert float(df.loc["flown", "collective"]) == 0.15
    assert df.loc["flown", "trim_iterations"] == 0


def test_two_workers_bitwise_equal_to_serial(serial_mixed, fmu_path, cluster, tmp_path):
    """The same cases on a 2-worker LocalCluster give the same results, bit for bit (the FMU is
    deterministic and every case starts from a fresh instance): all columns but wall_s."""
    _, rep = serial_mixed
    par = sweep(mixed_cases(), str(tmp_path), fmu_path, client=cluster, progress=False)
    a, b = _results(rep.results_csv), _results(par.results_csv)
    pd.testing.assert_frame_equal(a, b, check_exact=True)


def test_rerun_skips_finished_cases(serial_mixed, fmu_path):
    """Rerunning into the same folder finds every case's file (same row, FMU and options) and
    runs nothing; a changed row is the only case run again; retry_failed reruns the failed one."""
    out, rep = serial_mixed
    before = {f: os.path.getmtime(os.path.join(out, "cases", f)) for f in os.listdir(out / "cases")}
    again = sweep(mixed_cases(), str(out), fmu_path, workers=0, progress=False)
    assert (again.skipped, again.computed) == (len(mixed_cases()), 0)
    after = {f: os.path.getmtime(os.path.join(out, "cases", f)) for f in os.listdir(out / "cases")}
    assert before == after
    changed = mixed_cases()
    changed[2]["collective"] = "0.16"
    third = sweep(changed, str(out), fmu_path, workers=0, progress=False)
    assert (third.skipped, third.computed) == (len(changed) - 1, 1)
    df = pd.read_csv(third.results_csv).set_index("case")
    assert df.loc["flown", "collective"] == 0.16 and len(df) == len(changed)
    # --retry-failed runs again only the case whose row has an error
    retry = sweep(changed, str(out), fmu_path, workers=0, progress=False, retry_failed=True)
    assert (retry.computed, retry.failed) == (1, 1)


def test_killed_worker_costs_no_case(fmu_path, cluster, tmp_path):
    """SIGKILL one of the two workers while it runs a case: Dask reschedules its tasks on the
    survivor and the nanny's restarted worker; every case is in results.csv exactly once, equal
    to a serial run. The cases are made long enough (60 recorded revolutions, ~0.1-0.2 s) that
    both workers are busy when the first result arrives."""
    opts = SweepOptions(revs=60)
    cases = [{"case": f"c{k}", "V_inf": str(20 + 4 * k), "collective": str(0.12 + 0.004 * k)}
             for k in range(10)]
    killed = []

    def kill_one(row, client):
        if killed:
            return
        busy = {w: ks for w, ks in client.processing().items() if ks}
        assert busy, "no worker busy when the first case finished"
        addr = sorted(busy)[0]
        pid = client.run(os.getpid, workers=[addr])[addr]
        os.kill(pid, signal.SIGKILL)
        killed.append((addr, list(busy[addr])))

    rep = sweep(cases, str(tmp_path / "par"), fmu_path, opts, client=cluster, progress=False,
                on_result=kill_one)
    assert killed and killed[0][1], "the killed worker had no case in flight"
    df = pd.read_csv(rep.results_csv, keep_default_na=False)
    assert sorted(df["case"]) == sorted(c["case"] for c in cases)  # each once
    assert (df["error"] == "").all()
    assert len(os.listdir(tmp_path / "par" / "cases")) == len(cases)
    ser = sweep(cases, str(tmp_path / "ser"), fmu_path, opts, workers=0, progress=False)
    pd.testing.assert_frame_equal(_results(rep.results_csv), _results(ser.results_csv),
                                  check_exact=True)


def test_run_case_history_matches_its_row(fmu_path):
    """With history on, the recorded time history gives back the row's averages (the row is
    the revolution average of exactly these samples)."""
    row = run_case({"case": "h", "V_inf": "30", "collective": "0.14"}, fmu_path,
                   SweepOptions(revs=2, settle_revs=1, history=True))
    h = row["_history"]
    assert len(h["time"]) == 2 * 72
    assert np.mean(h["CT"]) == row["CT"]
    assert max(np.max(h[k]) for k in h if k.startswith("CL[")) == row["CL_max"]


def test_cli_contract(fmu_path, tmp_path):
    """`tools/sweep.sh CASES.csv --out DIR --workers N --revs N --fmu PATH --plots` (run here as
    `python -m rotor_sweep`, what sweep.sh execs): DIR/results.csv has the case columns then the
    contract columns, equal to the API's serial result for the same options, and the three maps."""
    import subprocess
    import sys
    cases = tmp_path / "cases.csv"
    cases.write_text("case,V_inf,shaft_angle,CT_target\nh,0,0,0.0064\nf,43.86,-0.053,0.0064\n")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "rotor_sweep", str(cases), "--out", str(out),
                        "--workers", "1", "--revs", "2", "--fmu", fmu_path, "--plots",
                        "--no-progress"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    df = pd.read_csv(out / "results.csv", keep_default_na=False)
    assert list(df.columns) == ["case", "V_inf", "shaft_angle", "CT_target"] + RESULT_COLUMNS
    api = sweep(str(cases), str(tmp_path / "api"), fmu_path, SweepOptions(revs=2), workers=0,
                progress=False)
    pd.testing.assert_frame_equal(df.drop(columns="wall_s"), _results(api.results_csv),
                                  check_exact=True)
    for name in ("performance_map", "stall_map", "disk_CL", "sweep_maps"):
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    again = subprocess.run([sys.executable, "-m", "rotor_sweep", str(cases), "--out", str(out),
                            "--fmu", fmu_path, "--workers", "0", "--revs", "2", "--no-progress"],
                           capture_output=True, text=True, timeout=120)
    assert again.returncode == 0, again.stderr[-2000:]
    assert "0 run, 2 already done" in again.stdout
