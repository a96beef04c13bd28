"""Wind-tunnel trim of the FMU: collective and both cyclics to a thrust coefficient with zero
revolution-averaged hub roll and pitch moments (rigid, hingeless blades), or with zero
first-harmonic flapping (`hinged_flap`, the articulated rotor's trim).

Method (damped quasi-Newton):
  * residuals are revolution averages over `avg_revs` revolutions after `settle_revs`
    revolutions at the new controls, continuing from the previous state (no restart);
  * the Jacobian is a forward difference taken from ONE settled state: fmi2GetFMUstate once,
    then for each control restore that state, perturb the control by `fd_step` and fly the same
    settle + average revolutions as the base run (whose end state is kept as well, so that the
    iteration continues from the unperturbed flight);
  * between Jacobians, Broyden's rank-one update (Broyden 1965, "good" form);
  * the step is limited to `max_step` rad per control and halved (from the saved state) while
    it does not reduce the tolerance-weighted residual norm; after a failed step search the
    Jacobian is taken again by differences;
  * not converged within `max_iter` iterations -> TrimFailed (the result is attached), never a
    silent best effort.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .fmu import RotorFMU

#: Lift-curve slope used only for the starting collective (thin aerofoil, per rad).
START_LIFT_SLOPE = 5.73


class TrimFailed(RuntimeError):
    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


@dataclass
class TrimResult:
    controls: dict
    residuals: dict
    converged: bool
    iterations: int
    revolutions: int
    jacobians: int
    target: str
    history: list = field(default_factory=list)
    message: str = ""


def start_controls(ref: dict, ct_target: float, twist_free: bool = True) -> dict:
    """The default start: collective from blade-element/momentum theory at 0.75 R,
    theta_75 = 6 C_T/(sigma a) + 3/2 lambda (Johnson, Helicopter Theory, 5-1; lambda from
    Glauert's momentum theory at the case's mu and shaft angle), cyclics zero."""
    mu, lf = ref["mu"], ref["lambda_f"]
    li = math.sqrt(ct_target / 2) if ct_target > 0 else 0.0
    for _ in range(50):
        s = math.hypot(mu, lf + li)
        li = ct_target / (2 * s) if s > 0 else li
    lam = lf + li
    # forward flight: theta_75 from C_T/sigma = a/4 [ (2/3)(1 + 3/2 mu^2) theta_75 - lambda ]
    theta = (4 * ct_target / (ref["sigma"] * START_LIFT_SLOPE) + lam) * 1.5 / (1 + 1.5 * mu * mu)
    return {"collective": theta, "cyclic_cos": 0.0, "cyclic_sin": 0.0}


class _Evaluator:
    """Residuals of the trim target over settle + average revolutions."""

    def __init__(self, rotor: RotorFMU, ct_target, hinged, settle_revs, avg_revs):
        self.rotor, self.target, self.hinged = rotor, ct_target, hinged
        self.settle, self.avg = int(settle_revs), int(avg_revs)
        self.ref = rotor.reference()
        names = ["CT", "hub_roll_moment", "hub_pitch_moment", "azimuth"]
        if hinged:
            names.append("flap_angle[1]")
        self.vr = rotor.vrs(names)
        self.revs = 0

    def __call__(self, u: np.ndarray) -> np.ndarray:
        r = self.rotor
        r.set(**dict(zip(RotorFMU.CONTROLS, map(float, u))))
        r.run(self.settle)
        x = r.run(self.avg, self.vr)
        self.revs += self.settle + self.avg
        return self.residual(x)

    def residual(self, x: np.ndarray) -> np.ndarray:
        ct = x[:, 0].mean() - self.target
        if self.hinged:
            psi, beta = x[:, 3], x[:, 4]
            # first harmonics over whole revolutions: beta = b0 + b1c cos psi + b1s sin psi
            return np.array([ct, 2 * np.mean(beta * np.cos(psi)), 2 * np.mean(beta * np.sin(psi))])
        m = self.ref["moment_ref"]
        return np.array([ct, x[:, 1].mean() / m, x[:, 2].mean() / m])

    def named(self, f: np.ndarray) -> dict:
        if self.hinged:
            return {"CT_error": f[0], "beta_1c": f[1], "beta_1s": f[2]}
        return {"CT_error": f[0], "CMx": f[1], "CMy": f[2]}


def held_thrust_slope(jac) -> float | None:
    """dC_T/dtheta_0 with the two other residuals held at zero (the Schur complement of the
    3 x 3 Jacobian), or None if the cyclic block is singular."""
    a, b, c, d = jac[0, 0], jac[0, 1:], jac[1:, 0], jac[1:, 1:]
    try:
        return float(a - b @ np.linalg.solve(d, c))
    except np.linalg.LinAlgError:
        return None


def trim(rotor: RotorFMU, ct_target: float, *, start: dict | None = None, tol_ct: float = 1e-6,
         tol_moment: float = 1e-7, tol_flap: float = math.radians(1e-3), settle_revs: int = 2,
         avg_revs: int = 1, fd_step: float = 1e-3, max_iter: int = 15,
         max_step: float = math.radians(3.0), raise_on_failure: bool = True) -> TrimResult:
    """Trim `rotor` (an initialised RotorFMU with the flight condition set) to `ct_target`.

    Rigid blades: C_T = target, C_Mx = C_My = 0 (hub moments over rho pi R^2 (Omega R)^2 R).
    `hinged_flap` true: C_T = target, beta_1c = beta_1s = 0 (blade 1's flap angle over whole
    revolutions). Converged when every residual is within its tolerance; the rotor is left at
    the trimmed controls after the converged evaluation."""
    hinged = bool(rotor.get("hinged_flap"))
    ev = _Evaluator(rotor, ct_target, hinged, settle_revs, avg_revs)
    tol = np.array([tol_ct, tol_flap if hinged else tol_moment, tol_flap if hinged else tol_moment])
    if start is None:
        start = start_controls(ev.ref, ct_target)
    u = np.array([float(start.get(c, rotor.get(c))) for c in RotorFMU.CONTROLS])

    def weighted(f):
        return float(np.linalg.norm(f / tol))

    f = ev(u)
    history = [(u.copy(), f.copy())]
    jac = None
    last_jac = None
    first_jac = None
    fresh = False  # the Jacobian was just taken by differences (not yet Broyden-updated)
    jacobians = 0
    it = 0
    converged = bool(np.all(np.abs(f) < tol))
    while not converged and it < max_iter:
        it += 1
        if jac is None:
            # One settled state S: the base run and every perturbed run start from it and fly
            # the same settle + average revolutions, so the differences see the same transient.
            s = rotor.save()
            f = ev(u)
            after_base = rotor.save()
            jac = np.empty((3, 3))
            for c in range(3):
                rotor.restore(s)
                up = u.copy()
                up[c] += fd_step
                jac[:, c] = (ev(up) - f) / fd_step
            rotor.restore(after_base)
            rotor.release(s)
            rotor.release(after_base)
            jacobians += 1
            last_jac = jac.copy()
            if first_jac is None:
                first_jac = jac.copy()
            fresh = True
            if np.all(np.abs(f) < tol):
                converged = True
                break
        try:
            du = -np.linalg.solve(jac, f)
        except np.linalg.LinAlgError:
            break
        big = np.max(np.abs(du))
        if big > max_step:
            du *= max_step / big
        here = rotor.save()
        alpha, accepted = 1.0, False
        for _ in range(4):
            u_try = u + alpha * du
            f_try = ev(u_try)
            if weighted(f_try) < weighted(f):
                accepted = True
                break
            rotor.restore(here)
            alpha *= 0.5
        if not accepted and not fresh:
            # The Broyden model is stale: difference again from the current state.
            rotor.release(here)
            jac = None
            continue
        if not accepted:
            # Even a fresh Jacobian gives no descent (transient-limited near the solution, or
            # strongly nonlinear in stall): take the smallest step to move on.
            f_try = ev(u_try)
        rotor.release(here)
        slow = weighted(f_try) > 0.5 * weighted(f)
        s_step, y = u_try - u, f_try - f
        jac = jac + np.outer(y - jac @ s_step, s_step) / float(s_step @ s_step)
        fresh = False
        if slow:
            # Less than halving the residual: the secant model has lost the curvature (stall);
            # take the Jacobian by differences again at the next iterate.
            jac = None
        u, f = u_try, f_try
        history.append((u.copy(), f.copy()))
        converged = bool(np.all(np.abs(f) < tol))

    result = TrimResult(controls=dict(zip(RotorFMU.CONTROLS, map(float, u))),
                        residuals={k: float(v) for k, v in ev.named(f).items()},
                        converged=converged, iterations=it, revolutions=ev.revs,
                        jacobians=jacobians, target="flapping" if hinged else "hub moments",
                        history=history)
    if not converged:
        worst = ", ".join(f"{k} {v:.3g}" for k, v in result.residuals.items())
        result.message = (f"trim to CT {ct_target} ({result.target}) did not converge in {it} "
                          f"iterations ({ev.revs} revolutions): residuals {worst}")
        if last_jac is not None and f[0] < -tol[0]:
            # Short of thrust at the rotor's stall thrust limit (diagnostics/thrust_limit.py
            # measures it): the thrust per collective with the other two targets held (Schur
            # complement of the difference Jacobian) no longer positive, or below a quarter of its
            # value at the start (the top of the C_T(theta) curve, which the iterates circle), or
            # the thrust shortfall not halved over the last three iterations.
            held_now, held_start = held_thrust_slope(last_jac), held_thrust_slope(first_jac)
            flat = held_now is not None and (held_now <= 0 or (
                held_start is not None and held_start > 0 and held_now < 0.25 * held_start))
            stuck = len(history) >= 4 and abs(f[0]) > 0.5 * abs(history[-4][1][0])
            if flat or stuck:
                result.message += ("; thrust no longer rises with collective at the trimmed "
                                   "moments/flapping (stall): the target is beyond the "
                                   "rotor's trimmable thrust at this condition")
        if raise_on_failure:
            raise TrimFailed(result.message, result)
    return result
