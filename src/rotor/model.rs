//! The rotor model ([`Rotor`]): parameters, precomputed segments, the airfoil table and its
//! hot-path grid, the state layout and the precomputed inflow tables. Its behaviour lives in the
//! files beside it, one responsibility each.

use super::geometry::Segments;
use super::kinematics::RotorInputs;
use super::params::{RotorParams, StateLayout};
use crate::airfoil::{AirfoilTable, GridTable};

/// The rotor model: parameters, precomputed segments and the airfoil table.
#[derive(Debug, Clone)]
pub struct Rotor {
    pub params: RotorParams,
    pub segments: Segments,
    pub airfoil: AirfoilTable,
    /// The airfoil table on one common α grid (the hot-path look-up; built from `airfoil`).
    pub(super) grid: GridTable,
    pub layout: StateLayout,
    /// Peters–He: φ_i(r̄_k) per segment k and state i (row-major K × n), and each state's
    /// harmonic m and whether it is a sine state.
    pub(super) shape: Vec<f64>,
    /// The same shape functions transposed (n × K, φ_i(r̄_k) at i·K + k), so that the induced
    /// velocity of a run of a blade's sections is a loop over contiguous segments per state.
    pub(super) shape_t: Vec<f64>,
    pub(super) harmonic: Vec<(usize, bool)>,
    /// The forcing weights ε_m φ_i(r̄_k) Δr̄_k (§3.4), zero for the harmonics that are not forced
    /// (m ≥ Q unless `inflow_blade_passage`), same layout as `shape`.
    pub(super) force_weight: Vec<f64>,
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
            shape_t: Vec::new(),
            harmonic: Vec::new(),
            force_weight: Vec::new(),
        }
        .with_inflow_tables()
    }

    pub(super) fn tip_speed(&self, inp: &RotorInputs) -> f64 {
        inp.omega * self.params.geometry.radius
    }
}
