//! A section driven through a prescribed oscillating-airfoil motion (the `section` CLI, the
//! oracle tests and the identification tool):
//!
//!   α(t) = A0 + A1 sin ωt about x/c = X,   h(t)/b = H sin ωt (down),
//!   U(t) = U0 (1 + λ_V sin(ωt + φ_V)),     k = ω b / U0,  τ = U0 t / b,
//!
//! with an optional sweep Λ (independence principle: the section sees U cos Λ and the
//! normal-plane angle; coefficients are referred back to the total velocity).

use super::stall::StallEvents;
use super::{sweep, Section, SectionInputs};
use crate::integrate::{rk4_step, Rk4Buffers};
use std::f64::consts::PI;

/// The prescribed motion (angles in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    pub alpha_mean: f64,
    pub alpha_amp: f64,
    /// Reduced frequency k = ω b / U0.
    pub k: f64,
    /// Plunge amplitude H = h/b (positive down).
    pub plunge_amp: f64,
    /// Free-stream oscillation λ_V and its phase φ_V.
    pub u_amp: f64,
    pub u_phase: f64,
    /// Sweep angle Λ.
    pub sweep: f64,
}

impl Motion {
    pub fn pitch(alpha_mean: f64, alpha_amp: f64, k: f64) -> Motion {
        Motion {
            alpha_mean,
            alpha_amp,
            k,
            plunge_amp: 0.0,
            u_amp: 0.0,
            u_phase: 0.0,
            sweep: 0.0,
        }
    }

    /// Streamwise α, α', α'' at τ.
    pub fn alpha(&self, tau: f64) -> (f64, f64, f64) {
        self.alpha_from((self.k * tau).sin_cos())
    }

    /// [`Self::alpha`] from (sin kτ, cos kτ).
    #[inline]
    fn alpha_from(&self, (s, c): (f64, f64)) -> (f64, f64, f64) {
        let a1 = self.alpha_amp;
        (
            self.alpha_mean + a1 * s,
            a1 * self.k * c,
            -a1 * self.k * self.k * s,
        )
    }

    /// Section inputs at τ, in the normal plane.
    pub fn inputs(&self, tau: f64) -> SectionInputs {
        self.inputs_at(tau, self.sweep.cos())
    }

    /// [`Self::inputs`] with cos Λ given (the integrator has it once per run). The phase of
    /// the free stream, kτ + φ_V, is kτ itself when φ_V = 0 (x + 0 = x but for the sign of a
    /// zero, which u = 1 + λ_V sin and u' = λ_V k cos do not see), so its sine and cosine are
    /// those of the pitch: one sin_cos a call, with the bits of three (`f64::sin_cos` is
    /// `(sin, cos)`).
    #[inline]
    fn inputs_at(&self, tau: f64, cl: f64) -> SectionInputs {
        let k = self.k;
        let (s, c) = (k * tau).sin_cos();
        let (a, ad, add) = self.alpha_from((s, c));
        let (an, and, andd) = sweep::normal_plane_angle(a, ad, add, cl);
        let (sp, cp) = if self.u_phase == 0.0 {
            (s, c)
        } else {
            (k * tau + self.u_phase).sin_cos()
        };
        let u = 1.0 + self.u_amp * sp;
        let ud = self.u_amp * k * cp;
        SectionInputs {
            alpha: an,
            alpha_rate: and,
            alpha_acc: andd,
            // The plunge velocity normal to the chord is unaffected by sweep; in normal-plane
            // units (U_ref cos Λ) it is scaled by 1/cos Λ, as is every τ-rate below.
            plunge_rate: self.plunge_amp * k * c / cl,
            plunge_acc: -self.plunge_amp * k * k * s / (cl * cl),
            u,
            u_rate: ud,
            sweep: self.sweep,
        }
        .normal_time(cl)
    }
}

impl SectionInputs {
    /// Rescales a streamwise-τ description to the normal-plane reference speed U_ref cos Λ:
    /// τ_n = τ cos Λ, so d/dτ_n = (1/cos Λ) d/dτ. The speed ratio u stays U/U0 (the section's
    /// reference speed is U0 cos Λ and its actual speed U cos Λ).
    fn normal_time(mut self, cos_sweep: f64) -> SectionInputs {
        let f = 1.0 / cos_sweep;
        self.alpha_rate *= f;
        self.alpha_acc *= f * f;
        self.u_rate *= f;
        self
    }
}

/// One output row (the CSV columns of the `section` CLI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub t_over_t: f64,
    pub tau: f64,
    pub alpha: f64,
    pub u_ratio: f64,
    pub cl: f64,
    pub cm: f64,
    pub cd: f64,
    pub cl_static: f64,
    pub cm_static: f64,
    pub alpha_eff: f64,
    /// Generalised lift L̄_0 on ρU0²b (normal plane), for the Isaacs normalisation.
    pub l0: f64,
}

/// Integrates the section through `cycles` cycles, writing `steps_per_cycle` rows per cycle
/// (plus the initial row). RK4 in τ_n with sub-steps small enough for the wake eigenvalues.
pub fn run(section: &Section, m: &Motion, cycles: usize, steps_per_cycle: usize) -> Vec<Row> {
    let cl_sweep = m.sweep.cos();
    let period = 2.0 * PI / m.k; // in streamwise τ
    let dtau = period / steps_per_cycle as f64;
    let u_max = 1.0 + m.u_amp.abs();
    // RK4 is stable for |λ|Δτ ≲ 2.8; keep a margin of 5 for accuracy on the fastest wake mode.
    let n = section.n_states();
    // The RK4 stages ask for the inputs at repeated times (the two midpoint stages, the end of
    // a sub-step that starts the next one, the step's end for the row and the next step's rate
    // bound): the memo computes them once per distinct τ (same argument, same bits).
    let mut memo = InputsMemo::new(m, cl_sweep);
    let mut z = section.initial_state(&memo.at(0.0));
    // The stall filters stiffen with the deficiency: bound their rate over the cycle's angles.
    let rho = (0..=16)
        .map(|k| section.rate_bound(&z, &memo.at(period * k as f64 / 16.0)))
        .fold(section.wake.spectral_radius(), f64::max)
        .max(1e-12);
    let sub = ((dtau * cl_sweep * u_max * rho) / 0.5).ceil().max(1.0) as usize;
    let h = dtau / sub as f64;
    let mut buf = Rk4Buffers::new(n);
    let mut ev = StallEvents::default();
    let mut rows = Vec::with_capacity(cycles * steps_per_cycle + 1);
    let total = cycles * steps_per_cycle;
    let row = |tau: f64, i: &SectionInputs, z: &[f64], ev: &StallEvents| {
        let o = section.outputs(z, i, ev);
        let (a, _, _) = m.alpha(tau);
        let st = section.table.coeffs(a, section.mach_ref * i.u);
        Row {
            t_over_t: tau / period,
            tau,
            alpha: a,
            u_ratio: i.u,
            cl: sweep::refer_to_total(o.cl, cl_sweep),
            cm: sweep::refer_to_total(o.cm, cl_sweep),
            cd: sweep::refer_to_total(o.cd, cl_sweep),
            cl_static: st.cl,
            cm_static: st.cm,
            alpha_eff: o.alpha_eff,
            l0: o.l0,
        }
    };
    rows.push(row(0.0, &memo.at(0.0), &z, &ev));
    for step in 0..total {
        // The filters stiffen with the deficiency, and 17 samples of the cycle at the initial
        // state can miss its largest value (a steep post-stall drop crossed between samples):
        // RK4 then diverges. Check the bound at this step's state and inputs and sub-step more
        // where it needs it (never less than the cycle's count, so steps where the global count
        // suffices are unchanged).
        let tau0 = step as f64 * dtau;
        let rho_here = section
            .rate_bound(&z, &memo.at(tau0))
            .max(section.rate_bound(&z, &memo.at(tau0 + dtau)));
        let sub_here = ((dtau * cl_sweep * u_max * rho_here) / 0.5).ceil().max(1.0) as usize;
        let (sub, h) = if sub_here > sub {
            (sub_here, dtau / sub_here as f64)
        } else {
            (sub, h)
        };
        for s in 0..sub {
            let tau = tau0 + s as f64 * h;
            // The section runs in normal-plane reduced time τ_n = τ cos Λ; the stall events are
            // updated after each accepted sub-step (crossings located to the sub-step).
            let evc = ev;
            rk4_step(
                &mut z,
                tau * cl_sweep,
                h * cl_sweep,
                &mut buf,
                |tn, zs, dz| section.rhs(zs, &memo.at(tn / cl_sweep), &evc, tn, dz),
            );
            let t1 = tau + h;
            section.update_events(&mut z, &memo.at(t1), &mut ev, t1 * cl_sweep);
        }
        let t_end = (step + 1) as f64 * dtau;
        rows.push(row(t_end, &memo.at(t_end), &z, &ev));
    }
    rows
}

/// The section inputs of the last τ asked for: [`Motion::inputs`] is a pure function of τ, so
/// a repeated τ (compared bit for bit) returns the stored value.
struct InputsMemo<'a> {
    motion: &'a Motion,
    cos_sweep: f64,
    tau_bits: Option<u64>,
    inputs: SectionInputs,
}

impl<'a> InputsMemo<'a> {
    fn new(motion: &'a Motion, cos_sweep: f64) -> Self {
        InputsMemo {
            motion,
            cos_sweep,
            tau_bits: None,
            inputs: SectionInputs::default(),
        }
    }

    #[inline]
    fn at(&mut self, tau: f64) -> SectionInputs {
        if self.tau_bits != Some(tau.to_bits()) {
            self.inputs = self.motion.inputs_at(tau, self.cos_sweep);
            self.tau_bits = Some(tau.to_bits());
        }
        self.inputs
    }
}

/// Complex first-harmonic amplitude (re, im) of `f` over the last full cycle of `rows`, for a
/// signal written as Re(X e^{ikτ}).
pub fn first_harmonic(
    rows: &[Row],
    steps_per_cycle: usize,
    k: f64,
    f: impl Fn(&Row) -> f64,
) -> (f64, f64) {
    let last = &rows[rows.len() - 1 - steps_per_cycle..rows.len() - 1];
    let n = last.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for r in last {
        let (s, c) = (k * r.tau).sin_cos();
        re += f(r) * c;
        im -= f(r) * s;
    }
    (2.0 * re / n, 2.0 * im / n)
}
