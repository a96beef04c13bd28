//! The evaluation of every blade section at one instant (rotor-inflow.md §4.1 steps 1–6): the
//! kinematics, the table look-up, the attached-flow unsteady terms, the rotor's stall layer
//! (through [`super::stall_layer`]) and the section loads, summed into the rotor totals. This is
//! the whole cost of a step.
//!
//! Structure of arrays: the sections of a blade are evaluated a run of up to
//! [`LANES`] at a time, in passes over columns ([`Lanes`]) — the arithmetic passes (kinematics,
//! blend, unsteady terms, stall angles, coefficients, loads) are branch-free loops the compiler
//! vectorises, the data-dependent ones (Mach bracket, α look-up, the stall states of record) are
//! scalar loops of their own. Every lane computes exactly the operations the section did in the
//! one-section-at-a-time loop, in the same order (no fused multiply-add: Rust never contracts),
//! so the results are bit for bit those of that loop (tests/rotor_bitwise.rs). The whole
//! evaluation is compiled for AVX2 and baseline x86-64 and the version chosen once at run time
//! (`multiversion`), so the FMU runs on any x86-64. An AVX-512 version was measured and left
//! out: on this project's Sapphire Rapids machine it made the step 8–11 % slower than AVX2 (same
//! run, alternating; the cause was not isolated — a blade's run of 20 sections is two 8-wide
//! iterations and a masked tail against five 4-wide ones).

use super::fast_math;
use super::kinematics::{self, Motion, RotorInputs, SectionKinematics};
use super::lanes::{Lanes, LANES};
use super::loads::{self, RotorTotals};
use super::model::Rotor;
use super::params::{ElasticInputs, RadialCoupling};
use super::state::{SectionOutputs, StallView};
use super::unsteady_terms::{
    alpha_trig_lanes, low_speed_blend, pitch_sin_cos, unsteady_increments,
};
use crate::airfoil::{wrap_angle, Coeffs};
use crate::rotor::inflow::InflowModel;
use crate::section;
use crate::section::stall::{N_LEV, N_STALL};
use multiversion::multiversion;
use std::f64::consts::PI;

/// The instruction set the kernel runs with on this CPU, for benchmarks and logs: asked of the
/// same `multiversion` dispatch, with the same targets, as the kernel's (not detected again).
pub fn kernel_instruction_set() -> &'static str {
    if selected_has_avx2() {
        "AVX2"
    } else {
        "baseline (no AVX2)"
    }
}

#[multiversion(targets("x86_64+avx2+fma"))]
fn selected_has_avx2() -> bool {
    multiversion::target::selected_target!().supports_feature_str("avx2")
}

/// What every section of one blade shares at the instant.
#[derive(Clone, Copy)]
struct BladeFrame {
    q: usize,
    /// (cos ψ, sin ψ) of the blade.
    trig1: (f64, f64),
    beta_dot: f64,
    /// V_x β cos ψ (flap, §2.2).
    flap_up: f64,
    /// U̇_T = Ω V_x cos ψ and θ̈ = −Ω²(θ_1c cos ψ + θ_1s sin ψ) of the held inputs.
    ut_dot: f64,
    theta_ddot: f64,
    /// (sin, cos) of the blade pitch θ_0 + θ_1c cos ψ + θ_1s sin ψ (all but the twist and the
    /// structural twist of a section's θ).
    pitch_sc: (f64, f64),
}

/// What every run of sections of one evaluation shares.
#[derive(Clone, Copy)]
struct Evaluation<'a> {
    inp: &'a RotorInputs,
    st: StallView<'a>,
    elastic: &'a ElasticInputs,
    /// Structural inputs given (else rigid blades).
    has_elastic: bool,
    /// Whether the section results are written (the outputs read them).
    results: bool,
}

/// One run of `m` sections of a blade, from segment `j0`, with the blade's induced-velocity
/// factors `w`.
#[derive(Clone, Copy)]
struct Run<'a> {
    ev: &'a Evaluation<'a>,
    frame: &'a BladeFrame,
    w: &'a [f64; 64],
    j0: usize,
    m: usize,
}

/// Evaluates every section at state `x` (kinematics, coefficients, loads) into `sections`, and
/// returns the rotor totals: [`Rotor::eval_sections_lanes`] compiled per instruction set (the
/// version is chosen at the first call and cached; everything below is inlined into it).
#[multiversion(targets("x86_64+avx2+fma"))]
pub(super) fn eval_sections(
    rotor: &Rotor,
    inp: &RotorInputs,
    x: &[f64],
    st: StallView,
    elastic: &ElasticInputs,
    sections: &mut SectionOutputs,
    lanes: &mut Lanes,
) -> RotorTotals {
    rotor.eval_sections_lanes(inp, x, st, elastic, sections, lanes, true)
}

impl Rotor {
    /// The kernel, for the per-instruction-set entry points ([`eval_sections`] and `stepping`'s
    /// right-hand side) to inline; the section results into `sections` only if `results` (the
    /// outputs read them; a step needs the columns of `lanes.record` alone).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn eval_sections_lanes(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        st: StallView,
        elastic: &ElasticInputs,
        sections: &mut SectionOutputs,
        lanes: &mut Lanes,
        results: bool,
    ) -> RotorTotals {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let si = &x[self.layout.inflow..self.layout.inflow + self.layout.n_inflow];
        let vx = inp.v_inplane();
        let mut totals = RotorTotals::default();
        let ev = Evaluation {
            inp,
            st,
            elastic,
            has_elastic: elastic.twist.len() == nq * nk,
            results,
        };
        lanes.blade_trig.resize(nq, [(0.0, 0.0); 9]);
        lanes.record.resize(nq * nk);
        lanes.alpha_hint.resize(nq * nk, 0);
        lanes.mach_hint.resize(nq * nk, 0);
        // Every blade's harmonics first, in a loop of their own: each is a chain of dependent
        // multiplications, and the chains of the blades overlap there (inside the blade loop
        // each waited for the one before).
        for (q, t) in lanes.blade_trig.iter_mut().enumerate() {
            let psi = x[self.layout.azimuth] + 2.0 * PI * q as f64 / nq as f64;
            *t = Self::trig(psi);
        }
        for q in 0..nq {
            let trig = lanes.blade_trig[q];
            let mut w = [0.0; 64];
            self.blade_weights(si, &trig, &mut w);
            // A rigid blade stands at its precone (0 on a flat hub), a hinged one at its flap
            // state (β measured from the disk plane, precone included).
            let (beta, beta_dot) = if self.layout.n_flap > 0 {
                (x[self.layout.flap + 2 * q], x[self.layout.flap + 2 * q + 1])
            } else {
                (g.precone, 0.0)
            };
            let (c, s) = trig[1];
            let frame = BladeFrame {
                q,
                trig1: trig[1],
                beta_dot,
                flap_up: vx * beta * c,
                ut_dot: inp.omega * vx * c,
                theta_ddot: -inp.omega * inp.omega * (inp.cyclic_cos * c + inp.cyclic_sin * s),
                pitch_sc: pitch_sin_cos(inp.collective + inp.cyclic_cos * c + inp.cyclic_sin * s),
            };
            let mut j0 = 0;
            while j0 < nk {
                let m = (nk - j0).min(LANES);
                // The run with its length known at compile time for the common blade sizes: the
                // passes then have constant trip counts, so LLVM sees that the columns they read
                // and write do not overlap (with a run-time length it compares every pair of
                // columns before each loop: some 1 500 instructions a run, callgrind).
                // The same operations either way.
                let run = Run {
                    ev: &ev,
                    frame: &frame,
                    w: &w,
                    j0,
                    m,
                };
                match m {
                    20 => self.eval_run::<20>(&run, sections, lanes, &mut totals),
                    10 => self.eval_run::<10>(&run, sections, lanes, &mut totals),
                    LANES => self.eval_run::<LANES>(&run, sections, lanes, &mut totals),
                    _ => self.eval_run::<0>(&run, sections, lanes, &mut totals),
                }
                j0 += m;
            }
        }
        totals
    }

    /// One run of `m` sections of a blade, from segment j0 (M > 0: m = M, known at compile time):
    /// the passes over the columns, then the totals in segment order (the sum's rounding as
    /// before) and the results.
    #[inline(always)]
    fn eval_run<const M: usize>(
        &self,
        run: &Run,
        sections: &mut SectionOutputs,
        lanes: &mut Lanes,
        totals: &mut RotorTotals,
    ) {
        let Run {
            ev,
            frame,
            w,
            j0,
            m,
        } = *run;
        let Evaluation {
            inp,
            st,
            elastic,
            has_elastic,
            results,
        } = *ev;
        let m = if M > 0 { M } else { m };
        let nk = self.params.geometry.n_segments;
        let q = frame.q;
        let run = j0..j0 + m;
        self.induced_lanes(w, run.clone(), lanes);
        match (has_elastic, self.swept) {
            (true, false) => {
                self.kinematics_lanes::<true, false>(inp, frame, elastic, run.clone(), lanes)
            }
            (false, false) => {
                self.kinematics_lanes::<false, false>(inp, frame, elastic, run.clone(), lanes)
            }
            (true, true) => {
                self.kinematics_lanes::<true, true>(inp, frame, elastic, run.clone(), lanes)
            }
            (false, true) => {
                self.kinematics_lanes::<false, true>(inp, frame, elastic, run.clone(), lanes)
            }
        }
        self.blend_lanes(inp, st, j0, m, lanes);
        self.table_slot_lanes(st, j0, q * nk + j0, m, lanes);
        self.angle_lanes(frame, has_elastic, q * nk + j0, j0, m, lanes);
        self.lookup_lanes(j0, q * nk + j0, m, lanes);
        self.coefficient_lanes(st, q * nk + j0, j0, m, lanes);
        // The totals in segment order (the sum's rounding as before).
        for j in 0..m {
            let k = j0 + j;
            let load = loads::SectionLoad {
                f_normal: lanes.f_normal[j],
                f_inplane: lanes.f_inplane[j],
                m_pitch: lanes.m_pitch[j],
            };
            if self.swept {
                totals.add_offset(
                    &load,
                    lanes.f_radial[j],
                    self.segments.sweep_offset[k],
                    self.segments.r[k],
                    self.segments.dr[k],
                    frame.trig1,
                );
            } else {
                totals.add(&load, self.segments.r[k], self.segments.dr[k], frame.trig1);
            }
        }
        // The columns the rest of the step reads, then (for the outputs) the results.
        let i0 = q * nk + j0;
        lanes.record_run(i0, m);
        if results {
            lanes.results_into(sections, i0, m);
        }
    }

    /// Induced velocity at the run's segments from the blade factors w ([`Self::blade_weights`]):
    /// for Peters–He Σ_i w_i φ_i(r̄_k), summed over the states in order for every segment.
    #[inline(always)]
    fn induced_lanes(&self, w: &[f64; 64], run: std::ops::Range<usize>, l: &mut Lanes) {
        let m = run.len();
        let vi = &mut l.vi[..m];
        match &self.params.inflow {
            InflowModel::Uniform(_) => vi.fill(w[0]),
            InflowModel::PittPeters(_) => {
                for (v, rb) in vi.iter_mut().zip(&self.segments.rbar[run]) {
                    *v = w[0] + rb * w[1];
                }
            }
            InflowModel::PetersHe(_) => {
                let nk = self.params.geometry.n_segments;
                let n = self.harmonic.len();
                vi.fill(-0.0); // the start value of an f64 sum
                for (i, wi) in w[..n].iter().enumerate() {
                    let row = &self.shape_t[i * nk..(i + 1) * nk][run.clone()];
                    for (v, phi) in vi.iter_mut().zip(row) {
                        *v += phi * wi;
                    }
                }
            }
        }
    }

    /// Blade-element kinematics of the run (rotor-inflow.md §2): [`kinematics::element_flow`] at
    /// every lane (U_P + (r − e R) β̇ + V_x β cos ψ with flap or precone, + the structural
    /// velocities), then φ (the lane form of atan2) and α.
    #[inline(always)]
    fn kinematics_lanes<const ELASTIC: bool, const SWEPT: bool>(
        &self,
        inp: &RotorInputs,
        f: &BladeFrame,
        e: &ElasticInputs,
        run: std::ops::Range<usize>,
        l: &mut Lanes,
    ) {
        let m = run.len();
        let nk = self.params.geometry.n_segments;
        let (vx, vz) = (inp.v_inplane(), inp.v_through());
        let inv_a_inf = 1.0 / self.params.speed_of_sound;
        let r = &self.segments.r[run.clone()];
        // U_P of the flapping blade: (r − e R) β̇ about the offset hinge.
        let arm = &self.flap_arm[run.clone()];
        let twist = &self.segments.twist[run.clone()];
        let at = f.q * nk + run.start..f.q * nk + run.end;
        // Rigid blades read zeros (the motion a rigid blade adds is +0.0, as before).
        let zeros = [0.0; LANES];
        let (e_tw, e_twr, e_vn, e_vi) = if ELASTIC {
            (
                &e.twist[at.clone()],
                &e.twist_rate[at.clone()],
                &e.v_normal[at.clone()],
                &e.v_inplane[at],
            )
        } else {
            (&zeros[..m], &zeros[..m], &zeros[..m], &zeros[..m])
        };
        for j in 0..m {
            let mut dup = arm[j] * f.beta_dot + f.flap_up;
            if ELASTIC {
                dup += e_vn[j];
            }
            let motion = Motion {
                dtheta: e_tw[j],
                dtheta_dot: e_twr[j],
                dup,
                dut: e_vi[j],
            };
            let k = kinematics::element_flow(
                inp, vx, vz, f.trig1, r[j], twist[j], l.vi[j], inv_a_inf, &motion,
            );
            let (ut, up, speed) = (k.ut, k.up, k.speed);
            l.ut[j] = ut;
            l.up[j] = up;
            l.ur[j] = k.ur;
            l.theta[j] = k.theta;
            l.theta_dot[j] = k.theta_dot;
            l.speed[j] = speed;
            l.phi[j] = fast_math::atan2_lane(up, ut);
            l.phi_exact[j] = fast_math::atan2_lane_exact(up, ut);
            // 1/max(U, U_min), for every term that divides by U (the unsteady terms and the
            // stall layer's angles need U ≥ U_min, where it is 1/U).
            l.inv_speed[j] = 1.0 / speed.max(section::MIN_SPEED);
            l.mach[j] = k.mach;
        }
        if SWEPT {
            self.swept_flow_lanes(run, l);
        }
        // The rare lanes: φ where the lane form does not hold, and α wrapped into [−π, π].
        for j in 0..m {
            if !l.phi_exact[j] {
                l.phi[j] = fast_math::atan2(l.up[j], l.ut[j]);
            }
            l.alpha[j] = wrap_angle(l.theta[j] - l.phi[j]);
        }
    }

    /// Forward flow, the low-speed blend, and whether the stall layer runs at each lane: the
    /// stall filters run only at full speed (w = 1, U ≥ 4Ωb): near the reverse-flow boundary the
    /// section is quasi-static and the filters restart from their quasi-static values when it
    /// leaves the low-speed zone (the angle there swings through ±90° over a few semichords,
    /// where no filter memory is physical).
    #[inline(always)]
    // The lanes' columns and the segments' columns indexed in lockstep.
    #[allow(clippy::needless_range_loop)]
    fn blend_lanes(&self, inp: &RotorInputs, st: StallView, j0: usize, m: usize, l: &mut Lanes) {
        let chord = &self.segments.chord[j0..j0 + m];
        let stall_layer = self.params.stall.is_some() && !st.stall.is_empty();
        for j in 0..m {
            let forward = l.ut[j] > 0.0 && l.alpha[j].abs() <= 0.5 * PI;
            let w = if forward {
                low_speed_blend(l.speed[j], inp.omega * (0.5 * chord[j]))
            } else {
                0.0
            };
            l.blend[j] = w;
            l.stall[j] = stall_layer && forward && w >= 1.0;
        }
    }

    /// The table's Mach bracket and derived quantities, once per section, and the stall states
    /// of record a stall lane reads (scalar: data-dependent searches and loads).
    #[inline(always)]
    // The lanes' columns and the hints indexed in lockstep (as every pass here).
    #[allow(clippy::needless_range_loop)]
    fn table_slot_lanes(&self, st: StallView, j0: usize, first: usize, m: usize, l: &mut Lanes) {
        let hints = &mut l.mach_hint[first..first + m];
        let table = &self.segments.airfoil[j0..j0 + m];
        let (single, g0) = (self.grids.len() == 1, &self.grids[0]);
        for j in 0..m {
            // Each segment's own table (one index per lane, no search; the one table of a
            // blade without a blade file read directly).
            let grid = if single {
                g0
            } else {
                &self.grids[table[j] as usize]
            };
            let slot = grid.slot_hinted(l.mach[j], &mut hints[j]);
            let d = grid.derived_at(slot);
            l.slot[j] = slot;
            l.alpha0[j] = d.alpha0;
            l.lift_slope[j] = d.lift_slope;
            l.alpha_stall[j] = d.alpha_stall;
            l.cm0[j] = d.cm0;
        }
        // f_L = (dC_L/dα)/2π, which the unsteady terms and the stall layer both use (one
        // division per lane, in a loop of its own that vectorises).
        for j in 0..m {
            l.f_l[j] = l.lift_slope[j] / (2.0 * PI);
        }
        let Some(p) = &self.params.stall else { return };
        // The run's slices of the stall states, taken once (not a range computed and checked
        // per lane). A state without stall-layer states (the initial-state solver's evaluations
        // before they exist) has no lane in the stall layer; the vortex and
        // leading-edge-vortex fields are empty where the model has none.
        let events = st.events.get(first..first + m).unwrap_or(&[]);
        let stall = st
            .stall
            .get(first * N_STALL..(first + m) * N_STALL)
            .unwrap_or(&[]);
        let vortex = st.vortex.get(first..first + m);
        let lev = st.lev.get(first * N_LEV..(first + m) * N_LEV);
        let sets = self.section_stall.get(first..first + m);
        for j in 0..m {
            if !l.stall[j] {
                continue;
            }
            let p = sets.map_or(p, |k| &self.params.stall_sets[k[j] as usize]);
            let ev = &events[j];
            let x = &stall[j * N_STALL..(j + 1) * N_STALL];
            l.reverse[j] = ev.reverse;
            l.hysteresis[j] = p.hysteresis_shift(ev, ev.last_rate);
            (l.held_l[j], l.held_m[j], l.held_s[j]) = (x[0], x[2], x[4]);
            l.vortex[j] = vortex.map_or(0.0, |v| v[j]);
            // Leading-edge vortex (section::stall, `lev`): none while the section restarts
            // from reverse flow (the vortex is reset then).
            (l.lev_l[j], l.lev_m[j]) = match lev {
                Some(xl) if !ev.reverse => p.lev_loads(&xl[j * N_LEV..(j + 1) * N_LEV]),
                _ => (0.0, 0.0),
            };
        }
    }

    /// The attached-flow unsteady increments and the stall layer's angles (the look-up angle of
    /// the table per lane).
    #[inline(always)]
    // The lanes' columns and the segments' columns indexed in lockstep.
    #[allow(clippy::needless_range_loop)]
    fn angle_lanes(
        &self,
        f: &BladeFrame,
        elastic: bool,
        first: usize,
        j0: usize,
        m: usize,
        l: &mut Lanes,
    ) {
        let chord = &self.segments.chord[j0..j0 + m];
        if self.params.unsteady_sections {
            alpha_trig_lanes(f.pitch_sc, &self.twist_sc[j0..j0 + m], elastic, m, l);
            for j in 0..m {
                let w = l.blend[j];
                let (a, mm) = unsteady_increments(
                    0.5 * chord[j],
                    l.speed[j],
                    l.inv_speed[j],
                    l.ut[j],
                    l.up[j],
                    (l.sin_alpha[j], l.cos_alpha[j]),
                    l.theta_dot[j],
                    f.ut_dot,
                    f.theta_ddot,
                    l.f_l[j],
                );
                let on = w > 0.0;
                l.d_cl[j] = if on { w * a } else { 0.0 };
                l.d_cm[j] = if on { w * mm } else { 0.0 };
            }
        } else {
            l.d_cl[..m].fill(0.0);
            l.d_cm[..m].fill(0.0);
        }
        let Some(p) = &self.params.stall else {
            l.table_angle[..m].copy_from_slice(&l.alpha[..m]);
            return;
        };
        let sweep = self.params.radial_coupling != RadialCoupling::Off;
        if self.section_stall.is_empty() {
            for j in 0..m {
                self.stall_angle_lane(p, sweep, 0.5 * chord[j], j, l);
            }
        } else {
            // Per-station stall sets: each lane's own (one index per lane).
            let sets = &self.section_stall[first..first + m];
            for j in 0..m {
                let p = &self.params.stall_sets[sets[j] as usize];
                self.stall_angle_lane(p, sweep, 0.5 * chord[j], j, l);
            }
        }
    }

    /// The table at each lane's look-up angle (scalar: the α search, from the interval the
    /// section's last look-up found); none below the minimum speed outside the stall layer.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // the lanes' columns and the hints in lockstep
    fn lookup_lanes(&self, j0: usize, first: usize, m: usize, l: &mut Lanes) {
        let hints = &mut l.alpha_hint[first..first + m];
        let table = &self.segments.airfoil[j0..j0 + m];
        let (single, g0) = (self.grids.len() == 1, &self.grids[0]);
        for j in 0..m {
            let t = if !l.stall[j] && l.speed[j] < section::MIN_SPEED {
                Coeffs::default()
            } else {
                let grid = if single {
                    g0
                } else {
                    &self.grids[table[j] as usize]
                };
                grid.coeffs_at_hinted(l.table_angle[j], l.slot[j], &mut hints[j])
            };
            (l.table_cl[j], l.table_cd[j], l.table_cm[j]) = (t.cl, t.cd, t.cm);
        }
    }

    /// The coefficients (quasi-static table + unsteady terms, or the stall layer's) and the
    /// section loads.
    #[inline(always)]
    // The lanes' columns and the segments' columns indexed in lockstep.
    #[allow(clippy::needless_range_loop)]
    fn coefficient_lanes(&self, st: StallView, first: usize, j0: usize, m: usize, l: &mut Lanes) {
        for j in 0..m {
            l.cl[j] = l.table_cl[j] + l.d_cl[j];
            l.cd[j] = l.table_cd[j];
            l.cm[j] = l.table_cm[j] + l.d_cm[j];
        }
        if let Some(p) = &self.params.stall {
            let with_vortex = !st.vortex.is_empty();
            if self.section_stall.is_empty() {
                for j in 0..m {
                    Self::stall_coefficient_lane(p, with_vortex, j, l);
                }
            } else {
                let sets = &self.section_stall[first..first + m];
                for j in 0..m {
                    let p = &self.params.stall_sets[sets[j] as usize];
                    Self::stall_coefficient_lane(p, with_vortex, j, l);
                }
            }
        }
        let rho = self.params.rho;
        let chord = &self.segments.chord[j0..j0 + m];
        for j in 0..m {
            let kin = SectionKinematics {
                ut: l.ut[j],
                up: l.up[j],
                speed: l.speed[j],
                ..SectionKinematics::default()
            };
            let c = Coeffs {
                cl: l.cl[j],
                cd: l.cd[j],
                cm: l.cm[j],
            };
            let load = loads::section_load(&kin, &c, rho, chord[j]);
            l.f_normal[j] = load.f_normal;
            l.f_inplane[j] = load.f_inplane;
            l.m_pitch[j] = load.m_pitch;
        }
        if self.swept {
            self.swept_load_lanes(j0, m, l);
        }
    }
}
