//! Get and Set of the instance's variables: the checks (reference, type, state, bounds, the
//! whole batch before any of it is applied) and the reads through the variable table.

use super::Instance;
use crate::fmi2::attributes::{Causality, VarType};
use crate::fmi2::ffi::*;
use crate::fmi2::instance::FmiState;
use crate::fmi2::model::{
    load_airfoil, load_stall_params, resolve_resource, SectionQty, StrParamId,
};
use crate::fmi2::variables::{RealRead, Slot, Variable};
use std::ffi::CString;

impl Instance {
    pub(super) fn lookup(&self, func: &str, ty: VarType, vr: u32) -> Result<&Variable, String> {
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
    pub(super) fn prepare_get(
        &mut self,
        func: &str,
        vrs: &[u32],
        ty: VarType,
    ) -> Result<(), fmi2Status> {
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
    pub(super) fn read_real(&self, columns: &[&[f64]; 8], vr: u32, have_out: bool) -> Option<f64> {
        match self.table.real_read(vr) {
            RealRead::Column(c, i) if have_out => Some(columns[c as usize][i as usize]),
            RealRead::NotReal => None,
            _ => self
                .table
                .slot(VarType::Real, vr)
                .map(|slot| self.real_value(slot, have_out)),
        }
    }

    /// `have_out`: the model has outputs to read (evaluated, or kept from before).
    pub(super) fn real_value(&self, slot: Slot, have_out: bool) -> f64 {
        let m = &self.model;
        match slot {
            Slot::Input(id) => id.get(&m.inputs),
            Slot::RealParam(id) => m.params.real(id),
            Slot::SegmentRadius(j) => {
                let w = (1.0 - m.params.root_cutout) / m.params.n_segments as f64;
                m.params.radius * (m.params.root_cutout + (j as f64 + 0.5) * w)
            }
            Slot::SegmentWidth(_) => {
                m.params.radius * (1.0 - m.params.root_cutout) / m.params.n_segments as f64
            }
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
    pub(super) fn check_settable(&self, func: &str, v: &Variable) -> Result<(), String> {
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
            let unit = v.unit.unwrap_or("");
            return Err(format!(
                "{func}: value {x} {unit} for '{}' (vr {}) is outside its declared range [{lo}, {hi}]",
                v.name, v.vr
            ));
        }
        Ok(())
    }

    /// Validates a whole Set batch before applying any of it; the slots to set, in the
    /// instance's buffer (taken out here and handed back by [`Self::after_set`]: a Set at every
    /// communication point allocates nothing).
    pub(super) fn validate_set<T: Copy>(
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
    pub(super) fn after_set(&mut self, slots: Vec<Slot>) {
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
                Slot::IntParam(crate::fmi2::model::IntParamId::NBlades) => format!(
                    "{e}: this FMU was packaged for {} blades (fmu-pack --blades N chooses another)",
                    config.n_blades
                ),
                Slot::IntParam(crate::fmi2::model::IntParamId::NSegments) => format!(
                    "{e}: this FMU was packaged for {} segments per blade (fmu-pack --segments M chooses another)",
                    config.n_segments
                ),
                _ => e,
            })
            .and_then(|()| match v.slot {
                Slot::IntParam(crate::fmi2::model::IntParamId::InflowStates) if ![3, 6, 10, 15, 21, 28].contains(&x) => Err(format!(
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
