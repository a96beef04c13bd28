//! The FMI 3.0 modelDescription.xml, instantiation token and documentation page, generated from
//! the FMI 3.0 view of the one variable table ([`Table3`]). XML is written with serde +
//! quick-xml, with the parts the FMI 2.0 one shares (`crate::fmi2::description_parts`):
//! `fmi-schema` 0.8.0 (the `fmi` crate's types) has no `unit`, `displayUnit` or `quantity` on a
//! `<Float64>` variable and rejects unknown attributes, so it could not write this file, and it
//! reads it back only because units go through `<TypeDefinitions>` (one `<Float64Type>` per
//! unit and display unit), which FMI 3.0 allows.

use super::variables::{Dim, Table3, Type3, Var3};
use crate::fmi2::description_parts::{
    braced_hash, html_escape, html_page, ModelDescription, MODEL_IDENTIFIER,
};
use crate::fmi2::variables::{Config, Start, VariableTable};
use serde::Serialize;

#[derive(Serialize)]
struct CoSim {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    /// fmi3DoStep calls the importer's intermediateUpdate at every internal step boundary.
    #[serde(rename = "@providesIntermediateUpdate")]
    intermediate_update: bool,
    /// … and returns there when asked (with earlyReturnAllowed); it never returns early on its
    /// own (`mightReturnEarlyFromDoStep` stays false).
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    early_return: bool,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "Float64Type")]
    types: Vec<Float64Type>,
}

#[derive(Serialize)]
struct Float64Type {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@unit")]
    unit: &'static str,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    vars: Vec<VarElement>,
}

#[derive(Serialize)]
enum VarElement {
    Float64(VarAttrs),
    Int32(VarAttrs),
    UInt64(VarAttrs),
    Boolean(VarAttrs),
    String(VarAttrs),
}

#[derive(Serialize)]
struct VarAttrs {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty")]
    dims: Vec<Dimension>,
    /// A String variable's start value is a child element in FMI 3.0.
    #[serde(rename = "Start", skip_serializing_if = "Vec::is_empty")]
    string_start: Vec<StringStart>,
}

#[derive(Serialize)]
struct Dimension {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<u64>,
    #[serde(rename = "@valueReference", skip_serializing_if = "Option::is_none")]
    vr: Option<u32>,
}

#[derive(Serialize)]
struct StringStart {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Output")]
    outputs: Vec<Unknown>,
    #[serde(rename = "InitialUnknown")]
    initial_unknowns: Vec<Unknown>,
}

/// `dependencies` is left out ("depends on everything"), as in the FMI 2.0 description.
#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    vr: u32,
}

/// The `<Float64Type>` name of a unit and display unit.
fn type_name(unit: &str, display: Option<&str>) -> String {
    match display {
        Some(d) => format!("{unit} in {d}"),
        None => unit.to_string(),
    }
}

fn join<T: std::fmt::Display>(xs: impl Iterator<Item = T>) -> Option<String> {
    let s: Vec<String> = xs.map(|x| x.to_string()).collect();
    (!s.is_empty()).then(|| s.join(" "))
}

fn variable(v: &Var3) -> VarElement {
    let reals = || {
        v.start.iter().filter_map(|s| match s {
            Start::Real(x) => Some(*x),
            _ => None,
        })
    };
    let ints = || {
        v.start.iter().filter_map(|s| match s {
            Start::Integer(x) => Some(*x),
            _ => None,
        })
    };
    let int_bound = |x: Option<f64>| x.map(|x| (x as i64).to_string());
    let (start, min, max) = match v.ty {
        Type3::Float64 => (
            join(reals()),
            v.min.map(|x| x.to_string()),
            v.max.map(|x| x.to_string()),
        ),
        Type3::Int32 | Type3::UInt64 => (join(ints()), int_bound(v.min), int_bound(v.max)),
        Type3::Boolean => (
            join(v.start.iter().filter_map(|s| match s {
                Start::Boolean(b) => Some(*b),
                _ => None,
            })),
            None,
            None,
        ),
        Type3::String => (None, None, None),
    };
    let attrs = VarAttrs {
        name: v.name.clone(),
        vr: v.vr,
        description: v.description.clone(),
        causality: v.causality,
        variability: v.variability,
        initial: v.initial,
        declared_type: v.unit.map(|u| type_name(u, v.display_unit)),
        min,
        max,
        start,
        dims: v
            .dims
            .iter()
            .map(|d| match *d {
                Dim::Fixed(n) => Dimension {
                    start: Some(n),
                    vr: None,
                },
                Dim::Param(vr) => Dimension {
                    start: None,
                    vr: Some(vr),
                },
            })
            .collect(),
        string_start: v
            .start
            .iter()
            .filter_map(|s| match s {
                Start::String(x) => Some(StringStart { value: x.clone() }),
                _ => None,
            })
            .collect(),
    };
    match v.ty {
        Type3::Float64 => VarElement::Float64(attrs),
        Type3::Int32 => VarElement::Int32(attrs),
        Type3::UInt64 => VarElement::UInt64(attrs),
        Type3::Boolean => VarElement::Boolean(attrs),
        Type3::String => VarElement::String(attrs),
    }
}

fn render(config: Config, token: String, date: Option<String>) -> String {
    let t3 = Table3::new(&VariableTable::new(config));
    let mut types: Vec<(&'static str, Option<&'static str>)> = Vec::new();
    for v in &t3.vars {
        if let Some(u) = v.unit {
            if !types.contains(&(u, v.display_unit)) {
                types.push((u, v.display_unit));
            }
        }
    }
    let co_simulation = CoSim {
        model_identifier: MODEL_IDENTIFIER,
        variable_step: true,
        get_set_state: true,
        serialize_state: true,
        intermediate_update: true,
        early_return: true,
    };
    let type_definitions = TypeDefinitions {
        types: types
            .iter()
            .map(|&(unit, display_unit)| Float64Type {
                name: type_name(unit, display_unit),
                unit,
                display_unit,
            })
            .collect(),
    };
    let model_variables = ModelVariables {
        vars: t3.vars.iter().map(variable).collect(),
    };
    let model_structure = ModelStructure {
        outputs: t3
            .vars
            .iter()
            .filter(|v| v.causality == "output")
            .map(|v| Unknown { vr: v.vr })
            .collect(),
        // Outputs with initial="calculated" and all calculated parameters.
        initial_unknowns: t3
            .vars
            .iter()
            .filter(|v| {
                (v.causality == "output" && v.initial == Some("calculated"))
                    || v.causality == "calculatedParameter"
            })
            .map(|v| Unknown { vr: v.vr })
            .collect(),
    };
    let mut md = ModelDescription::new(
        "3.0",
        config,
        date,
        co_simulation,
        model_variables,
        model_structure,
    );
    md.instantiation_token = Some(token);
    md.types = Some(type_definitions);
    md.to_xml()
}

/// The instantiation token of a configuration: a SHA-256 of its FMI 3.0 modelDescription
/// without token and date, written as a braced UUID (so it differs from the FMI 2.0 GUID).
pub fn instantiation_token(config: Config) -> String {
    braced_hash(&render(config, String::new(), None))
}

/// The FMI 3.0 modelDescription.xml of a configuration; `date` is the generationDateAndTime.
pub fn model_description_xml(config: Config, date: &str) -> String {
    render(config, instantiation_token(config), Some(date.to_string()))
}

/// documentation/index.html of the FMI 3.0 FMU: the model in a paragraph and a table of the
/// variables, arrays with their shape.
pub fn documentation_html(config: Config) -> String {
    let t3 = Table3::new(&VariableTable::new(config));
    let mut rows = String::new();
    for v in &t3.vars {
        let shape: Vec<String> = v
            .dims
            .iter()
            .map(|d| match *d {
                Dim::Fixed(n) => n.to_string(),
                Dim::Param(vr) => t3.lookup(vr).map_or("?".into(), |p| p.name.clone()),
            })
            .collect();
        let start = match v.start.as_slice() {
            [Start::Real(x)] => x.to_string(),
            [Start::Integer(x)] => x.to_string(),
            [Start::Boolean(x)] => x.to_string(),
            [Start::String(x)] => x.clone(),
            [Start::Real(x), ..] => format!("{x} (each)"),
            _ => String::new(),
        };
        let range = match (v.min, v.max) {
            (Some(a), Some(b)) => format!("{a} … {b}"),
            _ => String::new(),
        };
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&v.name),
            v.ty.name(),
            html_escape(&shape.join(" × ")),
            v.causality,
            v.variability,
            v.unit.unwrap_or(""),
            html_escape(&start),
            html_escape(&range),
        );
        rows += &format!(
            "<tr><td></td><td colspan=\"7\">{}</td></tr>\n",
            html_escape(&v.description)
        );
    }
    let intro = format!(
        r#"The model of the FMI 2.0 FMU of the same name, with the same results to the bit, through the FMI 3.0
interface. A blade-element model of a rotor with {nb} rigid blades of {ns} segments each; section lift,
drag and moment from the section airloads model with dynamic stall, on the static airfoil table in
<code>resources/</code>, and a finite-state inflow model. Per-section quantities are arrays of shape
<code>n_blades × n_segments</code> (row-major: blade q, segment j at index q·n_segments + j, j = 0 at the
root), per-blade quantities of shape <code>n_blades</code>, segment geometry of shape <code>n_segments</code>.
The structural parameters <code>n_blades</code> and <code>n_segments</code> are fixed when the FMU is
packaged (<code>fmu-pack --blades N --segments M</code>). Sources and licences of the shipped data:
<code>resources/README.md</code>."#,
        nb = config.n_blades,
        ns = config.n_segments,
    );
    html_page(
        &format!("{MODEL_IDENTIFIER} FMU (FMI 3.0)"),
        &format!("{MODEL_IDENTIFIER} — rotor airloads with dynamic stall (FMI 3.0 Co-Simulation)"),
        &intro,
        "<th>name</th><th>type</th><th>shape</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th>",
        &rows,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn token_depends_on_the_interface_and_differs_from_the_guid() {
        let a = instantiation_token(Config::DEFAULT);
        assert_eq!(a.len(), 38);
        assert_ne!(a, crate::fmi2::model_description::guid(Config::DEFAULT));
        assert_ne!(
            a,
            instantiation_token(Config {
                n_segments: 11,
                ..Config::DEFAULT
            })
        );
    }

    /// The checked-in modelDescription/modelDescription-fmi3.xml is the generated FMI 3.0 XML
    /// of the default build (`fmu-pack --fmi-version 3 --xml-only` regenerates it).
    #[test]
    fn checked_in_model_description_is_current() {
        let want = model_description_xml(
            Config::DEFAULT,
            crate::fmi2::model_description::GENERATION_DATE,
        );
        let have = include_str!("../../modelDescription/modelDescription-fmi3.xml");
        assert!(
            have == want,
            "modelDescription/modelDescription-fmi3.xml is stale: regenerate it with `cargo run -p fmu-pack -- --fmi-version 3 --xml-only`"
        );
    }

    /// The generated XML reads back with the `fmi` crate's own FMI 3.0 types (fmi-schema, which
    /// rejects unknown attributes and elements), with every variable of the view.
    #[test]
    fn xml_reads_back_with_fmi_schema() {
        use fmi::schema::fmi3::Fmi3ModelDescription;
        for structural_inputs in [false, true] {
            let c = Config {
                structural_inputs,
                ..Config::DEFAULT
            };
            let xml = model_description_xml(c, "2026-12-13T00:00:00Z");
            let md: Fmi3ModelDescription = fmi::schema::deserialize(&xml).expect("fmi-schema");
            let t3 = Table3::new(&VariableTable::new(c));
            assert_eq!(md.model_variables.len(), t3.vars.len());
            assert_eq!(md.instantiation_token, instantiation_token(c));
        }
    }
}
