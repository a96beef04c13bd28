//! The rotor's side of the inflow model (rotor-inflow.md §3): the induced velocity at each
//! section from the inflow states (precomputed Peters–He shape functions, per-blade trig
//! factors), the Peters–He forcing from the blade loads, and the inflow (and flap) part of the
//! right-hand side.

use super::inflow::{self, mass_flow, InflowModel};
use super::kinematics::RotorInputs;
use super::loads::RotorTotals;
use super::model::Rotor;
use super::params::FlapParams;
use super::workspace::InflowScratch;
use std::f64::consts::PI;

impl Rotor {
    /// Precomputes the Peters–He shape functions at the segment radii.
    pub(super) fn with_inflow_tables(mut self) -> Rotor {
        if let InflowModel::PetersHe(ph) = &self.params.inflow {
            let n = ph.n_states();
            self.harmonic = (0..n)
                .map(|i| {
                    let (r, _, sine) = ph.state(i);
                    (r as usize, sine)
                })
                .collect();
            self.shape = Vec::with_capacity(self.segments.rbar.len() * n);
            self.force_weight = Vec::with_capacity(self.segments.rbar.len() * n);
            let q = self.params.geometry.n_blades;
            let radius = self.params.geometry.radius;
            for (k, &rb) in self.segments.rbar.iter().enumerate() {
                for i in 0..n {
                    let (r, j, _) = ph.state(i);
                    let phi = inflow::peters_he::shape(r, j, rb);
                    self.shape.push(phi);
                    let eps = if r == 0 { 0.5 } else { 1.0 };
                    let forced = (r as usize) < q || self.params.inflow_blade_passage;
                    let w = if forced {
                        eps * phi * self.segments.dr[k] / radius
                    } else {
                        0.0
                    };
                    self.force_weight.push(w);
                }
            }
            let nk = self.segments.rbar.len();
            self.shape_t = (0..n * nk)
                .map(|t| self.shape[(t % nk) * n + t / nk])
                .collect();
        }
        self
    }

    /// Induced velocity (m/s, down) at any station r̄ and azimuth ψ for inflow states `s`
    /// (evaluates the shape functions directly; for post-processing, not the hot path).
    pub fn induced_at(&self, s: &[f64], rbar: f64, psi: f64) -> f64 {
        let trig = Self::trig(psi);
        match &self.params.inflow {
            InflowModel::PetersHe(ph) => (0..ph.n_states())
                .map(|i| {
                    let (r, j, sine) = ph.state(i);
                    let t = if sine {
                        trig[r as usize].1
                    } else {
                        trig[r as usize].0
                    };
                    inflow::peters_he::shape(r, j, rbar) * t * s[i]
                })
                .sum(),
            _ => {
                let mut w = [0.0; 64];
                self.blade_weights(s, &trig, &mut w);
                self.induced_w(&w, 0, rbar)
            }
        }
    }

    /// cos(mψ), sin(mψ) for m = 0..=8 by the angle-addition recurrence (one sin_cos per blade).
    #[inline]
    pub(super) fn trig(psi: f64) -> [(f64, f64); 9] {
        let (s1, c1) = psi.sin_cos();
        let mut t = [(1.0, 0.0); 9];
        for m in 1..9 {
            let (c, s) = t[m - 1];
            t[m] = (c * c1 - s * s1, s * c1 + c * s1);
        }
        t
    }

    /// Per-blade factors of the induced velocity at azimuth ψ (trig = Self::trig(ψ)): for
    /// Peters–He w_i = s_i cos/sin(m_i ψ), so that the induced velocity at segment k is the dot
    /// product of w with the precomputed shape row φ_i(r̄_k) (contiguous, no branch per state);
    /// for the other models w holds (λ_0, λ_1-weight) as used by [`Self::induced_w`]. Inlined
    /// into the kernel (compiled per instruction set; left to itself the compiler kept one
    /// baseline copy).
    #[inline(always)]
    pub(super) fn blade_weights(&self, s: &[f64], trig: &[(f64, f64); 9], w: &mut [f64; 64]) {
        match &self.params.inflow {
            InflowModel::Uniform(_) => w[0] = s[0],
            InflowModel::PittPeters(_) => {
                let (cs, sn) = trig[1];
                w[0] = s[0];
                w[1] = s[1] * sn + s[2] * cs;
            }
            InflowModel::PetersHe(_) => {
                for (i, &(m, sine)) in self.harmonic.iter().enumerate() {
                    let t = if sine { trig[m].1 } else { trig[m].0 };
                    w[i] = s[i] * t;
                }
            }
        }
    }

    /// Induced velocity (m/s, down) at segment k (radius r̄) from the blade factors w.
    #[inline]
    pub(super) fn induced_w(&self, w: &[f64; 64], k: usize, rbar: f64) -> f64 {
        match &self.params.inflow {
            InflowModel::Uniform(_) => w[0],
            InflowModel::PittPeters(_) => w[0] + rbar * w[1],
            InflowModel::PetersHe(_) => {
                let n = self.harmonic.len();
                let row = &self.shape[k * n..(k + 1) * n];
                row.iter().zip(&w[..n]).map(|(a, b)| a * b).sum()
            }
        }
    }

    /// Peters–He forcing τ_d (m/s², §3.4): (ε_m/(πρR²)) Σ_q Σ_k L_qk φ(r̄_k) cos/sin(mψ_q) Δr̄_k,
    /// with the precomputed weights ε_m φ Δr̄ (zero for the harmonics that are not forced).
    #[inline(always)]
    /// `blade_trig` = each blade's harmonics at this evaluation, as the kernel computed them
    /// (`Lanes::blade_trig`).
    /// `f_normal` = each section's disk-normal load per span (`SectionColumns::f_normal`).
    pub(super) fn ph_forcing(
        &self,
        blade_trig: &[[(f64, f64); 9]],
        f_normal: &[f64],
        tau: &mut [f64],
    ) {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let n = self.harmonic.len();
        tau[..n].fill(0.0);
        let c = 1.0 / (PI * self.params.rho * g.radius * g.radius);
        for (q, trig) in blade_trig[..nq].iter().enumerate() {
            // Σ_k L_qk w_ki for each state i (summed over k in order), then one trig factor per
            // state and blade. For the default set (15 states) with the count known at compile
            // time: the 15 sums then stay in registers across the k loop, where with a run-time
            // count they went through memory at every segment (a store-to-load chain; perf put
            // it at the top of the right-hand side). The same operations in the same order.
            let blade = &f_normal[q * nk..(q + 1) * nk];
            let mut acc = [0.0f64; 64];
            match n {
                15 => self.forcing_sums::<15>(blade, &mut acc),
                _ => self.forcing_sums::<0>(blade, &mut acc),
            }
            for i in 0..n {
                let (m, sine) = self.harmonic[i];
                let t = if sine { trig[m].1 } else { trig[m].0 };
                tau[i] += c * acc[i] * t;
            }
        }
    }

    /// acc[i] = Σ_k L_k w_ki over the blade's segments in order, for the n = harmonic count
    /// states (N > 0: n = N, known at compile time).
    #[inline(always)]
    fn forcing_sums<const N: usize>(&self, blade: &[f64], acc: &mut [f64; 64]) {
        if N > 0 {
            let mut sums = [0.0f64; N];
            for (&l, row) in blade.iter().zip(self.force_weight.chunks_exact(N)) {
                for (a, w) in sums.iter_mut().zip(row) {
                    *a += l * w;
                }
            }
            acc[..N].copy_from_slice(&sums);
        } else {
            let n = self.harmonic.len();
            let acc = &mut acc[..n];
            for (&l, row) in blade.iter().zip(self.force_weight.chunks_exact(n)) {
                for (a, w) in acc.iter_mut().zip(row) {
                    *a += l * w;
                }
            }
        }
    }

    /// The aerodynamic flap moment of blade q about its hinge, ∫ (r − e R) L dr
    /// (rotor-inflow.md §2.2; Johnson, *Helicopter Theory*, flap motion with hinge offset;
    /// docs/blades.md "Hub geometry"), from the sections' disk-normal loads per span (index
    /// q·K + k).
    #[inline(always)]
    pub(super) fn blade_flap_moment(&self, f_normal: &[f64], q: usize) -> f64 {
        let nk = self.params.geometry.n_segments;
        (0..nk)
            .map(|k| f_normal[q * nk + k] * self.flap_arm[k] * self.segments.dr[k])
            .sum()
    }

    /// The hinged blade's flap acceleration β̈ from its aerodynamic hinge moment `m` (N m), flap
    /// angle `beta` (from the disk plane) and the rotor speed: the rigid blade about an offset
    /// hinge with a spring relaxed at the precone (docs/blades.md, "Hub geometry"),
    /// I_β β̈ + I_β Ω² (1 + e S_β/I_β) β + K_β (β − β_p) = M.
    #[inline(always)]
    pub(super) fn flap_acceleration(&self, f: &FlapParams, m: f64, beta: f64, omega: f64) -> f64 {
        let stiffness = f.inertia * omega * omega * self.flap_stiffening() + f.spring;
        let precone = self.params.geometry.precone;
        let m = if precone != 0.0 {
            m + f.spring * precone
        } else {
            m
        };
        (m - stiffness * beta) / f.inertia
    }

    /// The vertical force F = ∫ L dr − S_β β̈ (N, up) that the offset hinge of blade q passes to
    /// the hub: the blade's lift less the inertia of its flap acceleration, the mass uniform
    /// outboard of the hinge (docs/blades.md, "Hub geometry"). The centrifugal force runs
    /// through the hinge, in the hub's plane, and has no moment about the shaft's centre.
    pub(super) fn hinge_shear(
        &self,
        f: &FlapParams,
        f_normal: &[f64],
        q: usize,
        beta: f64,
        omega: f64,
    ) -> f64 {
        let nk = self.params.geometry.n_segments;
        let lift: f64 = (0..nk)
            .map(|k| f_normal[q * nk + k] * self.segments.dr[k])
            .sum();
        let m = self.blade_flap_moment(f_normal, q);
        let beta_ddot = self.flap_acceleration(f, m, beta, omega);
        lift - self.flap_first_moment(f.inertia) * beta_ddot
    }

    /// The inflow part of the right-hand side, from the evaluated sections and totals.
    // Always inlined into the right-hand side that `stepping` compiles per instruction set.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn inflow_rhs(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        totals: &RotorTotals,
        dx: &mut [f64],
        f_normal: &[f64],
        blade_trig: &[[(f64, f64); 9]],
        scratch: &mut InflowScratch,
    ) -> bool {
        let l = self.layout;
        dx[l.azimuth] = inp.omega;
        if let Some(f) = &self.params.flap {
            // §2.2: I_b β̈ = ∫ (r − e R) L dr − (I_b Ω² (1 + e S_β/I_b) + K_β) β + K_β β_p,
            // L the blade's disk-normal load.
            let g = &self.params.geometry;
            for q in 0..g.n_blades {
                let m = self.blade_flap_moment(f_normal, q);
                let (b, bd) = (x[l.flap + 2 * q], x[l.flap + 2 * q + 1]);
                dx[l.flap + 2 * q] = bd;
                dx[l.flap + 2 * q + 1] = self.flap_acceleration(f, m, b, inp.omega);
            }
        }
        let p = &self.params;
        let r = p.geometry.radius;
        let tip = self.tip_speed(inp);
        let si = &x[l.inflow..l.inflow + l.n_inflow];
        let dv = &mut dx[l.inflow..l.inflow + l.n_inflow];
        match &p.inflow {
            InflowModel::Uniform(u) => {
                let (d, clamped) = u.rhs(
                    totals.thrust,
                    p.rho,
                    r,
                    inp.v_inplane(),
                    inp.v_through(),
                    si[0],
                    tip,
                );
                dv[0] = d;
                clamped
            }
            InflowModel::PittPeters(pp) => {
                let mf = mass_flow(inp.v_inplane(), inp.v_through(), p.inflow.mean(si), tip);
                let a = p.rho * PI * r.powi(3);
                // C_Ms: more lift on the advancing side (hub roll); C_Mc: more lift at the rear.
                let f = [
                    totals.thrust / a,
                    totals.hub_roll / (a * r),
                    -totals.hub_pitch / (a * r),
                ];
                pp.rhs(si, &f, mf.vt, mf.v, mf.x, r, dv);
                mf.clamped
            }
            InflowModel::PetersHe(ph) => {
                let mf = mass_flow(inp.v_inplane(), inp.v_through(), p.inflow.mean(si), tip);
                self.ph_forcing(blade_trig, f_normal, &mut scratch.tau);
                ph.rhs(si, &scratch.tau, mf.vt, mf.v, mf.x, r, dv, &mut scratch.mat);
                mf.clamped
            }
        }
    }
}
