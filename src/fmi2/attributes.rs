//! The attributes of an FMI 2.0 scalar variable (type, causality, variability, initial) and the
//! build configuration of the FMU (blade and segment counts). The bottom layer of the FMI shell:
//! the FMU parameters (`model`), the variable table (`variables`) and the instance all use these,
//! and this file imports nothing of theirs.

/// Blade and segment counts, and whether the per-segment structural inputs exist, are fixed
/// when packaging: `fmu-pack --blades N --segments M [--structural-inputs]` builds the library
/// with these environment variables set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Config {
    pub n_blades: usize,
    pub n_segments: usize,
    pub structural_inputs: bool,
    /// The start value of `blade_file` (a path in resources/; empty = the rectangular blade of
    /// the scalar parameters): `fmu-pack --blade FILE` builds with ROTOR_AIRLOADS_BLADE_FILE.
    pub blade_file: &'static str,
}

impl Config {
    pub const DEFAULT: Config = Config {
        n_blades: 4,
        n_segments: 10,
        structural_inputs: false,
        blade_file: "",
    };

    /// The counts compiled into this library.
    pub fn built_in() -> Config {
        fn parse(s: Option<&str>, d: usize) -> usize {
            s.and_then(|v| v.parse().ok())
                .filter(|&n| n >= 1)
                .unwrap_or(d)
        }
        Config {
            n_blades: parse(option_env!("ROTOR_AIRLOADS_BLADES"), Self::DEFAULT.n_blades),
            n_segments: parse(
                option_env!("ROTOR_AIRLOADS_SEGMENTS"),
                Self::DEFAULT.n_segments,
            ),
            structural_inputs: option_env!("ROTOR_AIRLOADS_STRUCTURAL") == Some("1"),
            blade_file: option_env!("ROTOR_AIRLOADS_BLADE_FILE").unwrap_or_default(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Independent,
}

impl Causality {
    pub fn xml(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn xml(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// No `initial` attribute (inputs, independent).
    Absent,
    Exact,
    Calculated,
}

impl Initial {
    pub fn xml(self) -> Option<&'static str> {
        match self {
            Initial::Absent => None,
            Initial::Exact => Some("exact"),
            Initial::Calculated => Some("calculated"),
        }
    }
}
