//! The rotor model ([`Rotor`]): parameters, precomputed segments, the airfoil table and its
//! hot-path grid, the state layout and the precomputed inflow tables. Its behaviour lives in the
//! files beside it, one responsibility each.

use super::geometry::Segments;
use super::kinematics::RotorInputs;
use super::params::{RotorParams, StateLayout};
use crate::airfoil::{AirfoilTable, GridTable};

/// The rotor model: parameters, precomputed segments and the airfoil tables.
#[derive(Debug, Clone)]
pub struct Rotor {
    pub params: RotorParams,
    pub segments: Segments,
    /// The first airfoil table (the only one of a blade without a blade definition).
    pub airfoil: AirfoilTable,
    /// Every airfoil table, indexed by `segments.airfoil`.
    pub airfoils: Vec<AirfoilTable>,
    /// Each table on one common α grid (the hot-path look-up; built from `airfoils`).
    pub(super) grids: Vec<GridTable>,
    /// Per section q·K + j, the semichord b = c_j/2 (m) the stall layer's distance steps use.
    pub(super) semichord: Vec<f64>,
    /// Per section, the index of its stall set in `params.stall_sets` where the blade has
    /// sets that differ; empty = `params.stall` everywhere.
    pub(super) section_stall: Vec<u32>,
    /// Per section, ω_s of its stall set (the vortex convection's decay) where the blade has
    /// several sets; empty = that of `params.stall`.
    pub(super) pulse_omega: Vec<f64>,
    /// Any segment swept or offset (else the kernel skips the swept-section passes), and per
    /// segment (cos Λ, sin Λ) of the geometric sweep.
    pub(super) swept: bool,
    pub(super) sweep_cs: Vec<(f64, f64)>,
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
    /// The rotor of `params` with one airfoil table. Panics where `params.blade` is set and
    /// does not build (use [`Rotor::with_tables`], which reports it).
    pub fn new(params: RotorParams, airfoil: AirfoilTable) -> Rotor {
        match Self::with_tables(params, vec![airfoil]) {
            Ok(r) => r,
            Err(e) => panic!("Rotor::new: {e}"),
        }
    }

    /// The rotor of `params` with the airfoil tables its segments name (`tables[i]` is the
    /// blade definition's airfoil i; one table without a blade definition). Errors: the blade
    /// definition's geometry does not build, or a segment names a table not given.
    pub fn with_tables(
        mut params: RotorParams,
        tables: Vec<AirfoilTable>,
    ) -> Result<Rotor, String> {
        // The stall parameters' provenance record is documentation, not model input (and would
        // make every parameter comparison of the evaluation cache compare JSON).
        if let Some(s) = &mut params.stall {
            s.provenance = None;
        }
        for s in &mut params.stall_sets {
            s.provenance = None;
        }
        if let (Some(p), false) = (&params.stall, params.stall_sets.is_empty()) {
            if let Some(s) = params
                .stall_sets
                .iter()
                .find(|s| s.lev != p.lev || s.secondary_stall != p.secondary_stall)
            {
                return Err(format!(
                    "the stall sets of a blade must agree on lev ({} vs {}) and secondary_stall ({} vs {}): they decide which stall states a section has",
                    p.lev, s.lev, p.secondary_stall, s.secondary_stall
                ));
            }
        }
        // Sets that are all the same are one set.
        if params
            .stall_sets
            .iter()
            .all(|s| Some(s) == params.stall.as_ref())
        {
            params.stall_sets.clear();
        }
        let layout = StateLayout::with_flap(
            params.inflow.n_states(),
            if params.flap.is_some() {
                params.geometry.n_blades
            } else {
                0
            },
        );
        let segments = match &params.blade {
            Some(b) => Segments::from_blade(&params.geometry, b)?,
            None => Segments::new(&params.geometry),
        };
        let Some(first) = tables.first().cloned() else {
            return Err("no airfoil table".into());
        };
        if let Some(&k) = segments
            .airfoil
            .iter()
            .find(|&&k| k as usize >= tables.len())
        {
            return Err(format!(
                "a segment names airfoil table {} of {} given",
                k + 1,
                tables.len()
            ));
        }
        let nq = params.geometry.n_blades;
        let semichord = (0..nq)
            .flat_map(|_| segments.chord.iter().map(|c| 0.5 * c))
            .collect();
        let section_stall: Vec<u32> = if params.stall.is_some() && !params.stall_sets.is_empty() {
            (0..nq)
                .flat_map(|_| segments.stall_set.iter().copied())
                .collect()
        } else {
            Vec::new()
        };
        if let Some(&k) = section_stall
            .iter()
            .find(|&&k| k as usize >= params.stall_sets.len())
        {
            return Err(format!(
                "a segment names stall set {} of {} given",
                k + 1,
                params.stall_sets.len()
            ));
        }
        let pulse_omega = section_stall
            .iter()
            .map(|&k| params.stall_sets[k as usize].pulse_omega)
            .collect();
        let swept = segments
            .sweep
            .iter()
            .chain(&segments.sweep_offset)
            .any(|&x| x != 0.0);
        let sweep_cs = segments.sweep.iter().map(|l| (l.cos(), l.sin())).collect();
        Ok(Rotor {
            section_stall,
            pulse_omega,
            swept,
            sweep_cs,
            grids: tables.iter().map(GridTable::new).collect(),
            airfoil: first,
            airfoils: tables,
            semichord,
            segments,
            params,
            layout,
            shape: Vec::new(),
            shape_t: Vec::new(),
            harmonic: Vec::new(),
            force_weight: Vec::new(),
        }
        .with_inflow_tables())
    }

    pub(super) fn tip_speed(&self, inp: &RotorInputs) -> f64 {
        inp.omega * self.params.geometry.radius
    }
}
