//! The stall layer of the section model (airloads-2d.md §5–6), in reference reduced time τ with
//! speed ratio u. Each feature has its own switch.
//!
//! **Primary lift and moment stall** (§5.1–5.2; structure \[P\], coupling \[R\]): ONERA /
//! Ahaus–Peters second-order filters of the static deficiencies, in the explicit first-order form
//! that needs no derivative of the deficiency:
//!
//!   Δ_L = C_L,lin(α_look) − C_L,static(α_look),  C_L,lin = 2π f_L (α_look − α_0)
//!   r = (r_0 + r_2 Δ_L²)²/f_d²,  a = (a_0 + a_2 Δ_L²)/f_d,  E_L = e_2 Δ_L³/3
//!   Γ_L' = ψ_L + u E_L
//!   ψ_L' = (u'/u) Γ_L' − a u Γ_L' − r u² Γ_L + r u² Δ_L − u' E_L
//!
//! (implemented in the equivalent distance-derivative form of [`StallParams::rhs`], which is
//! regular at u = 0)
//!
//! and the same pair for the moment with Δ_M = C_M0 − C_M,static(α_look), the rates of the lift
//! deficiency (Petot's practice) and E_M = e_M2 Δ_L² Δ_M. In the quasi-static limit Γ → Δ, so
//! the loads return to the static table at any angle, including beyond stall.
//!
//! **Secondary lift stall** (§5.3, \[R\]): at the upward crossing α_eff = α_ss with α' > 0 the pitch
//! rate q* is recorded; if q* ≥ q_crit a pulse F_s = v [w h_s + K(q* − q_crit)] acts from
//! τ_i = τ_cross + τ_delay to τ_e = min(τ_i + Δτ, first α_eff < α_end), driving
//! Γ_s'' = u²ω_s²(F_s − Γ_s) − 2ζ_s ω_s u Γ_s' + (u'/u)Γ_s'; the loads get −Γ_s and −κ_Ms Γ_s.
//! A negative h_s is a lift *gain* (the secondary vortex). The onset weights w and v rise linearly
//! from 0 at q_crit to 1 at q_crit + Δq_onset (`pulse_onset_band`), and from 0 to 1 as the
//! largest excess of α_eff over α_ss since the crossing grows to Δα_onset (`pulse_onset_deg`),
//! so the loads are continuous in the inputs at both thresholds (the rate and whether α_eff
//! reaches α_ss). Re-armed after α_eff < α_ss − Δα_rearm.
//!
//! **Static hysteresis** (§5.4, \[R\]): at the stall crossing, H = 1 if q* < q_up, with the weight
//! g(q*) = 1 below q_low, linear to 0 at q_up; on the downstroke (α' < 0) the look-up angle is
//! α_eff + H g Δα_hys, which delays reattachment. H is reset below α_ss − Δα_hys or at the next
//! upward crossing.
//!
//! **Sweep hooks** (§6, \[R\]): α_ss(Λ) = α_ss(0)[1 + k_Λs(1/cos Λ − 1)] by stretching the static
//! table in α (C_static(α · α_ss(0)/α_ss(Λ))), and the stall filters slowed by
//! f_d = 1 + k_Λd(1/cos Λ − 1). Fixed here: §6 says the time constants are *divided* by that
//! factor yet calls the result "a longer effective delay"; dividing the filter *rates* is what
//! gives the longer delay, so that is what is implemented.
//!
//! The layer's files, one part each (docs/model.md §3):
//!
//! - `params`: the parameters [`StallParams`] and their literature defaults;
//! - `state`: the continuous state layout ([`N_STALL`]), the deficiencies ([`Deficiency`]) and
//!   the event state ([`StallEvents`]);
//! - `primary`: the primary lift and moment filters — right-hand side, exact advance, losses;
//! - `events`: the stall crossing, the pulse's start and the static hysteresis latch;
//! - `pulse`: the secondary-lift pulse — its onset weights, window and filter;
//! - `vortex`: the leading-edge vortex ([`N_LEV`] states);
//! - `hooks`: the sweep and Mach hooks on the stall angle and the filter rates;
//! - `exact`: the exact transition of a second-order filter pair ([`Transition`]).

mod events;
mod exact;
mod hooks;
mod params;
mod primary;
mod pulse;
mod state;
mod vortex;

pub use exact::{exact_pair, Transition, CRITICAL_BAND};
pub use params::StallParams;
pub use state::{Deficiency, StallEvents, N_STALL, STALL_STATE_NAMES};
pub use vortex::N_LEV;

#[cfg(test)]
mod tests;
