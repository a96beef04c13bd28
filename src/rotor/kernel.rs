//! The evaluation of every blade section at one instant (rotor-inflow.md §4.1 steps 1–6): the
//! kinematics, the table look-up, the attached-flow unsteady terms, the rotor's stall layer
//! (through [`super::stall_layer`]) and the section loads, summed into the rotor totals. This is
//! the whole cost of a step.

use super::kinematics::{self, Motion, RotorInputs, SectionKinematics};
use super::loads::{self, RotorTotals};
use super::model::Rotor;
use super::params::ElasticInputs;
use super::state::{SectionResult, StallView};
use crate::airfoil::Coeffs;
use crate::section;
use crate::section::stall::{N_LEV, N_STALL};
use std::f64::consts::PI;

/// Low-speed blend of the unsteady section terms: the attached-flow theory needs a moderate
/// section reduced frequency k = Ω b / U. Near the reverse-flow boundary U → 0 and the pitch-rate
/// term b θ̇ / U would grow without bound, so the terms fade out (C¹ smoothstep) between
/// k = 0.5 and k = 0.25, i.e. U from 2Ωb to 4Ωb; below it the section is quasi-steady.
#[inline]
pub fn low_speed_blend(speed: f64, omega_b: f64) -> f64 {
    let x = ((speed - 2.0 * omega_b) / (2.0 * omega_b)).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

impl Rotor {
    /// Evaluates every section at state `x` (kinematics, coefficients, loads) into `sections`,
    /// and returns the rotor totals.
    pub(super) fn eval_sections(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        st: StallView,
        elastic: &ElasticInputs,
        sections: &mut [SectionResult],
    ) -> RotorTotals {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let si = &x[self.layout.inflow..self.layout.inflow + self.layout.n_inflow];
        let (vx, vz) = (inp.v_inplane(), inp.v_through());
        let mut totals = RotorTotals::default();
        let b = 0.5 * g.chord;
        // Per-segment constants as slices of exactly K entries, and each blade's sections as a
        // slice of K: indexing them by j < K needs no bounds check in the loop below.
        let seg = &self.segments;
        let (seg_r, seg_twist, seg_rbar, seg_dr) = (
            &seg.r[..nk],
            &seg.twist[..nk],
            &seg.rbar[..nk],
            &seg.dr[..nk],
        );
        let has_elastic = elastic.twist.len() == nq * nk;
        let omega_b = inp.omega * b;
        for (q, blade) in sections[..nq * nk].chunks_exact_mut(nk).enumerate() {
            let psi = x[self.layout.azimuth] + 2.0 * PI * q as f64 / nq as f64;
            let trig = Self::trig(psi);
            let mut w = [0.0; 64];
            self.blade_weights(si, &trig, &mut w);
            let (beta, beta_dot) = if self.layout.n_flap > 0 {
                (x[self.layout.flap + 2 * q], x[self.layout.flap + 2 * q + 1])
            } else {
                (0.0, 0.0)
            };
            let flap_up = vx * beta * trig[1].0;
            for (j, s) in blade.iter_mut().enumerate() {
                let i = q * nk + j;
                // §2.2: U_P += r β̇ + V_x β cos ψ (flap); structural motion as given.
                let mut motion = Motion {
                    dup: seg_r[j] * beta_dot + flap_up,
                    ..Motion::default()
                };
                if has_elastic {
                    motion.dtheta = elastic.twist[i];
                    motion.dtheta_dot = elastic.twist_rate[i];
                    motion.dup += elastic.v_normal[i];
                    motion.dut = elastic.v_inplane[i];
                }
                s.kin = kinematics::section(
                    inp,
                    vx,
                    vz,
                    trig[1],
                    seg_r[j],
                    seg_twist[j],
                    self.induced_w(&w, j, seg_rbar[j]),
                    self.params.speed_of_sound,
                    &motion,
                );
                s.stall_active = false;
                s.alpha_eff = s.kin.alpha;
                let forward = s.kin.ut > 0.0 && s.kin.alpha.abs() <= 0.5 * PI;
                let w = if forward {
                    low_speed_blend(s.kin.speed, omega_b)
                } else {
                    0.0
                };
                // The table's Mach bracket and derived quantities, once per section.
                let slot = self.grid.slot(s.kin.mach);
                let d = self.grid.derived_at(slot);
                let (d_cl, d_cm) = if self.params.unsteady_sections && w > 0.0 {
                    let (a, m) = self.unsteady_increments(inp, &s.kin, trig[1], vx, &d);
                    (w * a, w * m)
                } else {
                    (0.0, 0.0)
                };
                // The stall filters run only at full speed (w = 1, U ≥ 4Ωb): near the
                // reverse-flow boundary the section is quasi-static and the filters restart from
                // their quasi-static values when it leaves the low-speed zone (the angle there
                // swings through ±90° over a few semichords, where no filter memory is physical).
                match (
                    &self.params.stall,
                    forward && w >= 1.0 && !st.stall.is_empty(),
                ) {
                    (Some(p), true) => self.stall_section(
                        p,
                        s,
                        &d,
                        slot,
                        w * b,
                        (d_cl, d_cm),
                        &st.events[i],
                        &st.stall[i * N_STALL..(i + 1) * N_STALL],
                        st.vortex.get(i).copied(),
                        st.lev.get(i * N_LEV..(i + 1) * N_LEV),
                    ),
                    _ => {
                        s.coeffs = if s.kin.speed < section::MIN_SPEED {
                            Coeffs::default()
                        } else {
                            self.grid.coeffs_at(s.kin.alpha, slot)
                        };
                        s.coeffs.cl += d_cl;
                        s.coeffs.cm += d_cm;
                    }
                }
                s.load = loads::section_load(&s.kin, &s.coeffs, self.params.rho, g.chord);
                totals.add(&s.load, seg_r[j], seg_dr[j], trig[1]);
            }
        }
        totals
    }

    /// Attached-flow unsteady increments (ΔC_L, ΔC_M) of the section model at one segment
    /// (section::rotor_unsteady_increments): pitch rate and apparent mass, with the rates of the
    /// held inputs — U̇_T = Ω V_x cos ψ, θ̈ = −Ω²(θ_1c cos ψ + θ_1s sin ψ). The segment has no
    /// shed-wake states of its own: the rotor inflow model carries the wake
    /// (rotor-inflow.md §4.1, `shed_wake = rotor`). Reverse flow (U_T ≤ 0) stays quasi-steady.
    #[inline]
    pub(super) fn unsteady_increments(
        &self,
        inp: &RotorInputs,
        k: &SectionKinematics,
        trig1: (f64, f64),
        vx: f64,
        d: &crate::airfoil::Derived,
    ) -> (f64, f64) {
        let (c, s) = trig1;
        let ut_dot = inp.omega * vx * c;
        let u2 = k.speed * k.speed;
        let speed_rate = k.ut * ut_dot / k.speed;
        let phi_dot = -k.up * ut_dot / u2;
        let theta_ddot = -inp.omega * inp.omega * (inp.cyclic_cos * c + inp.cyclic_sin * s);
        let p = section::AttachedParams {
            pivot_a: -0.5,
            f_l: d.lift_slope / (2.0 * PI),
            alpha0: d.alpha0,
            cm0: 0.0,
        };
        section::rotor_unsteady_increments(
            &p,
            0.5 * self.params.geometry.chord,
            k.speed,
            speed_rate,
            k.alpha,
            k.theta_dot,
            theta_ddot,
            phi_dot,
        )
    }
}
