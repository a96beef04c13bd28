//! One blade element in 2-D (airloads-2d.md): attached-flow generalised loads (§2), the
//! Peters–Karunamoorthy–Cao shed wake (§3), yawed flow (§6) and a free stream that varies in time
//! (§7). The state, parameters and right-hand side are plain values; the rotor holds one section
//! per blade segment, the `section` CLI drives one through a prescribed motion
//! ([`oscillating`]).

pub mod attached;
pub mod kinematics;
pub mod oscillating;
pub mod shed_wake;
pub mod stall;
pub mod sweep;

pub use attached::{AttachedLoads, AttachedParams, SectionInputs};
pub use kinematics::SectionKinematics;
pub use shed_wake::ShedWake;
pub use stall::StallParams;

use crate::airfoil::{AirfoilTable, Coeffs};
use std::f64::consts::PI;

/// Below this resultant speed (m/s) a section carries no load (hub region, Ω → 0;
/// rotor-inflow.md §2.3).
pub const MIN_SPEED: f64 = 1e-6;

/// Quasi-steady coefficients: the static table at (α, M).
#[inline]
pub fn quasi_steady(table: &AirfoilTable, k: &SectionKinematics) -> Coeffs {
    if k.speed < MIN_SPEED {
        return Coeffs::default();
    }
    table.coeffs(k.alpha, k.mach)
}

/// A 2-D section: attached-flow theory with its own shed wake, and the static table for the
/// drag and for the static reference values. Time is τ = U_ref t / b.
#[derive(Debug, Clone)]
pub struct Section {
    pub attached: AttachedParams,
    pub wake: ShedWake,
    pub table: AirfoilTable,
    /// Mach number of U_ref (0 = incompressible; the table is then read at its lowest Mach).
    pub mach_ref: f64,
    /// The dynamic stall layer (§5.1–5.2); None = attached flow only.
    pub stall: Option<StallParams>,
}

/// Outputs of the 2-D section at one instant, on the local dynamic pressure.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SectionOutputs {
    pub cl: f64,
    pub cm: f64,
    pub cd: f64,
    /// Circulatory lift only (without apparent mass).
    pub cl_circ: f64,
    pub alpha_eff: f64,
    pub lambda0: f64,
    /// Generalised loads L̄_0, L̄_1 (on ρU_ref²b).
    pub l0: f64,
    pub l1: f64,
}

impl Section {
    /// A section with `n_states` shed-wake states whose lift slope, zero-lift angle and C_M0
    /// come from `table` at Mach `mach` (f_L = C_lα/2π).
    pub fn from_table(table: AirfoilTable, mach: f64, pivot: f64, n_states: usize) -> Section {
        let d = table.derived(mach);
        Section {
            attached: AttachedParams {
                pivot_a: attached::pivot_to_a(pivot),
                f_l: d.lift_slope / (2.0 * PI),
                alpha0: d.alpha0,
                cm0: d.cm0,
            },
            wake: ShedWake::new(n_states),
            table,
            mach_ref: mach,
            stall: None,
        }
    }

    /// Wake states, then (with stall) the six stall states of [`stall::StallParams::rhs`],
    /// then (with the leading-edge vortex on) the [`stall::N_LEV`] vortex states.
    pub fn n_states(&self) -> usize {
        self.wake.n
            + match &self.stall {
                Some(p) if p.lev => stall::N_STALL + stall::N_LEV,
                Some(_) => stall::N_STALL,
                None => 0,
            }
    }

    /// Offset of the leading-edge-vortex states (with the vortex on).
    #[inline]
    fn lev_offset(&self) -> usize {
        self.wake.n + stall::N_STALL
    }

    /// The attached loads and λ̄_0 at state `x`: the first and last values of
    /// [`Self::attached_and_deficiency`] without its table look-up, for the callers that do
    /// not use the deficiency.
    #[inline]
    fn attached_only(&self, x: &[f64], i: &SectionInputs) -> (AttachedLoads, f64) {
        let lambda0 = self.wake.lambda0(&x[..self.wake.n], self.drive(i));
        (attached::loads(&self.attached, i, lambda0), lambda0)
    }

    /// Attached loads and the static deficiencies at state `x` (look-up angle with the
    /// hysteresis shift, static table stretched by the sweep hook).
    #[inline]
    fn attached_and_deficiency(
        &self,
        x: &[f64],
        i: &SectionInputs,
        ev: &stall::StallEvents,
    ) -> (AttachedLoads, stall::Deficiency, f64) {
        let z = &x[..self.wake.n];
        let lambda0 = self.wake.lambda0(z, self.drive(i));
        let l = attached::loads(&self.attached, i, lambda0);
        let d = match &self.stall {
            Some(p) => {
                // Low-speed blend: as U → 0 the effective angle (a ratio of two vanishing
                // quantities) is meaningless, so the look-up fades to the geometric angle.
                let w = attached::low_speed_weight(i.u);
                let a_eff = w * l.alpha_eff + (1.0 - w) * i.alpha;
                let look = a_eff + p.hysteresis_shift(ev, i.alpha_rate);
                // The sweep hook stretches the table in α; the Mach hook moves only the stall
                // onset of the events (`update_events`), so the quasi-static loads stay the
                // static table at every Mach number.
                let (stretch, _) = p.sweep_factors(i.sweep);
                let a0 = self.attached.alpha0;
                let st = self
                    .table
                    .coeffs(a0 + (look - a0) / stretch, self.mach_ref * i.u);
                let cl_lin = 2.0 * PI * self.attached.f_l * (look - a0);
                stall::Deficiency {
                    lift: cl_lin - st.cl,
                    moment: self.attached.cm0 - st.cm,
                }
            }
            None => stall::Deficiency::default(),
        };
        (l, d, lambda0)
    }

    /// The initial state at the inputs `i`: no wake memory, stall filters at their quasi-static
    /// values (so a run starts on the static table).
    pub fn initial_state(&self, i: &SectionInputs) -> Vec<f64> {
        let mut x = vec![0.0; self.n_states()];
        if let Some(p) = &self.stall {
            let (_, d, _) = self.attached_and_deficiency(&x, i, &stall::StallEvents::default());
            p.quasi_static_state(d, i.u, &mut x[self.wake.n..]);
            if p.lev {
                let o = self.lev_offset();
                p.lev_rest(&mut x[o..]);
            }
        }
        x
    }

    /// Largest rate of the state equations (per unit τ) for explicit step limits.
    pub fn rate_bound(&self, x: &[f64], i: &SectionInputs) -> f64 {
        let mut r = self.wake.spectral_radius() * i.u.abs();
        if let Some(p) = &self.stall {
            let (_, d, _) = self.attached_and_deficiency(x, i, &stall::StallEvents::default());
            r = r.max(p.rate_bound(d, i.u));
        }
        r
    }

    /// W = w̄_0 + ½ w̄_1, the ¾-chord upwash that drives the wake.
    #[inline]
    fn drive(&self, i: &SectionInputs) -> f64 {
        let (w0, w1, _, _) = attached::upwash(&self.attached, i);
        w0 + 0.5 * w1
    }

    /// Reverse flow (|α| > 90°, the trailing edge leading): the linear theory does not apply;
    /// the section is quasi-steady on the table (rotor-inflow.md §2.3 (b)) and the stall filters
    /// hold their values until the flow is forward again.
    #[inline]
    pub fn reverse_flow(i: &SectionInputs) -> bool {
        crate::airfoil::wrap_angle(i.alpha).abs() > std::f64::consts::FRAC_PI_2
    }

    /// d/dτ of the state at reference time τ: shed-wake states, then the stall filters.
    #[inline]
    pub fn rhs(
        &self,
        x: &[f64],
        i: &SectionInputs,
        ev: &stall::StallEvents,
        tau: f64,
        dx: &mut [f64],
    ) {
        let n = self.wake.n;
        self.wake.rhs(&x[..n], self.drive(i), i.u, &mut dx[..n]);
        if Self::reverse_flow(i) {
            dx[n..].fill(0.0);
            return;
        }
        if let Some(p) = &self.stall {
            let (_, d, _) = self.attached_and_deficiency(x, i, ev);
            let (_, f_d) = p.hook_factors(i.sweep, self.mach_ref * i.u);
            p.rhs(
                &x[n..],
                d,
                p.pulse(ev, tau),
                i.u,
                i.u_rate,
                f_d,
                &mut dx[n..],
            );
            if p.lev {
                let o = self.lev_offset();
                p.lev_rhs(&x[o..], i.u, f_d, &mut dx[o..]);
            }
        }
    }

    /// Updates the stall events after an accepted step ending at τ. On the way out of reverse
    /// flow the stall filters restart from their quasi-static values: the flow there is fully
    /// separated (|α| ≈ 90°), and the values held since the entry belong to the other stroke.
    pub fn update_events(
        &self,
        x: &mut [f64],
        i: &SectionInputs,
        ev: &mut stall::StallEvents,
        tau: f64,
    ) {
        let Some(p) = &self.stall else { return };
        let reverse = Self::reverse_flow(i);
        if ev.reverse && !reverse {
            let (_, d, _) = self.attached_and_deficiency(x, i, ev);
            p.quasi_static_state(d, i.u, &mut x[self.wake.n..]);
            if p.lev {
                let o = self.lev_offset();
                p.lev_rest(&mut x[o..]);
            }
        }
        ev.reverse = reverse;
        if reverse {
            return;
        }
        let (l, _) = self.attached_only(x, i);
        // The stall onset of the events: the sweep and the Mach hooks' stretch.
        let (stretch, _) = p.hook_factors(i.sweep, self.mach_ref * i.u);
        let d = self.table.derived(self.mach_ref * i.u);
        let alpha_ss = d.alpha0 + (d.alpha_stall - d.alpha0) * stretch;
        let armed = ev.armed;
        p.update_events(ev, tau, l.alpha_eff, i.alpha_rate, alpha_ss);
        if p.lev {
            let o = self.lev_offset();
            let excess = l.alpha_eff - alpha_ss;
            if armed && !ev.armed {
                // The upward stall crossing just happened: a leading-edge vortex starts, in
                // proportion to how far α_eff is past α_ss.
                p.lev_start(&mut x[o..], ev, excess, i.alpha_rate);
            } else {
                p.lev_grow(&mut x[o..], ev, excess, i.alpha_rate);
            }
        }
    }

    /// Loads at state x; the drag is the static table at α_eff and the local Mach number.
    pub fn outputs(&self, x: &[f64], i: &SectionInputs, ev: &stall::StallEvents) -> SectionOutputs {
        let (l, d, lambda0) = self.attached_and_deficiency(x, i, ev);
        if Self::reverse_flow(i) {
            let st = self.table.coeffs(i.alpha, self.mach_ref * i.u);
            return SectionOutputs {
                cl: st.cl,
                cm: st.cm,
                cd: st.cd,
                cl_circ: st.cl,
                alpha_eff: i.alpha,
                lambda0,
                l0: l.l0,
                l1: l.l1,
            };
        }
        let cd = self.table.cd(l.alpha_eff, self.mach_ref * i.u);
        let n = self.wake.n;
        let (g_l, g_m) = match &self.stall {
            Some(p) if p.lev => {
                let (gl, gm) = p.losses_at(&x[n..], d);
                let (vl, vm) = p.lev_loads(&x[self.lev_offset()..]);
                (gl - vl, gm - vm)
            }
            Some(p) => p.losses_at(&x[n..], d),
            None => (0.0, 0.0),
        };
        SectionOutputs {
            cl: l.cl - g_l,
            cm: l.cm - g_m,
            cd,
            cl_circ: l.cl_circ,
            alpha_eff: l.alpha_eff,
            lambda0,
            l0: l.l0,
            l1: l.l1,
        }
    }
}

/// Attached-flow increments of a rotor blade segment without its own shed wake (the rotor's
/// inflow model carries the wake, rotor-inflow.md §4.1): pitch-rate and apparent-mass terms of
/// §2.1 relative to the quasi-steady lift at α = θ − φ, dimensional kinematics.
///
/// Returns (ΔC_L, ΔC_M) on the local dynamic pressure. The circulatory part is that of §2.1 with
/// the pitch-rate upwash w_0 = −a b θ̇, w_1 = b θ̇ (the α-part of w_0 is the quasi-steady lift,
/// kept out of the increment). The apparent mass is that of a flat plate at any angle
/// (docs/model.md §5, "Apparent mass of the rotor's sections"): the force π ρ b² ẇ_n normal to the
/// chord, with the rate of the chord-normal velocity at midchord w_n = U sin α − a b θ̇,
/// ẇ_n = U̇ sin α + U cos α (θ̇ − φ̇) − a b θ̈; the lift takes its component cos α, the
/// moment about the quarter chord the whole normal force. For small α it is the thin-airfoil
/// form U̇ α + U(θ̇ − φ̇) − a b θ̈ booked as lift.
///
/// `inv_speed` = 1/U, which the caller has (the rotor kernel computes it once per section for
/// every term that divides by U: the divisions were what its lanes waited for);
/// `(sin_alpha, cos_alpha)` = (sin α, cos α), which the kernel forms from quantities at hand.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn rotor_unsteady_increments(
    p: &AttachedParams,
    semichord: f64,
    speed: f64,
    inv_speed: f64,
    speed_rate: f64,
    (sin_alpha, cos_alpha): (f64, f64),
    theta_dot: f64,
    theta_ddot: f64,
    phi_dot: f64,
) -> (f64, f64) {
    if speed < MIN_SPEED {
        return (0.0, 0.0);
    }
    let b = semichord;
    let a = p.pivot_a;
    // Non-dimensional on U (u = 1 at the instant, u' = b U̇/U²): τ-derivatives are (b/U) d/dt.
    let b_u = b * inv_speed;
    let rate = b_u * theta_dot;
    let acc = b_u * b_u * theta_ddot;
    let u_rate = b_u * speed_rate * inv_speed;
    let w0 = -a * rate;
    let w1 = rate;
    // ẇ_n, the rate of the chord-normal velocity at midchord (on U²/b).
    let w0d = u_rate * sin_alpha + cos_alpha * (rate - b_u * phi_dot) - a * acc;
    let q = w0 + 0.5 * w1;
    let circulatory = 2.0 * PI * p.f_l * q;
    // L̄_0 with the whole normal force (the moment's), and the lift with its lift component.
    let l0 = circulatory + PI * w0d;
    let l1 = -PI * (p.f_l * q - 0.5 * w1) + PI / 8.0 * acc;
    let cl = circulatory + PI * w0d * cos_alpha;
    (cl, (-l1 - 0.5 * l0) / 2.0)
}
