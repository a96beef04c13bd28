//! The Set functions of the instance: a whole batch validated (the variable settable in this
//! state, its value within its declared range, a resource file that loads) before any of it
//! is applied.

use super::Instance;
use crate::fmi2::attributes::{Causality, VarType};
use crate::fmi2::ffi::*;
use crate::fmi2::log_format::Num;
use crate::fmi2::model::{
    load_airfoil, load_blade, load_stall_params, resolve_resource, IntParamId, StrParamId,
};
use crate::fmi2::state_machine::FmiState;
use crate::fmi2::variables::{Slot, Variable};

impl Instance {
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

    pub(super) fn check_bounds(func: &str, v: &Variable, x: f64) -> Result<(), String> {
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
                Slot::IntParam(IntParamId::NBlades) => format!(
                    "{e}: this FMU was packaged for {} blades (fmu-pack --blades N chooses another)",
                    config.n_blades
                ),
                Slot::IntParam(IntParamId::NSegments) => format!(
                    "{e}: this FMU was packaged for {} segments per blade (fmu-pack --segments M chooses another)",
                    config.n_segments
                ),
                _ => e,
            })
            .and_then(|()| match v.slot {
                Slot::IntParam(IntParamId::InflowStates) if ![3, 6, 10, 15, 21, 28].contains(&x) => Err(format!(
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
}
