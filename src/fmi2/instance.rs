//! One FMU instance: the FMI state machine, the logger, held inputs and parameters, sub-stepping
//! through the model, and the FMU state (save, restore, serialise). Safe Rust; the C exports in
//! `exports.rs` only convert pointers into slices and call in here.

use super::attributes::{Causality, Config, VarType};
use super::ffi::*;
use super::log_format::Num;
use super::model::{
    load_airfoil, load_blade, load_stall_params, resolve_resource, Model, SectionQty, StrParamId,
};
use super::output_check::OutputCheck;
pub use super::state_format::{Snapshot, MAX_TIME, STATE_VERSION};
pub use super::state_machine::FmiState;
use super::state_registry::StateRegistry;
use super::variables::{RealRead, Slot, Variable, VariableTable};
use std::ffi::CString;
use std::path::PathBuf;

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

    fn lookup(&self, func: &str, ty: VarType, vr: u32) -> Result<&Variable, String> {
        self.table.lookup(ty, vr).ok_or_else(|| {
            let others: Vec<String> = self
                .table
                .any_with_vr(vr)
                .iter()
                .map(|v| format!("{} '{}'", v.ty.name(), v.name))
                .collect();
            if others.is_empty() {
                format!("{func}: unknown value reference {vr}")
            } else {
                format!(
                    "{func}: value reference {vr} is not of type {} (it is {})",
                    ty.name(),
                    others.join(", ")
                )
            }
        })
    }

    /// Makes the outputs current before a Get (initial state in InitializationMode).
    fn prepare_get(&mut self, func: &str, vrs: &[u32], ty: VarType) -> Result<(), fmi2Status> {
        // One pass over the compact slot table: every reference valid, and whether any is an
        // output (the message of an invalid one from the full lookup).
        let mut needs_model = false;
        for &vr in vrs {
            match self.table.slot(ty, vr) {
                Some(slot) => {
                    needs_model |=
                        matches!(slot, Slot::Out(_) | Slot::Section(..) | Slot::Blade(..))
                }
                None => {
                    let e = self.lookup(func, ty, vr).err().unwrap_or_default();
                    return Err(self.fail(func, e.split_once(": ").map(|x| x.1).unwrap_or(&e)));
                }
            }
        }
        if needs_model && self.state == FmiState::InitializationMode {
            self.ensure_initialized(func)?;
        }
        if needs_model {
            self.model.refresh_outputs();
        }
        Ok(())
    }

    /// The values of Real variables, through the precomputed reads of the variable table
    /// ([`RealRead`]: a per-section output is its column at its index; the read of every
    /// section's loads at every step went from some 75 instructions a value to 27).
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        const F: &str = "fmi2GetReal";
        // The outputs current (after a step, as a master reads them): one pass, reading as it
        // validates; at a reference that is not a Real, the checked path below reports it.
        let m = &self.model;
        if m.outputs_valid && self.state != FmiState::InitializationMode {
            let columns = SectionQty::columns(&m.outputs);
            let all_real = out
                .iter_mut()
                .zip(vrs)
                .all(|(o, &vr)| self.read_real(&columns, vr, true).map(|x| *o = x).is_some());
            if all_real {
                return fmi2OK;
            }
        }
        // Otherwise (outputs to evaluate, initialisation mode, a bad reference) checked first.
        if let Err(s) = self.prepare_get(F, vrs, VarType::Real) {
            return s;
        }
        let m = &self.model;
        let have_out = m.outputs_valid || !m.outputs.sections.is_empty();
        let columns = SectionQty::columns(&m.outputs);
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.read_real(&columns, vr, have_out).expect("checked");
        }
        fmi2OK
    }

    /// The value of Real `vr` (None if it is not a Real): a section output from `columns`
    /// ([`SectionQty::columns`] of the outputs), anything else through its slot.
    #[inline(always)]
    fn read_real(&self, columns: &[&[f64]; 8], vr: u32, have_out: bool) -> Option<f64> {
        match self.table.real_read(vr) {
            RealRead::Column(c, i) if have_out => Some(columns[c as usize][i as usize]),
            RealRead::NotReal => None,
            _ => self
                .table
                .slot(VarType::Real, vr)
                .map(|slot| self.real_value(slot, have_out)),
        }
    }

    /// The segments the parameters describe: the built rotor's where it is built from the
    /// current parameters, else those of the parameters now (a blade file that does not load
    /// gives the rectangular blade's here; its error comes where it is set or at initialisation).
    fn segments(&self) -> std::borrow::Cow<'_, crate::rotor::Segments> {
        use std::borrow::Cow;
        let m = &self.model;
        if let (Some(r), false) = (&m.rotor, self.needs_init) {
            return Cow::Borrowed(&r.segments);
        }
        let g = m.params.rotor_params().geometry;
        if !m.params.blade_file.is_empty() {
            if let Ok(lb) = load_blade(self.resources.as_deref(), &m.params.blade_file, None) {
                if let Ok(s) = crate::rotor::Segments::from_blade(&g, &lb.blade) {
                    return Cow::Owned(s);
                }
            }
        }
        Cow::Owned(crate::rotor::Segments::new(&g))
    }

    /// `have_out`: the model has outputs to read (evaluated, or kept from before).
    fn real_value(&self, slot: Slot, have_out: bool) -> f64 {
        let m = &self.model;
        match slot {
            Slot::Input(id) => id.get(&m.inputs),
            Slot::RealParam(id) => m.params.real(id),
            Slot::SegmentRadius(j) => self.segments().r.get(j).copied().unwrap_or(0.0),
            Slot::SegmentWidth(j) => self.segments().dr.get(j).copied().unwrap_or(0.0),
            Slot::Segment(q, j) => q.get(&self.segments(), j),
            Slot::Out(id) if have_out => id.get(&m.outputs),
            Slot::Section(q, i) if have_out => q.get(&m.outputs, i),
            Slot::InflowState(i) => m.outputs.inflow_states.get(i).copied().unwrap_or(0.0),
            Slot::Blade(q, b) if have_out => q.get(&m.outputs, b),
            Slot::SectionInput(q, i) => q.get(&m.elastic, i),
            // Only reachable in Error/Terminated before any evaluation (debug reads).
            _ => 0.0,
        }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        if let Err(s) = self.prepare_get("fmi2GetInteger", vrs, VarType::Integer) {
            return s;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            out[k] = match self
                .table
                .lookup(VarType::Integer, vr)
                .expect("checked")
                .slot
            {
                Slot::IntParam(id) => self.model.params.int(id),
                _ => 0,
            };
        }
        fmi2OK
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        if let Err(s) = self.prepare_get("fmi2GetBoolean", vrs, VarType::Boolean) {
            return s;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            out[k] = match self
                .table
                .lookup(VarType::Boolean, vr)
                .expect("checked")
                .slot
            {
                Slot::BoolParam(id) => self.model.params.boolean(id) as i32,
                _ => 0,
            };
        }
        fmi2OK
    }

    /// Returns pointers into strings owned by the instance, valid until the next call.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const i8]) -> fmi2Status {
        if let Err(s) = self.prepare_get("fmi2GetString", vrs, VarType::String) {
            return s;
        }
        self.strings.clear();
        for &vr in vrs {
            let s = match self
                .table
                .lookup(VarType::String, vr)
                .expect("checked")
                .slot
            {
                Slot::StrParam(id) => self.model.params.string(id).to_string(),
                _ => String::new(),
            };
            self.strings
                .push(CString::new(s.replace('\0', " ")).unwrap_or_default());
        }
        for (k, s) in self.strings.iter().enumerate() {
            out[k] = s.as_ptr();
        }
        fmi2OK
    }

    /// Checks that `v` may be set now; the message names the variable.
    fn check_settable(&self, func: &str, v: &Variable) -> Result<(), String> {
        if v.settable_in(self.state) {
            return Ok(());
        }
        let what = match v.causality {
            Causality::Output => "an output".to_string(),
            Causality::Independent => "the independent variable".to_string(),
            Causality::CalculatedParameter => "a calculated parameter".to_string(),
            Causality::Parameter => format!("a {} parameter", v.variability.xml()),
            Causality::Input => "an input".to_string(),
        };
        Err(format!(
            "{func}: variable '{}' (vr {}) is {what} and cannot be set in state {}",
            v.name,
            v.vr,
            self.state.name()
        ))
    }

    fn check_bounds(func: &str, v: &Variable, x: f64) -> Result<(), String> {
        if !x.is_finite() {
            return Err(format!(
                "{func}: value {x} for '{}' (vr {}) is not finite",
                v.name, v.vr
            ));
        }
        let lo = v.min.unwrap_or(f64::NEG_INFINITY);
        let hi = v.max.unwrap_or(f64::INFINITY);
        if x < lo || x > hi {
            let unit = v.unit.map(|u| format!(" {u}")).unwrap_or_default();
            return Err(format!(
                "{func}: value {}{unit} for '{}' (vr {}) is outside its declared range [{}, {}]",
                Num(x),
                v.name,
                v.vr,
                Num(lo),
                Num(hi)
            ));
        }
        Ok(())
    }

    /// Validates a whole Set batch before applying any of it; the slots to set, in the
    /// instance's buffer (taken out here and handed back by [`Self::after_set`]: a Set at every
    /// communication point allocates nothing).
    fn validate_set<T: Copy>(
        &mut self,
        func: &str,
        ty: VarType,
        vrs: &[u32],
        vals: &[T],
        check: impl Fn(&Variable, T) -> Result<(), String>,
    ) -> Result<Vec<Slot>, String> {
        let mut slots = std::mem::take(&mut self.set_slots);
        slots.clear();
        for (&vr, &x) in vrs.iter().zip(vals) {
            let checked = self.lookup(func, ty, vr).and_then(|v| {
                self.check_settable(func, v)?;
                check(v, x)?;
                Ok(v.slot)
            });
            match checked {
                Ok(slot) => slots.push(slot),
                Err(e) => {
                    self.set_slots = slots;
                    return Err(e);
                }
            }
        }
        Ok(slots)
    }

    /// After a Set: tunables applied, outputs due again; the slot buffer handed back.
    fn after_set(&mut self, slots: Vec<Slot>) {
        let changes_state = slots.iter().any(|s| {
            matches!(
                s,
                Slot::RealParam(_) | Slot::IntParam(_) | Slot::BoolParam(_) | Slot::StrParam(_)
            )
        });
        match self.state {
            FmiState::StepComplete => {
                if changes_state {
                    self.model.apply_tunables();
                }
            }
            _ => self.needs_init = true,
        }
        self.model.outputs_valid = false;
        self.set_slots = slots;
    }

    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        const F: &str = "fmi2SetReal";
        let slots = match self.validate_set(F, VarType::Real, vrs, vals, |v, x| {
            Self::check_bounds(F, v, x)
        }) {
            Ok(s) => s,
            Err(e) => return self.fail(F, e.trim_start_matches("fmi2SetReal: ")),
        };
        for (slot, &x) in slots.iter().zip(vals) {
            match *slot {
                Slot::Input(id) => id.set(&mut self.model.inputs, x),
                Slot::SectionInput(q, i) => q.set(&mut self.model.elastic, i, x),
                Slot::RealParam(id) => self.model.params.set_real(id, x),
                _ => unreachable!("validated settable"),
            }
        }
        self.after_set(slots);
        fmi2OK
    }

    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        const F: &str = "fmi2SetInteger";
        let config = self.table.config;
        let check = |v: &Variable, x: i32| {
            Self::check_bounds(F, v, x as f64).map_err(|e| match v.slot {
                Slot::IntParam(super::model::IntParamId::NBlades) => format!(
                    "{e}: this FMU was packaged for {} blades (fmu-pack --blades N chooses another)",
                    config.n_blades
                ),
                Slot::IntParam(super::model::IntParamId::NSegments) => format!(
                    "{e}: this FMU was packaged for {} segments per blade (fmu-pack --segments M chooses another)",
                    config.n_segments
                ),
                _ => e,
            })
            .and_then(|()| match v.slot {
                Slot::IntParam(super::model::IntParamId::InflowStates) if ![3, 6, 10, 15, 21, 28].contains(&x) => Err(format!(
                    "{F}: inflow_states = {x} is not a Peters-He state set (3, 6, 10, 15, 21 or 28)"
                )),
                _ => Ok(()),
            })
        };
        let slots = match self.validate_set(F, VarType::Integer, vrs, vals, check) {
            Ok(s) => s,
            Err(e) => return self.fail(F, e.trim_start_matches("fmi2SetInteger: ")),
        };
        for (slot, &x) in slots.iter().zip(vals) {
            if let Slot::IntParam(id) = *slot {
                self.model.params.set_int(id, x);
            }
        }
        self.after_set(slots);
        fmi2OK
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        const F: &str = "fmi2SetBoolean";
        let slots = match self.validate_set(F, VarType::Boolean, vrs, vals, |_, _| Ok(())) {
            Ok(s) => s,
            Err(e) => return self.fail(F, e.trim_start_matches("fmi2SetBoolean: ")),
        };
        for (slot, &x) in slots.iter().zip(vals) {
            if let Slot::BoolParam(id) = *slot {
                self.model.params.set_boolean(id, x != fmi2False);
            }
        }
        self.after_set(slots);
        fmi2OK
    }

    /// `vals` are the already-converted strings (None = NULL or not UTF-8).
    pub fn set_string(&mut self, vrs: &[u32], vals: &[Option<String>]) -> fmi2Status {
        const F: &str = "fmi2SetString";
        let idx: Vec<usize> = (0..vals.len()).collect();
        let resources = self.resources.clone();
        let resources = resources.as_deref();
        let check = |v: &Variable, k: usize| match &vals[k] {
            None => Err(format!(
                "{F}: the value for '{}' (vr {}) is NULL or not UTF-8",
                v.name, v.vr
            )),
            // The file is checked here, where it is set (inside resources/, readable, parses),
            // so the call that names a bad file fails with the reason; a master that only learns
            // of it at ExitInitializationMode may abort the whole process (libcosim does).
            // Without a usable resource location only the path is checked now and the load
            // error comes at initialisation.
            Some(s) => match (v.slot, resources) {
                (Slot::StrParam(StrParamId::AirfoilFile), Some(dir)) => load_airfoil(Some(dir), s)
                    .map(|_| ())
                    .map_err(|e| format!("{F}: '{}': {e}", v.name)),
                // Empty: the rectangular blade of the scalar parameters.
                (Slot::StrParam(StrParamId::BladeFile), _) if s.is_empty() => Ok(()),
                (Slot::StrParam(StrParamId::BladeFile), Some(dir)) => {
                    load_blade(Some(dir), s, None)
                        .map(|_| ())
                        .map_err(|e| format!("{F}: '{}': {e}", v.name))
                }
                (Slot::StrParam(StrParamId::StallParamsFile), Some(dir)) => {
                    load_stall_params(Some(dir), s)
                        .map(|_| ())
                        .map_err(|e| format!("{F}: '{}': {e}", v.name))
                }
                (Slot::StrParam(id), _) => {
                    resolve_resource(Some(std::path::Path::new(".")), id.name(), s)
                        .map(|_| ())
                        .map_err(|e| format!("{F}: {e}"))
                }
                _ => Ok(()),
            },
        };
        let slots = match self.validate_set(F, VarType::String, vrs, &idx, check) {
            Ok(s) => s,
            Err(e) => return self.fail(F, e.trim_start_matches("fmi2SetString: ")),
        };
        for (slot, v) in slots.iter().zip(vals) {
            if let (Slot::StrParam(id), Some(s)) = (*slot, v) {
                self.model.params.set_string(id, s.clone());
            }
        }
        self.after_set(slots);
        fmi2OK
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        let now = self.model.state.time;
        if !h.is_finite() || h <= 0.0 {
            return self.fail(
                F,
                &format!("communicationStepSize {} must be finite and > 0", Num(h)),
            );
        }
        if !t.is_finite() || (t - now).abs() > time_tolerance(now, h) {
            return self.fail(
                F,
                &format!(
                    "currentCommunicationPoint {} does not match the FMU time {}",
                    Num(t),
                    Num(now)
                ),
            );
        }
        // The step must move the time by itself (to 10⁻⁴ of it, which every step of 1 ms or
        // more does up to MAX_TIME) and stay within MAX_TIME.
        let next = now + h;
        if !within_max_time(next) || ((next - now) - h).abs() > 1e-4 * h {
            return self.fail(
                F,
                &format!(
                    "a step of {} s from t = {} s cannot advance the time in floating point (it would move it by {} s; times are limited to +-{} s)",
                    Num(h),
                    Num(now),
                    Num(next - now),
                    Num(MAX_TIME)
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if now + h > stop + time_tolerance(stop, h) {
                return self.fail(
                    F,
                    &format!(
                        "a step to t = {} goes past the stop time {}",
                        Num(now + h),
                        Num(stop)
                    ),
                );
            }
        }
        let (Some(rotor), Some(ws)) = (&self.model.rotor, &mut self.model.ws) else {
            return self.fail(F, "the model is not initialised");
        };
        let n_steps = rotor.substeps(&self.model.inputs, &self.model.state, h);
        if n_steps > MAX_INTERNAL_STEPS {
            let max_h = h * MAX_INTERNAL_STEPS as f64 / n_steps as f64;
            return self.fail(
                F,
                &format!(
                    "a communication step of {} s from t = {} s needs about {} internal steps (azimuth step max_azimuth_step and the inflow dynamics); one fmi2DoStep takes at most {MAX_INTERNAL_STEPS}: take steps of at most {} s",
                    Num(h),
                    Num(now),
                    Num(n_steps as f64),
                    Num(max_h)
                ),
            );
        }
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
                // Never a NaN or infinite output: every output of the table is checked before
                // the step is accepted (columns scanned at a time, the scan vectorises).
                let mut out = std::mem::take(&mut self.model.spare_outputs);
                rotor.outputs(&self.model.inputs, &state, ws, &mut out);
                if let Some(vr) = self.output_check.first_non_finite(&self.table, &out) {
                    self.model.spare_state = state;
                    self.model.spare_outputs = out;
                    let name = self
                        .table
                        .lookup(VarType::Real, vr)
                        .map_or("an output", |v| v.name.as_str())
                        .to_string();
                    return self.fail(
                        F,
                        &format!(
                            "the output '{name}' became non-finite at t = {}; the state stays at t = {}",
                            Num(now + h),
                            Num(now)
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
                            "{F}: the momentum closure hit its floor in {clamps} evaluations between t = {} and {} (vortex-ring state or near-zero mass flow) with V_inf {} m/s, shaft_angle {} rad, Omega {} rad/s, collective {} rad, cyclic_cos {} rad, cyclic_sin {} rad; results there are not physical",
                            Num(now),
                            Num(now + h),
                            Num(self.model.inputs.v_inf),
                            Num(self.model.inputs.shaft_angle),
                            Num(self.model.inputs.omega),
                            Num(self.model.inputs.collective),
                            Num(self.model.inputs.cyclic_cos),
                            Num(self.model.inputs.cyclic_sin)
                        ),
                    );
                    return fmi2Warning;
                }
                fmi2OK
            }
            Err(e) => {
                self.model.spare_state = state;
                self.fail(F, &format!("{e}; the state stays at t = {}", Num(now)))
            }
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            fmi_state: self.state,
            params: self.model.params.clone(),
            inputs: self.model.inputs,
            elastic: self.model.elastic.clone(),
            state: self.model.state.clone(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            needs_init: self.needs_init,
            clamp_events: self.model.ws.as_ref().map(|w| w.clamp_events).unwrap_or(0),
        }
    }

    /// Checks a snapshot's content (it may come from deserialised bytes): every parameter and
    /// input within its declared range, finite times and states, a valid airfoil path.
    fn validate_snapshot(&self, s: &Snapshot) -> Result<(), String> {
        let c = self.table.config;
        if s.params.n_blades as usize != c.n_blades || s.params.n_segments as usize != c.n_segments
        {
            return Err("the FMU state belongs to an FMU with other blade/segment counts".into());
        }
        for v in &self.table.vars {
            let x = match v.slot {
                Slot::Input(id) => id.get(&s.inputs),
                Slot::SectionInput(q, i) => q.get(&s.elastic, i),
                Slot::RealParam(id) => s.params.real(id),
                Slot::IntParam(id) => s.params.int(id) as f64,
                _ => continue,
            };
            Self::check_bounds("fmi2SetFMUstate", v, x)
                .map_err(|e| format!("invalid FMU state: {e}"))?;
        }
        resolve_resource(
            Some(std::path::Path::new(".")),
            "airfoil_file",
            &s.params.airfoil_file,
        )
        .map_err(|e| format!("invalid FMU state: {e}"))?;
        if !s.params.blade_file.is_empty() {
            resolve_resource(
                Some(std::path::Path::new(".")),
                "blade_file",
                &s.params.blade_file,
            )
            .map_err(|e| format!("invalid FMU state: {e}"))?;
        }
        super::state_format::check_physical(s).map_err(|e| format!("invalid FMU state: {e}"))?;
        let e = &s.elastic;
        let n_el = if c.structural_inputs {
            c.n_blades * c.n_segments
        } else {
            0
        };
        if [&e.twist, &e.twist_rate, &e.v_normal, &e.v_inplane]
            .iter()
            .any(|v| v.len() != n_el)
        {
            return Err("invalid FMU state: structural inputs do not match the FMU".into());
        }
        Ok(())
    }

    /// Restores a snapshot; all or nothing (on error the instance is unchanged apart from the
    /// move to the Error state).
    pub fn restore(&mut self, s: &Snapshot) -> fmi2Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(e) = self.validate_snapshot(s) {
            return self.fail(F, &e);
        }
        let mut m = self.model.clone();
        m.params = s.params.clone();
        m.inputs = s.inputs;
        m.elastic = s.elastic.clone();
        let has_state = !s.state.x.is_empty();
        if has_state || matches!(s.fmi_state, FmiState::StepComplete | FmiState::Terminated) {
            if let Err(e) = m.build(self.resources.as_deref()) {
                return self.fail(F, &e);
            }
            let want = m.rotor.as_ref().map(|r| r.layout.len).unwrap_or(0);
            let n_sec = self.table.config.n_blades * self.table.config.n_segments;
            let want_stall = match m.rotor.as_ref().and_then(|r| r.params.stall.as_ref()) {
                Some(_) if has_state => n_sec * crate::section::stall::N_STALL,
                _ => 0,
            };
            let want_vortex = match m.rotor.as_ref() {
                Some(r)
                    if want_stall > 0
                        && r.params.radial_coupling == crate::rotor::RadialCoupling::Convect
                        && r.params.stall.as_ref().is_some_and(|p| p.secondary_stall) =>
                {
                    n_sec
                }
                _ => 0,
            };
            let want_lev = match m.rotor.as_ref().and_then(|r| r.params.stall.as_ref()) {
                Some(p) if want_stall > 0 && p.lev => n_sec * crate::section::stall::N_LEV,
                _ => 0,
            };
            let want_history = if s.state.history.rate.is_empty() {
                0
            } else {
                want
            };
            if s.state.stall.len() != want_stall
                || (want_stall > 0 && s.state.events.len() != n_sec)
                || s.state.vortex.len() != want_vortex
                || s.state.lev.len() != want_lev
                || s.state.history.rate.len() != want_history
                || !(s.state.history.deficiency.is_empty()
                    || s.state.history.deficiency.len() == n_sec)
            {
                return self.fail(F, "invalid FMU state: stall states do not match the model");
            }
            if s.state.x.len() != want {
                return self.fail(
                    F,
                    &format!(
                        "invalid FMU state: {} states where the model has {want}",
                        s.state.x.len()
                    ),
                );
            }
        }
        m.state = s.state.clone();
        if let Some(ws) = &mut m.ws {
            ws.clamp_events = s.clamp_events;
        }
        m.record_in_cache = false;
        m.outputs_valid = false;
        self.model = m;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.needs_init = s.needs_init;
        self.state = s.fmi_state;
        fmi2OK
    }

    /// Versioned, checksummed bytes ([`super::state_format`]).
    pub fn serialize_snapshot(&self, s: &Snapshot) -> Vec<u8> {
        super::state_format::encode(self.table.config, s)
    }

    pub fn deserialize_snapshot(&self, b: &[u8]) -> Result<Snapshot, String> {
        super::state_format::decode(self.table.config, b)
    }

    pub fn last_successful_time(&self) -> f64 {
        self.model.state.time
    }
}
