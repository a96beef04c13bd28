//! An FMI 3.0 instance: the core instance (`crate::fmi2::instance::Instance`, which holds the
//! inputs, parameters, state machine, FMU states and logger for both APIs) and the FMI 3.0 view
//! of its variable table. Everything here translates: FMI 3.0 value references and flattened
//! arrays into the core's scalars, FMI 3.0 types into the core's, function and state names in
//! messages. Safe Rust; the C functions in `exports.rs` only convert pointers.

use super::ffi::{fmi3InstanceEnvironment, fmi3IntermediateUpdateCallback};
use super::variables::{Table3, Type3, TIME};
use crate::fmi2::boundary::HasCore;
use crate::fmi2::ffi::*;
use crate::fmi2::instance::{FmiState, Instance};

/// FMI 2.0 names the core uses in its messages, and their FMI 3.0 counterparts.
const NAMES: &[(&str, &str)] = &[
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
    ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("fmi2Terminate", "fmi3Terminate"),
    ("fmi2Reset", "fmi3Reset"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetBoolean", "fmi3GetBoolean"),
    ("fmi2SetBoolean", "fmi3SetBoolean"),
    ("fmi2GetString", "fmi3GetString"),
    ("fmi2SetString", "fmi3SetString"),
    ("fmi2DoStep", "fmi3DoStep"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2FMUstate*", "fmi3FMUState*"),
    ("FMI 2.0 expects", "FMI 3.0 expects"),
    ("FMUstate", "FMUState"),
    ("state StepComplete", "state StepMode"),
    ("fmi2Reset or ", "fmi3Reset or "),
];

/// A core message in FMI 3.0 terms.
pub fn rename(msg: &str) -> String {
    let mut s = msg.to_string();
    for (a, b) in NAMES {
        if s.contains(a) {
            s = s.replace(a, b);
        }
    }
    s
}

/// As [`rename`], inside fmi3GetUInt64/fmi3SetUInt64 (the structural parameters are the
/// core's Integer parameters).
pub fn rename_uint64(msg: &str) -> String {
    rename(
        &msg.replace("fmi2GetInteger", "fmi3GetUInt64")
            .replace("fmi2SetInteger", "fmi3SetUInt64")
            .replace("is not of type Integer", "is not of type UInt64"),
    )
}

pub struct Fmi3Instance {
    pub core: Instance,
    pub view: Table3,
    /// In Configuration Mode (the core is in Instantiated meanwhile).
    pub configuring: bool,
    /// The importer's intermediateUpdate callback and environment (fmi3InstantiateCoSimulation),
    /// called at the internal step boundaries of fmi3DoStep.
    pub intermediate_update: fmi3IntermediateUpdateCallback,
    pub environment: fmi3InstanceEnvironment,
    /// `earlyReturnAllowed` of fmi3InstantiateCoSimulation: a request in intermediateUpdate
    /// ends fmi3DoStep at that boundary.
    pub early_return_allowed: bool,
    /// The expanded core value references of the current call (reused: no allocation per call).
    vrs: Vec<u32>,
    ints: Vec<i32>,
    reals: Vec<f64>,
}

/// Functions legal in Configuration Mode (FMI 3.0 §3.2.3: set and get structural parameters).
const IN_CONFIGURATION: &[&str] = &[
    "fmi3ExitConfigurationMode",
    "fmi3SetUInt64",
    "fmi3GetUInt64",
    "fmi3SetDebugLogging",
    "fmi3Reset",
];

impl HasCore for Fmi3Instance {
    fn core(&mut self) -> &mut Instance {
        &mut self.core
    }
    fn refuses(&self, func: &str) -> Option<String> {
        (self.configuring && !IN_CONFIGURATION.contains(&func))
            .then(|| "illegal call in state ConfigurationMode".into())
    }
    fn state_name(&self, s: FmiState) -> &'static str {
        match s {
            FmiState::StepComplete => "StepMode",
            s => s.name(),
        }
    }
}

impl Fmi3Instance {
    pub fn new(core: Instance) -> Fmi3Instance {
        let view = Table3::new(&core.table);
        Fmi3Instance {
            core,
            view,
            configuring: false,
            intermediate_update: None,
            environment: std::ptr::null_mut(),
            early_return_allowed: false,
            vrs: Vec::new(),
            ints: Vec::new(),
            reals: Vec::new(),
        }
    }

    /// Expands `vrs` (of type `ty`, `n` values) into `self.vrs`; a logged error otherwise.
    fn expand(&mut self, func: &str, ty: Type3, vrs: &[u32], n: usize) -> Result<(), fmi2Status> {
        match self.view.expand(ty, vrs, n, &mut self.vrs) {
            Ok(()) => Ok(()),
            Err(e) => Err(self.core.fail(func, &e)),
        }
    }

    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        const F: &str = "fmi3GetFloat64";
        if let Err(s) = self.expand(F, Type3::Float64, vrs, out.len()) {
            return s;
        }
        if !self.vrs.contains(&TIME) {
            return self.core.get_real(&self.vrs, out);
        }
        // The independent variable is the FMU time; everything else comes from the core.
        let core_vrs: Vec<u32> = self.vrs.iter().copied().filter(|&v| v != TIME).collect();
        self.reals.resize(core_vrs.len(), 0.0);
        let s = self.core.get_real(&core_vrs, &mut self.reals);
        if s > fmi2Warning {
            return s;
        }
        let mut vals = self.reals.iter();
        for (o, &vr) in out.iter_mut().zip(&self.vrs) {
            *o = if vr == TIME {
                self.core.last_successful_time()
            } else {
                *vals.next().expect("one value per core reference")
            };
        }
        s
    }

    pub fn set_float64(&mut self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        const F: &str = "fmi3SetFloat64";
        if let Err(s) = self.expand(F, Type3::Float64, vrs, vals.len()) {
            return s;
        }
        if self.vrs.contains(&TIME) {
            return self.core.fail(
                F,
                &format!(
                    "variable 'time' (vr {}) is the independent variable and cannot be set",
                    self.view.time_vr
                ),
            );
        }
        self.core.set_real(&self.vrs, vals)
    }

    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        match self.expand("fmi3GetInt32", Type3::Int32, vrs, out.len()) {
            Ok(()) => self.core.get_integer(&self.vrs, out),
            Err(s) => s,
        }
    }

    pub fn set_int32(&mut self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        match self.expand("fmi3SetInt32", Type3::Int32, vrs, vals.len()) {
            Ok(()) => self.core.set_integer(&self.vrs, vals),
            Err(s) => s,
        }
    }

    pub fn get_uint64(&mut self, vrs: &[u32], out: &mut [u64]) -> fmi2Status {
        if let Err(s) = self.expand("fmi3GetUInt64", Type3::UInt64, vrs, out.len()) {
            return s;
        }
        self.ints.resize(out.len(), 0);
        self.core.logger.set_rename(Some(rename_uint64));
        let s = self.core.get_integer(&self.vrs, &mut self.ints);
        self.core.logger.set_rename(Some(rename));
        for (o, &x) in out.iter_mut().zip(&self.ints) {
            // The structural parameters are at least 1 (their declared minimum).
            *o = x.max(0) as u64;
        }
        s
    }

    pub fn set_uint64(&mut self, vrs: &[u32], vals: &[u64]) -> fmi2Status {
        const F: &str = "fmi3SetUInt64";
        if let Err(s) = self.expand(F, Type3::UInt64, vrs, vals.len()) {
            return s;
        }
        self.ints.clear();
        for (&x, &vr) in vals.iter().zip(vrs) {
            match i32::try_from(x) {
                Ok(v) => self.ints.push(v),
                Err(_) => {
                    let name = self
                        .view
                        .lookup(vr)
                        .map_or("", |v| v.name.as_str())
                        .to_string();
                    return self.core.fail(
                        F,
                        &format!("value {x} for '{name}' (vr {vr}) is outside its declared range"),
                    );
                }
            }
        }
        self.core.logger.set_rename(Some(rename_uint64));
        let ints = std::mem::take(&mut self.ints);
        let s = self.core.set_integer(&self.vrs, &ints);
        self.ints = ints;
        self.core.logger.set_rename(Some(rename));
        s
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> fmi2Status {
        if let Err(s) = self.expand("fmi3GetBoolean", Type3::Boolean, vrs, out.len()) {
            return s;
        }
        self.ints.resize(out.len(), 0);
        let s = self.core.get_boolean(&self.vrs, &mut self.ints);
        for (o, &x) in out.iter_mut().zip(&self.ints) {
            *o = x != fmi2False;
        }
        s
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> fmi2Status {
        if let Err(s) = self.expand("fmi3SetBoolean", Type3::Boolean, vrs, vals.len()) {
            return s;
        }
        let ints: Vec<i32> = vals.iter().map(|&b| b as i32).collect();
        self.core.set_boolean(&self.vrs, &ints)
    }

    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const i8]) -> fmi2Status {
        match self.expand("fmi3GetString", Type3::String, vrs, out.len()) {
            Ok(()) => self.core.get_string(&self.vrs, out),
            Err(s) => s,
        }
    }

    pub fn set_string(&mut self, vrs: &[u32], vals: &[Option<String>]) -> fmi2Status {
        match self.expand("fmi3SetString", Type3::String, vrs, vals.len()) {
            Ok(()) => self.core.set_string(&self.vrs, vals),
            Err(s) => s,
        }
    }

    /// A Get or Set of a type this FMU has no variables of: fine for no references, an
    /// error naming the first one otherwise.
    pub fn no_such_type(&mut self, func: &str, ty: &str, vrs: &[u32]) -> fmi2Status {
        match vrs.first() {
            None => fmi2OK,
            Some(vr) => self.core.fail(
                func,
                &format!(
                    "value reference {vr} is not of type {ty} (this FMU has no {ty} variables)"
                ),
            ),
        }
    }
}
