//! The rotating environment (rotor-inflow.md): Q rigid blades of K segments each, blade-element
//! kinematics, section loads from the section model, an inflow model driven by the blade loads,
//! and the blade/hub integrals.
//!
//! State is a plain value ([`RotorState`]): time and a flat vector `x` laid out by
//! [`StateLayout`] — `x[0]` the azimuth ψ of blade 1 (∫Ω dt), then the inflow states (m/s).
//! [`Rotor::advance`] takes the state in and gives it out, sub-stepping so that no internal step
//! exceeds `max_azimuth_step` of azimuth: one evaluation of the blade sections per internal step
//! (second-order Adams–Bashforth on the inflow states, the stall filters advanced exactly with a
//! mid-step forcing), see [`Rotor::advance`].

pub mod fast_math;
pub mod geometry;
pub mod inflow;
pub mod kinematics;
pub mod loads;

pub use geometry::{GeometryParams, Segments};
pub use kinematics::{Motion, RotorInputs, SectionKinematics};
pub use loads::{RotorTotals, SectionLoad};

use crate::airfoil::{AirfoilTable, Coeffs, GridTable};
use crate::section;
use crate::section::stall::{Deficiency, StallEvents, StallParams, N_STALL};
use inflow::{mass_flow, InflowModel, UniformInflow};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Rotor parameters: geometry, air and numerics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RotorParams {
    pub geometry: GeometryParams,
    /// Air density ρ (kg/m³).
    pub rho: f64,
    /// Speed of sound a∞ (m/s).
    pub speed_of_sound: f64,
    /// Largest internal step in azimuth, Ω Δt (rad). Default 4°: with one evaluation per step,
    /// exact stall filters and stall crossings located inside the step, halving it changes the
    /// revolution-averaged C_T by < 0.05 % even in deep stall (docs/model.md §6, measured).
    pub max_azimuth_step: f64,
    pub inflow: InflowModel,
    /// Add the attached-flow unsteady terms of the section model (pitch rate, apparent mass) to
    /// the quasi-steady table loads; false = purely quasi-steady sections.
    pub unsteady_sections: bool,
    /// Peters–He: force the harmonics m ≥ Q with the raw Q-blade sum. Off by default: for
    /// m ≥ Q the blade sum aliases the blades' own mean load onto a blade-locked inflow (for
    /// m = Q, Σ_q L_q cos(Qψ_q) = cos(Qψ) Σ_q L_q), i.e. the near field of each blade's bound
    /// vortex, which the section model's lift theory already contains (docs/model.md §5).
    #[serde(default)]
    pub inflow_blade_passage: bool,
    /// Optional rigid flapping blade, hinge at the centre (rotor-inflow.md §2.2); None = rigid.
    #[serde(default)]
    pub flap: Option<FlapParams>,
    /// Spanwise coupling of the stall layer between neighbouring segments (rotor-inflow.md
    /// §4.3, a reconstruction).
    #[serde(default)]
    pub radial_coupling: RadialCoupling,
    /// The dynamic stall layer of every segment (airloads-2d.md §5–6); None = quasi-static stall
    /// (the static table).
    pub stall: Option<StallParams>,
}

impl RotorParams {
    /// The NASA Langley rotor of rotor-inflow.md §6.2 at sea level.
    pub fn nasa_langley(n_blades: usize, n_segments: usize) -> Self {
        RotorParams {
            geometry: GeometryParams::nasa_langley(n_blades, n_segments),
            rho: 1.225,
            speed_of_sound: 340.3,
            max_azimuth_step: 4f64.to_radians(),
            inflow: InflowModel::Uniform(UniformInflow::default()),
            unsteady_sections: true,
            inflow_blade_passage: false,
            flap: None,
            radial_coupling: RadialCoupling::default(),
            stall: None,
        }
    }
}

/// The minimal flap model of rotor-inflow.md §2.2: I_b (β̈ + ν_β² Ω² β) = ∫ r L dr with
/// ν_β² = 1 + K_β/(I_b Ω²), hinge offset neglected, two states (β, β̇) per blade.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlapParams {
    /// Blade flap inertia about the hinge I_b (kg m²).
    pub inertia: f64,
    /// Flap spring K_β (N m/rad); 0 = articulated.
    pub spring: f64,
}

/// Radial coupling options (rotor-inflow.md §4.3, reconstruction).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RadialCoupling {
    /// Independent strips: no yawed-flow effect on the stall layer.
    Off,
    /// Yawed-flow (independence) principle with the sweep stall-delay hooks of each section.
    SweepOnly,
    /// SweepOnly, and the shed stall vortex (the secondary-stall lift, airloads-2d.md §5.3)
    /// convects spanwise with the radial flow U_R from segment to segment and decays.
    #[default]
    Convect,
}

/// Where each state lives in the flat state vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateLayout {
    pub azimuth: usize,
    pub inflow: usize,
    pub n_inflow: usize,
    /// Flap states (β_q, β̇_q) of blade q at flap + 2q, flap + 2q + 1 (n_flap = 0: rigid).
    pub flap: usize,
    pub n_flap: usize,
    pub len: usize,
}

impl StateLayout {
    pub fn new(n_inflow: usize) -> Self {
        Self::with_flap(n_inflow, 0)
    }

    pub fn with_flap(n_inflow: usize, n_blades_flapping: usize) -> Self {
        StateLayout {
            azimuth: 0,
            inflow: 1,
            n_inflow,
            flap: 1 + n_inflow,
            n_flap: 2 * n_blades_flapping,
            len: 1 + n_inflow + 2 * n_blades_flapping,
        }
    }
}

/// Per-section structural motion (the `--structural-inputs` FMU inputs), added to the rigid
/// kinematics exactly as rigid motion enters: elastic twist to the pitch, its rate to the pitch
/// rate, the section's own velocity to the relative flow (rotor-inflow.md §2.2). Empty = rigid.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ElasticInputs {
    /// Elastic twist (rad, nose-up) and its rate (rad/s), per section q·K + j.
    pub twist: Vec<f64>,
    pub twist_rate: Vec<f64>,
    /// Section velocity from the blade deformation (m/s): normal to the disk, positive up
    /// (along thrust); in the disk plane, positive in the direction of the blade's rotation.
    pub v_normal: Vec<f64>,
    pub v_inplane: Vec<f64>,
}

impl ElasticInputs {
    pub fn zeros(n: usize) -> Self {
        ElasticInputs {
            twist: vec![0.0; n],
            twist_rate: vec![0.0; n],
            v_normal: vec![0.0; n],
            v_inplane: vec![0.0; n],
        }
    }
}

/// The whole continuous state of the rotor model.
#[derive(Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct RotorState {
    /// Simulation time (s).
    pub time: f64,
    /// Flat state vector, see [`StateLayout`].
    pub x: Vec<f64>,
    /// Stall-filter states, 6 per section (q·K + j), advanced exactly after each RK4 step
    /// (empty without the stall layer).
    #[serde(default)]
    pub stall: Vec<f64>,
    /// Stall events per section.
    #[serde(default)]
    pub events: Vec<StallEvents>,
    /// Multistep history of the integrator (empty at the start and after a change of inputs).
    #[serde(default)]
    pub history: History,
    /// Radial coupling `Convect`: the convected stall-vortex lift g per section (empty when off).
    #[serde(default)]
    pub vortex: Vec<f64>,
}

/// What the second-order one-evaluation integrator remembers from the previous internal step:
/// the derivative of `x`, the step size, the inputs it was evaluated with and each section's
/// stall deficiencies (for the mid-step extrapolation of the filter forcing).
#[derive(Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    pub valid: bool,
    pub dt: f64,
    pub inputs: Option<RotorInputs>,
    pub rate: Vec<f64>,
    pub deficiency: Vec<Deficiency>,
}

// Clone by hand so that `clone_from` reuses the buffers (the derived one reallocates): the FMU
// copies the state once per communication step.
impl Clone for History {
    fn clone(&self) -> Self {
        History {
            valid: self.valid,
            dt: self.dt,
            inputs: self.inputs,
            rate: self.rate.clone(),
            deficiency: self.deficiency.clone(),
        }
    }

    fn clone_from(&mut self, o: &Self) {
        self.valid = o.valid;
        self.dt = o.dt;
        self.inputs = o.inputs;
        self.rate.clone_from(&o.rate);
        self.deficiency.clone_from(&o.deficiency);
    }
}

impl Clone for RotorState {
    fn clone(&self) -> Self {
        RotorState {
            time: self.time,
            x: self.x.clone(),
            stall: self.stall.clone(),
            events: self.events.clone(),
            history: self.history.clone(),
            vortex: self.vortex.clone(),
        }
    }

    fn clone_from(&mut self, o: &Self) {
        self.time = o.time;
        self.x.clone_from(&o.x);
        self.stall.clone_from(&o.stall);
        self.events.clone_from(&o.events);
        self.history.clone_from(&o.history);
        self.vortex.clone_from(&o.vortex);
    }
}

/// Everything evaluated at one section.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SectionResult {
    pub kin: SectionKinematics,
    pub coeffs: Coeffs,
    pub load: SectionLoad,
    /// Effective angle (rad) and static deficiencies of the stall layer (forward flow only).
    pub alpha_eff: f64,
    pub deficiency: Deficiency,
    /// Forward flow with the stall layer active (U_T > 0, |α| ≤ 90°).
    pub stall_active: bool,
    /// With the stall layer: the static stall angle at this Mach number and sweep (rad), and
    /// the sweep slow-down factor of the filter rates.
    pub alpha_ss: f64,
    pub slow_down: f64,
}

/// Outputs of the rotor at one instant. Per-section arrays are indexed q·K + j (blade-major).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RotorOutputs {
    pub totals: RotorTotals,
    /// C_T = T/(ρπR²(ΩR)²).
    pub ct: f64,
    /// Power Ω·torque (W).
    pub power: f64,
    /// Mean induced inflow ratio λ_m (positive down).
    pub inflow_mean: f64,
    /// Azimuth of blade 1 (rad, in [0, 2π)).
    pub azimuth: f64,
    /// Inflow states nondimensionalised by ΩR (α_j^r, β_j^r; λ_0, λ_s, λ_c; or λ).
    pub inflow_states: Vec<f64>,
    pub sections: Vec<SectionResult>,
    /// Flap angle β_q per blade (rad, up; empty for rigid blades).
    pub flap: Vec<f64>,
    /// Moments transmitted to the hub (N m): roll positive for more lift on the advancing
    /// side, pitch positive nose-up (rigid blades: the lift moments of `totals`).
    pub hub_roll: f64,
    pub hub_pitch: f64,
}

/// Why a step failed; the state is left at the last good value.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    NonFinite { time: f64, what: String },
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::NonFinite { time, what } => {
                write!(
                    f,
                    "the solution became non-finite near t = {time} s ({what})"
                )
            }
        }
    }
}

/// Scratch space for a rotor: RK4 stages and the per-section results of the last evaluation.
#[derive(Debug, Clone)]
pub struct Workspace {
    sections: Vec<SectionResult>,
    /// Derivative at the start of the step and at the Heun predictor.
    rate: Vec<f64>,
    rate2: Vec<f64>,
    x: Vec<f64>,
    trial: Option<RotorState>,
    inflow: InflowScratch,
    /// Number of right-hand-side evaluations at which the momentum closure hit its floor.
    pub clamp_events: u64,
    /// Structural inputs per section, held (like the rotor inputs) over the next steps; empty
    /// vectors = rigid blades. Set them with [`Workspace::set_elastic`].
    elastic: ElasticInputs,
    elastic_generation: u64,
    /// What `sections` and `rate` were last evaluated at: a step that starts where the outputs
    /// were just read (the usual co-simulation pattern) reuses that evaluation.
    key: EvalKey,
}

#[derive(Debug, Clone, Default)]
struct EvalKey {
    valid: bool,
    /// The parameters too: they are public and tunable (ρ, a∞) between steps.
    params: Option<RotorParams>,
    inputs: Option<RotorInputs>,
    x: Vec<f64>,
    stall: Vec<f64>,
    events: Vec<StallEvents>,
    vortex: Vec<f64>,
    elastic_generation: u64,
    clamped: bool,
    totals: RotorTotals,
}

impl EvalKey {
    fn matches(
        &self,
        p: &RotorParams,
        inp: &RotorInputs,
        st: &RotorState,
        generation: u64,
    ) -> bool {
        self.valid
            && self.inputs.as_ref() == Some(inp)
            && self.params.as_ref() == Some(p)
            && self.elastic_generation == generation
            && self.x == st.x
            && self.stall == st.stall
            && self.events == st.events
            && self.vortex == st.vortex
    }

    fn store(&mut self, p: &RotorParams, inp: &RotorInputs, st: &RotorState, generation: u64) {
        self.valid = true;
        if self.params.as_ref() != Some(p) {
            self.params = Some(p.clone());
        }
        self.inputs = Some(*inp);
        self.elastic_generation = generation;
        self.x.clone_from(&st.x);
        self.stall.clone_from(&st.stall);
        self.events.clone_from(&st.events);
        self.vortex.clone_from(&st.vortex);
    }
}

impl Workspace {
    /// Sets the per-section structural inputs (lengths Q·K, or empty for rigid blades).
    pub fn set_elastic(&mut self, e: &ElasticInputs) {
        if &self.elastic != e {
            self.elastic.clone_from(e);
            self.elastic_generation += 1;
        }
    }
}

/// Scratch of the inflow right-hand side (forcing vector, matrix for the L solve).
#[derive(Debug, Clone, Default)]
pub struct InflowScratch {
    tau: Vec<f64>,
    mat: (Vec<f64>, Vec<f64>),
}

/// Low-speed blend of the unsteady section terms: the attached-flow theory needs a moderate
/// section reduced frequency k = Ω b / U. Near the reverse-flow boundary U → 0 and the pitch-rate
/// term b θ̇ / U would grow without bound, so the terms fade out (C¹ smoothstep) between
/// k = 0.5 and k = 0.25, i.e. U from 2Ωb to 4Ωb; below it the section is quasi-steady.
#[inline]
pub fn low_speed_blend(speed: f64, omega_b: f64) -> f64 {
    let x = ((speed - 2.0 * omega_b) / (2.0 * omega_b)).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The rotor model: parameters, precomputed segments and the airfoil table.
#[derive(Debug, Clone)]
pub struct Rotor {
    pub params: RotorParams,
    pub segments: Segments,
    pub airfoil: AirfoilTable,
    /// The airfoil table on one common α grid (the hot-path look-up; built from `airfoil`).
    grid: GridTable,
    pub layout: StateLayout,
    /// Peters–He: φ_i(r̄_k) per segment k and state i (row-major K × n), and each state's
    /// harmonic m and whether it is a sine state.
    shape: Vec<f64>,
    harmonic: Vec<(usize, bool)>,
    /// The forcing weights ε_m φ_i(r̄_k) Δr̄_k (§3.4), zero for the harmonics that are not forced
    /// (m ≥ Q unless `inflow_blade_passage`), same layout as `shape`.
    force_weight: Vec<f64>,
}

impl Rotor {
    pub fn new(mut params: RotorParams, airfoil: AirfoilTable) -> Rotor {
        // The stall parameters' provenance record is documentation, not model input (and would
        // make every parameter comparison of the evaluation cache compare JSON).
        if let Some(s) = &mut params.stall {
            s.provenance = None;
        }
        let layout = StateLayout::with_flap(
            params.inflow.n_states(),
            if params.flap.is_some() {
                params.geometry.n_blades
            } else {
                0
            },
        );
        Rotor {
            segments: Segments::new(&params.geometry),
            params,
            grid: GridTable::new(&airfoil),
            airfoil,
            layout,
            shape: Vec::new(),
            harmonic: Vec::new(),
            force_weight: Vec::new(),
        }
        .with_inflow_tables()
    }

    /// Precomputes the Peters–He shape functions at the segment radii.
    fn with_inflow_tables(mut self) -> Rotor {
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
    fn trig(psi: f64) -> [(f64, f64); 9] {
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
    /// for the other models w holds (λ_0, λ_1-weight) as used by [`Self::induced_w`].
    #[inline]
    fn blade_weights(&self, s: &[f64], trig: &[(f64, f64); 9], w: &mut [f64; 64]) {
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
    fn induced_w(&self, w: &[f64; 64], k: usize, rbar: f64) -> f64 {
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
    fn ph_forcing(&self, x: &[f64], sections: &[SectionResult], tau: &mut [f64]) {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let n = self.harmonic.len();
        tau[..n].fill(0.0);
        let c = 1.0 / (PI * self.params.rho * g.radius * g.radius);
        for q in 0..nq {
            let psi = x[self.layout.azimuth] + 2.0 * PI * q as f64 / nq as f64;
            let trig = Self::trig(psi);
            // Σ_k L_qk w_ki for each state i, then one trig factor per state and blade.
            let mut acc = [0.0f64; 64];
            for k in 0..nk {
                let l = sections[q * nk + k].load.f_normal;
                let row = &self.force_weight[k * n..(k + 1) * n];
                for i in 0..n {
                    acc[i] += l * row[i];
                }
            }
            for i in 0..n {
                let (m, sine) = self.harmonic[i];
                let t = if sine { trig[m].1 } else { trig[m].0 };
                tau[i] += c * acc[i] * t;
            }
        }
    }

    pub fn workspace(&self) -> Workspace {
        let n = self.params.geometry.n_blades * self.params.geometry.n_segments;
        Workspace {
            sections: vec![SectionResult::default(); n],
            rate: vec![0.0; self.layout.len],
            rate2: vec![0.0; self.layout.len],
            x: vec![0.0; self.layout.len],
            trial: None,
            elastic: ElasticInputs::default(),
            elastic_generation: 0,
            key: EvalKey::default(),
            inflow: InflowScratch {
                tau: vec![0.0; self.layout.n_inflow],
                mat: (
                    Vec::with_capacity(self.layout.n_inflow * self.layout.n_inflow),
                    Vec::with_capacity(self.layout.n_inflow * self.layout.n_inflow),
                ),
            },
            clamp_events: 0,
        }
    }

    fn tip_speed(&self, inp: &RotorInputs) -> f64 {
        inp.omega * self.params.geometry.radius
    }

    /// Evaluates every section at state `x` (kinematics, coefficients, loads) into `sections`,
    /// and returns the rotor totals.
    #[allow(clippy::too_many_arguments)]
    fn eval_sections(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        stall: &[f64],
        events: &[StallEvents],
        vortex: &[f64],
        elastic: &ElasticInputs,
        sections: &mut [SectionResult],
    ) -> RotorTotals {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let si = &x[self.layout.inflow..self.layout.inflow + self.layout.n_inflow];
        let (vx, vz) = (inp.v_inplane(), inp.v_through());
        let mut totals = RotorTotals::default();
        let b = 0.5 * g.chord;
        for q in 0..nq {
            let psi = x[self.layout.azimuth] + 2.0 * PI * q as f64 / nq as f64;
            let trig = Self::trig(psi);
            let mut w = [0.0; 64];
            self.blade_weights(si, &trig, &mut w);
            let (beta, beta_dot) = if self.layout.n_flap > 0 {
                (x[self.layout.flap + 2 * q], x[self.layout.flap + 2 * q + 1])
            } else {
                (0.0, 0.0)
            };
            let has_elastic = elastic.twist.len() == nq * nk;
            for j in 0..nk {
                let i = q * nk + j;
                // §2.2: U_P += r β̇ + V_x β cos ψ (flap); structural motion as given.
                let mut motion = Motion {
                    dup: self.segments.r[j] * beta_dot + vx * beta * trig[1].0,
                    ..Motion::default()
                };
                if has_elastic {
                    motion.dtheta = elastic.twist[i];
                    motion.dtheta_dot = elastic.twist_rate[i];
                    motion.dup += elastic.v_normal[i];
                    motion.dut = elastic.v_inplane[i];
                }
                let s = &mut sections[i];
                s.kin = kinematics::section(
                    inp,
                    vx,
                    vz,
                    trig[1],
                    self.segments.r[j],
                    self.segments.twist[j],
                    self.induced_w(&w, j, self.segments.rbar[j]),
                    self.params.speed_of_sound,
                    &motion,
                );
                s.stall_active = false;
                s.alpha_eff = s.kin.alpha;
                let forward = s.kin.ut > 0.0 && s.kin.alpha.abs() <= 0.5 * PI;
                let w = if forward {
                    low_speed_blend(s.kin.speed, inp.omega * b)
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
                match (&self.params.stall, forward && w >= 1.0 && !stall.is_empty()) {
                    (Some(p), true) => {
                        // Stall layer (airloads-2d.md §5): C_L = C_L,att − Γ_L − Γ_s with
                        // C_L,att = 2π f_L(α − α_0) + the unsteady terms, and the deficiency at
                        // the ¾-chord angle α_eff = α + b θ̇/U (pitch axis at c/4, blended at low
                        // speed), shifted by the hysteresis latch.
                        let f_l = d.lift_slope / (2.0 * PI);
                        let a_eff = s.kin.alpha
                            + w * b * s.kin.theta_dot / s.kin.speed.max(section::MIN_SPEED);
                        let ev = &events[i];
                        let look = a_eff + p.hysteresis_shift(ev, ev.last_rate);
                        // cos Λ = |U_T|/√(U_T² + U_R²) (Λ = atan2(U_R, |U_T|), §2.3).
                        let cos_sweep =
                            s.kin.ut / (s.kin.ut * s.kin.ut + s.kin.ur * s.kin.ur).sqrt();
                        let (stretch, delay) = if self.params.radial_coupling == RadialCoupling::Off
                        {
                            (1.0, 1.0)
                        } else {
                            p.sweep_factors_cos(cos_sweep)
                        };
                        let st = self
                            .grid
                            .coeffs_at(d.alpha0 + (look - d.alpha0) / stretch, slot);
                        let def = Deficiency {
                            lift: 2.0 * PI * f_l * (look - d.alpha0) - st.cl,
                            moment: d.cm0 - st.cm,
                        };
                        // A section just back from reverse flow or the low-speed zone restarts
                        // its filters quasi-static at the next stall update (advance_stall);
                        // until then its held filter values are stale: use the quasi-static
                        // state it is about to get.
                        let mut fresh = [0.0; N_STALL];
                        let xs = if ev.reverse {
                            p.quasi_static_state(def, 1.0, &mut fresh);
                            &fresh[..]
                        } else {
                            &stall[i * N_STALL..(i + 1) * N_STALL]
                        };
                        // Radial coupling `Convect`: the convected vortex lift replaces the
                        // section's own secondary-stall lift.
                        let (loss_l, loss_m) = match vortex.get(i) {
                            Some(&g) if !ev.reverse => p.losses_with_vortex(xs, g),
                            _ => p.losses(xs),
                        };
                        s.coeffs.cl = 2.0 * PI * f_l * (s.kin.alpha - d.alpha0) + d_cl - loss_l;
                        s.coeffs.cm = d.cm0 + d_cm - loss_m;
                        s.coeffs.cd = st.cd;
                        s.alpha_eff = a_eff;
                        s.deficiency = def;
                        s.stall_active = true;
                        s.alpha_ss = d.alpha0 + (d.alpha_stall - d.alpha0) * stretch;
                        s.slow_down = delay;
                    }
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
                totals.add(&s.load, self.segments.r[j], self.segments.dr[j], trig[1]);
            }
        }
        totals
    }

    /// Advances the stall layer of every section over dt from the evaluation at the start of the
    /// step (in `ws.sections`): the filters exactly (airloads-2d.md §5, `advance_exact`) with
    /// the deficiency extrapolated to mid-step from the previous step's — second order in dt,
    /// and no step-size limit however fast the filters are — then the events; on the way out of
    /// reverse flow the filters restart quasi-static.
    fn advance_stall(&self, state: &mut RotorState, dt: f64, ws: &Workspace) {
        let Some(p) = &self.params.stall else { return };
        let b = 0.5 * self.params.geometry.chord;
        let h = &mut state.history;
        let extrapolate = h.valid && h.deficiency.len() == ws.sections.len() && h.dt > 0.0;
        let ratio = if extrapolate { 0.5 * dt / h.dt } else { 0.0 };
        h.deficiency
            .resize(ws.sections.len(), Deficiency::default());
        for (i, s) in ws.sections.iter().enumerate() {
            let xs = &mut state.stall[i * N_STALL..(i + 1) * N_STALL];
            let ev = &mut state.events[i];
            let prev = std::mem::replace(&mut h.deficiency[i], s.deficiency);
            if !s.stall_active {
                ev.reverse = true;
                continue;
            }
            if ev.reverse {
                p.quasi_static_state(s.deficiency, 1.0, xs);
                ev.reverse = false;
                ev.last_alpha = s.alpha_eff;
                continue;
            }
            let mid = Deficiency {
                lift: s.deficiency.lift + ratio * (s.deficiency.lift - prev.lift),
                moment: s.deficiency.moment + ratio * (s.deficiency.moment - prev.moment),
            };
            let dsigma = s.kin.speed * dt / b;
            let rate = if dsigma > 0.0 {
                (s.alpha_eff - ev.last_alpha) / dsigma
            } else {
                0.0
            };
            // Events at the start of the step, with an upward crossing of α_ss located inside
            // the last step by linear interpolation (second order in the step, like the rest);
            // the pulse clock counts semichords travelled by this section.
            let clock = ev.pulse_clock;
            let tau_cross = if rate > 0.0 && s.alpha_eff >= s.alpha_ss && ev.last_alpha < s.alpha_ss
            {
                clock - ((s.alpha_eff - s.alpha_ss) / rate).clamp(0.0, dsigma)
            } else {
                clock
            };
            ev.last_rate = rate;
            ev.last_alpha = s.alpha_eff;
            p.update_events_at(ev, clock, tau_cross, s.alpha_eff, rate, s.alpha_ss);
            // The filters over [t, t + dt], with the pulse window's mean over the step.
            let f_s = p.pulse_mean(ev, clock, dsigma);
            p.advance_exact(xs, mid, f_s, dsigma, s.slow_down);
            ev.pulse_clock += dsigma;
        }
        if !state.vortex.is_empty() {
            self.convect_vortex(p, state, dt, ws);
        }
    }

    /// Radial coupling `Convect` (rotor-inflow.md §4.3, a reconstruction): the stall-vortex lift
    /// g of each segment obeys ∂g/∂t + U_R ∂g/∂r = (Γ_s − g)/T_v, i.e. it relaxes to the
    /// segment's own secondary-stall lift Γ_s with the vortex time T_v = b/(ω_s U) of the pulse
    /// filter and is carried spanwise by the radial flow U_R. Discretised upwind on the segment
    /// grid and advanced exactly over the step with the upwind value already updated (sweeping
    /// from the upwind end, an implicit upwind scheme): stable for any step. At the upwind end no
    /// vortex enters from outside the blade. Sections out of the stall layer (reverse flow, low
    /// speed) carry g = Γ_s.
    fn convect_vortex(&self, p: &StallParams, state: &mut RotorState, dt: f64, ws: &Workspace) {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let b = 0.5 * g.chord;
        for q in 0..nq {
            let outboard = ws.sections[q * nk].kin.ur >= 0.0;
            let mut upwind: Option<f64> = None;
            for step in 0..nk {
                let k = if outboard { step } else { nk - 1 - step };
                let i = q * nk + k;
                let s = &ws.sections[i];
                let source = state.stall[i * N_STALL + 4];
                let gi = &mut state.vortex[i];
                if !s.stall_active {
                    *gi = source;
                } else {
                    let decay = p.pulse_omega * s.kin.speed / (b * s.slow_down);
                    let carry = s.kin.ur.abs() / self.segments.dr[k];
                    let g_up = upwind.unwrap_or(source);
                    let rate = decay + carry;
                    let eq = (decay * source + carry * g_up) / rate;
                    *gi = eq + (*gi - eq) * (-rate * dt).exp();
                }
                upwind = Some(*gi);
            }
        }
    }

    /// Attached-flow unsteady increments (ΔC_L, ΔC_M) of the section model at one segment
    /// (section::rotor_unsteady_increments): pitch rate and apparent mass, with the rates of the
    /// held inputs — U̇_T = Ω V_x cos ψ, θ̈ = −Ω²(θ_1c cos ψ + θ_1s sin ψ). The segment has no
    /// shed-wake states of its own: the rotor inflow model carries the wake
    /// (rotor-inflow.md §4.1, `shed_wake = rotor`). Reverse flow (U_T ≤ 0) stays quasi-steady.
    #[inline]
    fn unsteady_increments(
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

    /// Right-hand side dx/dt at state `x`; returns whether the momentum closure was clamped.
    #[allow(clippy::too_many_arguments)]
    fn rhs(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        stall: &[f64],
        events: &[StallEvents],
        vortex: &[f64],
        elastic: &ElasticInputs,
        dx: &mut [f64],
        sections: &mut [SectionResult],
        scratch: &mut InflowScratch,
    ) -> (bool, RotorTotals) {
        let totals = self.eval_sections(inp, x, stall, events, vortex, elastic, sections);
        (
            self.inflow_rhs(inp, x, &totals, dx, sections, scratch),
            totals,
        )
    }

    /// The inflow part of the right-hand side, from the evaluated sections and totals.
    fn inflow_rhs(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        totals: &RotorTotals,
        dx: &mut [f64],
        sections: &[SectionResult],
        scratch: &mut InflowScratch,
    ) -> bool {
        let l = self.layout;
        dx[l.azimuth] = inp.omega;
        if let Some(f) = &self.params.flap {
            // §2.2: I_b β̈ = ∫ r L dr − (I_b Ω² + K_β) β, L the blade's disk-normal load.
            let g = &self.params.geometry;
            let nk = g.n_segments;
            for q in 0..g.n_blades {
                let m: f64 = (0..nk)
                    .map(|k| {
                        sections[q * nk + k].load.f_normal
                            * self.segments.r[k]
                            * self.segments.dr[k]
                    })
                    .sum();
                let (b, bd) = (x[l.flap + 2 * q], x[l.flap + 2 * q + 1]);
                dx[l.flap + 2 * q] = bd;
                dx[l.flap + 2 * q + 1] =
                    (m - (f.inertia * inp.omega * inp.omega + f.spring) * b) / f.inertia;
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
                self.ph_forcing(x, sections, &mut scratch.tau);
                ph.rhs(si, &scratch.tau, mf.vt, mf.v, mf.x, r, dv, &mut scratch.mat);
                mf.clamped
            }
        }
    }

    /// Azimuth-averaged steady forcing target of the inflow states at `x` (initialisation).
    fn steady_target(&self, inp: &RotorInputs, x: &[f64], ws: &mut Workspace, out: &mut [f64]) {
        const N_PSI: usize = 24;
        let q = self.params.geometry.n_blades as f64;
        let l = self.layout;
        let p = &self.params;
        let r = p.geometry.radius;
        let mut xx = x.to_vec();
        let n = l.n_inflow;
        let mut acc = vec![0.0; n.max(3)];
        let mut tau = vec![0.0; n];
        for i in 0..N_PSI {
            xx[l.azimuth] = 2.0 * PI / q * i as f64 / N_PSI as f64;
            let t = self.eval_sections(inp, &xx, &[], &[], &[], &ws.elastic, &mut ws.sections);
            match &p.inflow {
                InflowModel::PetersHe(_) => {
                    self.ph_forcing(&xx, &ws.sections, &mut tau);
                    for k in 0..n {
                        acc[k] += tau[k] / N_PSI as f64;
                    }
                }
                _ => {
                    let a = p.rho * PI * r.powi(3);
                    acc[0] += t.thrust / a / N_PSI as f64;
                    acc[1] += t.hub_roll / (a * r) / N_PSI as f64;
                    acc[2] += -t.hub_pitch / (a * r) / N_PSI as f64;
                }
            }
        }
        let si = &x[l.inflow..l.inflow + n];
        let mf = mass_flow(
            inp.v_inplane(),
            inp.v_through(),
            p.inflow.mean(si),
            self.tip_speed(inp),
        );
        match &p.inflow {
            InflowModel::Uniform(_) => out[0] = si[0],
            InflowModel::PittPeters(pp) => {
                pp.steady(&[acc[0], acc[1], acc[2]], mf.vt, mf.v, mf.x, r, out)
            }
            InflowModel::PetersHe(ph) => ph.steady(&acc, mf.vt, mf.v, mf.x, r, out),
        }
    }

    /// Revolution-averaged thrust at a frozen mean inflow `v` (m/s), starting azimuth `psi0`.
    fn mean_thrust(&self, inp: &RotorInputs, v: f64, psi0: f64, ws: &mut Workspace) -> f64 {
        const N_PSI: usize = 24;
        let q = self.params.geometry.n_blades as f64;
        let mut x = vec![0.0; self.layout.len];
        let mut sum = 0.0;
        for i in 0..N_PSI {
            x[self.layout.azimuth] = psi0 + 2.0 * PI / q * i as f64 / N_PSI as f64;
            self.params
                .inflow
                .uniform_states(v, &mut x[self.layout.inflow..]);
            sum += self
                .eval_sections(inp, &x, &[], &[], &[], &ws.elastic, &mut ws.sections)
                .thrust;
        }
        sum / N_PSI as f64
    }

    /// The initial state: azimuth 0 and the steady inflow of the revolution-averaged loads
    /// (rotor-inflow.md §4.2), found by bisection on the momentum balance
    /// T̄(v)/(ρπR³) = 2 V_T(v) v / R.
    pub fn initial_state(&self, inp: &RotorInputs, time: f64, ws: &mut Workspace) -> RotorState {
        // The solves below overwrite `ws.sections` with trial evaluations: whatever the cache
        // key says, the sections no longer belong to the state it names (a master that reads
        // outputs in initialization mode, re-sets a value and exits would otherwise read the
        // last trial's section loads; issue 11 item 1).
        ws.key.valid = false;
        let mut x = vec![0.0; self.layout.len];
        let tip = self.tip_speed(inp);
        let p = &self.params;
        let r = p.geometry.radius;
        let g = |v: f64, ws: &mut Workspace| {
            let t = self.mean_thrust(inp, v, 0.0, ws);
            let (vt, _) =
                inflow::uniform::mass_flow_total(inp.v_inplane(), inp.v_through(), v, tip);
            t / (p.rho * PI * r.powi(3)) - 2.0 * vt * v / r
        };
        // Bracket the root, widening symmetrically about 0 up to the tip speed.
        let mut a = 0.02 * tip.max(1e-6);
        let (mut lo, mut hi) = (-a, a);
        let (mut glo, mut ghi) = (g(lo, ws), g(hi, ws));
        while glo.signum() == ghi.signum() && a < 2.0 * tip {
            a *= 2.0;
            lo = -a;
            hi = a;
            glo = g(lo, ws);
            ghi = g(hi, ws);
        }
        let v = if glo.signum() == ghi.signum() || !glo.is_finite() || !ghi.is_finite() {
            0.0
        } else {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if hi - lo <= 1e-13 * tip.max(1.0) {
                    break;
                }
                let gm = g(mid, ws);
                if gm.signum() == glo.signum() {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        self.params
            .inflow
            .uniform_states(v, &mut x[self.layout.inflow..]);
        // Pitt–Peters / Peters–He: under-relaxed fixed point on the steady solution with the
        // azimuth-averaged loads (rotor-inflow.md §3.5: 0.3 converges in ~40 iterations).
        if !matches!(self.params.inflow, InflowModel::Uniform(_)) {
            let n = self.layout.n_inflow;
            let mut target = vec![0.0; n];
            for _ in 0..120 {
                self.steady_target(inp, &x, ws, &mut target);
                let mut change: f64 = 0.0;
                for k in 0..n {
                    let xi = &mut x[self.layout.inflow + k];
                    let d = 0.3 * (target[k] - *xi);
                    change = change.max(d.abs());
                    *xi += d;
                }
                if !change.is_finite() || change < 1e-10 * tip.max(1.0) {
                    break;
                }
            }
            if x.iter().any(|v| !v.is_finite()) {
                self.params
                    .inflow
                    .uniform_states(v, &mut x[self.layout.inflow..]);
            }
        }
        if let Some(f) = &self.params.flap {
            // Flap: start at the coning angle of the azimuth-averaged flap moment,
            // β_0 = M̄/(I_b Ω² + K_β), no rate; the 1/rev flapping settles in a few
            // revolutions (aerodynamic damping γ/8 per radian).
            let nk = self.params.geometry.n_segments;
            let mut m = 0.0;
            const N_PSI: usize = 24;
            let mut xx = x.clone();
            for k in 0..N_PSI {
                xx[self.layout.azimuth] = 2.0 * PI * k as f64 / N_PSI as f64;
                self.eval_sections(inp, &xx, &[], &[], &[], &ws.elastic, &mut ws.sections);
                m += (0..nk)
                    .map(|j| {
                        ws.sections[j].load.f_normal * self.segments.r[j] * self.segments.dr[j]
                    })
                    .sum::<f64>()
                    / N_PSI as f64;
            }
            let beta0 = m / (f.inertia * inp.omega * inp.omega + f.spring);
            for q in 0..self.params.geometry.n_blades {
                x[self.layout.flap + 2 * q] = beta0;
            }
        }
        let mut st = RotorState {
            time,
            x,
            stall: Vec::new(),
            events: Vec::new(),
            history: History::default(),
            vortex: Vec::new(),
        };
        if let Some(p) = &self.params.stall {
            // Stall filters at their quasi-static values for the initial kinematics.
            let n = self.params.geometry.n_blades * self.params.geometry.n_segments;
            st.stall = vec![0.0; n * N_STALL];
            st.events = vec![StallEvents::default(); n];
            if self.params.radial_coupling == RadialCoupling::Convect && p.secondary_stall {
                st.vortex = vec![0.0; n];
            }
            self.eval_sections(
                inp,
                &st.x,
                &st.stall,
                &st.events,
                &[],
                &ws.elastic,
                &mut ws.sections,
            );
            for (i, s) in ws.sections.iter().enumerate() {
                let ev = &mut st.events[i];
                ev.last_alpha = s.alpha_eff;
                ev.reverse = !s.stall_active;
                if s.stall_active {
                    p.quasi_static_state(
                        s.deficiency,
                        1.0,
                        &mut st.stall[i * N_STALL..(i + 1) * N_STALL],
                    );
                }
            }
        }
        st
    }

    /// Number of internal RK4 steps for a communication step `h`: the azimuth limit and a
    /// stability/accuracy limit of the inflow dynamics (rate·dt ≤ ½).
    pub fn substeps(&self, inp: &RotorInputs, state: &RotorState, h: f64) -> usize {
        let by_azimuth = inp.omega.abs() * h / self.params.max_azimuth_step;
        let l = self.layout;
        let r = self.params.geometry.radius;
        let si = &state.x[l.inflow..l.inflow + l.n_inflow];
        let rate = match &self.params.inflow {
            InflowModel::Uniform(u) => u.rate(
                r,
                inp.v_inplane(),
                inp.v_through(),
                si[0],
                self.tip_speed(inp),
            ),
            other => {
                // Largest decay rate of [M]⁻¹[V][L]⁻¹ (per unit V/R): 11.4 for Q_p = 4 in
                // hover (rotor-inflow.md §3.5), growing with Q_p; 4 + 3 Q_p bounds the sets used.
                let mf = mass_flow(
                    inp.v_inplane(),
                    inp.v_through(),
                    other.mean(si),
                    self.tip_speed(inp),
                );
                let qp = match other {
                    InflowModel::PetersHe(ph) => ph.set.qp as f64,
                    _ => 1.0,
                };
                (4.0 + 3.0 * qp) * mf.vt.max(mf.v) / r
            }
        };
        // Adams–Bashforth 2 is stable for rate·dt < 1 on the real axis; keep a factor 2 margin.
        let n = by_azimuth.max(2.0 * rate * h).ceil();
        if n.is_finite() {
            (n as usize).max(1)
        } else {
            1
        }
    }

    /// Advances `state` by `h` seconds with inputs held constant (zero-order hold). On failure the
    /// state is unchanged.
    ///
    /// Each internal step evaluates the blade sections once, at its start (rotor-inflow.md §4.1:
    /// kinematics, section loads, forcing), and then
    /// * advances the stall filters exactly over the step ([`Self::advance_stall`]);
    /// * advances ψ, the inflow states (and any other states in `x`) with the variable-step
    ///   second-order Adams–Bashforth formula x += dt[(1 + r/2) f_n − (r/2) f_{n−1}],
    ///   r = dt/dt_{n−1}, whose history lives in the state (so save/restore stays exact). With no
    ///   history — the first step, or inputs changed at a communication point — it takes a Heun
    ///   step (two evaluations) and does not extrapolate the stall forcing across the change.
    ///   Measured on a 2° collective step (hover and μ 0.23, 4° steps against 0.25°): the restart
    ///   keeps the thrust within 0.1–0.6 % of the response, carrying the history across the jump
    ///   gave 1.5–2 %. The price: a co-simulation whose inputs change at every communication point
    ///   pays two evaluations for the first internal step of each.
    ///
    /// One evaluation per step instead of RK4's four: the section evaluation is the whole cost,
    /// and the inflow dynamics are slow on the step (rate·dt ≤ ½ is enforced in `substeps`).
    pub fn advance(
        &self,
        inp: &RotorInputs,
        state: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
    ) -> Result<(), StepError> {
        let n = self.substeps(inp, state, h);
        let dt = h / n as f64;
        // Work on a copy (buffers reused): on failure the caller's state is unchanged.
        let mut st = ws.trial.take().unwrap_or_else(|| state.clone());
        st.clone_from(state);
        let mut clamps = 0u64;
        let len = self.layout.len;
        for i in 0..n {
            let t = state.time + i as f64 * dt;
            if self.evaluate(inp, &st, ws) {
                clamps += 1;
            }
            let same_inputs = st.history.inputs.as_ref() == Some(inp);
            let multistep = st.history.valid && same_inputs && st.history.rate.len() == len;
            // Stall filters over [t, t + dt] from the evaluation at t.
            if !same_inputs {
                st.history.deficiency.clear();
            }
            self.advance_stall(&mut st, dt, ws);
            if multistep {
                let r = dt / st.history.dt;
                let (a, b) = (1.0 + 0.5 * r, 0.5 * r);
                for k in 0..len {
                    st.x[k] += dt * (a * ws.rate[k] - b * st.history.rate[k]);
                }
            } else {
                // Heun: predictor, then the trapezoidal corrector with the derivative there.
                ws.x.clear();
                ws.x.extend(st.x.iter().zip(&ws.rate).map(|(x, f)| x + dt * f));
                let xp = std::mem::take(&mut ws.x);
                if self.evaluate_predictor(inp, &xp, &st, ws) {
                    clamps += 1;
                }
                ws.x = xp;
                for k in 0..len {
                    st.x[k] += 0.5 * dt * (ws.rate[k] + ws.rate2[k]);
                }
            }
            st.history.rate.clear();
            st.history.rate.extend_from_slice(&ws.rate);
            st.history.dt = dt;
            st.history.inputs = Some(*inp);
            st.history.valid = true;
            let bad =
                st.x.iter()
                    .position(|v| !v.is_finite())
                    .map(|k| format!("state {k}"))
                    .or_else(|| {
                        st.stall
                            .iter()
                            .position(|v| !v.is_finite())
                            .map(|k| format!("stall state {k}"))
                    });
            if let Some(what) = bad {
                ws.trial = Some(st);
                return Err(StepError::NonFinite { time: t + dt, what });
            }
        }
        // Keep the azimuth in [0, 2π) so that long runs keep full precision.
        st.x[self.layout.azimuth] = st.x[self.layout.azimuth].rem_euclid(2.0 * PI);
        st.time = state.time + h;
        std::mem::swap(state, &mut st);
        ws.trial = Some(st);
        ws.clamp_events += clamps;
        Ok(())
    }

    /// Evaluates the sections and the derivative at `st` into `ws.sections` and `ws.rate`,
    /// unless they already hold exactly that evaluation; returns whether the momentum closure
    /// was clamped.
    fn evaluate(&self, inp: &RotorInputs, st: &RotorState, ws: &mut Workspace) -> bool {
        if ws.key.matches(&self.params, inp, st, ws.elastic_generation) {
            return ws.key.clamped;
        }
        let (clamped, totals) = self.rhs_into(inp, &st.x, st, ws, false);
        let generation = ws.elastic_generation;
        ws.key.store(&self.params, inp, st, generation);
        ws.key.clamped = clamped;
        ws.key.totals = totals;
        clamped
    }

    /// The derivative at the Heun predictor `x` (other states from `st`) into `ws.rate2`; the
    /// section results then belong to no state of record.
    fn evaluate_predictor(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        st: &RotorState,
        ws: &mut Workspace,
    ) -> bool {
        ws.key.valid = false;
        self.rhs_into(inp, x, st, ws, true).0
    }

    /// [`Self::rhs`] at `x` (other states from `st`) into `ws.rate`, or `ws.rate2` if `second`.
    fn rhs_into(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        st: &RotorState,
        ws: &mut Workspace,
        second: bool,
    ) -> (bool, RotorTotals) {
        let mut dx = std::mem::take(if second { &mut ws.rate2 } else { &mut ws.rate });
        let r = self.rhs(
            inp,
            x,
            &st.stall,
            &st.events,
            &st.vortex,
            &ws.elastic,
            &mut dx,
            &mut ws.sections,
            &mut ws.inflow,
        );
        *(if second { &mut ws.rate2 } else { &mut ws.rate }) = dx;
        r
    }

    /// Outputs at `state` (the evaluation of the right-hand side, reused by the next step when it
    /// starts from this state with the same inputs).
    pub fn outputs(
        &self,
        inp: &RotorInputs,
        state: &RotorState,
        ws: &mut Workspace,
        out: &mut RotorOutputs,
    ) {
        self.evaluate(inp, state, ws);
        let totals = ws.key.totals;
        let g = &self.params.geometry;
        let tip = self.tip_speed(inp);
        let area = PI * g.radius * g.radius;
        out.totals = totals;
        out.ct = totals.thrust / (self.params.rho * area * tip * tip);
        out.power = inp.omega * totals.torque;
        let l = self.layout;
        let si = &state.x[l.inflow..l.inflow + l.n_inflow];
        out.inflow_mean = self.params.inflow.mean(si) / tip;
        out.inflow_states.clear();
        out.inflow_states.extend(si.iter().map(|v| v / tip));
        out.azimuth = state.x[l.azimuth].rem_euclid(2.0 * PI);
        out.sections.clear();
        out.sections.extend_from_slice(&ws.sections);
        out.flap.clear();
        // Hub moments: rigid blades pass the lift moments to the hub; hinged blades only the
        // hinge-spring moments K_β β_q (same signs: a blade held up on the advancing side rolls
        // the hub like lift there).
        match &self.params.flap {
            None => {
                out.hub_roll = totals.hub_roll;
                out.hub_pitch = totals.hub_pitch;
            }
            Some(f) => {
                let (mut roll, mut pitch) = (0.0, 0.0);
                for q in 0..g.n_blades {
                    let beta = state.x[l.flap + 2 * q];
                    out.flap.push(beta);
                    let psi = state.x[l.azimuth] + 2.0 * PI * q as f64 / g.n_blades as f64;
                    let (sn, cs) = psi.sin_cos();
                    roll += f.spring * beta * sn;
                    pitch -= f.spring * beta * cs;
                }
                out.hub_roll = roll;
                out.hub_pitch = pitch;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn default_rotor() -> Rotor {
        let t =
            AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
                .unwrap();
        Rotor::new(RotorParams::nasa_langley(4, 10), t)
    }

    /// Hover, uniform momentum inflow: the steady state is λ = √(C_T/2) (momentum theory) —
    /// exactly, since the dynamic uniform model's equilibrium is that balance.
    #[test]
    fn hover_initial_state_is_momentum_theory() {
        let rotor = default_rotor();
        let inp = RotorInputs::default();
        let mut ws = rotor.workspace();
        let s = rotor.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        rotor.outputs(&inp, &s, &mut ws, &mut out);
        let ideal = (out.ct / 2.0).sqrt();
        assert!(
            (out.inflow_mean / ideal - 1.0).abs() < 1e-9,
            "{} {}",
            out.inflow_mean,
            ideal
        );
        // Hover is axisymmetric: no hub moments.
        assert!(out.totals.hub_roll.abs() < 1e-9 * out.totals.thrust);
    }

    /// Stepping from the steady state stays there (hover, all blades identical).
    #[test]
    fn hover_is_an_equilibrium_of_the_dynamics() {
        let rotor = default_rotor();
        let inp = RotorInputs::default();
        let mut ws = rotor.workspace();
        let mut s = rotor.initial_state(&inp, 0.0, &mut ws);
        let v0 = s.x[1];
        rotor.advance(&inp, &mut s, 0.1, &mut ws).unwrap();
        assert!((s.x[1] / v0 - 1.0).abs() < 1e-9);
        assert!((s.time - 0.1).abs() < 1e-15);
    }

    /// The section model's attached-flow increments in the rotor: hover with θ_1s, so that
    /// θ̇ = Ω θ_1s cos ψ and θ̈ = −Ω² θ_1s sin ψ, U̇ = φ̇ = 0. About the quarter chord (a = −½)
    /// airloads-2d.md §2.1 gives ΔC_L = 2π f_L α' + π(α' + ½ α'') and ΔC_M from L̄_1, checked
    /// here against the closed form with α' = b θ̇/U, α'' = (b/U)² θ̈.
    #[test]
    fn unsteady_increments_follow_the_section_theory() {
        let mut rotor = default_rotor();
        let inp = RotorInputs {
            cyclic_sin: 0.05,
            ..RotorInputs::default()
        };
        let mut ws = rotor.workspace();
        let mut st = rotor.initial_state(&inp, 0.0, &mut ws);
        st.x[0] = 0.3;
        let mut on = RotorOutputs::default();
        rotor.outputs(&inp, &st, &mut ws, &mut on);
        rotor.params.unsteady_sections = false;
        let mut off = RotorOutputs::default();
        rotor.outputs(&inp, &st, &mut ws, &mut off);
        let b = 0.5 * rotor.params.geometry.chord;
        for (i, (a, q)) in on.sections.iter().zip(&off.sections).enumerate() {
            let psi = st.x[0] + 2.0 * PI * (i / 10) as f64 / 4.0;
            let u = a.kin.speed;
            let rate = b / u * inp.omega * inp.cyclic_sin * psi.cos();
            let acc = (b / u).powi(2) * (-inp.omega * inp.omega * inp.cyclic_sin * psi.sin());
            let f_l = rotor.airfoil.derived(a.kin.mach).lift_slope / (2.0 * PI);
            let want_cl = 2.0 * PI * f_l * rate + PI * (rate + 0.5 * acc);
            // C_M,c/4 = (−L̄_1 − ½L̄_0)/2 with L̄_1 = −π(f_L α' − ½α') + (π/8)α''.
            let l1 = -PI * (f_l * rate - 0.5 * rate) + PI / 8.0 * acc;
            let want_cm = (-l1 - 0.5 * want_cl) / 2.0;
            assert!((a.coeffs.cl - q.coeffs.cl - want_cl).abs() < 1e-12, "{i}");
            assert!((a.coeffs.cm - q.coeffs.cm - want_cm).abs() < 1e-12, "{i}");
            assert!(want_cl.abs() > 1e-4);
        }
    }

    #[test]
    fn low_speed_blend_is_smooth_and_bounded() {
        let ob = 7.3;
        assert_eq!(low_speed_blend(0.0, ob), 0.0);
        assert_eq!(low_speed_blend(2.0 * ob, ob), 0.0);
        assert_eq!(low_speed_blend(4.0 * ob, ob), 1.0);
        assert_eq!(low_speed_blend(100.0, ob), 1.0);
        assert!((low_speed_blend(3.0 * ob, ob) - 0.5).abs() < 1e-15);
    }

    fn stall_rotor() -> Rotor {
        let mut r = default_rotor();
        r.params.stall = Some(
            serde_json::from_str(include_str!("../../resources/naca0012_rotor_stall.json"))
                .unwrap(),
        );
        r
    }

    /// Hover is steady, so the stall filters sit at their quasi-static values and the loads
    /// are those of the quasi-static (table) rotor.
    #[test]
    fn stall_layer_is_quasi_static_in_hover() {
        let inp = RotorInputs {
            collective: 14f64.to_radians(),
            ..RotorInputs::default()
        };
        let (a, b) = (default_rotor(), stall_rotor());
        let (mut wa, mut wb) = (a.workspace(), b.workspace());
        let (mut sa, mut sb) = (
            a.initial_state(&inp, 0.0, &mut wa),
            b.initial_state(&inp, 0.0, &mut wb),
        );
        a.advance(&inp, &mut sa, 0.02, &mut wa).unwrap();
        b.advance(&inp, &mut sb, 0.02, &mut wb).unwrap();
        let (mut oa, mut ob) = (RotorOutputs::default(), RotorOutputs::default());
        a.outputs(&inp, &sa, &mut wa, &mut oa);
        b.outputs(&inp, &sb, &mut wb, &mut ob);
        assert!(
            (ob.totals.thrust / oa.totals.thrust - 1.0).abs() < 1e-6,
            "{} {}",
            ob.totals.thrust,
            oa.totals.thrust
        );
    }

    /// Forward flight at μ ≈ 0.35 with a high collective (16°): the retreating side exceeds the static
    /// CL max (dynamic overshoot), which the quasi-static rotor cannot do, and everything stays
    /// finite.
    #[test]
    fn stall_layer_gives_dynamic_overshoot_on_the_retreating_side() {
        let inp = RotorInputs {
            v_inf: 66.75,
            shaft_angle: (-5.7f64).to_radians(),
            collective: 16f64.to_radians(),
            cyclic_cos: 0.3f64.to_radians(),
            cyclic_sin: (-6.8f64).to_radians(),
            ..RotorInputs::default()
        };
        let overshoot = |r: &Rotor| {
            let mut ws = r.workspace();
            let mut s = r.initial_state(&inp, 0.0, &mut ws);
            let mut out = RotorOutputs::default();
            let (mut over, mut psi_at) = (f64::MIN, 0.0);
            for k in 0..300 {
                r.advance(&inp, &mut s, 2e-4, &mut ws).unwrap();
                r.outputs(&inp, &s, &mut ws, &mut out);
                if k > 150 {
                    for (i, sec) in out.sections.iter().enumerate() {
                        let clmax = r.airfoil.derived(sec.kin.mach).cl_max;
                        if sec.coeffs.cl - clmax > over {
                            over = sec.coeffs.cl - clmax;
                            psi_at =
                                (s.x[0] + 2.0 * PI * (i / 10) as f64 / 4.0).rem_euclid(2.0 * PI);
                        }
                        assert!(sec.coeffs.cl.is_finite() && sec.coeffs.cm.is_finite());
                    }
                }
            }
            (over, psi_at)
        };
        let (over, psi_at) = overshoot(&stall_rotor());
        let (over_qs, _) = overshoot(&default_rotor());
        println!("quasi-static rotor: largest CL above the static CL max {over_qs:.3}");
        println!(
            "largest CL above the static CL max: {over:.3} at psi = {:.0} deg",
            psi_at.to_degrees()
        );
        assert!(over > over_qs + 0.03, "{over} vs {over_qs}");
        assert!(
            psi_at > PI,
            "overshoot on the retreating side, got psi = {}",
            psi_at.to_degrees()
        );
    }

    /// Peters–He, hover: the initial state (steady solution of the azimuth-averaged loads) is an
    /// equilibrium of the mean and axisymmetric states, and λ_m/√(C_T/2) is within the 0.4–1.2 %
    /// that the finite radial expansion leaves (rotor-inflow.md §7).
    #[test]
    fn peters_he_hover_initial_state_is_steady() {
        let mut p = RotorParams::nasa_langley(4, 10);
        p.inflow = InflowModel::PetersHe(inflow::PetersHe::new(4));
        let t =
            AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
                .unwrap();
        let rotor = Rotor::new(p, t);
        let inp = RotorInputs::default();
        let mut ws = rotor.workspace();
        let s = rotor.initial_state(&inp, 0.0, &mut ws);
        let mut dx = vec![0.0; rotor.layout.len];
        let mut scratch = ws.inflow.clone();
        let _ = rotor.rhs(
            &inp,
            &s.x,
            &s.stall,
            &s.events,
            &s.vortex,
            &ElasticInputs::default(),
            &mut dx,
            &mut ws.sections,
            &mut scratch,
        );
        let mut out = RotorOutputs::default();
        rotor.outputs(&inp, &s, &mut ws, &mut out);
        let ratio = out.inflow_mean / (out.ct / 2.0).sqrt();
        assert!((ratio - 1.0).abs() < 0.02, "{ratio}");
        // States (0,1), (0,3), (0,5): steady; the m = Q = 4 harmonic is forced by the blade sum
        // (blade-locked 4/rev inflow) and starts its own transient.
        assert!(dx[1..4].iter().all(|d| d.abs() < 1e-3), "{dx:?}");
    }

    /// Negative thrust in hover (collective −8°): momentum theory gives an upwash of the same
    /// magnitude, λ = −√(|C_T|/2) — the reason the momentum floor acts on |V_T| and not as the
    /// one-sided clamp λ ≥ λ_floor of rotor-inflow.md §3.5 (documented deviation).
    #[test]
    fn negative_thrust_hover_is_momentum_theory() {
        let rotor = default_rotor();
        let inp = RotorInputs {
            collective: (-8f64).to_radians(),
            ..RotorInputs::default()
        };
        let mut ws = rotor.workspace();
        let s = rotor.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        rotor.outputs(&inp, &s, &mut ws, &mut out);
        assert!(out.ct < 0.0);
        assert!(
            (out.inflow_mean / -(out.ct.abs() / 2.0).sqrt() - 1.0).abs() < 1e-9,
            "{} {}",
            out.inflow_mean,
            out.ct
        );
    }

    /// Radial coupling `Convect`: a stall vortex produced in one segment (Γ_s = 1 there, 0
    /// elsewhere) is carried along the radial flow and decays — downstream segments see it,
    /// upstream ones do not, and reversing U_R reverses the direction. The steady profile decays
    /// downstream by the upwind ratio 1/(1 + Δr/L) per segment, the first-order approximation
    /// of the continuous solution's exp(−Δr/L), L = |U_R| T_v (asserted to the upwind error
    /// (Δr/L)²/2 of one segment).
    #[test]
    fn radial_coupling_convects_the_stall_vortex_downstream() {
        let r = stall_rotor();
        assert_eq!(r.params.radial_coupling, RadialCoupling::Convect);
        let p = r.params.stall.clone().unwrap();
        let inp = RotorInputs::default();
        let mut ws = r.workspace();
        let mut st = r.initial_state(&inp, 0.0, &mut ws);
        assert_eq!(st.vortex.len(), 40);
        let (u, b) = (150.0, 0.5 * r.params.geometry.chord);
        let dr = r.segments.dr[0];
        let decay = p.pulse_omega * u / b;
        for sign in [1.0, -1.0] {
            // U_R chosen so that Δr/L = 0.2 (L = U_R T_v, T_v = 1/decay).
            let ur = sign * decay * dr / 0.2;
            for s in ws.sections.iter_mut() {
                s.stall_active = true;
                s.kin.speed = u;
                s.kin.ur = ur;
                s.slow_down = 1.0;
            }
            st.stall.fill(0.0);
            st.vortex.fill(0.0);
            st.stall[4 * N_STALL + 4] = 1.0; // blade 1, segment 5
            for _ in 0..2000 {
                r.convect_vortex(&p, &mut st, 1e-5, &ws);
            }
            let g = &st.vortex[0..10];
            println!("U_R {ur:+.0} m/s: g = {g:.4?}");
            let (down, up): (Vec<usize>, Vec<usize>) = if sign > 0.0 {
                ((5..10).collect(), (0..4).collect())
            } else {
                ((0..4).rev().collect(), (5..10).collect())
            };
            assert!(up.iter().all(|&k| g[k] == 0.0), "nothing upstream");
            // In the source segment the balance of relaxation and outflow:
            // g = (Δr/L)/(1 + Δr/L) = 1/6.
            assert!((g[4] - 1.0 / 6.0).abs() < 1e-9);
            let mut prev = g[4];
            for &k in &down {
                let ratio = g[k] / prev;
                assert!((ratio - 1.0 / 1.2).abs() < 1e-9, "{ratio}");
                assert!((ratio - (-0.2f64).exp()).abs() < 0.2f64.powi(2) / 2.0);
                prev = g[k];
            }
            // The other blades carry nothing.
            assert!(st.vortex[10..].iter().all(|&x| x == 0.0));
        }
    }

    /// Without the convect option the rotor carries no vortex field and each section's own
    /// secondary-stall lift is its loss (the strip model).
    #[test]
    fn no_vortex_field_without_convection() {
        let mut r = stall_rotor();
        r.params.radial_coupling = RadialCoupling::SweepOnly;
        let inp = RotorInputs::default();
        let mut ws = r.workspace();
        let st = r.initial_state(&inp, 0.0, &mut ws);
        assert!(st.vortex.is_empty());
    }
}
