//! The Get functions of the instance: every reference checked against the variable table, the
//! outputs made current first (the initial state in Initialization Mode).

use super::Instance;
use crate::fmi2::attributes::VarType;
use crate::fmi2::ffi::*;
use crate::fmi2::model::{load_blade, SectionQty};
use crate::fmi2::state_machine::FmiState;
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
}
