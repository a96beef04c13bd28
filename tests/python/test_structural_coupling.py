"""Coupling to a structural blade model through the `--structural-inputs` FMU, in fmpy: each
blade is a rigid blade on a torsion spring at the root (pitch-link flexibility), written here,
with the feathering axis a distance e behind the quarter chord, so that lift and pitching moment
twist it:

    I_f theta'' + c_f theta' + k_f theta = sum_j (m_pitch[q,j] + e f_normal[q,j]) dr[j]

The structural model sends twist_elastic[q,j] = theta_q and twist_rate[q,j] = theta'_q to every
segment of blade q, the FMU sends back the loads (staggered, one communication step of lag).
"""
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

Q, K = 4, 10
OMEGA = 221.27
REV = 2 * np.pi / OMEGA
N_PER_REV = 180
H = REV / N_PER_REV
E = 0.1 * 0.06604           # feathering axis 10 % chord behind c/4 (m)
OMEGA_F = 4.3 * OMEGA       # torsion frequency, 4.3/rev (rad/s)
K_F = 60.0                  # torsion spring (N m/rad): about 1 deg of twist at 8 deg collective
I_F = K_F / OMEGA_F ** 2
C_F = 2 * 0.3 * np.sqrt(K_F * I_F)  # 30 % of critical damping


class Rotor:
    def __init__(self, md, d, name, **start):
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.f = FMU2Slave(guid=md.guid, unzipDirectory=d,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.f.instantiate()
        self.f.setupExperiment(startTime=0.0)
        self.f.enterInitializationMode()
        self.f.setReal([self.vr[k] for k in start], list(start.values()))
        self.f.exitInitializationMode()
        seg = [(q, j) for q in range(1, Q + 1) for j in range(1, K + 1)]
        self.tw = [self.vr[f"twist_elastic[{q},{j}]"] for q, j in seg]
        self.rate = [self.vr[f"twist_rate[{q},{j}]"] for q, j in seg]
        self.m = [self.vr[f"m_pitch[{q},{j}]"] for q, j in seg]
        self.fn = [self.vr[f"f_normal[{q},{j}]"] for q, j in seg]
        self.dr = np.array(self.f.getReal([self.vr[f"dr[{j}]"] for j in range(1, K + 1)]))
        self.t = 0.0

    def set_motion(self, theta, rate):
        self.f.setReal(self.tw, list(np.repeat(theta, K)))
        self.f.setReal(self.rate, list(np.repeat(rate, K)))

    def loads(self):
        m = np.array(self.f.getReal(self.m)).reshape(Q, K)
        fn = np.array(self.f.getReal(self.fn)).reshape(Q, K)
        return m, fn

    def moment(self):
        m, fn = self.loads()
        return ((m + E * fn) * self.dr).sum(axis=1)

    def step(self):
        self.f.doStep(currentCommunicationPoint=self.t, communicationStepSize=H)
        self.t += H

    def close(self):
        self.f.terminate()
        self.f.freeInstance()


def structure_step(theta, rate, moment):
    """One communication step of the torsion springs with the moment held: exact solution of
    the damped oscillator with constant forcing (the structural side adds no integration error)."""
    wn, z = OMEGA_F, C_F / (2 * np.sqrt(K_F * I_F))
    wd = wn * np.sqrt(1 - z * z)
    x_eq = moment / K_F
    x0, v0 = theta - x_eq, rate
    e = np.exp(-z * wn * H)
    c, s = np.cos(wd * H), np.sin(wd * H)
    x = e * (x0 * c + (v0 + z * wn * x0) / wd * s)
    v = e * (v0 * c - (z * wn * v0 + wn * wn * x0) / wd * s)
    return x + x_eq, v


def couple(md, d, revs, **start):
    r = Rotor(md, d, "coupled", **start)
    theta, rate = np.zeros(Q), np.zeros(Q)
    hist = []
    for _ in range(revs * N_PER_REV):
        theta, rate = structure_step(theta, rate, r.moment())
        r.set_motion(theta, rate)
        r.step()
        hist.append((theta.copy(), rate.copy(), *r.loads()))
    return r, hist


def test_static_aeroelastic_equilibrium_in_hover(structural_fmu):
    """Hover: the loop converges to the static aeroelastic twist theta* with k theta* = M(theta*),
    and the loads there are those of the rigid rotor with the collective raised by theta*
    (the same motion prescribed directly through the rigid pitch input)."""
    path, md, d = structural_fmu
    collective = np.radians(8.0)
    r, hist = couple(md, d, 8, collective=collective)
    theta = hist[-1][0]
    spread = np.ptp([h[0] for h in hist[-N_PER_REV:]], axis=0).max()
    resid = np.abs(K_F * theta - r.moment()).max() / (K_F * np.abs(theta).max())
    print(f"\nhover: static twist {np.degrees(theta).round(4)} deg, last-revolution spread "
          f"{np.degrees(spread):.2e} deg, equilibrium residual {resid:.2e}")
    assert spread < 1e-6 and resid < 1e-4
    assert np.ptp(theta) < 1e-9 and np.radians(0.5) < theta[0] < np.radians(2.0)  # axisymmetric, nose-up
    thrust_coupled = r.f.getReal([r.vr["thrust"]])[0]
    rigid = Rotor(md, d, "rigid", collective=collective + theta[0])
    rigid.step()
    thrust_rigid = rigid.f.getReal([rigid.vr["thrust"]])[0]
    print(f"thrust: coupled {thrust_coupled:.4f} N, rigid with collective + twist {thrust_rigid:.4f} N")
    # The converged twist is known to the loop's residual (1e-4 of theta*, ~1e-6 rad), whose
    # effect on the thrust is a few 1e-6 relative.
    assert abs(thrust_coupled / thrust_rigid - 1) < 1e-4
    r.close()
    rigid.close()


def test_torsion_coupling_converges_in_forward_flight(structural_fmu):
    """Forward flight (mu 0.23, NASA case 2 cyclic): the staggered loop settles to a periodic
    twist response (revolution-to-revolution change below 1e-3 of its amplitude, 4 blades
    alike shifted by a quarter revolution), and replaying the recorded twist open loop through
    the same inputs reproduces the coupled loads exactly."""
    path, md, d = structural_fmu
    start = dict(V_inf=43.86, shaft_angle=np.radians(-3.04), collective=np.radians(8.0),
                 cyclic_cos=np.radians(1.52), cyclic_sin=np.radians(-4.13))
    revs = 10
    r, hist = couple(md, d, revs, **start)
    th = np.array([h[0] for h in hist])
    last, prev = th[-N_PER_REV:, 0], th[-2 * N_PER_REV:-N_PER_REV, 0]
    amp = np.ptp(last)
    change = np.abs(last - prev).max() / amp
    shift = np.abs(th[-N_PER_REV:, 1] - np.roll(th[-N_PER_REV:, 0], -N_PER_REV // 4)).max() / amp
    print(f"\nforward flight: twist {np.degrees(last.mean()):.3f} deg mean, {np.degrees(amp):.3f} deg "
          f"peak-to-peak; change over the last revolution {change:.2e}, blade-to-blade {shift:.2e}")
    assert amp > np.radians(0.01)
    assert change < 1e-3
    assert shift < 1e-2
    r.close()
    # Open-loop replay of the recorded motion.
    o = Rotor(md, d, "replay", **start)
    worst = 0.0
    for theta, rate, m, fn in hist:
        o.set_motion(theta, rate)
        o.step()
        m2, fn2 = o.loads()
        worst = max(worst, np.abs(fn2 - fn).max(), np.abs(m2 - m).max())
    print(f"open-loop replay: worst load difference {worst:.2e}")
    assert worst == 0.0
    o.close()


def test_structural_inputs_are_declared(structural_fmu):
    """The contract names, with units and causality input; the default FMU does not have them."""
    path, md, d = structural_fmu
    v = {x.name: x for x in md.modelVariables}
    for name, unit in (("twist_elastic", "rad"), ("twist_rate", "rad/s"), ("v_normal", "m/s"),
                       ("v_inplane", "m/s")):
        for q in range(1, Q + 1):
            for j in range(1, K + 1):
                x = v[f"{name}[{q},{j}]"]
                assert x.causality == "input" and x.unit == unit
    from fmpy.validation import validate_fmu
    assert validate_fmu(path) == []
