//! The rotor's parameters (geometry, air, numerics, flap, radial coupling, stall layer), the
//! layout of the flat state vector and the per-section structural inputs: plain values, no
//! behaviour beyond their constructors.

use super::blade::BladeDefinition;
use super::geometry::GeometryParams;
use super::inflow::{InflowModel, UniformInflow};
use crate::section::stall::StallParams;
use serde::{Deserialize, Serialize};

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
    /// Per-station stall sets of a blade definition whose stations name sets with different
    /// parameters (indexed by `Segments::stall_set`; each with the structure of `stall`: the same
    /// `lev` and `secondary_stall`); empty = `stall` at every segment.
    #[serde(default)]
    pub stall_sets: Vec<StallParams>,
    /// A blade definition (stations with chord, twist, offsets and tables); None = the
    /// rectangular blade of `geometry` (constant chord, linear twist, one table).
    #[serde(default)]
    pub blade: Option<BladeDefinition>,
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
            stall_sets: Vec::new(),
            blade: None,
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

    /// What state k of the state vector is, in words (for messages: "inflow state 1 of 15",
    /// not "state 1").
    pub fn describe(&self, k: usize) -> String {
        if k == self.azimuth {
            "the azimuth".into()
        } else if (self.inflow..self.inflow + self.n_inflow).contains(&k) {
            format!("inflow state {} of {}", k - self.inflow + 1, self.n_inflow)
        } else if (self.flap..self.flap + self.n_flap).contains(&k) {
            let (q, rate) = ((k - self.flap) / 2, (k - self.flap) % 2 == 1);
            let what = if rate { "flap rate" } else { "flap angle" };
            format!("the {what} of blade {}", q + 1)
        } else {
            format!("state {k} (outside the layout of {} states)", self.len)
        }
    }
}

/// What stall state k of the rotor's stall states is (6 per section, section q·K + j): the
/// filter state's name, its blade and segment, counted from 1.
pub fn describe_stall_state(k: usize, n_segments: usize) -> String {
    use crate::section::stall::{N_STALL, STALL_STATE_NAMES};
    let i = k / N_STALL;
    format!(
        "stall state {} of blade {}, segment {}",
        STALL_STATE_NAMES[k % N_STALL],
        i / n_segments.max(1) + 1,
        i % n_segments.max(1) + 1
    )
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
