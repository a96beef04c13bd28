//! One FMU instance: the FMI state machine, the logger, held inputs and parameters, sub-stepping
//! through the model, and the FMU state (save, restore, serialise). Safe Rust; the C exports
//! only convert pointers into slices and call in here.
//!
//! This file holds the instance and its life cycle (instantiate, experiment set-up,
//! initialisation, terminate, reset); the other responsibilities are one file each:
//! `get_values.rs` and `set_values.rs` (the Get and Set functions, a batch validated before it
//! is applied), `step.rs` (the communication step), `fmu_state.rs` (save, restore, serialise).

mod fmu_state;
mod get_values;
mod set_values;
mod step;

use super::attributes::Config;
use super::ffi::*;
use super::log_format::Num;
use super::model::Model;
use super::output_check::OutputCheck;
pub use super::state_format::{Snapshot, MAX_TIME, STATE_VERSION};
pub use super::state_machine::FmiState;
use super::state_registry::StateRegistry;
use super::variables::{Slot, VariableTable};
use std::ffi::CString;
use std::path::PathBuf;
pub use step::StepEnd;

pub use super::logger::{LogSink, Logger, TextSink};

/// The most internal steps one fmi2DoStep may take: 10⁵, about 0.8 s of computing on the
/// benchmark's 4 × 20-section rotor (7.8 µs an internal step, docs/model.md §7) — a master can
/// rely on every fmi2DoStep returning within seconds. At the default 4° azimuth step that is
/// 1 100 revolutions in one communication step, far more than a co-simulation takes; a longer
/// step is refused up front with the estimate instead of blocking for hours (fmi2DoStep is
/// synchronous and cannot be cancelled).
pub const MAX_INTERNAL_STEPS: usize = 100_000;

/// An FMU instance.
pub struct Instance {
    pub name: String,
    pub logger: Logger,
    pub state: FmiState,
    pub table: VariableTable,
    pub resources: Option<PathBuf>,
    pub resource_error: Option<String>,
    pub model: Model,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Set when parameters or inputs changed before the initial state was computed.
    needs_init: bool,
    /// Strings returned by fmi2GetString stay valid until the next call on this instance.
    strings: Vec<CString>,
    /// The FMU states this instance handed out; handles are only ever looked up here.
    pub saved_states: StateRegistry<Snapshot>,
    /// The Set functions' buffer of the slots they set (reused: no allocation per call).
    set_slots: Vec<Slot>,
    /// The check of every output after a step, generated from `table`.
    output_check: OutputCheck,
}

/// |t| ≤ MAX_TIME (false for NaN).
fn within_max_time(t: f64) -> bool {
    t.abs() <= MAX_TIME
}

/// Tolerance when comparing a communication point with the FMU time (relative, with a floor).
fn time_tolerance(t: f64, h: f64) -> f64 {
    1e-9 * t.abs().max(h.abs()).max(1e-3)
}

impl Instance {
    pub fn new(name: &str, logger: Logger, resources: Result<PathBuf, String>) -> Instance {
        let config = Config::built_in();
        let (resources, resource_error) = match resources {
            Ok(p) => (Some(p), None),
            Err(e) => (None, Some(e)),
        };
        let table = VariableTable::new(config);
        Instance {
            name: name.to_string(),
            logger,
            state: FmiState::Instantiated,
            output_check: OutputCheck::new(&table),
            table,
            resources,
            resource_error,
            model: Model::new(config),
            start_time: 0.0,
            stop_time: None,
            needs_init: true,
            strings: Vec::new(),
            saved_states: StateRegistry::default(),
            set_slots: Vec::new(),
        }
    }

    /// Logs an error for `func`, moves to the Error state, returns fmi2Error.
    pub fn fail(&mut self, func: &str, msg: &str) -> fmi2Status {
        self.logger
            .log(fmi2Error, "logStatusError", &format!("{func}: {msg}"));
        self.state = FmiState::Error;
        fmi2Error
    }

    pub fn info(&self, msg: &str) {
        self.logger.log(fmi2OK, "logEvents", msg);
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        const F: &str = "fmi2SetupExperiment";
        if !within_max_time(start) {
            return self.fail(
                F,
                &format!(
                    "startTime {} is not finite or beyond +-{} s, where communication steps cannot advance the time in floating point",
                    Num(start),
                    Num(MAX_TIME)
                ),
            );
        }
        if let Some(s) = stop {
            if !within_max_time(s) || s < start {
                return self.fail(
                    F,
                    &format!(
                        "stopTime {} is not finite, beyond {} s or before startTime {}",
                        Num(s),
                        Num(MAX_TIME),
                        Num(start)
                    ),
                );
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.model.state.time = start;
        fmi2OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.state = FmiState::InitializationMode;
        self.needs_init = true;
        fmi2OK
    }

    /// Builds the rotor (loading and checking the airfoil table) and computes the initial state
    /// if anything changed since the last time.
    fn ensure_initialized(&mut self, func: &str) -> Result<(), fmi2Status> {
        if !self.needs_init && self.model.rotor.is_some() {
            return Ok(());
        }
        let res = self.resources.clone();
        if let Err(e) = self.model.build(res.as_deref()) {
            let extra = self
                .resource_error
                .as_ref()
                .map(|r| format!(" ({r})"))
                .unwrap_or_default();
            return Err(self.fail(func, &format!("{e}{extra}")));
        }
        for note in std::mem::take(&mut self.model.build_notes) {
            self.info(&format!("{func}: {note}"));
        }
        self.model.initialize(self.start_time);
        self.needs_init = false;
        self.info(&format!(
            "{func}: initial state computed at t = {} s (airfoil table '{}'; section kernel: {})",
            Num(self.start_time),
            self.model.params.airfoil_file,
            crate::rotor::kernel_instruction_set()
        ));
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.ensure_initialized("fmi2ExitInitializationMode") {
            return s;
        }
        self.state = FmiState::StepComplete;
        fmi2OK
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.state = FmiState::Terminated;
        fmi2OK
    }

    /// Back to the post-instantiate state with the start values of the XML.
    pub fn reset(&mut self) -> fmi2Status {
        self.model = Model::new(self.table.config);
        self.state = FmiState::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.needs_init = true;
        self.strings.clear();
        fmi2OK
    }

    pub fn last_successful_time(&self) -> f64 {
        self.model.state.time
    }
}
