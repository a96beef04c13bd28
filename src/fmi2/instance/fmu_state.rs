//! The FMU state of an instance: the snapshot of everything needed to continue bitwise the same,
//! its checks when it is restored (it may come from foreign bytes), and its versioned,
//! checksummed serialisation (one byte format for both C APIs).

use super::Instance;
use crate::fmi2::ffi::*;
use crate::fmi2::instance::FmiState;
use crate::fmi2::model::{resolve_resource, FmuParams};
use crate::fmi2::variables::Slot;
use crate::rotor::{RotorInputs, RotorState};
use serde::{Deserialize, Serialize};

/// The saved FMU state: everything needed to continue bitwise the same.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    pub fmi_state: FmiState,
    pub params: FmuParams,
    pub inputs: RotorInputs,
    pub elastic: crate::rotor::ElasticInputs,
    pub state: RotorState,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub needs_init: bool,
    pub clamp_events: u64,
}

/// Magic, version and layout of serialised FMU states.
const STATE_MAGIC: &[u8; 8] = b"RAFMUST\0";
pub const STATE_VERSION: u32 = 3;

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
    pub(super) fn validate_snapshot(&self, s: &Snapshot) -> Result<(), String> {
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
        let times_ok = s.start_time.is_finite()
            && s.state.time.is_finite()
            && s.stop_time
                .map_or(true, |t| t.is_finite() && t >= s.start_time);
        if !times_ok {
            return Err("invalid FMU state: non-finite or inconsistent times".into());
        }
        if let Some(k) = s
            .state
            .x
            .iter()
            .chain(&s.state.stall)
            .chain(&s.state.vortex)
            .chain(&s.state.lev)
            .chain(&s.state.history.rate)
            .position(|x| !x.is_finite())
        {
            return Err(format!("invalid FMU state: state {k} is not finite"));
        }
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

    /// Versioned, checksummed bytes: magic, version, blade and segment counts, payload length,
    /// postcard payload, CRC-32 of everything before it.
    pub fn serialize_snapshot(&self, s: &Snapshot) -> Vec<u8> {
        let payload = postcard::to_stdvec(s).expect("snapshot serialisation cannot fail");
        let mut out = Vec::with_capacity(payload.len() + 32);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&(self.table.config.n_blades as u32).to_le_bytes());
        out.extend_from_slice(&(self.table.config.n_segments as u32).to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        out
    }

    pub fn deserialize_snapshot(&self, b: &[u8]) -> Result<Snapshot, String> {
        const HEAD: usize = 8 + 4 + 4 + 4 + 8;
        if b.len() < HEAD + 4 {
            return Err(format!(
                "serialized FMU state too short ({} bytes)",
                b.len()
            ));
        }
        if &b[..8] != STATE_MAGIC {
            return Err("not a rotor-airloads FMU state (bad magic)".into());
        }
        let u32_at = |i: usize| u32::from_le_bytes(b[i..i + 4].try_into().unwrap());
        let version = u32_at(8);
        if version != STATE_VERSION {
            return Err(format!("FMU state version {version} is not supported (this FMU writes version {STATE_VERSION})"));
        }
        let (nb, ns) = (u32_at(12) as usize, u32_at(16) as usize);
        if nb != self.table.config.n_blades || ns != self.table.config.n_segments {
            return Err(format!(
                "FMU state for {nb} blades x {ns} segments; this FMU has {} x {}",
                self.table.config.n_blades, self.table.config.n_segments
            ));
        }
        let len = u64::from_le_bytes(b[20..28].try_into().unwrap());
        if len != (b.len() - HEAD - 4) as u64 {
            return Err(format!(
                "FMU state truncated or padded: payload {len} bytes declared, {} present",
                b.len() - HEAD - 4
            ));
        }
        let crc = u32_at(b.len() - 4);
        if crc32fast::hash(&b[..b.len() - 4]) != crc {
            return Err("FMU state checksum mismatch (corrupted bytes)".into());
        }
        let s: Snapshot = postcard::from_bytes(&b[HEAD..b.len() - 4])
            .map_err(|e| format!("FMU state payload unreadable: {e}"))?;
        Ok(s)
    }
}
