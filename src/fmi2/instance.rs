//! One FMU instance, the core behind both C APIs: the FMI state machine, the logger, held inputs
//! and parameters, sub-stepping through the model; reading and writing values
//! ([`values`](self::values)) and the FMU state (save, restore, serialise: `fmu_state`) are in
//! the child files. Safe Rust; the C exports only convert pointers into slices and call in here.

mod fmu_state;
mod values;

use super::attributes::Config;
use super::ffi::*;
pub use super::logger::{LogSink, Logger, TextSink};
use super::model::Model;
pub use super::state_machine::FmiState;
use super::state_registry::StateRegistry;
use super::variables::{Slot, VariableTable};
pub use fmu_state::{Snapshot, STATE_VERSION};
use std::ffi::CString;
use std::path::PathBuf;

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
        Instance {
            name: name.to_string(),
            logger,
            state: FmiState::Instantiated,
            table: VariableTable::new(config),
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
        if !start.is_finite() {
            return self.fail(F, &format!("startTime {start} is not finite"));
        }
        if let Some(s) = stop {
            if !s.is_finite() || s < start {
                return self.fail(
                    F,
                    &format!("stopTime {s} is not finite or before startTime {start}"),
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
        self.model.initialize(self.start_time);
        self.needs_init = false;
        self.info(&format!(
            "{func}: initial state computed at t = {} s (airfoil table '{}'; section kernel: {})",
            self.start_time,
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

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        let now = self.model.state.time;
        if !h.is_finite() || h <= 0.0 {
            return self.fail(
                F,
                &format!("communicationStepSize {h} must be finite and > 0"),
            );
        }
        if !t.is_finite() || (t - now).abs() > time_tolerance(now, h) {
            return self.fail(
                F,
                &format!("currentCommunicationPoint {t} does not match the FMU time {now}"),
            );
        }
        if let Some(stop) = self.stop_time {
            if now + h > stop + time_tolerance(stop, h) {
                return self.fail(
                    F,
                    &format!("a step to t = {} goes past the stop time {stop}", now + h),
                );
            }
        }
        let (Some(rotor), Some(ws)) = (&self.model.rotor, &mut self.model.ws) else {
            return self.fail(F, "the model is not initialised");
        };
        // The step from the state of record into a scratch state (buffers reused: no
        // allocation per step, and no copy), accepted below only when its outputs are finite.
        let mut state = std::mem::take(&mut self.model.spare_state);
        ws.set_elastic(&self.model.elastic);
        let clamps_before = ws.clamp_events;
        // Where the cache holds the evaluation of the state of record the step vouches for it;
        // from here on the cache moves with the step.
        let vouched = std::mem::replace(&mut self.model.record_in_cache, false);
        let (inp, from) = (&self.model.inputs, &self.model.state);
        let res = if vouched {
            rotor.advance_into_vouched(inp, from, &mut state, h, ws)
        } else {
            rotor.advance_into(inp, from, &mut state, h, ws)
        };
        let clamps = ws.clamp_events - clamps_before;
        match res {
            Ok(()) => {
                // Never a NaN or infinite output: check them before accepting the step.
                let mut out = std::mem::take(&mut self.model.spare_outputs);
                rotor.outputs(&self.model.inputs, &state, ws, &mut out);
                // A column at a time, without a branch per value (the scan vectorises).
                let finite = crate::rotor::all_finite;
                let s = &out.sections;
                let bad = !(finite(&s.cl)
                    && finite(&s.cm)
                    && finite(&s.f_normal)
                    && finite(&s.f_inplane))
                    || !(out.totals.thrust.is_finite()
                        && out.ct.is_finite()
                        && out.totals.torque.is_finite());
                if bad {
                    self.model.spare_state = state;
                    self.model.spare_outputs = out;
                    return self.fail(
                        F,
                        &format!(
                            "the outputs became non-finite at t = {}; the state stays at t = {now}",
                            now + h
                        ),
                    );
                }
                self.model.spare_state = std::mem::replace(&mut self.model.state, state);
                self.model.spare_outputs = std::mem::replace(&mut self.model.outputs, out);
                self.model.outputs_valid = true;
                // The outputs were evaluated at the state just accepted.
                self.model.record_in_cache = true;
                if clamps > 0 {
                    self.logger.log(
                        fmi2Warning,
                        "logStatusWarning",
                        &format!(
                            "{F}: the momentum closure hit its floor in {clamps} evaluations between t = {now} and {} (vortex-ring state or near-zero mass flow); results there are not physical",
                            now + h
                        ),
                    );
                    return fmi2Warning;
                }
                fmi2OK
            }
            Err(e) => {
                self.model.spare_state = state;
                self.fail(F, &format!("{e}; the state stays at t = {now}"))
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.model.state.time
    }
}
