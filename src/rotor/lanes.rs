//! The section kernel's columns ([`Lanes`]): one run of up to [`LANES`] sections of a blade as
//! a structure of arrays, the scratch every pass of `kernel` reads and writes; each blade's
//! harmonics cos/sin(mψ_q) of the evaluation, which the Peters–He forcing reads after the kernel;
//! and, per section, the columns of the evaluation that the rest of the step reads
//! ([`SectionColumns`]), and how a run's lanes go into those and into the outputs' columns
//! ([`Lanes::record_run`], [`Lanes::results_into`]). The workspace holds them.

use super::state::SectionOutputs;
use crate::airfoil::MachSlot;

/// Sections evaluated together (a run of one blade's sections; a blade of more segments is
/// evaluated in several runs).
pub const LANES: usize = 32;

/// Per section (index q·K + j), what the rest of the step reads of the last evaluation — the
/// inflow forcing and flap moment the normal load, the stall layer (`stall_layer`: the filter
/// advance, the events, the vortex convection) the rest — written by the kernel beside the
/// section results, so that the results are written only for the outputs (an evaluation inside a
/// step skips them) and [`Rotor::outputs`](super::Rotor::outputs) can hand them to the caller
/// without a copy. The deficiency, α_ss and slow-down are those of the
/// section's last stall-layer evaluation: the kernel keeps them where the layer is not active
/// (and the section results report them so).
#[derive(Debug, Clone, Default)]
pub struct SectionColumns {
    /// The section's disk-normal load per span (the Peters–He forcing and the flap moment).
    pub(super) f_normal: Vec<f64>,
    pub(super) stall_active: Vec<bool>,
    pub(super) speed: Vec<f64>,
    pub(super) ur: Vec<f64>,
    pub(super) alpha_eff: Vec<f64>,
    pub(super) def_l: Vec<f64>,
    pub(super) def_m: Vec<f64>,
    pub(super) alpha_ss: Vec<f64>,
    pub(super) slow_down: Vec<f64>,
}

impl SectionColumns {
    /// Sized for `n` sections (new sections start from zeros, as a new workspace's results do).
    pub(super) fn resize(&mut self, n: usize) {
        self.stall_active.resize(n, false);
        for c in [
            &mut self.f_normal,
            &mut self.speed,
            &mut self.ur,
            &mut self.alpha_eff,
            &mut self.def_l,
            &mut self.def_m,
            &mut self.alpha_ss,
            &mut self.slow_down,
        ] {
            c.resize(n, 0.0);
        }
    }
}

/// The columns of one run of sections (lane j = segment j0 + j of the blade): scratch that the
/// workspace holds (no lane value survives an evaluation); with them the per-blade harmonics and
/// the per-section columns of the last evaluation.
#[derive(Debug, Clone)]
pub struct Lanes {
    /// Per section, what the rest of the step reads of the last evaluation.
    pub(super) record: SectionColumns,
    /// (cos mψ_q, sin mψ_q), m = 0..=8, of each blade q at this evaluation (`Rotor::trig`):
    /// computed once for the kernel and the Peters–He forcing.
    pub(super) blade_trig: Vec<[(f64, f64); 9]>,
    /// Per section, the α interval of the common grid its last look-up found: a guess for the
    /// next (`GridTable::coeffs_at_hinted`; it changes no result, only the search).
    pub(super) alpha_hint: Vec<u32>,
    /// Per section, the first of the two Mach tables its last look-up bracketed by (a guess
    /// for the next, `GridTable::slot_hinted`).
    pub(super) mach_hint: Vec<u32>,
    // Kinematics (§2).
    pub(super) vi: [f64; LANES],
    pub(super) ut: [f64; LANES],
    pub(super) up: [f64; LANES],
    pub(super) ur: [f64; LANES],
    pub(super) speed: [f64; LANES],
    /// 1/max(U, U_min).
    pub(super) inv_speed: [f64; LANES],
    pub(super) phi: [f64; LANES],
    pub(super) theta: [f64; LANES],
    pub(super) theta_dot: [f64; LANES],
    pub(super) alpha: [f64; LANES],
    /// sin α and cos α (the unsteady terms' flat-plate apparent mass).
    pub(super) sin_alpha: [f64; LANES],
    pub(super) cos_alpha: [f64; LANES],
    pub(super) mach: [f64; LANES],
    /// atan2's lane form is exact here (else the scalar one recomputes φ).
    pub(super) phi_exact: [bool; LANES],
    /// Low-speed blend (0 in reverse flow) and whether the stall layer runs here.
    pub(super) blend: [f64; LANES],
    pub(super) stall: [bool; LANES],
    // The table at this Mach number.
    pub(super) slot: [MachSlot; LANES],
    pub(super) alpha0: [f64; LANES],
    pub(super) lift_slope: [f64; LANES],
    /// f_L = (dC_L/dα)/2π.
    pub(super) f_l: [f64; LANES],
    pub(super) alpha_stall: [f64; LANES],
    pub(super) cm0: [f64; LANES],
    // The stall states of record the section reads (stall lanes only).
    pub(super) reverse: [bool; LANES],
    pub(super) hysteresis: [f64; LANES],
    /// Γ_L, Γ_M, Γ_s of the section's filters.
    pub(super) held_l: [f64; LANES],
    pub(super) held_m: [f64; LANES],
    pub(super) held_s: [f64; LANES],
    pub(super) vortex: [f64; LANES],
    /// The leading-edge vortex's (ΔC_L, ΔC_M).
    pub(super) lev_l: [f64; LANES],
    pub(super) lev_m: [f64; LANES],
    // Attached-flow unsteady increments, the stall layer's angles, the table at the look-up
    // angle, the coefficients and the loads.
    pub(super) d_cl: [f64; LANES],
    pub(super) d_cm: [f64; LANES],
    pub(super) a_eff: [f64; LANES],
    pub(super) look: [f64; LANES],
    pub(super) alpha_ss: [f64; LANES],
    pub(super) slow_down: [f64; LANES],
    pub(super) table_angle: [f64; LANES],
    pub(super) table_cl: [f64; LANES],
    pub(super) table_cd: [f64; LANES],
    pub(super) table_cm: [f64; LANES],
    pub(super) cl: [f64; LANES],
    pub(super) cd: [f64; LANES],
    pub(super) cm: [f64; LANES],
    pub(super) def_l: [f64; LANES],
    pub(super) def_m: [f64; LANES],
    pub(super) f_normal: [f64; LANES],
    pub(super) f_inplane: [f64; LANES],
    /// Swept segments: the radial component of the section's in-plane force (N/m, outboard).
    pub(super) f_radial: [f64; LANES],
    pub(super) m_pitch: [f64; LANES],
}

impl Default for Lanes {
    fn default() -> Self {
        const Z: [f64; LANES] = [0.0; LANES];
        Lanes {
            record: SectionColumns::default(),
            blade_trig: Vec::new(),
            alpha_hint: Vec::new(),
            mach_hint: Vec::new(),
            vi: Z,
            ut: Z,
            up: Z,
            ur: Z,
            speed: Z,
            inv_speed: Z,
            phi: Z,
            theta: Z,
            theta_dot: Z,
            alpha: Z,
            sin_alpha: Z,
            cos_alpha: Z,
            mach: Z,
            phi_exact: [true; LANES],
            blend: Z,
            stall: [false; LANES],
            slot: [MachSlot::default(); LANES],
            alpha0: Z,
            lift_slope: Z,
            f_l: Z,
            alpha_stall: Z,
            cm0: Z,
            reverse: [false; LANES],
            hysteresis: Z,
            held_l: Z,
            held_m: Z,
            held_s: Z,
            vortex: Z,
            lev_l: Z,
            lev_m: Z,
            d_cl: Z,
            d_cm: Z,
            a_eff: Z,
            look: Z,
            alpha_ss: Z,
            slow_down: Z,
            table_angle: Z,
            table_cl: Z,
            table_cd: Z,
            table_cm: Z,
            cl: Z,
            cd: Z,
            cm: Z,
            def_l: Z,
            def_m: Z,
            f_normal: Z,
            f_inplane: Z,
            f_radial: Z,
            m_pitch: Z,
        }
    }
}

impl Lanes {
    /// The run's columns that the rest of the step reads into the per-section record (sections
    /// i0.., lane j = section i0 + j), a loop per column: copies and selects that vectorise
    /// (stored one section at a time inside the totals' loop they were some 3 k instructions of
    /// a step). The stall layer's deficiency, α_ss and slow-down only where it is active
    /// (elsewhere they keep the section's last stall-layer values, which nothing reads there).
    #[inline(always)]
    pub(super) fn record_run(&mut self, i0: usize, m: usize) {
        let r = i0..i0 + m;
        let rec = &mut self.record;
        let on = &self.stall[..m];
        rec.f_normal[r.clone()].copy_from_slice(&self.f_normal[..m]);
        rec.stall_active[r.clone()].copy_from_slice(on);
        rec.speed[r.clone()].copy_from_slice(&self.speed[..m]);
        rec.ur[r.clone()].copy_from_slice(&self.ur[..m]);
        // The five selects in one loop: the lane mask is built once for all of them.
        let (alpha_eff, def_l, def_m, alpha_ss, slow_down) = (
            &mut rec.alpha_eff[r.clone()],
            &mut rec.def_l[r.clone()],
            &mut rec.def_m[r.clone()],
            &mut rec.alpha_ss[r.clone()],
            &mut rec.slow_down[r],
        );
        for j in 0..m {
            let w = on[j];
            alpha_eff[j] = if w { self.a_eff[j] } else { self.alpha[j] };
            def_l[j] = if w { self.def_l[j] } else { def_l[j] };
            def_m[j] = if w { self.def_m[j] } else { def_m[j] };
            alpha_ss[j] = if w { self.alpha_ss[j] } else { alpha_ss[j] };
            slow_down[j] = if w { self.slow_down[j] } else { slow_down[j] };
        }
    }

    /// The run's results into the outputs' columns, a copy per column (after
    /// [`Self::record_run`]: the stall layer's quantities come from the record, so that a section
    /// outside the layer reports its last stall-layer values).
    #[inline(always)]
    pub(super) fn results_into(&self, s: &mut SectionOutputs, i0: usize, m: usize) {
        let r = i0..i0 + m;
        for (dst, src) in [
            (&mut s.ut, &self.ut),
            (&mut s.up, &self.up),
            (&mut s.ur, &self.ur),
            (&mut s.speed, &self.speed),
            (&mut s.phi, &self.phi),
            (&mut s.theta, &self.theta),
            (&mut s.theta_dot, &self.theta_dot),
            (&mut s.alpha, &self.alpha),
            (&mut s.mach, &self.mach),
            (&mut s.cl, &self.cl),
            (&mut s.cd, &self.cd),
            (&mut s.cm, &self.cm),
            (&mut s.f_normal, &self.f_normal),
            (&mut s.f_inplane, &self.f_inplane),
            (&mut s.m_pitch, &self.m_pitch),
        ] {
            dst[r.clone()].copy_from_slice(&src[..m]);
        }
        let rec = &self.record;
        for (dst, src) in [
            (&mut s.alpha_eff, &rec.alpha_eff),
            (&mut s.def_l, &rec.def_l),
            (&mut s.def_m, &rec.def_m),
            (&mut s.alpha_ss, &rec.alpha_ss),
            (&mut s.slow_down, &rec.slow_down),
        ] {
            dst[r.clone()].copy_from_slice(&src[r.clone()]);
        }
        s.stall_active[r.clone()].copy_from_slice(&rec.stall_active[r]);
    }
}
