//! What the FMI 2.0 and FMI 3.0 modelDescription.xml and documentation pages share, written
//! once: the root element with its attributes, the unit definitions, log categories and default
//! experiment, the serialisation (serde + quick-xml, two-space indent), the identifier hashed
//! from the description, and HTML escaping. Each version's `model_description` module supplies
//! its own `<CoSimulation>`, type definitions, variables and model structure.

use super::attributes::Config;
use super::units::UNITS;
use serde::Serialize;
use sha2::{Digest, Sha256};

/// The `modelIdentifier` and file stem of the binary.
pub const MODEL_IDENTIFIER: &str = "RotorAirloads";
/// Logger categories we use (declared in `<LogCategories>`).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Information: initialisation, resource loading, configuration",
    ),
    (
        "logStatusWarning",
        "Warnings: e.g. the momentum closure hit its floor",
    ),
    (
        "logStatusError",
        "Errors: bad input, wrong calls, bad resources, divergence",
    ),
    ("logStatusFatal", "Fatal errors: internal failures"),
];
/// Default experiment: 0.5 s (about 18 revolutions of the default rotor) at a 1 ms step.
pub const DEFAULT_STOP_TIME: f64 = 0.5;
pub const DEFAULT_STEP: f64 = 1e-3;

/// `<fmiModelDescription>` of either version: `Co` is its `<CoSimulation>`, `Td` its
/// `<TypeDefinitions>` (FMI 3.0), `Mv` and `Ms` its variables and model structure. The
/// attributes one version does not have are `None` and left out.
#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription<Co, Td, Mv, Ms> {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    pub model_name: &'static str,
    /// FMI 2.0.
    #[serde(rename = "@guid", skip_serializing_if = "Option::is_none")]
    pub guid: Option<String>,
    /// FMI 3.0.
    #[serde(
        rename = "@instantiationToken",
        skip_serializing_if = "Option::is_none"
    )]
    pub instantiation_token: Option<String>,
    #[serde(rename = "@description")]
    pub description: String,
    #[serde(rename = "@version")]
    pub version: &'static str,
    #[serde(rename = "@license")]
    pub license: &'static str,
    #[serde(rename = "@generationTool")]
    pub generation_tool: String,
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none"
    )]
    pub date: Option<String>,
    #[serde(rename = "@variableNamingConvention")]
    pub naming: &'static str,
    /// FMI 2.0.
    #[serde(
        rename = "@numberOfEventIndicators",
        skip_serializing_if = "Option::is_none"
    )]
    pub n_events: Option<u32>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Co,
    #[serde(rename = "UnitDefinitions")]
    pub units: UnitDefinitions,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    pub types: Option<Td>,
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    pub model_variables: Mv,
    #[serde(rename = "ModelStructure")]
    pub model_structure: Ms,
}

impl<Co, Td, Mv, Ms> ModelDescription<Co, Td, Mv, Ms> {
    /// The description of `config` with what both versions write alike; the version-specific
    /// attributes (`guid` / `instantiation_token`, `n_events`, `types`) start as `None`.
    pub fn new(
        fmi_version: &'static str,
        config: Config,
        date: Option<String>,
        co_simulation: Co,
        model_variables: Mv,
        model_structure: Ms,
    ) -> Self {
        ModelDescription {
            fmi_version,
            model_name: MODEL_IDENTIFIER,
            guid: None,
            instantiation_token: None,
            description: format!(
                "Rotor airloads with dynamic stall (Peters / Ahaus / Modarres line of work): {} blades x {} segments{}",
                config.n_blades,
                config.n_segments,
                if config.structural_inputs {
                    ", structural inputs"
                } else {
                    ""
                }
            ),
            version: env!("CARGO_PKG_VERSION"),
            license: "MIT",
            generation_tool: format!("rotor-airloads fmu-pack {}", env!("CARGO_PKG_VERSION")),
            date,
            naming: "structured",
            n_events: None,
            co_simulation,
            units: UnitDefinitions::all(),
            types: None,
            log_categories: LogCategories::all(),
            default_experiment: DefaultExperiment {
                start: 0.0,
                stop: DEFAULT_STOP_TIME,
                step: DEFAULT_STEP,
            },
            model_variables,
            model_structure,
        }
    }
}

impl<Co: Serialize, Td: Serialize, Mv: Serialize, Ms: Serialize> ModelDescription<Co, Td, Mv, Ms> {
    /// The XML text: declaration, the element indented by two spaces, a final newline.
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser)
            .expect("modelDescription serialisation cannot fail");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }
}

#[derive(Serialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

impl UnitDefinitions {
    /// Every unit of the variable table ([`UNITS`]) with its display units.
    fn all() -> UnitDefinitions {
        UnitDefinitions {
            units: UNITS
                .iter()
                .map(|u| Unit {
                    name: u.name,
                    base: BaseUnit {
                        kg: u.kg,
                        m: u.m,
                        s: u.s,
                        rad: u.rad,
                    },
                    display: u
                        .display
                        .iter()
                        .map(|(n, f)| DisplayUnit {
                            name: n,
                            factor: *f,
                        })
                        .collect(),
                })
                .collect(),
        }
    }
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    display: Vec<DisplayUnit>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: f64,
}

#[derive(Serialize)]
pub struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

impl LogCategories {
    /// [`LOG_CATEGORIES`].
    fn all() -> LogCategories {
        LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(n, d)| Category {
                    name: n,
                    description: d,
                })
                .collect(),
        }
    }
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: f64,
    #[serde(rename = "@stopTime")]
    stop: f64,
    #[serde(rename = "@stepSize")]
    step: f64,
}

/// A SHA-256 of `xml` (a description without its identifier and date), written as a braced
/// UUID: the FMI 2.0 GUID and the FMI 3.0 instantiation token. Any interface change changes it.
pub fn braced_hash(xml: &str) -> String {
    let h = Sha256::digest(xml.as_bytes());
    let x: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

/// `s` with `&`, `<`, `>` and `"` escaped for HTML text and attributes.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// documentation/index.html: `title`, a heading, the `intro` paragraph (HTML) and a table of
/// `header` cells (`<th>…</th>…`) over `rows` (`<tr>…</tr>` lines).
pub fn html_page(title: &str, heading: &str, intro: &str, header: &str, rows: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style>
</head><body>
<h1>{heading}</h1>
<p>{intro}</p>
<table><tr>{header}</tr>
{rows}</table>
</body></html>
"#
    )
}
