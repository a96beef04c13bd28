//! The rotor model ([`Rotor`]): parameters, precomputed segments, the airfoil table and its
//! hot-path grid, the state layout and the precomputed inflow tables. Its behaviour lives in the
//! files beside it, one responsibility each.

use super::geometry::Segments;
use super::kinematics::RotorInputs;
use super::params::{RotorParams, StateLayout};
use crate::airfoil::{AirfoilTable, GridTable};

/// The largest |precone| a rotor accepts (rad): 20°, four times the precone of any rotor built.
pub const MAX_PRECONE: f64 = 20.0 * std::f64::consts::PI / 180.0;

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
    /// Per segment (sin θ_tw, cos θ_tw) of its twist: with the blade pitch's the kernel forms
    /// sin α and cos α without a transcendental call per section (`Rotor::alpha_trig_lanes`).
    pub(super) twist_sc: Vec<(f64, f64)>,
    /// Per segment, the flap moment arm r_j − e R about the hinge (m; r_j itself for e = 0).
    pub(super) flap_arm: Vec<f64>,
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
        let g = &params.geometry;
        // The aerodynamic blade's root as a fraction of R: the blade file's first station wins
        // over root_cutout (as in `Segments::from_blade`).
        let root = params
            .blade
            .as_ref()
            .and_then(|b| b.stations.first())
            .map_or(g.root_cutout, |s| s.r_r);
        let hinge = g.hinge_offset * g.radius;
        // e = 0 (the hinge on the shaft) is the blade of every root cutout, 0 included.
        if !(g.hinge_offset == 0.0 || (g.hinge_offset > 0.0 && g.hinge_offset < root)) {
            return Err(format!(
                "hinge_offset {} (a hinge {hinge} m from the shaft) must be ≥ 0 and inboard of the aerodynamic blade's root at r/R {root} ({} m): the hinge cannot lie on the lifting blade",
                g.hinge_offset,
                root * g.radius
            ));
        }
        if !(g.precone.abs() <= MAX_PRECONE) {
            return Err(format!(
                "precone {} rad must lie within ±{MAX_PRECONE:.4} rad (20°): beyond, the small-angle kinematics of the coned blade do not hold",
                g.precone
            ));
        }
        let flap_arm = segments.r.iter().map(|r| r - hinge).collect();
        let swept = segments
            .sweep
            .iter()
            .chain(&segments.sweep_offset)
            .chain(&segments.droop_offset)
            .any(|&x| x != 0.0);
        let sweep_cs = segments.sweep.iter().map(|l| (l.cos(), l.sin())).collect();
        let twist_sc = segments.twist.iter().map(|t| t.sin_cos()).collect();
        Ok(Rotor {
            section_stall,
            pulse_omega,
            swept,
            sweep_cs,
            twist_sc,
            flap_arm,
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

    /// The hinged blade's centrifugal stiffening factor 1 + e S_β/I_β = 1 + (3/2) e/(1 − e)
    /// (docs/blades.md, "Hub geometry"): the blade's mass taken uniform outboard of the hinge,
    /// S_β = ∫ m (r − e) dr = m (R − e)²/2 and I_β = m (R − e)³/3 about the hinge; exactly 1
    /// for e = 0.
    #[inline]
    pub(super) fn flap_stiffening(&self) -> f64 {
        let e = self.params.geometry.hinge_offset;
        if e == 0.0 {
            1.0
        } else {
            1.0 + 1.5 * e / (1.0 - e)
        }
    }

    /// The first moment of the hinged blade's mass about the hinge S_β = 3 I_β / (2 (R − e R))
    /// (kg m; the uniform blade of [`Self::flap_stiffening`]).
    pub(super) fn flap_first_moment(&self, inertia: f64) -> f64 {
        let g = &self.params.geometry;
        1.5 * inertia / (g.radius * (1.0 - g.hinge_offset))
    }
}
