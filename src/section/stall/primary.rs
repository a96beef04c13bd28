//! The primary lift and moment stall filters (docs/model.md §3 "Primary lift and moment stall",
//! "Deficiency range"; airloads-2d.md §5.1–5.2): their coefficients, the quasi-static state,
//! the right-hand side of the six stall states, the exact advance over a step and the losses
//! the loads take.

use super::exact::Transition;
use super::params::StallParams;
use super::state::Deficiency;

impl StallParams {
    /// The coefficients (r, a) of the lift and moment filters for a lift deficiency Δ_L and
    /// slow-down f_d (of [`Self::rhs`] and [`Self::advance_exact`]'s transition; a caller that
    /// builds the transition itself, like the rotor's batched advance, takes them from here).
    #[inline]
    pub fn filter_rates(&self, dl: f64, f_d: f64) -> (f64, f64) {
        let d2 = dl * dl;
        let w = (self.r0 + self.r2 * d2) / f_d;
        (w * w, (self.a0 + self.a2 * d2) / f_d)
    }

    /// The lift deficiency at which the deficiency-dependent coefficients are evaluated: Δ_L
    /// held inside ±`deficiency_limit` (Δ_L itself without a limit: the same bits).
    #[inline(always)]
    pub fn coefficient_deficiency(&self, dl: f64) -> f64 {
        let lim = self.deficiency_limit.unwrap_or(f64::INFINITY);
        dl.max(-lim).min(lim)
    }

    /// The primary filters' outputs (Γ_L, Γ_M) as the loads take them: within
    /// `overshoot_limit_lift` / `overshoot_limit_moment` of the deficiencies `d` (unchanged
    /// without limits: the same bits).
    #[inline(always)]
    pub fn held_outputs(&self, gamma_l: f64, gamma_m: f64, d: Deficiency) -> (f64, f64) {
        // Γ itself inside the limit (Δ − (Δ − Γ) is not Γ in floating point), else Δ ∓ limit.
        let held = |gamma: f64, delta: f64, limit: Option<f64>| match limit {
            Some(l) => {
                let lag = delta - gamma;
                if lag > l {
                    delta - l
                } else if lag < -l {
                    delta + l
                } else {
                    gamma
                }
            }
            None => gamma,
        };
        (
            held(gamma_l, d.lift, self.overshoot_limit_lift),
            held(gamma_m, d.moment, self.overshoot_limit_moment),
        )
    }

    /// The forcing terms (E_L, E_M) of the lift and moment filters for deficiencies `d`:
    /// E_L = e₂ Δ̂_L³/3, E_M = e_M2 Δ̂_L² Δ_M (at rest φ = −E), Δ̂_L the deficiency of
    /// [`Self::coefficient_deficiency`].
    #[inline(always)]
    pub fn equilibrium_offsets(&self, d: Deficiency) -> (f64, f64) {
        let dl = self.coefficient_deficiency(d.lift);
        (self.e2 * dl.powi(3) / 3.0, self.e_m2 * dl * dl * d.moment)
    }

    /// The quasi-static state for deficiencies `d`: Γ = Δ, dΓ/dσ = 0 ⇒ φ = −E; no pulse.
    pub fn quasi_static_state(&self, d: Deficiency, _u: f64, x: &mut [f64]) {
        let (el, em) = self.equilibrium_offsets(d);
        (x[0], x[2], x[4]) = self.quasi_static_outputs(d);
        x[1] = if self.lift_stall { -el } else { 0.0 };
        x[3] = if self.moment_stall { -em } else { 0.0 };
        x[5] = 0.0;
    }

    /// The filter outputs (Γ_L, Γ_M, Γ_s) of [`Self::quasi_static_state`].
    #[inline(always)]
    pub fn quasi_static_outputs(&self, d: Deficiency) -> (f64, f64, f64) {
        (
            if self.lift_stall { d.lift } else { 0.0 },
            if self.moment_stall { d.moment } else { 0.0 },
            0.0,
        )
    }

    /// d/dτ of the six stall states [Γ_L, φ_L, Γ_M, φ_M, Γ_s, χ_s] for deficiencies `d`, pulse
    /// forcing `f_s`, speed ratio u and filter slow-down f_d.
    ///
    /// The second state of each pair is a derivative in the distance coordinate σ (dσ = u dτ):
    /// φ = dΓ/dσ − E, χ_s = dΓ_s/dσ. Then Γ' = u(φ + E), φ' = u[−a(φ + E) − r(Γ − Δ)] and
    /// Γ_s' = u χ_s, χ_s' = u[ω_s²(F_s − Γ_s) − 2ζ_s ω_s χ_s]. This is §5.1's system exactly for
    /// u > 0 (its ψ = Γ' − uE is u φ), but it carries no (u'/u) term, so it stays regular when
    /// the free stream passes through zero — §5.1's form, with ψ as a state, is singular there
    /// (found by the low-speed test; the fix is ours, recorded in docs/model.md).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn rhs(
        &self,
        x: &[f64],
        d: Deficiency,
        f_s: f64,
        u: f64,
        _u_rate: f64,
        f_d: f64,
        dx: &mut [f64],
    ) {
        let (r, a) = self.filter_rates(d.lift, f_d);
        // One filter pair (Γ, φ) toward the deficiency δ with offset e; at rest when switched off.
        let pair = |on: bool, gamma: f64, phi: f64, delta: f64, e: f64| {
            if on {
                let gs = phi + e;
                (u * gs, u * (-a * gs - r * (gamma - delta)))
            } else {
                (0.0, 0.0)
            }
        };
        let (el, em) = self.equilibrium_offsets(d);
        (dx[0], dx[1]) = pair(self.lift_stall, x[0], x[1], d.lift, el);
        (dx[2], dx[3]) = pair(self.moment_stall, x[2], x[3], d.moment, em);
        if self.secondary_stall {
            let w = self.pulse_omega / f_d;
            dx[4] = u * x[5];
            dx[5] = u * (w * w * (f_s - x[4]) - 2.0 * self.pulse_zeta * w * x[5]);
        } else {
            dx[4] = 0.0;
            dx[5] = 0.0;
        }
    }

    /// [`Self::losses`] with the secondary-stall lift replaced by a convected vortex lift g
    /// (the rotor's radial coupling, rotor-inflow.md §4.3).
    #[inline]
    pub fn losses_with_vortex(&self, x: &[f64], g: f64) -> (f64, f64) {
        self.losses_from(x[0], x[2], g)
    }

    /// Lift and moment stall losses (Γ_L + Γ_s, Γ_M + κ_Ms Γ_s) from the state.
    #[inline]
    pub fn losses(&self, x: &[f64]) -> (f64, f64) {
        self.losses_from(x[0], x[2], x[4])
    }

    /// [`Self::losses`] with the primary filters' outputs held within the overshoot limits of
    /// the deficiencies `d` ([`Self::held_outputs`]), as the loads take them.
    #[inline]
    pub fn losses_at(&self, x: &[f64], d: Deficiency) -> (f64, f64) {
        let (gl, gm) = self.held_outputs(x[0], x[2], d);
        self.losses_from(gl, gm, x[4])
    }

    /// [`Self::losses`] from the filter outputs Γ_L, Γ_M and the secondary-stall lift Γ_s.
    #[inline(always)]
    pub fn losses_from(&self, gamma_l: f64, gamma_m: f64, gamma_s: f64) -> (f64, f64) {
        let gs = if self.secondary_stall { gamma_s } else { 0.0 };
        (gamma_l + gs, gamma_m + self.kappa_ms * gs)
    }

    /// Advances the six stall states over a distance dσ = U dt / b with the deficiencies, the
    /// pulse forcing and the coefficients frozen over the step, exactly (each filter pair is a
    /// linear 2×2 system with constant coefficients): stable and accurate for any step, so stiff
    /// filters at high speed do not force small steps on a rotor.
    pub fn advance_exact(&self, x: &mut [f64], d: Deficiency, f_s: f64, dsigma: f64, f_d: f64) {
        let (r, a) = self.filter_rates(d.lift, f_d);
        // Lift and moment filters share (r, a): one transition matrix for both.
        self.apply_primary(x, d, &Transition::new(r, a, dsigma));
        if self.pulse_moves(x, f_s) {
            let (r, a) = self.pulse_rates(f_d);
            self.apply_pulse(x, f_s, &Transition::new(r, a, dsigma));
        }
    }

    /// The lift and moment filters over a step with the transition `m` of their shared (r, a):
    /// each pair's deviation from its equilibrium (Γ = Δ, φ = −E) moves by `m`.
    #[inline]
    pub fn apply_primary(&self, x: &mut [f64], d: Deficiency, m: &Transition) {
        self.apply_primary_offsets(x, d, self.equilibrium_offsets(d), m);
    }

    /// [`Self::apply_primary`] with the forcing terms [`Self::equilibrium_offsets`] of `d`
    /// computed by the caller (the rotor computes them for all sections in a loop that
    /// vectorises).
    #[inline(always)]
    pub fn apply_primary_offsets(
        &self,
        x: &mut [f64],
        d: Deficiency,
        (el, em): (f64, f64),
        m: &Transition,
    ) {
        if self.lift_stall {
            let (g, s) = m.apply(x[0] - d.lift, x[1] + el);
            x[0] = g + d.lift;
            x[1] = s - el;
        }
        if self.moment_stall {
            let (g, s) = m.apply(x[2] - d.moment, x[3] + em);
            x[2] = g + d.moment;
            x[3] = s - em;
        }
    }

    /// Largest filter rate (per unit τ), for explicit step limits.
    pub fn rate_bound(&self, d: Deficiency, u: f64) -> f64 {
        let (r, a) = self.filter_rates(d.lift, 1.0);
        let lev = if self.lev {
            self.lev_omega * (1.0 + self.lev_zeta)
        } else {
            0.0
        };
        (r.sqrt() + a)
            .max(self.pulse_omega * (1.0 + self.pulse_zeta))
            .max(lev)
            * u.abs()
    }
}
