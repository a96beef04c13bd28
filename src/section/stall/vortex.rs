//! The leading-edge vortex at primary stall onset (docs/model.md §3 "Leading-edge vortex", a
//! reconstruction after Beddoes–Leishman): its states, forcing window, right-hand side, exact
//! advance and loads.

use super::events::onset_share;
use super::exact::exact_pair;
use super::params::StallParams;
use super::state::StallEvents;

/// Leading-edge-vortex states (section model only): [Γ_v, χ_v, ξ_v, F_v] — the vortex lift,
/// its distance derivative, the vortex clock (semichords since the vortex started over the
/// chord; negative during the delay) and the forcing recorded at the stall crossing.
pub const N_LEV: usize = 4;

impl StallParams {
    /// The leading-edge-vortex states at rest (no vortex over the chord).
    pub fn lev_rest(&self, x: &mut [f64]) {
        x[0] = 0.0;
        x[1] = 0.0;
        x[2] = self.lev_length;
        x[3] = 0.0;
    }

    /// Starts a vortex at the primary stall crossing with pitch rate q* (per τ): its clock at
    /// −delay and its forcing F_v = lev_gain · q* (zero in the quasi-static limit, so the
    /// vortex cannot move the loads off the static table there).
    pub fn lev_onset(&self, x: &mut [f64], q_star: f64) {
        if self.lev {
            x[2] = -self.lev_delay;
            x[3] = self.lev_gain * self.strength_rate(q_star).max(0.0);
        }
    }

    /// The share of its full forcing lev_gain · q* a vortex whose α_eff has exceeded α_ss by
    /// at most `excess` (rad) gets: linear from 0 to 1 at `lev_onset_deg` (1 for 0).
    #[inline]
    pub fn lev_excess_share(&self, excess: f64) -> f64 {
        onset_share(excess, self.lev_onset_deg)
    }

    /// Starts a vortex at the upward stall crossing recorded in `ev` (q*), α_eff being `excess`
    /// (rad) above α_ss when the crossing is seen and `rate` the pitch rate there (per τ).
    /// With an onset band (`lev_onset_deg` > 0) the forcing starts from nothing and gathers as
    /// the excess grows ([`Self::lev_grow`]); without one it is [`Self::lev_onset`]'s full
    /// lev_gain · q* at once.
    #[inline]
    pub fn lev_start(&self, x: &mut [f64], ev: &mut StallEvents, excess: f64, rate: f64) {
        if !self.lev {
            return;
        }
        self.lev_onset(x, ev.q_star);
        if self.lev_onset_deg > 0.0 {
            x[3] = 0.0;
            ev.lev_excess = 0.0;
            self.lev_grow(x, ev, excess, rate);
        }
    }

    /// A vortex forming or over the chord gathers strength while the excess of α_eff over α_ss
    /// (rad) grows past its largest value since the crossing: F_v += lev_gain · q ·
    /// (v(excess) − v(largest before)), v = [`Self::lev_excess_share`], q the pitch rate of
    /// the step (`rate`, per τ, at most `rate_limit`, not below 0). F_v is then lev_gain
    /// times the rate averaged over the first `lev_onset_deg` of excess: q* for a steady
    /// crossing, and a continuous function of the motion, with nothing for a peak of α_eff
    /// that only just reaches α_ss and the same value whichever step first sees the crossing.
    #[inline]
    pub fn lev_grow(&self, x: &mut [f64], ev: &mut StallEvents, excess: f64, rate: f64) {
        if self.lev && x[2] < self.lev_length && excess > ev.lev_excess {
            let gained = self.lev_excess_share(excess) - self.lev_excess_share(ev.lev_excess);
            ev.lev_excess = excess;
            x[3] += self.lev_gain * self.strength_rate(rate).max(0.0) * gained;
        }
    }

    /// The forcing window w(ξ) of the vortex: the smooth build-up s²(3 − 2s),
    /// s = (ξ + T_d)/T_d, over the delay T_d from the stall crossing (ξ = −T_d), then 1 while
    /// the vortex is over the chord (0 ≤ ξ < T_vl), then 0. The build-up replaces the earlier
    /// step at ξ = 0, whose filtered response put a corner in the lift (Glasgow 05014061 at
    /// 20°): the vortex gathers vorticity from the crossing on, and w is C¹ there and at ξ = 0.
    #[inline]
    pub fn lev_window(&self, xi: f64) -> f64 {
        if xi >= self.lev_length {
            0.0
        } else if xi >= 0.0 {
            1.0
        } else if self.lev_delay > 0.0 && xi > -self.lev_delay {
            let s = (xi + self.lev_delay) / self.lev_delay;
            s * s * (3.0 - 2.0 * s)
        } else {
            0.0
        }
    }

    /// d/dτ of the vortex states: the clock runs at u while the vortex is on the chord or
    /// building up; Γ_v'' = u²ω_v²(F_v w(ξ) − Γ_v) − 2ζ_v ω_v u Γ_v', with the window
    /// w of [`Self::lev_window`] (the vortex feeds lift while it forms and crosses the chord).
    #[inline]
    pub fn lev_rhs(&self, x: &[f64], u: f64, f_d: f64, dx: &mut [f64]) {
        if !self.lev {
            dx[..N_LEV].fill(0.0);
            return;
        }
        let xi = x[2];
        let f = x[3] * self.lev_window(xi);
        let w = self.lev_omega / f_d;
        dx[0] = u * x[1];
        dx[1] = u * (w * w * (f - x[0]) - 2.0 * self.lev_zeta * w * x[1]);
        dx[2] = if xi < self.lev_length { u } else { 0.0 };
        dx[3] = 0.0;
    }

    /// Advances the vortex states over a distance dσ exactly (for a caller with large steps,
    /// like the rotor's [`Self::advance_exact`]): the forcing is a cubic in σ during the
    /// build-up and constant after it, so the step is split where the vortex clock passes 0
    /// and T_vl and each piece is the exact 2 × 2 transition of the deviation from the
    /// polynomial particular solution g_p = f − α f' + (α² − β) f'' + (2αβ − α³) f'''
    /// (α = a/r, β = 1/r: (D² + aD + r)⁻¹ r expanded to third order, exact for a cubic).
    pub fn lev_advance_exact(&self, x: &mut [f64], dsigma: f64, f_d: f64) {
        if !self.lev {
            return;
        }
        let len = self.lev_length;
        if x[2] >= len && x[0] == 0.0 && x[1] == 0.0 {
            // At rest with no vortex over the chord: it stays at rest (the transition of a zero
            // deviation is zero), so the transcendental functions are skipped.
            return;
        }
        let w = self.lev_omega / f_d;
        let (r, a) = (w * w, 2.0 * self.lev_zeta * w);
        let mut left = dsigma;
        while left > 0.0 {
            let xi = x[2];
            let (seg, (p0, dp0), (p1, dp1)) = if xi < 0.0 {
                let seg = left.min(-xi);
                (
                    seg,
                    self.lev_particular(xi, r, a, x[3]),
                    self.lev_particular(xi + seg, r, a, x[3]),
                )
            } else if xi < len {
                (left.min(len - xi), (x[3], 0.0), (x[3], 0.0))
            } else {
                (left, (0.0, 0.0), (0.0, 0.0))
            };
            let (g, c) = exact_pair(x[0] - p0, x[1] - dp0, r, a, seg);
            x[0] = g + p1;
            x[1] = c + dp1;
            if xi < 0.0 && seg >= -xi {
                x[2] = 0.0;
            } else if xi < len {
                x[2] = if seg >= len - xi { len } else { xi + seg };
            }
            left -= seg;
        }
    }

    /// The particular solution (g_p, g_p') of g'' + a g' + r g = r F w(ξ) during the build-up
    /// (−T_d ≤ ξ < 0, where w is the cubic of [`Self::lev_window`]); see
    /// [`Self::lev_advance_exact`].
    fn lev_particular(&self, xi: f64, r: f64, a: f64, force: f64) -> (f64, f64) {
        let d = self.lev_delay;
        if d <= 0.0 {
            return (0.0, 0.0);
        }
        let s = ((xi + d) / d).clamp(0.0, 1.0);
        let f0 = force * s * s * (3.0 - 2.0 * s);
        let f1 = force * 6.0 * s * (1.0 - s) / d;
        let f2 = force * (6.0 - 12.0 * s) / (d * d);
        let f3 = force * -12.0 / (d * d * d);
        let (al, be) = (a / r, 1.0 / r);
        let c2 = al * al - be;
        let c3 = 2.0 * al * be - al * al * al;
        (f0 - al * f1 + c2 * f2 + c3 * f3, f1 - al * f2 + c2 * f3)
    }

    /// Lift gain and moment of the vortex: (Γ_v, −x_cp Γ_v) with the centre of pressure
    /// x_cp = lev_cp · ½(1 − cos(π ξ/T_vl)) aft of the quarter chord (Beddoes–Leishman's
    /// C_P,v form), held at lev_cp once the vortex has passed the trailing edge.
    #[inline]
    pub fn lev_loads(&self, x: &[f64]) -> (f64, f64) {
        if !self.lev {
            return (0.0, 0.0);
        }
        if x[0] == 0.0 {
            // No vortex lift (at rest): nothing to place.
            return (x[0], -0.0 * x[0]);
        }
        let s = (x[2] / self.lev_length).clamp(0.0, 1.0);
        // At the ends of the passage the cosine is exactly ±1: x_cp = 0 and lev_cp, the same
        // bits without the call.
        let x_cp = if s >= 1.0 {
            self.lev_cp
        } else if s <= 0.0 {
            0.0
        } else {
            self.lev_cp * 0.5 * (1.0 - (std::f64::consts::PI * s).cos())
        };
        (x[0], -x_cp * x[0])
    }
}
