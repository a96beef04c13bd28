//! One blade element in 2-D (airloads-2d.md): attached-flow generalised loads (§2), the
//! Peters–Karunamoorthy–Cao shed wake (§3), yawed flow (§6) and a free stream that varies in time
//! (§7). The state, parameters and right-hand side are plain values; the rotor holds one section
//! per blade segment, the `section` CLI drives one through a prescribed motion
//! ([`oscillating`]).

pub mod attached;
pub mod oscillating;
pub mod shed_wake;
pub mod sweep;

pub use attached::{AttachedLoads, AttachedParams, SectionInputs};
pub use shed_wake::ShedWake;

use crate::airfoil::{AirfoilTable, Coeffs};
use crate::rotor::SectionKinematics;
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
        }
    }

    pub fn n_states(&self) -> usize {
        self.wake.n
    }

    /// W = w̄_0 + ½ w̄_1, the ¾-chord upwash that drives the wake.
    #[inline]
    fn drive(&self, i: &SectionInputs) -> f64 {
        let (w0, w1, _, _) = attached::upwash(&self.attached, i);
        w0 + 0.5 * w1
    }

    /// dz/dτ of the shed-wake states.
    #[inline]
    pub fn rhs(&self, z: &[f64], i: &SectionInputs, dz: &mut [f64]) {
        self.wake.rhs(z, self.drive(i), i.u, dz);
    }

    /// Loads at state z; the drag is the static table at α_eff and the local Mach number.
    pub fn outputs(&self, z: &[f64], i: &SectionInputs) -> SectionOutputs {
        let lambda0 = self.wake.lambda0(z, self.drive(i));
        let l = attached::loads(&self.attached, i, lambda0);
        let cd = self.table.coeffs(l.alpha_eff, self.mach_ref * i.u).cd;
        SectionOutputs {
            cl: l.cl,
            cm: l.cm,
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
/// Returns (ΔC_L, ΔC_M) on the local dynamic pressure. The upwash of §4.1 is
/// w_0 = U(θ − φ) − a b θ̇, w_1 = b θ̇, with ẇ_0 = U̇(θ − φ) + U(θ̇ − φ̇) − a b θ̈.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn rotor_unsteady_increments(
    p: &AttachedParams,
    semichord: f64,
    speed: f64,
    speed_rate: f64,
    alpha: f64,
    theta_dot: f64,
    theta_ddot: f64,
    phi_dot: f64,
) -> (f64, f64) {
    if speed < MIN_SPEED {
        return (0.0, 0.0);
    }
    let (b, u) = (semichord, speed);
    let a = p.pivot_a;
    // Non-dimensional on U (u = 1 at the instant, u' = b U̇/U²): τ-derivatives are (b/U) d/dt.
    let rate = b / u * theta_dot;
    let acc = (b / u) * (b / u) * theta_ddot;
    let u_rate = b * speed_rate / (u * u);
    let w0 = -a * rate; // the α-part of w̄_0 is the quasi-steady lift, kept out of the increment
    let w1 = rate;
    let w0d = u_rate * alpha + (rate - b / u * phi_dot) - a * acc;
    let q = w0 + 0.5 * w1;
    let l0 = 2.0 * PI * p.f_l * q + PI * w0d;
    let l1 = -PI * (p.f_l * q - 0.5 * w1) + PI / 8.0 * acc;
    (l0, (-l1 - 0.5 * l0) / 2.0)
}
