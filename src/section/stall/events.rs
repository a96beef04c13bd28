//! The stall events (docs/model.md §3 "Secondary lift stall", "Static hysteresis";
//! airloads-2d.md §5.3–5.4): the upward stall crossing, which starts the secondary pulse and
//! latches the static hysteresis, the re-arming, and the hysteresis shift of the look-up angle.

use super::params::StallParams;
use super::state::StallEvents;

/// The share of its full strength an event term (secondary pulse, leading-edge vortex) gets
/// once α_eff has exceeded α_ss by at most `excess` (rad): linear from 0 to 1 over `band_deg`
/// degrees, 1 without a band (0) — the onset that keeps the loads continuous where a stall
/// crossing first appears (docs/model.md §3).
#[inline]
pub(super) fn onset_share(excess: f64, band_deg: f64) -> f64 {
    let band = band_deg.to_radians();
    if band > 0.0 {
        (excess / band).clamp(0.0, 1.0)
    } else {
        1.0
    }
}

impl StallParams {
    /// The pitch rate at which the event strengths are evaluated: q* held at most
    /// `rate_limit` (q* itself without a limit: the same bits).
    #[inline(always)]
    pub fn strength_rate(&self, q_star: f64) -> f64 {
        q_star.min(self.rate_limit.unwrap_or(f64::INFINITY))
    }

    /// The look-up angle shift of the static hysteresis (rad).
    #[inline]
    pub fn hysteresis_shift(&self, ev: &StallEvents, alpha_rate: f64) -> f64 {
        if self.hysteresis && ev.hyst_on && alpha_rate < 0.0 {
            ev.hyst_weight * self.hysteresis_deg.to_radians()
        } else {
            0.0
        }
    }

    /// Updates the event state after an accepted step ending at τ with effective angle α_eff,
    /// pitch rate α' (per τ) and static stall angle α_ss (rad). Crossings are located to the
    /// step (first order in the step size).
    pub fn update_events(
        &self,
        ev: &mut StallEvents,
        tau: f64,
        alpha_eff: f64,
        alpha_rate: f64,
        alpha_ss: f64,
    ) {
        self.update_events_at(ev, tau, tau, alpha_eff, alpha_rate, alpha_ss)
    }

    /// [`Self::update_events`] with the time τ_c at which α_eff crossed α_ss, when the caller has
    /// located it inside the step (the pulse window then starts from the crossing itself).
    #[inline]
    pub fn update_events_at(
        &self,
        ev: &mut StallEvents,
        tau: f64,
        tau_cross: f64,
        alpha_eff: f64,
        alpha_rate: f64,
        alpha_ss: f64,
    ) {
        let above = alpha_eff >= alpha_ss;
        if above && !ev.above && alpha_rate > 0.0 && ev.armed {
            // Upward stall crossing (§5.3 step 1).
            ev.q_star = alpha_rate;
            ev.armed = false;
            if self.secondary_stall && alpha_rate >= self.q_crit {
                ev.pulse_start = tau_cross + self.pulse_delay;
                ev.pulse_end = ev.pulse_start + self.pulse_length;
                ev.pulse_full = self.pulse_onset(alpha_rate) * self.pulse_height
                    + self.pulse_gain * (self.strength_rate(alpha_rate) - self.q_crit);
                ev.pulse_excess = alpha_eff - alpha_ss;
                ev.pulse_force = ev.pulse_full * self.pulse_excess_share(ev.pulse_excess);
                ev.pulses += 1;
            }
            // Static hysteresis latch (§5.4).
            let q = alpha_rate;
            ev.hyst_on = self.hysteresis && q < self.q_up;
            ev.hyst_weight = if q <= self.q_low {
                1.0
            } else if q < self.q_up {
                (self.q_up - q) / (self.q_up - self.q_low)
            } else {
                0.0
            };
        } else if self.secondary_stall
            && tau < ev.pulse_end
            && ev.pulse_end > ev.pulse_start
            && alpha_eff - alpha_ss > ev.pulse_excess
        {
            // A pulse pending or running grows with the excess of α_eff over α_ss.
            ev.pulse_excess = alpha_eff - alpha_ss;
            ev.pulse_force = ev.pulse_full * self.pulse_excess_share(ev.pulse_excess);
        }
        if let Some(end) = self.alpha_end_deg {
            if tau >= ev.pulse_start && tau < ev.pulse_end && alpha_eff < end.to_radians() {
                ev.pulse_end = tau;
            }
        }
        if alpha_eff < alpha_ss - self.rearm_deg.to_radians() {
            ev.armed = true;
        }
        if ev.hyst_on && alpha_eff < alpha_ss - self.hysteresis_deg.to_radians().abs() {
            ev.hyst_on = false;
        }
        ev.above = above;
    }
}
