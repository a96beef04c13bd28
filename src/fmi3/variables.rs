//! The FMI 3.0 view of the one variable table: every per-section, per-blade, per-segment and
//! per-inflow-state group of scalars becomes one array variable, with the name of the group
//! without the index and the value reference of its first element. The dimensions are the
//! structural parameters `n_blades` and `n_segments` (type UInt64, as FMI 3.0 requires of a
//! `<Dimension>` reference) or, for the inflow states, a fixed size. The FMI 3.0 model
//! description and the FMI 3.0 C API both read this view; the values behind it are the core's.

use crate::fmi2::model::IntParamId;
use crate::fmi2::variables::{Causality, Initial, Slot, Start, VarType, Variable, VariableTable};

/// The FMI 3.0 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    UInt64,
    Boolean,
    String,
}

impl Type3 {
    pub fn name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::UInt64 => "UInt64",
            Type3::Boolean => "Boolean",
            Type3::String => "String",
        }
    }
}

/// One `<Dimension>` of an array variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    /// `start="N"`.
    Fixed(u64),
    /// `valueReference` of a structural parameter.
    Param(u32),
}

/// What the values of an FMI 3.0 variable are in the core.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Elements {
    /// The independent variable `time` (FMI 3.0 requires exactly one): the FMU time.
    Time,
    /// The core value references `first .. first + len`, row-major.
    Core { first: u32, len: u32 },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Var3 {
    pub name: String,
    pub vr: u32,
    pub ty: Type3,
    pub causality: &'static str,
    pub variability: &'static str,
    pub initial: Option<&'static str>,
    /// Row-major start values (one for a scalar, every element for an array).
    pub start: Vec<Start>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub dims: Vec<Dim>,
    pub elements: Elements,
}

impl Var3 {
    /// Number of scalar values (1 for a scalar).
    pub fn len(&self) -> usize {
        match self.elements {
            Elements::Time => 1,
            Elements::Core { len, .. } => len as usize,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The FMI 3.0 variables of one build configuration.
#[derive(Debug, Clone)]
pub struct Table3 {
    pub vars: Vec<Var3>,
    /// by_vr[vr] = index into `vars` (u32::MAX: no FMI 3.0 variable has this reference).
    by_vr: Vec<u32>,
    pub time_vr: u32,
}

/// The group key of a core variable: its name without the index (`CL[2,3]` → `CL`).
fn stem(name: &str) -> &str {
    name.split_once('[').map_or(name, |(s, _)| s)
}

fn is_dimension(v: &Variable) -> bool {
    matches!(
        v.slot,
        Slot::IntParam(IntParamId::NBlades) | Slot::IntParam(IntParamId::NSegments)
    )
}

/// The description of the array a group of scalars forms.
fn array_description(first: &Variable) -> String {
    match first.slot {
        Slot::Section(q, _) => format!("{} (blade, segment)", q.description()),
        Slot::SectionInput(q, _) => format!("{} (blade, segment)", q.description()),
        Slot::Blade(q, _) => format!("{} (per blade)", q.description()),
        Slot::SegmentRadius(_) => "Centre radius of each segment".into(),
        Slot::SegmentWidth(_) => "Width of each segment".into(),
        Slot::Segment(q, _) => format!("{} (per segment)", q.description()),
        Slot::InflowState(_) => first
            .description
            .replacen("Inflow state 1 ", "Inflow states ", 1),
        _ => first.description.clone(),
    }
}

impl Table3 {
    pub fn new(t: &VariableTable) -> Table3 {
        let vr_of = |id: IntParamId| {
            t.vars
                .iter()
                .find(|v| v.slot == Slot::IntParam(id))
                .map(|v| v.vr)
                .expect("the table has the dimension parameters")
        };
        let (nb, ns) = (vr_of(IntParamId::NBlades), vr_of(IntParamId::NSegments));
        let mut vars = Vec::new();
        let mut i = 0;
        while i < t.vars.len() {
            let v = &t.vars[i];
            let name = stem(&v.name);
            let n = t.vars[i..]
                .iter()
                .take_while(|w| w.name.contains('[') && stem(&w.name) == name)
                .count()
                .max(1);
            let group = &t.vars[i..i + n];
            let arrayed = v.name.contains('[');
            let dims = if !arrayed {
                Vec::new()
            } else {
                match v.slot {
                    Slot::Section(..) | Slot::SectionInput(..) => {
                        vec![Dim::Param(nb), Dim::Param(ns)]
                    }
                    Slot::Blade(..) => vec![Dim::Param(nb)],
                    Slot::SegmentRadius(_) | Slot::SegmentWidth(_) | Slot::Segment(..) => {
                        vec![Dim::Param(ns)]
                    }
                    _ => vec![Dim::Fixed(n as u64)],
                }
            };
            let ty = match v.ty {
                VarType::Real => Type3::Float64,
                VarType::Integer if is_dimension(v) => Type3::UInt64,
                VarType::Integer => Type3::Int32,
                VarType::Boolean => Type3::Boolean,
                VarType::String => Type3::String,
            };
            let causality = match v.causality {
                Causality::Parameter if is_dimension(v) => "structuralParameter",
                c => c.xml(),
            };
            let initial = match (v.causality, v.initial) {
                // FMI 3.0: an input's initial is "exact" (its default); leave it out as in 2.0.
                (_, Initial::Absent) => None,
                (_, i) => i.xml(),
            };
            let variability = v.variability.xml();
            // The blade geometry per segment (FMI 2.0 `chord[j]`, `twist[j]`, …) would share its
            // name with the scalar parameters `chord` and `twist` once the index is dropped:
            // FMI 3.0 names these arrays `segment_chord`, `segment_twist`, … (all five alike).
            let name = match v.slot {
                Slot::Segment(..) if arrayed => format!("segment_{name}"),
                _ => name.to_string(),
            };
            vars.push(Var3 {
                name,
                vr: v.vr,
                ty,
                causality,
                variability,
                initial,
                start: group.iter().filter_map(|w| w.start.clone()).collect(),
                unit: v.unit,
                display_unit: v.display_unit,
                min: v.min,
                max: v.max,
                description: if arrayed {
                    array_description(v)
                } else {
                    v.description.clone()
                },
                dims,
                elements: Elements::Core {
                    first: v.vr,
                    len: n as u32,
                },
            });
            i += n;
        }
        let time_vr = t.vars.len() as u32;
        vars.insert(
            0,
            Var3 {
                name: "time".into(),
                vr: time_vr,
                ty: Type3::Float64,
                causality: "independent",
                variability: "continuous",
                initial: None,
                start: Vec::new(),
                unit: Some("s"),
                display_unit: None,
                min: None,
                max: None,
                description: "Simulation time".into(),
                dims: Vec::new(),
                elements: Elements::Time,
            },
        );
        let mut by_vr = vec![u32::MAX; time_vr as usize + 1];
        for (k, v) in vars.iter().enumerate() {
            by_vr[v.vr as usize] = k as u32;
        }
        Table3 {
            vars,
            by_vr,
            time_vr,
        }
    }

    /// The FMI 3.0 variable with value reference `vr`.
    pub fn lookup(&self, vr: u32) -> Option<&Var3> {
        match self.by_vr.get(vr as usize) {
            Some(&k) if k != u32::MAX => Some(&self.vars[k as usize]),
            _ => None,
        }
    }

    pub fn by_name(&self, name: &str) -> Option<&Var3> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Translates the value references of an FMI 3.0 Get/Set of type `ty` into the core's
    /// scalar value references, row-major, into `out` (cleared first); `TIME` stands for the
    /// independent variable. Checks every reference and that `n_values` is the number of
    /// scalar values they name (FMI 3.0 §2.2.6.2).
    pub fn expand(
        &self,
        ty: Type3,
        vrs: &[u32],
        n_values: usize,
        out: &mut Vec<u32>,
    ) -> Result<(), String> {
        out.clear();
        for &vr in vrs {
            let Some(v) = self.lookup(vr) else {
                return Err(format!("unknown value reference {vr}"));
            };
            if v.ty != ty {
                return Err(format!(
                    "value reference {vr} is not of type {} (it is {} '{}')",
                    ty.name(),
                    v.ty.name(),
                    v.name
                ));
            }
            match v.elements {
                Elements::Time => out.push(TIME),
                Elements::Core { first, len } => out.extend(first..first + len),
            }
        }
        if out.len() != n_values {
            return Err(format!(
                "nValues = {n_values}, but the {} value references name {} values",
                vrs.len(),
                out.len()
            ));
        }
        Ok(())
    }
}

/// Stands for the independent variable in an expanded value-reference list.
pub const TIME: u32 = u32::MAX;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::Config;

    /// Every core scalar belongs to exactly one FMI 3.0 variable, at its row-major place; the
    /// arrays have the shape their dimensions give; the one independent variable is time.
    #[test]
    fn the_view_covers_the_table_once_row_major() {
        for structural_inputs in [false, true] {
            let c = Config {
                structural_inputs,
                ..Config::DEFAULT
            };
            let t = VariableTable::new(c);
            let v3 = Table3::new(&t);
            let mut seen = vec![0u32; t.vars.len()];
            for v in &v3.vars {
                let Elements::Core { first, len } = v.elements else {
                    assert_eq!(v.name, "time");
                    continue;
                };
                let shape: usize = v
                    .dims
                    .iter()
                    .map(|d| match *d {
                        Dim::Fixed(n) => n as usize,
                        Dim::Param(vr) if vr == v3.by_name("n_blades").unwrap().vr => c.n_blades,
                        Dim::Param(_) => c.n_segments,
                    })
                    .product();
                assert_eq!(shape, len as usize, "{}", v.name);
                for k in first..first + len {
                    seen[k as usize] += 1;
                }
                if v.dims.len() == 2 {
                    // Row-major: element (q, j) is the core's `name[q+1,j+1]`.
                    let (q, j) = (c.n_blades - 1, 2);
                    let core = &t.vars[(first as usize) + q * c.n_segments + j];
                    assert_eq!(core.name, format!("{}[{},{}]", v.name, q + 1, j + 1));
                }
            }
            assert!(seen.iter().all(|&n| n == 1));
            // FMI 3.0 requires unique names (the per-segment geometry arrays must not take the
            // names of the scalar parameters `chord` and `twist`).
            let mut names: Vec<&str> = v3.vars.iter().map(|v| v.name.as_str()).collect();
            names.sort_unstable();
            let n_names = names.len();
            names.dedup();
            assert_eq!(names.len(), n_names, "duplicate FMI 3.0 variable names");
            assert_eq!(
                v3.by_name("segment_chord").unwrap().dims,
                vec![Dim::Param(v3.by_name("n_segments").unwrap().vr)]
            );
            assert_eq!(
                v3.vars
                    .iter()
                    .filter(|v| v.causality == "independent")
                    .count(),
                1
            );
            let cl = v3.by_name("CL").unwrap();
            assert_eq!(cl.len(), c.n_blades * c.n_segments);
            assert_eq!(v3.by_name("n_blades").unwrap().ty, Type3::UInt64);
            assert_eq!(
                v3.by_name("inflow_state").unwrap().dims,
                vec![Dim::Fixed(28)]
            );
        }
    }

    #[test]
    fn expand_checks_types_and_counts() {
        let t = VariableTable::new(Config::DEFAULT);
        let v3 = Table3::new(&t);
        let cl = v3.by_name("CL").unwrap().vr;
        let thrust = v3.by_name("thrust").unwrap().vr;
        let mut out = Vec::new();
        v3.expand(Type3::Float64, &[thrust, cl], 41, &mut out)
            .unwrap();
        assert_eq!(out[0], t.by_name("thrust").unwrap().vr);
        assert_eq!(out[1], t.by_name("CL[1,1]").unwrap().vr);
        assert_eq!(out[40], t.by_name("CL[4,10]").unwrap().vr);
        let e = v3
            .expand(Type3::Float64, &[cl], 40 - 1, &mut out)
            .unwrap_err();
        assert!(e.contains("nValues = 39") && e.contains("40 values"), "{e}");
        let nb = v3.by_name("n_blades").unwrap().vr;
        let e = v3.expand(Type3::Int32, &[nb], 1, &mut out).unwrap_err();
        assert!(
            e.contains("not of type Int32") && e.contains("UInt64"),
            "{e}"
        );
        // An element's reference inside an array is not a variable of its own.
        let e = v3
            .expand(Type3::Float64, &[cl + 1], 1, &mut out)
            .unwrap_err();
        assert!(e.contains("unknown value reference"), "{e}");
    }
}
