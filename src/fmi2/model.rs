//! The FMU's model adapter: the FMU parameters as a plain struct and the model (rotor, state,
//! outputs) behind the C API; the identifiers that the variable table points at are in
//! `ids`. Nothing here is `unsafe` or knows about C.

mod ids;

use super::attributes::Config;
use crate::airfoil::AirfoilTable;
use crate::rotor::blade::MAX_OFFSET_SLOPE;
use crate::rotor::inflow::{InflowModel, PetersHe, PittPeters, UniformInflow};
use crate::rotor::{
    BladeDefinition, BladeStation, ElasticInputs, GeometryParams, Rotor, RotorInputs, RotorOutputs,
    RotorParams, RotorState, SegmentSpacing, Segments, Workspace,
};
use crate::section::StallParams;
pub use ids::{
    BladeQty, BoolParamId, ElasticQty, InputId, IntParamId, OutScalar, RealParamId, SectionQty,
    SegmentQty, StrParamId,
};
use serde::{Deserialize, Serialize};
use std::path::{Component, Path};

/// Every FMU parameter, as a plain value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FmuParams {
    pub radius: f64,
    pub chord: f64,
    pub root_cutout: f64,
    pub twist: f64,
    pub rho: f64,
    pub speed_of_sound: f64,
    pub max_azimuth_step: f64,
    pub inflow_m11: f64,
    pub n_blades: i32,
    pub n_segments: i32,
    pub inflow_model: i32,
    pub inflow_states: i32,
    pub unsteady_sections: bool,
    pub dynamic_stall: bool,
    pub lift_stall: bool,
    pub moment_stall: bool,
    pub secondary_stall: bool,
    pub static_hysteresis: bool,
    pub sweep_stall_hooks: bool,
    pub inflow_blade_passage: bool,
    pub hinged_flap: bool,
    pub flap_inertia: f64,
    pub flap_spring: f64,
    pub hinge_offset: f64,
    pub precone: f64,
    pub radial_coupling: i32,
    pub segment_spacing: i32,
    pub airfoil_file: String,
    pub stall_params_file: String,
    pub blade_file: String,
}

/// The default airfoil table shipped in `resources/`.
pub const DEFAULT_AIRFOIL: &str = "naca0012.csv";
/// The FMU's default stall parameters shipped in `resources/`: the ten-frame NACA 0012 set
/// (also the `section` CLI's default; leading-edge vortex, rate-proportional pulse, Mach hooks;
/// see resources/README.md). The rotor set `naca0012_rotor_stall.json` (McAlister 10022
/// primary constants with the Glasgow 05014061 pulse) stays shipped for files that name it.
pub const DEFAULT_STALL: &str = "naca0012_stall.json";

impl FmuParams {
    /// Defaults: the NASA Langley rotor (rotor-inflow.md §6.2).
    pub fn defaults(c: Config) -> FmuParams {
        let p = RotorParams::nasa_langley(c.n_blades, c.n_segments);
        FmuParams {
            radius: p.geometry.radius,
            chord: p.geometry.chord,
            root_cutout: p.geometry.root_cutout,
            twist: p.geometry.twist,
            rho: p.rho,
            speed_of_sound: p.speed_of_sound,
            max_azimuth_step: p.max_azimuth_step,
            inflow_m11: crate::rotor::inflow::uniform::M11_PITT_PETERS,
            n_blades: c.n_blades as i32,
            n_segments: c.n_segments as i32,
            // Peters–He with 15 states (rotor-inflow.md §3).
            inflow_model: 2,
            inflow_states: 15,
            unsteady_sections: p.unsteady_sections,
            dynamic_stall: true,
            lift_stall: true,
            moment_stall: true,
            secondary_stall: true,
            static_hysteresis: true,
            sweep_stall_hooks: true,
            inflow_blade_passage: false,
            hinged_flap: false,
            // Lock number γ = ρ a c R⁴ / I_b ≈ 8 with a = 5.73 on the default rotor
            // (ρ a c R⁴ = 0.2542 kg m²); a literal, so that every build writes the same XML.
            flap_inertia: 0.0318,
            flap_spring: 0.0,
            hinge_offset: p.geometry.hinge_offset,
            precone: p.geometry.precone,
            radial_coupling: 2,
            segment_spacing: 0,
            airfoil_file: DEFAULT_AIRFOIL.to_string(),
            stall_params_file: DEFAULT_STALL.to_string(),
            blade_file: c.blade_file.to_string(),
        }
    }

    pub fn real(&self, id: RealParamId) -> f64 {
        match id {
            RealParamId::Radius => self.radius,
            RealParamId::Chord => self.chord,
            RealParamId::RootCutout => self.root_cutout,
            RealParamId::Twist => self.twist,
            RealParamId::Rho => self.rho,
            RealParamId::SpeedOfSound => self.speed_of_sound,
            RealParamId::MaxAzimuthStep => self.max_azimuth_step,
            RealParamId::InflowM11 => self.inflow_m11,
            RealParamId::FlapInertia => self.flap_inertia,
            RealParamId::FlapSpring => self.flap_spring,
            RealParamId::HingeOffset => self.hinge_offset,
            RealParamId::Precone => self.precone,
        }
    }

    pub fn set_real(&mut self, id: RealParamId, v: f64) {
        match id {
            RealParamId::Radius => self.radius = v,
            RealParamId::Chord => self.chord = v,
            RealParamId::RootCutout => self.root_cutout = v,
            RealParamId::Twist => self.twist = v,
            RealParamId::Rho => self.rho = v,
            RealParamId::SpeedOfSound => self.speed_of_sound = v,
            RealParamId::MaxAzimuthStep => self.max_azimuth_step = v,
            RealParamId::InflowM11 => self.inflow_m11 = v,
            RealParamId::FlapInertia => self.flap_inertia = v,
            RealParamId::FlapSpring => self.flap_spring = v,
            RealParamId::HingeOffset => self.hinge_offset = v,
            RealParamId::Precone => self.precone = v,
        }
    }

    pub fn int(&self, id: IntParamId) -> i32 {
        match id {
            IntParamId::NBlades => self.n_blades,
            IntParamId::NSegments => self.n_segments,
            IntParamId::InflowModel => self.inflow_model,
            IntParamId::InflowStates => self.inflow_states,
            IntParamId::RadialCoupling => self.radial_coupling,
            IntParamId::SegmentSpacing => self.segment_spacing,
        }
    }

    pub fn set_int(&mut self, id: IntParamId, v: i32) {
        match id {
            IntParamId::NBlades => self.n_blades = v,
            IntParamId::NSegments => self.n_segments = v,
            IntParamId::InflowModel => self.inflow_model = v,
            IntParamId::InflowStates => self.inflow_states = v,
            IntParamId::RadialCoupling => self.radial_coupling = v,
            IntParamId::SegmentSpacing => self.segment_spacing = v,
        }
    }

    pub fn boolean(&self, id: BoolParamId) -> bool {
        match id {
            BoolParamId::UnsteadySections => self.unsteady_sections,
            BoolParamId::DynamicStall => self.dynamic_stall,
            BoolParamId::LiftStall => self.lift_stall,
            BoolParamId::MomentStall => self.moment_stall,
            BoolParamId::SecondaryStall => self.secondary_stall,
            BoolParamId::Hysteresis => self.static_hysteresis,
            BoolParamId::SweepHooks => self.sweep_stall_hooks,
            BoolParamId::InflowBladePassage => self.inflow_blade_passage,
            BoolParamId::HingedFlap => self.hinged_flap,
        }
    }

    pub fn set_boolean(&mut self, id: BoolParamId, v: bool) {
        match id {
            BoolParamId::UnsteadySections => self.unsteady_sections = v,
            BoolParamId::DynamicStall => self.dynamic_stall = v,
            BoolParamId::LiftStall => self.lift_stall = v,
            BoolParamId::MomentStall => self.moment_stall = v,
            BoolParamId::SecondaryStall => self.secondary_stall = v,
            BoolParamId::Hysteresis => self.static_hysteresis = v,
            BoolParamId::SweepHooks => self.sweep_stall_hooks = v,
            BoolParamId::InflowBladePassage => self.inflow_blade_passage = v,
            BoolParamId::HingedFlap => self.hinged_flap = v,
        }
    }

    pub fn string(&self, id: StrParamId) -> &str {
        match id {
            StrParamId::AirfoilFile => &self.airfoil_file,
            StrParamId::StallParamsFile => &self.stall_params_file,
            StrParamId::BladeFile => &self.blade_file,
        }
    }

    pub fn set_string(&mut self, id: StrParamId, v: String) {
        match id {
            StrParamId::AirfoilFile => self.airfoil_file = v,
            StrParamId::StallParamsFile => self.stall_params_file = v,
            StrParamId::BladeFile => self.blade_file = v,
        }
    }

    /// The rotor parameters these FMU parameters describe.
    pub fn rotor_params(&self) -> RotorParams {
        RotorParams {
            geometry: GeometryParams {
                n_blades: self.n_blades as usize,
                n_segments: self.n_segments as usize,
                radius: self.radius,
                chord: self.chord,
                root_cutout: self.root_cutout,
                twist: self.twist,
                spacing: SegmentSpacing::from_index(self.segment_spacing).unwrap_or_default(),
                hinge_offset: self.hinge_offset,
                precone: self.precone,
            },
            rho: self.rho,
            speed_of_sound: self.speed_of_sound,
            max_azimuth_step: self.max_azimuth_step,
            inflow: match self.inflow_model {
                0 => InflowModel::Uniform(UniformInflow {
                    m11: self.inflow_m11,
                }),
                1 => InflowModel::PittPeters(PittPeters {
                    m11: self.inflow_m11,
                }),
                _ => InflowModel::PetersHe(PetersHe::new(
                    crate::rotor::inflow::peters_he::StateSet::qp_for_states(
                        self.inflow_states as usize,
                    )
                    .unwrap_or(4),
                )),
            },
            unsteady_sections: self.unsteady_sections,
            inflow_blade_passage: self.inflow_blade_passage,
            flap: self.hinged_flap.then_some(crate::rotor::FlapParams {
                inertia: self.flap_inertia,
                spring: self.flap_spring,
            }),
            radial_coupling: match self.radial_coupling {
                0 => crate::rotor::RadialCoupling::Off,
                1 => crate::rotor::RadialCoupling::SweepOnly,
                _ => crate::rotor::RadialCoupling::Convect,
            },
            stall: None,
            stall_sets: Vec::new(),
            blade: None,
        }
    }
}

/// Resolves `file` inside the resources directory; absolute paths and `..` are refused, so a
/// parameter cannot reach outside the FMU.
pub fn resolve_resource(
    resources: Option<&Path>,
    variable: &str,
    file: &str,
) -> Result<std::path::PathBuf, String> {
    let rel = Path::new(file);
    if file.trim().is_empty() {
        return Err(format!("{variable} is empty"));
    }
    if rel.is_absolute()
        || rel
            .components()
            .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(format!("{variable} '{file}' must be a relative path inside the resources folder (no '..', not absolute)"));
    }
    let dir = resources.ok_or_else(|| {
        format!("cannot load {variable} '{file}': the importer gave no usable fmuResourceLocation")
    })?;
    Ok(dir.join(rel))
}

/// Loads and validates the airfoil table `file` of the resources folder.
pub fn load_airfoil(resources: Option<&Path>, file: &str) -> Result<AirfoilTable, String> {
    let path = resolve_resource(resources, "airfoil_file", file)?;
    AirfoilTable::from_file(&path).map_err(|e| format!("airfoil table: {e}"))
}

/// Loads and parses the stall parameter file `file` of the resources folder.
pub fn load_stall_params(resources: Option<&Path>, file: &str) -> Result<StallParams, String> {
    let sp = resolve_resource(resources, "stall_params_file", file)?;
    let text = std::fs::read_to_string(&sp)
        .map_err(|e| format!("stall parameters {}: {e}", sp.display()))?;
    serde_json::from_str(&text)
        .map_err(|e| format!("stall parameters {}: line {}: {e}", sp.display(), e.line()))
}

/// A blade definition file of the resources folder and what it names, loaded and checked.
#[derive(Debug, Clone)]
pub struct LoadedBlade {
    pub blade: BladeDefinition,
    /// The airfoil tables and stall sets in the order of `blade.airfoils` / `blade.stall_sets`.
    pub airfoils: Vec<AirfoilTable>,
    pub stall_sets: Vec<StallParams>,
}

/// Loads blade definition `file` of the resources folder and every table it names (relative to
/// the resources folder), and, with `p`, checks that its geometry builds with those parameters
/// (segment count, radius, spacing: the offsets' slopes are in metres over R Δ(r/R), so they
/// are checked where the radius is final, at initialisation). Messages name the file, line
/// and column.
pub fn load_blade(
    resources: Option<&Path>,
    file: &str,
    p: Option<&FmuParams>,
) -> Result<LoadedBlade, String> {
    let path = resolve_resource(resources, "blade_file", file)?;
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("blade file {}: {e}", path.display()))?;
    let blade = BladeDefinition::parse(file, &text)?;
    // An offset too steep at every radius the FMU accepts is an error where the file is read;
    // one too steep only at the radius set now waits for the final radius (initialisation).
    let (_, radius_max) = RealParamId::Radius.bounds();
    if let Some((least, i, col, d)) = blade.least_radius() {
        if least > radius_max {
            return Err(format!(
                "{file}: line {}, column '{col}': the offset changes by {d} m over r/R {} to {}: steeper than {MAX_OFFSET_SLOPE} (45°) at any radius up to {radius_max} m (it needs R ≥ {least:.4} m)",
                blade.lines.get(i).copied().unwrap_or(0),
                blade.stations[i - 1].r_r,
                blade.stations[i].r_r
            ));
        }
    }
    // The first station that names table k (its line and column, for the message).
    let named_at = |col: &str, k: usize, pick: fn(&BladeStation) -> usize| {
        let i = blade
            .stations
            .iter()
            .position(|s| pick(s) == k)
            .unwrap_or(0);
        format!(
            "line {}, column '{col}'",
            blade.lines.get(i).copied().unwrap_or(0)
        )
    };
    let mut airfoils = Vec::new();
    for (k, a) in blade.airfoils.iter().enumerate() {
        let t = load_airfoil(resources, a)
            .map_err(|e| format!("{file}: {}: {e}", named_at("airfoil", k, |s| s.airfoil)))?;
        airfoils.push(t);
    }
    let mut stall_sets = Vec::new();
    for (k, a) in blade.stall_sets.iter().enumerate() {
        let mut t = load_stall_params(resources, a).map_err(|e| {
            format!(
                "{file}: {}: {e}",
                named_at("stall_params", k, |s| s.stall_params)
            )
        })?;
        t.provenance = None;
        stall_sets.push(t);
    }
    if let Some(p) = p {
        let mut g = p.rotor_params().geometry;
        g.n_segments = g.n_segments.max(1);
        Segments::from_blade(&g, &blade)?;
    }
    Ok(LoadedBlade {
        blade,
        airfoils,
        stall_sets,
    })
}

/// The model behind one FMU instance.
#[derive(Debug, Clone)]
pub struct Model {
    pub config: Config,
    pub params: FmuParams,
    pub inputs: RotorInputs,
    /// Per-section structural inputs (`--structural-inputs` builds; empty otherwise).
    pub elastic: ElasticInputs,
    pub rotor: Option<Rotor>,
    pub state: RotorState,
    pub outputs: RotorOutputs,
    pub outputs_valid: bool,
    pub ws: Option<Workspace>,
    /// The workspace's cached evaluation is of `state` as it is now: `outputs` evaluated it
    /// there (at the end of a step or on a read) and nothing was evaluated or replaced since.
    /// The next step then vouches for its start state (`Rotor::advance_into_vouched`).
    /// Set only where the outputs are evaluated at `state`; cleared wherever `state` or `ws` is
    /// replaced, and at the start of a step (a failed step leaves the cache elsewhere).
    pub record_in_cache: bool,
    /// Scratch state and outputs for a step (buffers reused, see `Instance::do_step`).
    pub spare_state: RotorState,
    pub spare_outputs: RotorOutputs,
    /// The fixed parameters the current `rotor` was built from.
    built_from: Option<FmuParams>,
    /// What the last build decided and the log should say (which parameters a blade file
    /// overrides); taken by the instance.
    pub build_notes: Vec<String>,
}

impl Model {
    pub fn new(config: Config) -> Model {
        Model {
            config,
            params: FmuParams::defaults(config),
            inputs: RotorInputs::default(),
            elastic: if config.structural_inputs {
                ElasticInputs::zeros(config.n_blades * config.n_segments)
            } else {
                ElasticInputs::default()
            },
            rotor: None,
            state: RotorState {
                time: 0.0,
                x: Vec::new(),
                stall: Vec::new(),
                events: Vec::new(),
                history: Default::default(),
                vortex: Vec::new(),
                lev: Vec::new(),
            },
            outputs: RotorOutputs::default(),
            outputs_valid: false,
            ws: None,
            record_in_cache: false,
            spare_state: RotorState::default(),
            spare_outputs: RotorOutputs::default(),
            built_from: None,
            build_notes: Vec::new(),
        }
    }

    /// Builds the rotor from the parameters (loading and validating the airfoil table), unless it
    /// was already built from the same fixed parameters. Tunable parameters are applied in place.
    pub fn build(&mut self, resources: Option<&Path>) -> Result<(), String> {
        let fixed_same = self.built_from.as_ref().is_some_and(|b| {
            let mut b = b.clone();
            b.rho = self.params.rho;
            b.speed_of_sound = self.params.speed_of_sound;
            b.max_azimuth_step = self.params.max_azimuth_step;
            b == self.params
        });
        if fixed_same {
            self.apply_tunables();
            return Ok(());
        }
        let mut rp = self.params.rotor_params();
        let (tables, stall) = if self.params.blade_file.is_empty() {
            let table = load_airfoil(resources, &self.params.airfoil_file)?;
            let stall = if self.params.dynamic_stall {
                Some(load_stall_params(
                    resources,
                    &self.params.stall_params_file,
                )?)
            } else {
                None
            };
            (vec![table], stall)
        } else {
            let f = &self.params.blade_file;
            let lb = load_blade(resources, f, Some(&self.params))?;
            let stall = if self.params.dynamic_stall {
                // Per-station sets must agree on the layer's structure (which states a section
                // has): name the two files that do not.
                let s0 = &lb.stall_sets[0];
                if let Some((k, _)) = lb
                    .stall_sets
                    .iter()
                    .enumerate()
                    .find(|(_, s)| s.lev != s0.lev || s.secondary_stall != s0.secondary_stall)
                {
                    return Err(format!(
                        "{f}: column 'stall_params': '{}' and '{}' differ in lev or secondary_stall; the stations' stall sets must agree on them",
                        lb.blade.stall_sets[0], lb.blade.stall_sets[k]
                    ));
                }
                rp.stall_sets = lb
                    .stall_sets
                    .iter()
                    .map(|s| self.switched(s.clone()))
                    .collect();
                lb.stall_sets.first().cloned()
            } else {
                None
            };
            self.build_notes.push(format!(
                "blade_file '{f}' ({} stations, {} airfoil table(s)) wins over chord, twist, root_cutout (it gives r/R {} to 1), airfoil_file and stall_params_file; radius {} m scales its r/R",
                lb.blade.stations.len(),
                lb.airfoils.len(),
                lb.blade.stations[0].r_r,
                self.params.radius
            ));
            rp.blade = Some(lb.blade);
            (lb.airfoils, stall)
        };
        if let Some(stall) = stall {
            rp.stall = Some(self.switched(stall));
        }
        let rotor = Rotor::with_tables(rp, tables)?;
        // Every step vouches for its start state where it can (`record_in_cache`): the cache
        // needs no copy of the stall-layer arrays.
        let mut ws = rotor.workspace();
        ws.keep_only_vouched_evaluations();
        self.ws = Some(ws);
        self.record_in_cache = false;
        self.rotor = Some(rotor);
        self.built_from = Some(self.params.clone());
        self.outputs_valid = false;
        Ok(())
    }

    /// A stall set with the FMU's switches applied (they override the file's), no provenance.
    fn switched(&self, mut stall: StallParams) -> StallParams {
        stall.provenance = None;
        stall.lift_stall &= self.params.lift_stall;
        stall.moment_stall &= self.params.moment_stall;
        stall.secondary_stall &= self.params.secondary_stall;
        stall.hysteresis &= self.params.static_hysteresis;
        stall.sweep_hooks &= self.params.sweep_stall_hooks;
        stall
    }

    /// Copies the tunable parameters into the built rotor.
    pub fn apply_tunables(&mut self) {
        if let Some(r) = &mut self.rotor {
            r.params.rho = self.params.rho;
            r.params.speed_of_sound = self.params.speed_of_sound;
            r.params.max_azimuth_step = self.params.max_azimuth_step;
        }
        self.outputs_valid = false;
    }

    /// The steady initial state at `time` for the current inputs.
    pub fn initialize(&mut self, time: f64) {
        let (Some(r), Some(ws)) = (&self.rotor, &mut self.ws) else {
            return;
        };
        ws.set_elastic(&self.elastic);
        self.state = r.initial_state(&self.inputs, time, ws);
        self.record_in_cache = false;
        self.outputs_valid = false;
    }

    /// Recomputes the outputs if inputs or state changed since the last evaluation.
    pub fn refresh_outputs(&mut self) {
        if self.outputs_valid {
            return;
        }
        if let (Some(r), Some(ws)) = (&self.rotor, &mut self.ws) {
            // A state restored from before initialisation has no state vector yet (found by the
            // property tests): keep the last outputs for debug reads until it is initialised.
            if self.state.x.len() == r.layout.len {
                ws.set_elastic(&self.elastic);
                r.outputs(&self.inputs, &self.state, ws, &mut self.outputs);
                self.outputs_valid = true;
                self.record_in_cache = true;
            }
        }
    }
}
