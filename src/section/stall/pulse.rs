//! The secondary-lift pulse (docs/model.md §3 "Secondary lift stall"; airloads-2d.md §5.3): the
//! onset weights of its force, its window in time and the filter it drives.

use super::events::onset_share;
use super::exact::Transition;
use super::params::StallParams;
use super::state::StallEvents;

impl StallParams {
    /// The share of its full height h_s a pulse started at the pitch rate q* gets: 0 at q_crit,
    /// rising linearly to 1 at q_crit + `pulse_onset_band` (1 above q_crit for a band of 0).
    #[inline]
    pub fn pulse_onset(&self, q_star: f64) -> f64 {
        if self.pulse_onset_band > 0.0 {
            ((q_star - self.q_crit) / self.pulse_onset_band).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// The share of its full force a pulse whose α_eff has exceeded α_ss by at most
    /// `excess` (rad) gets: linear from 0 to 1 at `pulse_onset_deg` (1 for 0).
    #[inline]
    pub fn pulse_excess_share(&self, excess: f64) -> f64 {
        onset_share(excess, self.pulse_onset_deg)
    }

    /// Secondary-pulse forcing F_s at τ.
    #[inline]
    pub fn pulse(&self, ev: &StallEvents, tau: f64) -> f64 {
        if self.secondary_stall && tau >= ev.pulse_start && tau < ev.pulse_end {
            ev.pulse_force
        } else {
            0.0
        }
    }

    /// Secondary-pulse forcing averaged over the step [τ, τ + Δσ): the exact mean of the
    /// window function, so that a pulse that starts or ends inside a step acts for its share of
    /// the step (the pulse timing is then not quantised to the step).
    #[inline]
    pub fn pulse_mean(&self, ev: &StallEvents, tau: f64, dsigma: f64) -> f64 {
        if !self.secondary_stall || ev.pulse_end <= ev.pulse_start {
            return 0.0;
        }
        if dsigma <= 0.0 {
            return self.pulse(ev, tau);
        }
        let lo = tau.max(ev.pulse_start);
        let hi = (tau + dsigma).min(ev.pulse_end);
        if hi > lo {
            ev.pulse_force * (hi - lo) / dsigma
        } else {
            0.0
        }
    }

    /// The coefficients (r, a) = (ω_s², 2ζ_s ω_s) of the secondary-pulse filter with slow-down
    /// f_d, ω_s = pulse_omega / f_d.
    #[inline]
    pub fn pulse_rates(&self, f_d: f64) -> (f64, f64) {
        let w = self.pulse_omega / f_d;
        (w * w, 2.0 * self.pulse_zeta * w)
    }

    /// Whether the pulse filter moves over a step with the mean forcing f_s: it is on and not
    /// at rest at f_s (at rest with no pulse it stays at rest exactly, so the work is skipped).
    #[inline]
    pub fn pulse_moves(&self, x: &[f64], f_s: f64) -> bool {
        self.secondary_stall && (x[4] != f_s || x[5] != 0.0)
    }

    /// The pulse filter over a step with the transition `m` of [`Self::pulse_rates`]: its
    /// deviation from F_s moves by `m` (the caller checks [`Self::pulse_moves`]).
    #[inline]
    pub fn apply_pulse(&self, x: &mut [f64], f_s: f64, m: &Transition) {
        let (g, s) = m.apply(x[4] - f_s, x[5]);
        x[4] = g + f_s;
        x[5] = s;
    }
}
