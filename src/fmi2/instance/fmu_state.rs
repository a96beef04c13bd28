//! The FMU state of an instance: the snapshot of everything that defines it, its checks
//! (declared ranges, physical bounds, sizes that match the model) before it is restored all or
//! nothing, and its serialised bytes.

use super::Instance;
use crate::fmi2::ffi::*;
use crate::fmi2::model::resolve_resource;
use crate::fmi2::state_format::Snapshot;
use crate::fmi2::state_machine::FmiState;
use crate::fmi2::variables::Slot;

impl Instance {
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
        crate::fmi2::state_format::check_physical(s)
            .map_err(|e| format!("invalid FMU state: {e}"))?;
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

    /// Versioned, checksummed bytes ([`crate::fmi2::state_format`]).
    pub fn serialize_snapshot(&self, s: &Snapshot) -> Vec<u8> {
        crate::fmi2::state_format::encode(self.table.config, s)
    }

    pub fn deserialize_snapshot(&self, b: &[u8]) -> Result<Snapshot, String> {
        crate::fmi2::state_format::decode(self.table.config, b)
    }
}
