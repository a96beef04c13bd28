//! The one variable table: name, value reference, type, causality, variability, initial, start,
//! unit, bounds and description of every FMU variable, and the slot of the model it reads or
//! writes. Get/Set dispatch, the which-state-may-set-what checks, modelDescription.xml, the
//! GUID and the documentation page are all generated from it.

pub use super::attributes::{Causality, Config, Initial, VarType, Variability};
use super::model::{
    BladeQty, BoolParamId, ElasticQty, FmuParams, InputId, IntParamId, OutScalar, RealParamId,
    SectionQty, SegmentQty, StrParamId,
};
use super::state_machine::FmiState;
pub use super::units::{UnitDef, UNITS};

/// Outputs `inflow_state[1..28]`: the largest Peters–He set offered (Q_p = 6).
pub const MAX_INFLOW_STATES: usize = 28;

/// Where a variable's value lives in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    Input(InputId),
    RealParam(RealParamId),
    IntParam(IntParamId),
    BoolParam(BoolParamId),
    StrParam(StrParamId),
    /// Segment centre radius `r[j]` (0-based j).
    SegmentRadius(usize),
    /// Segment width `dr[j]`.
    SegmentWidth(usize),
    /// Segment geometry (chord, twist, offsets) of segment j.
    Segment(SegmentQty, usize),
    Out(OutScalar),
    /// A per-section output at flat index q·K + j.
    Section(SectionQty, usize),
    /// Inflow state i (0-based), nondimensional by ΩR; 0 beyond the active count.
    InflowState(usize),
    /// A per-blade output of blade q (0-based).
    Blade(BladeQty, usize),
    /// A per-section structural input at flat index q·K + j (`--structural-inputs` builds).
    SectionInput(ElasticQty, usize),
}

/// A start value of the XML.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    pub start: Option<Start>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub slot: Slot,
}

impl Variable {
    /// FMI 2.0 §2.2.7 / fmi-conventions.md §3: may this variable be set in `state`?
    pub fn settable_in(&self, state: FmiState) -> bool {
        use FmiState as S;
        match self.causality {
            Causality::Independent | Causality::Output | Causality::CalculatedParameter => false,
            // Inputs are also accepted before initialisation (the compliance checker sets them
            // there; the leniency is on purpose, conventions §3).
            Causality::Input => matches!(
                state,
                S::Instantiated | S::InitializationMode | S::StepComplete
            ),
            Causality::Parameter => match state {
                S::Instantiated | S::InitializationMode => true,
                S::StepComplete => self.variability == Variability::Tunable,
                _ => false,
            },
        }
    }
}

/// The variable table of one build configuration, with per-type value-reference indexes.
#[derive(Debug, Clone)]
pub struct VariableTable {
    pub config: Config,
    pub vars: Vec<Variable>,
    /// by_vr[vr] = index into `vars`. Value references are unique across all types (one counter
    /// in table order): FMI 2.0 allows each type its own numbering, but a master that sets a value
    /// through the wrong type's function (cofmpy sets every start value with fmi2SetReal) would
    /// then silently write another variable; with one numbering it gets "is not of type Real".
    by_vr: Vec<usize>,
    /// (type, slot) of each value reference, compact (a Get of every section output per step
    /// reads it; the `Variable`s are hundreds of bytes apart).
    slots: Vec<(VarType, Slot)>,
    /// How fmi2GetReal reads each value reference ([`RealRead`]), from `slots`.
    real_reads: Vec<RealRead>,
}

/// How fmi2GetReal reads a value reference, precomputed from its slot, so that the per-step
/// read of every section's outputs (a structural or load coupling) is a column index and an
/// element index instead of a match on the slot and the quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RealRead {
    /// Not a Real variable (or no variable at all).
    NotReal,
    /// A per-section output: column [`SectionQty::column`] of the outputs, element i.
    Column(u8, u32),
    /// Any other Real (totals, per-blade outputs, the sweep, inputs, parameters, geometry):
    /// read through its slot.
    Slot,
}

impl RealRead {
    fn of(ty: VarType, slot: Slot) -> RealRead {
        match (ty, slot) {
            (VarType::Real, Slot::Section(q, i)) => match (q.column(), u32::try_from(i)) {
                (Some(c), Ok(i)) => RealRead::Column(c, i),
                _ => RealRead::Slot,
            },
            (VarType::Real, _) => RealRead::Slot,
            _ => RealRead::NotReal,
        }
    }
}

struct Builder {
    vars: Vec<Variable>,
    next_vr: u32,
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn add(
        &mut self,
        name: String,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        initial: Initial,
        start: Option<Start>,
        unit: Option<&'static str>,
        bounds: (Option<f64>, Option<f64>),
        description: String,
        slot: Slot,
    ) {
        let vr = self.next_vr;
        self.next_vr += 1;
        let display_unit = match unit {
            Some("rad") => Some("deg"),
            Some("rad/s") if matches!(slot, Slot::Input(InputId::Omega)) => Some("rpm"),
            _ => None,
        };
        self.vars.push(Variable {
            name,
            vr,
            ty,
            causality,
            variability,
            initial,
            start,
            unit,
            display_unit,
            min: bounds.0,
            max: bounds.1,
            description,
            slot,
        });
    }
}

impl VariableTable {
    pub fn new(config: Config) -> VariableTable {
        use Causality as C;
        use Variability as V;
        let d = FmuParams::defaults(config);
        let mut b = Builder {
            vars: Vec::new(),
            next_vr: 0,
        };
        // No `time` variable: it is optional in FMI 2.0 (§2.2.7), and FMI Library (libcosim,
        // OMSimulator and other FMIL-based masters) warns on every load that an independent
        // variable has no start value, which the standard forbids it to have.
        for &id in InputId::ALL {
            let (lo, hi) = id.bounds();
            b.add(
                id.name().into(),
                VarType::Real,
                C::Input,
                V::Continuous,
                Initial::Absent,
                Some(Start::Real(id.start())),
                Some(id.unit()),
                (Some(lo), Some(hi)),
                id.description().into(),
                Slot::Input(id),
            );
        }
        if config.structural_inputs {
            for &qty in ElasticQty::ALL {
                let (lo, hi) = qty.bounds();
                for q in 0..config.n_blades {
                    for j in 0..config.n_segments {
                        b.add(
                            format!("{}[{},{}]", qty.name(), q + 1, j + 1),
                            VarType::Real,
                            C::Input,
                            V::Continuous,
                            Initial::Absent,
                            Some(Start::Real(0.0)),
                            Some(qty.unit()),
                            (Some(lo), Some(hi)),
                            format!("{}, blade {}, segment {}", qty.description(), q + 1, j + 1),
                            Slot::SectionInput(qty, q * config.n_segments + j),
                        );
                    }
                }
            }
        }
        for &id in RealParamId::ALL {
            let (lo, hi) = id.bounds();
            b.add(
                id.name().into(),
                VarType::Real,
                C::Parameter,
                id.variability(),
                Initial::Exact,
                Some(Start::Real(d.real(id))),
                Some(id.unit()).filter(|u| !u.is_empty()),
                (Some(lo), Some(hi)),
                id.description().into(),
                Slot::RealParam(id),
            );
        }
        for &id in IntParamId::ALL {
            let (lo, hi) = id.bounds(config);
            b.add(
                id.name().into(),
                VarType::Integer,
                C::Parameter,
                V::Fixed,
                Initial::Exact,
                Some(Start::Integer(d.int(id))),
                None,
                (Some(lo as f64), Some(hi as f64)),
                id.description().into(),
                Slot::IntParam(id),
            );
        }
        for &id in BoolParamId::ALL {
            b.add(
                id.name().into(),
                VarType::Boolean,
                C::Parameter,
                V::Fixed,
                Initial::Exact,
                Some(Start::Boolean(d.boolean(id))),
                None,
                (None, None),
                id.description().into(),
                Slot::BoolParam(id),
            );
        }
        for &id in StrParamId::ALL {
            b.add(
                id.name().into(),
                VarType::String,
                C::Parameter,
                V::Fixed,
                Initial::Exact,
                Some(Start::String(d.string(id).to_string())),
                None,
                (None, None),
                id.description().into(),
                Slot::StrParam(id),
            );
        }
        for j in 0..config.n_segments {
            b.add(
                format!("r[{}]", j + 1),
                VarType::Real,
                C::CalculatedParameter,
                V::Fixed,
                Initial::Calculated,
                None,
                Some("m"),
                (None, None),
                format!("Centre radius of segment {}", j + 1),
                Slot::SegmentRadius(j),
            );
        }
        for j in 0..config.n_segments {
            b.add(
                format!("dr[{}]", j + 1),
                VarType::Real,
                C::CalculatedParameter,
                V::Fixed,
                Initial::Calculated,
                None,
                Some("m"),
                (None, None),
                format!("Width of segment {}", j + 1),
                Slot::SegmentWidth(j),
            );
        }
        for &qty in SegmentQty::ALL {
            for j in 0..config.n_segments {
                b.add(
                    format!("{}[{}]", qty.name(), j + 1),
                    VarType::Real,
                    C::CalculatedParameter,
                    V::Fixed,
                    Initial::Calculated,
                    None,
                    Some(qty.unit()),
                    (None, None),
                    format!("{} {}", qty.description(), j + 1),
                    Slot::Segment(qty, j),
                );
            }
        }
        for &id in OutScalar::ALL {
            b.add(
                id.name().into(),
                VarType::Real,
                C::Output,
                V::Continuous,
                Initial::Calculated,
                None,
                Some(id.unit()).filter(|u| !u.is_empty()),
                (None, None),
                id.description().into(),
                Slot::Out(id),
            );
        }
        for i in 0..MAX_INFLOW_STATES {
            b.add(format!("inflow_state[{}]", i + 1), VarType::Real, C::Output, V::Continuous, Initial::Calculated, None, None, (None, None), format!("Inflow state {} over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)", i + 1), Slot::InflowState(i));
        }
        for &qty in BladeQty::ALL {
            for q in 0..config.n_blades {
                b.add(
                    format!("{}[{}]", qty.name(), q + 1),
                    VarType::Real,
                    C::Output,
                    V::Continuous,
                    Initial::Calculated,
                    None,
                    Some(qty.unit()),
                    (None, None),
                    format!("{}, blade {}", qty.description(), q + 1),
                    Slot::Blade(qty, q),
                );
            }
        }
        for &qty in SectionQty::ALL {
            for q in 0..config.n_blades {
                for j in 0..config.n_segments {
                    b.add(
                        format!("{}[{},{}]", qty.name(), q + 1, j + 1),
                        VarType::Real,
                        C::Output,
                        V::Continuous,
                        Initial::Calculated,
                        None,
                        Some(qty.unit()).filter(|u| !u.is_empty()),
                        (None, None),
                        format!("{}, blade {}, segment {}", qty.description(), q + 1, j + 1),
                        Slot::Section(qty, q * config.n_segments + j),
                    );
                }
            }
        }
        let by_vr: Vec<usize> = (0..b.vars.len()).collect();
        debug_assert!(b.vars.iter().enumerate().all(|(i, v)| v.vr as usize == i));
        let slots: Vec<(VarType, Slot)> = b.vars.iter().map(|v| (v.ty, v.slot)).collect();
        let real_reads = slots.iter().map(|&(t, s)| RealRead::of(t, s)).collect();
        VariableTable {
            config,
            vars: b.vars,
            by_vr,
            slots,
            real_reads,
        }
    }

    /// How fmi2GetReal reads value reference `vr` ([`RealRead::NotReal`] for none).
    #[inline]
    pub fn real_read(&self, vr: u32) -> RealRead {
        self.real_reads
            .get(vr as usize)
            .copied()
            .unwrap_or(RealRead::NotReal)
    }

    /// The slot of value reference `vr` if it is of type `ty` ([`Self::lookup`]'s, from the
    /// compact table).
    #[inline]
    pub fn slot(&self, ty: VarType, vr: u32) -> Option<Slot> {
        match self.slots.get(vr as usize) {
            Some(&(t, slot)) if t == ty => Some(slot),
            _ => None,
        }
    }

    /// The variable with value reference `vr` of type `ty`.
    pub fn lookup(&self, ty: VarType, vr: u32) -> Option<&Variable> {
        self.by_vr
            .get(vr as usize)
            .map(|&i| &self.vars[i])
            .filter(|v| v.ty == ty)
    }

    /// The variable of any type with value reference `vr` (for error messages).
    pub fn any_with_vr(&self, vr: u32) -> Vec<&Variable> {
        self.vars.iter().filter(|v| v.vr == vr).collect()
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }
}

#[cfg(test)]
mod tests;
