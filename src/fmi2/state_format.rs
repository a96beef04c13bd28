//! The saved FMU state ([`Snapshot`]), its byte format (encode, decode) and the check of its
//! content by physical meaning ([`check_physical`]), which a restored state passes before it
//! is applied — bytes that decode are not yet a state the model can continue from.
//!
//! Byte format: magic `RAFMUST\0`, version, blade and segment counts (u32 each), payload length
//! (u64), postcard payload, CRC-32 of everything before it; little-endian.

use super::attributes::Config;
use super::model::{FmuParams, InputId};
use super::state_machine::FmiState;
use crate::rotor::{ElasticInputs, RotorInputs, RotorState};
use crate::section::stall::{N_LEV, N_STALL, STALL_STATE_NAMES};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The saved FMU state: everything needed to continue bitwise the same.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    pub fmi_state: FmiState,
    pub params: FmuParams,
    pub inputs: RotorInputs,
    pub elastic: ElasticInputs,
    pub state: RotorState,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub needs_init: bool,
    pub clamp_events: u64,
}

/// Magic, version and layout of serialised FMU states.
pub const STATE_MAGIC: &[u8; 8] = b"RAFMUST\0";
/// Version 6: the stall events gained `lev_excess` (version 5: the parameters gained
/// `hinge_offset` and `precone`; version 4: `segment_spacing` and `blade_file`).
pub const STATE_VERSION: u32 = 6;
/// Bytes before the payload: magic, version, blades, segments, payload length.
pub const STATE_HEAD: usize = 8 + 4 + 4 + 4 + 8;

/// The largest |time| (s) the FMU accepts, as startTime, communication point or restored time:
/// 10⁹ s (32 years), where one unit in the last place of the time is 1.2·10⁻⁷ s, so that a
/// 1 ms communication step still advances the time to within 10⁻⁴ of itself. Beyond, steps
/// cannot advance in floating point (at 10³⁰⁸ s no step below 10²⁹² s changes the time).
pub const MAX_TIME: f64 = 1e9;

/// Versioned, checksummed bytes of `s` for an FMU of `config`'s blade and segment counts.
pub fn encode(config: Config, s: &Snapshot) -> Vec<u8> {
    let payload = postcard::to_stdvec(s).expect("snapshot serialisation cannot fail");
    let mut out = Vec::with_capacity(payload.len() + STATE_HEAD + 4);
    out.extend_from_slice(STATE_MAGIC);
    out.extend_from_slice(&STATE_VERSION.to_le_bytes());
    out.extend_from_slice(&(config.n_blades as u32).to_le_bytes());
    out.extend_from_slice(&(config.n_segments as u32).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// The snapshot in `b`, or why `b` is not a state of an FMU of `config`.
pub fn decode(config: Config, b: &[u8]) -> Result<Snapshot, String> {
    if b.len() < STATE_HEAD + 4 {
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
    if nb != config.n_blades || ns != config.n_segments {
        return Err(format!(
            "FMU state for {nb} blades x {ns} segments; this FMU has {} x {}",
            config.n_blades, config.n_segments
        ));
    }
    let len = u64::from_le_bytes(b[20..28].try_into().unwrap());
    if len != (b.len() - STATE_HEAD - 4) as u64 {
        return Err(format!(
            "FMU state truncated or padded: payload {len} bytes declared, {} present",
            b.len() - STATE_HEAD - 4
        ));
    }
    let crc = u32_at(b.len() - 4);
    if crc32fast::hash(&b[..b.len() - 4]) != crc {
        return Err("FMU state checksum mismatch (corrupted bytes)".into());
    }
    postcard::from_bytes(&b[STATE_HEAD..b.len() - 4])
        .map_err(|e| format!("FMU state payload unreadable: {e}"))
}

/// A named state value and its admissible range, for [`check_physical`].
struct Bound {
    what: &'static str,
    lo: f64,
    hi: f64,
}

impl Bound {
    const fn sym(what: &'static str, b: f64) -> Bound {
        Bound {
            what,
            lo: -b,
            hi: b,
        }
    }

    fn check(&self, x: f64, index: Option<usize>) -> Result<(), String> {
        if x.is_finite() && x >= self.lo && x <= self.hi {
            return Ok(());
        }
        let at = index
            .map(|i| format!(" of section {}", i + 1))
            .unwrap_or_default();
        Err(format!(
            "{}{at} is {}, outside [{}, {}]",
            self.what,
            super::log_format::Num(x),
            super::log_format::Num(self.lo),
            super::log_format::Num(self.hi)
        ))
    }

    fn check_all(&self, v: &[f64]) -> Result<(), String> {
        v.iter().try_for_each(|&x| self.check(x, None))
    }
}

/// Stall filter lifts and moments Γ_L, Γ_M, Γ_s, the convected vortex lift, the leading-edge
/// vortex lift Γ_v and its forcing F_v, the static deficiencies Δ_L, Δ_M and the secondary
/// pulse's height: lift or moment *coefficients*. A deficiency is C_L,lin − C_L,static with
/// C_L,lin = 2π f_L (α − α₀), at most 4π² ≈ 39.5 at |α − α₀| ≤ 2π for f_L ≤ 1, plus the static
/// table's |C_L| of a few; the filters follow the deficiencies. 100 is over twice that.
const COEFF: f64 = 100.0;
/// The filters' rate states φ_L, φ_M (φ = dΓ/dσ − E, E = e₂Δ_L³/3: at rest −E, 3.3·10⁵|e₂| at
/// Γ = 100) and χ_s, χ_v (dΓ/dσ, per semichord): 10⁹ admits e₂ up to 10³ and fast transients,
/// and keeps every product of two states (10¹⁸) far from overflow.
const RATE: f64 = 1e9;
/// Reduced pitch rates q* and α' (rad per semichord travelled): the fastest pitch of a rotor
/// blade, 2000 rad/s × 20° of cyclic at 1 m/s, is 700; 10⁴ is beyond any.
const REDUCED_RATE: f64 = 1e4;

/// Checks the content of `s` against the ranges the model can reach, each derived below from the
/// declared ranges of the inputs and parameters (which the caller has checked already): a state
/// of the right shape with a value far outside them (1e308 in a filter state, a flap angle of
/// 10 rad) would step into non-finite or meaningless outputs, so it is refused with the name of
/// the value and its range.
pub fn check_physical(s: &Snapshot) -> Result<(), String> {
    let p = &s.params;
    let t = &s.state;
    // Times: finite, within MAX_TIME, the state not before the start.
    for (what, x) in [("startTime", s.start_time), ("the time", t.time)] {
        Bound::sym(what, MAX_TIME).check(x, None)?;
    }
    if t.time < s.start_time {
        return Err(format!(
            "the time {} is before the start time {}",
            super::log_format::Num(t.time),
            super::log_format::Num(s.start_time)
        ));
    }
    if let Some(stop) = s.stop_time {
        Bound {
            what: "the stop time",
            lo: s.start_time,
            hi: MAX_TIME,
        }
        .check(stop, None)?;
    }
    // The largest section speed the declared ranges allow: Ω ≤ 2000 rad/s at the tip, plus the
    // free stream V∞ ≤ 200 m/s.
    let (_, omega_max) = InputId::Omega.bounds();
    let (omega_min, _) = InputId::Omega.bounds();
    let (_, v_max) = InputId::VInf.bounds();
    let u_max = omega_max * p.radius + v_max;
    // Inflow states (m/s): momentum theory's induced velocity is ΩR√(C_T/2), under 0.4 ΩR
    // for any C_T a table with |C_L| ≤ 3 can give (σ ≤ 1); the higher Peters–He states are of
    // the same order. Ten times the largest section speed is beyond any induced velocity.
    let inflow = Bound::sym("inflow state", 10.0 * u_max);
    // The azimuth is kept in [0, 2π) after every step (the initial state starts at 0).
    let azimuth = Bound {
        what: "the azimuth",
        lo: 0.0,
        hi: 2.0 * PI,
    };
    // Flap: a blade flapped past ±90° is not a rotor. The flap rate of a free oscillation of
    // amplitude π/2 at the flap frequency ω_β = √(Ω² (1 + (3/2) e/(1 − e)) + K_β/I_b) is
    // π/2 ω_β; ten times that at the largest Ω covers the aerodynamic forcing.
    let flap = Bound::sym("a flap angle", PI / 2.0);
    let e = p.hinge_offset.clamp(0.0, 0.9);
    let omega_flap = (omega_max * omega_max * (1.0 + 1.5 * e / (1.0 - e))
        + p.flap_spring / p.flap_inertia)
        .sqrt();
    let flap_rate = Bound::sym("a flap rate", 10.0 * PI / 2.0 * omega_flap);
    if let Some((&psi, rest)) = t.x.split_first() {
        azimuth.check(psi, None)?;
        let n_inflow = if p.hinged_flap {
            rest.len().saturating_sub(2 * p.n_blades.max(0) as usize)
        } else {
            rest.len()
        };
        inflow.check_all(&rest[..n_inflow])?;
        for pair in rest[n_inflow..].chunks(2) {
            flap.check(pair[0], None)?;
            if let Some(&r) = pair.get(1) {
                flap_rate.check(r, None)?;
            }
        }
    }
    // Stall filters, six per section [Γ_L, φ_L, Γ_M, φ_M, Γ_s, χ_s].
    for (k, &x) in t.stall.iter().enumerate() {
        let what = STALL_STATE_NAMES[k % N_STALL];
        let b = if k % 2 == 0 { COEFF } else { RATE };
        Bound {
            what,
            lo: -b,
            hi: b,
        }
        .check(x, Some(k / N_STALL))?;
    }
    Bound::sym("the convected vortex lift", COEFF).check_all(&t.vortex)?;
    // Leading-edge vortex [Γ_v, χ_v, ξ_v, F_v]: lift, its rate, the vortex clock (semichords,
    // bounded like the stall clocks below) and the forcing F_v = gain·q* recorded at stall.
    // Semichords a section can travel from the start: the largest speed over the time since
    // the start (plus one second of margin), over the half chord.
    // The pulse window ends up to the stall parameters' delay and length (tens of semichords)
    // after the clock: 10⁴ semichords more.
    let tau_max = 2.0 * u_max * (t.time - s.start_time + 1.0) / p.chord + 1e4;
    let clock = Bound::sym("a stall clock (semichords)", tau_max);
    for (k, &x) in t.lev.iter().enumerate() {
        let (what, b) = match k % N_LEV {
            0 => ("the vortex lift Γ_v", COEFF),
            1 => ("the vortex rate χ_v", RATE),
            2 => ("the vortex clock ξ_v", tau_max),
            _ => ("the vortex forcing F_v", COEFF),
        };
        Bound {
            what,
            lo: -b,
            hi: b,
        }
        .check(x, Some(k / N_LEV))?;
    }
    for (i, e) in t.events.iter().enumerate() {
        let i = Some(i);
        Bound::sym("the recorded pitch rate q*", REDUCED_RATE).check(e.q_star, i)?;
        Bound::sym("the last α_eff rate", REDUCED_RATE).check(e.last_rate, i)?;
        // α_eff of forward or reverse flow, an angle of at most a full turn.
        Bound::sym("the last α_eff", 2.0 * PI).check(e.last_alpha, i)?;
        Bound::sym("the secondary pulse's height", COEFF).check(e.pulse_force, i)?;
        // g(q*) is 1 below q_low, 0 above q_up, linear between.
        Bound {
            what: "the hysteresis weight",
            lo: 0.0,
            hi: 1.0,
        }
        .check(e.hyst_weight, i)?;
        clock.check(e.pulse_start, i)?;
        clock.check(e.pulse_end, i)?;
        clock.check(e.pulse_clock, i)?;
    }
    let h = &t.history;
    // The internal step is at most max_azimuth_step/Ω ≤ 10° at Ω ≥ 1 rad/s (declared ranges).
    let dt_max = super::model::RealParamId::MaxAzimuthStep.bounds().1 / omega_min;
    Bound {
        what: "the integrator's last step",
        lo: 0.0,
        hi: dt_max,
    }
    .check(h.dt, None)?;
    // Derivatives of the flat state: the azimuth moves at Ω; any other state changes at most
    // by its whole range per radian of the fastest rotor (100 × its bound × Ω_max).
    let state_rate = 100.0 * inflow.hi.max(flap_rate.hi) * omega_max;
    for (k, &r) in h.rate.iter().enumerate() {
        let b = if k == 0 { omega_max } else { state_rate };
        Bound::sym("a state derivative of the integrator", b).check(r, None)?;
    }
    for d in &h.deficiency {
        Bound::sym("a remembered lift deficiency", COEFF).check(d.lift, None)?;
        Bound::sym("a remembered moment deficiency", COEFF).check(d.moment, None)?;
    }
    if let Some(inp) = &h.inputs {
        check_inputs(inp).map_err(|e| format!("the integrator's remembered {e}"))?;
    }
    check_inputs(&s.inputs)
}

/// The inputs within their declared ranges (the same as fmi2SetReal's).
fn check_inputs(inp: &RotorInputs) -> Result<(), String> {
    for &id in InputId::ALL {
        let (lo, hi) = id.bounds();
        Bound {
            what: id.name(),
            lo,
            hi,
        }
        .check(id.get(inp), None)
        .map_err(|e| format!("input {e}"))?;
    }
    Ok(())
}
