//! modelDescription.xml, the GUID and the documentation page, all generated from the variable
//! table (fmi-conventions.md §4, §7). XML is written with serde + quick-xml; the parts both
//! versions share are in `description_parts`.

use super::description_parts::{braced_hash, html_escape, html_page, ModelDescription};
use super::variables::{Causality, Config, Initial, Start, VarType, Variable, VariableTable};
use serde::Serialize;

pub use super::description_parts::{
    DEFAULT_STEP, DEFAULT_STOP_TIME, LOG_CATEGORIES, MODEL_IDENTIFIER,
};
/// generationDateAndTime of this version's files, unless SOURCE_DATE_EPOCH says otherwise at
/// packaging time (the date must be fixed so that the same inputs give a byte-identical FMU).
pub const GENERATION_DATE: &str = "2026-12-13T00:00:00Z";

#[derive(Serialize)]
struct CoSim {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    vars: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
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
    #[serde(rename = "$value")]
    ty: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real(RealAttrs),
    Integer(IntAttrs),
    Boolean(BoolAttrs),
    String(StrAttrs),
}

#[derive(Serialize)]
struct RealAttrs {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<f64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<f64>,
}

#[derive(Serialize)]
struct IntAttrs {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct BoolAttrs {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct StrAttrs {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

/// An output or initial unknown; `dependencies` is left out ("depends on everything"): the
/// airloads depend directly on every input (fmi-conventions.md §4).
#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
}

fn scalar_variable(v: &Variable) -> ScalarVariable {
    let ty = match v.ty {
        VarType::Real => TypeElement::Real(RealAttrs {
            unit: v.unit,
            display_unit: v.display_unit,
            min: v.min,
            max: v.max,
            start: match &v.start {
                Some(Start::Real(x)) => Some(*x),
                _ => None,
            },
        }),
        VarType::Integer => TypeElement::Integer(IntAttrs {
            min: v.min.map(|x| x as i32),
            max: v.max.map(|x| x as i32),
            start: match &v.start {
                Some(Start::Integer(x)) => Some(*x),
                _ => None,
            },
        }),
        VarType::Boolean => TypeElement::Boolean(BoolAttrs {
            start: match &v.start {
                Some(Start::Boolean(x)) => Some(*x),
                _ => None,
            },
        }),
        VarType::String => TypeElement::String(StrAttrs {
            start: match &v.start {
                Some(Start::String(x)) => Some(x.clone()),
                _ => None,
            },
        }),
    };
    ScalarVariable {
        name: v.name.clone(),
        vr: v.vr,
        description: v.description.clone(),
        causality: v.causality.xml(),
        variability: v.variability.xml(),
        initial: v.initial.xml(),
        ty,
    }
}

fn render(table: &VariableTable, guid: String, date: Option<String>) -> String {
    let co_simulation = CoSim {
        model_identifier: MODEL_IDENTIFIER,
        variable_step: true,
        no_memory_management: true,
        get_set_state: true,
        serialize_state: true,
    };
    let model_variables = ModelVariables {
        vars: table.vars.iter().map(scalar_variable).collect(),
    };
    let model_structure = ModelStructure {
        outputs: Unknowns {
            unknowns: table
                .vars
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Output)
                .map(|(i, _)| Unknown { index: i + 1 })
                .collect(),
        },
        // Outputs with initial="calculated" and all calculated parameters, sorted by index.
        initial_unknowns: Unknowns {
            unknowns: table
                .vars
                .iter()
                .enumerate()
                .filter(|(_, v)| {
                    (v.causality == Causality::Output && v.initial == Initial::Calculated)
                        || v.causality == Causality::CalculatedParameter
                })
                .map(|(i, _)| Unknown { index: i + 1 })
                .collect(),
        },
    };
    let mut md: ModelDescription<_, (), _, _> = ModelDescription::new(
        "2.0",
        table.config,
        date,
        co_simulation,
        model_variables,
        model_structure,
    );
    md.guid = Some(guid);
    md.n_events = Some(0);
    md.to_xml()
}

/// The GUID of a configuration: a SHA-256 of its modelDescription without GUID and date,
/// written as a braced UUID. Any interface change changes it.
pub fn guid(config: Config) -> String {
    braced_hash(&render(&VariableTable::new(config), String::new(), None))
}

/// The modelDescription.xml of a configuration; `date` is the generationDateAndTime.
pub fn model_description_xml(config: Config, date: &str) -> String {
    let table = VariableTable::new(config);
    render(&table, guid(config), Some(date.to_string()))
}

/// documentation/index.html: the model in a paragraph and a table of the variables.
pub fn documentation_html(config: Config) -> String {
    let table = VariableTable::new(config);
    let mut rows = String::new();
    for v in &table.vars {
        if matches!(v.causality, Causality::Output)
            && v.name.contains('[')
            && !v.name.ends_with("[1,1]")
        {
            continue; // one row per per-section array
        }
        let start = match &v.start {
            Some(Start::Real(x)) => format!("{x}"),
            Some(Start::Integer(x)) => format!("{x}"),
            Some(Start::Boolean(x)) => format!("{x}"),
            Some(Start::String(x)) => x.clone(),
            None => String::new(),
        };
        let range = match (v.min, v.max) {
            (Some(a), Some(b)) => format!("{a} … {b}"),
            _ => String::new(),
        };
        let name = if v.name.ends_with("[1,1]") {
            v.name.replace("[1,1]", "[q,j]")
        } else {
            v.name.clone()
        };
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&name),
            v.causality.xml(),
            v.variability.xml(),
            v.unit.unwrap_or(""),
            html_escape(&start),
            html_escape(&range),
            html_escape(&v.description)
        );
    }
    let intro = format!(
        r#"A blade-element model of a rotor with {nb} rigid blades of {ns} segments each. Every segment sees its
own tangential, normal and radial velocity (free stream, rotation, cyclic pitch, induced inflow) and
computes section lift, drag and quarter-chord moment from the section airloads model, using the static
airfoil table in <code>resources/</code>. The blade loads drive a finite-state inflow model. The FMU
integrates internally with steps of at most <code>max_azimuth_step</code> of azimuth and lands exactly on
every communication point; inputs are held constant over a communication step. Angles are in rad
(display unit deg), per-section outputs are named <code>X[q,j]</code> for blade q and segment j
(1-based, j = 1 at the root). Sources and licences of the shipped data: <code>resources/README.md</code>."#,
        nb = config.n_blades,
        ns = config.n_segments,
    );
    html_page(
        &format!("{MODEL_IDENTIFIER} FMU"),
        &format!("{MODEL_IDENTIFIER} — rotor airloads with dynamic stall (FMI 2.0 Co-Simulation)"),
        &intro,
        "<th>name</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th>",
        &rows,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_depends_on_the_interface() {
        let a = guid(Config::DEFAULT);
        assert_eq!(a.len(), 38);
        assert_eq!(a, guid(Config::DEFAULT));
        assert_ne!(
            a,
            guid(Config {
                n_blades: 3,
                ..Config::DEFAULT
            })
        );
        assert_ne!(
            a,
            guid(Config {
                structural_inputs: true,
                ..Config::DEFAULT
            })
        );
    }

    /// The checked-in modelDescription/modelDescription.xml is the generated XML of the default
    /// build: the test fails when the variable table and the file drift apart.
    #[test]
    fn checked_in_model_description_is_current() {
        let want = model_description_xml(Config::DEFAULT, GENERATION_DATE);
        let have = include_str!("../../modelDescription/modelDescription.xml");
        if have != want {
            std::fs::write(
                concat!(
                    env!("CARGO_MANIFEST_DIR"),
                    "/target/modelDescription.generated.xml"
                ),
                &want,
            )
            .ok();
            panic!("modelDescription/modelDescription.xml is stale: regenerate it with `cargo run -p fmu-pack -- --xml-only` (new file written to target/modelDescription.generated.xml)");
        }
    }
}
