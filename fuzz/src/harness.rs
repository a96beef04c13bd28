//! What the three fuzz targets do with their input, and how far each input got, without the
//! fuzzer: the AFL++ binaries in `src/bin/` call these, and the test suite runs them too
//! (`tests/fuzz_reach.rs` includes this file), so that a change which stops the targets reaching
//! decoding, validation, restore or stepping fails a test instead of going unnoticed.
//!
//! * [`table_case`]: the airfoil-table parser on any bytes.
//! * [`state_case`]: FMU-state bytes. The first byte picks the mode: below [`RAW`] a
//!   structure-aware mutation of one of the [`base_states`] (decode, mutate values — NaN, ±inf,
//!   ±1e308, subnormals, sign flips, scalings —, counts, lengths, flags and integers, re-encode
//!   with a valid length and CRC, see [`mutate`]), so that mutations reach the state's
//!   validation and restore instead of stopping at the checksum; from [`RAW`] on the rest of the
//!   input is the bytes themselves (the header checks).
//! * [`calls_case`]: C-API call sequences: every kind of value reference for every setter, the
//!   time from fmi2GetRealStatus, every Real output checked after every successful step.
//!
//! Each returns what the input reached; a violated property (a status outside OK..Error, a
//! non-finite output after a successful step, a table without its error line) panics, which the
//! fuzzer reports as a crash.

use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::instance::Snapshot;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::state_format;
use rotor_airloads::fmi2::variables::{Config, VarType, VariableTable};
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// The repository's resources/ (the harness is built from fuzz/ and from the repository root).
fn resources() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    [here.join("resources"), here.join("../resources")]
        .into_iter()
        .find(|p| p.join("naca0012.csv").exists())
        .expect("resources/ next to the fuzz crate")
        .canonicalize()
        .expect("resources/")
}

/// A new instance through the C exports, without a logger (the targets check statuses).
pub fn instantiate() -> fmi2Component {
    let uri = url::Url::from_directory_path(resources())
        .unwrap()
        .to_string();
    let uri = CString::new(uri).unwrap();
    let g = CString::new(guid(Config::built_in())).unwrap();
    let n = CString::new("fuzz").unwrap();
    fmi2Instantiate(
        n.as_ptr(),
        fmi2CoSimulation,
        g.as_ptr(),
        uri.as_ptr(),
        std::ptr::null(),
        0,
        0,
    )
}

/// A status outside OK..Error (a caught panic is logged as fatal but returned as Error; a
/// Discard, Pending or Fatal here would be a defect) fails the case.
pub fn check(st: fmi2Status) -> fmi2Status {
    assert!(st <= fmi2Error, "status {st}");
    st
}

/// The value references of every Real output.
pub fn real_outputs(table: &VariableTable) -> Vec<u32> {
    table
        .vars
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// Every Real variable (outputs, inputs, parameters) must be finite after a successful step.
fn assert_reals_finite(c: fmi2Component, vrs: &[u32]) {
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(
        fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
        fmi2OK,
        "fmi2GetReal of the Real variables after a successful step"
    );
    if let Some(k) = out.iter().position(|x| !x.is_finite()) {
        panic!(
            "value reference {} is {} after a successful step",
            vrs[k], out[k]
        );
    }
}

fn set_real(c: fmi2Component, table: &VariableTable, name: &str, x: f64) {
    let vr = table.by_name(name).expect(name).vr;
    check(fmi2SetReal(c, &vr, 1, &x));
}

fn set_string(c: fmi2Component, table: &VariableTable, name: &str, s: &str) {
    let vr = table.by_name(name).expect(name).vr;
    let s = CString::new(s).unwrap();
    check(fmi2SetString(c, &vr, 1, &s.as_ptr()));
}

fn set_int(c: fmi2Component, table: &VariableTable, name: &str, x: i32) {
    let vr = table.by_name(name).expect(name).vr;
    check(fmi2SetInteger(c, &vr, 1, &x));
}

fn set_bool(c: fmi2Component, table: &VariableTable, name: &str, x: bool) {
    let vr = table.by_name(name).expect(name).vr;
    check(fmi2SetBoolean(c, &vr, 1, &(x as i32)));
}

/// The time of the instance (fmi2LastSuccessfulTime); NaN where the call is refused.
pub fn time_of(c: fmi2Component) -> f64 {
    let mut t = f64::NAN;
    fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
    t
}

/// An instance initialised in forward flight with retreating-side stall (μ ≈ 0.35), set up
/// by `variant`: 0 the defaults (Peters–He, stall layer with convected vortex), 1 hinged flap,
/// Pitt–Peters inflow and the section stall parameters with the leading-edge vortex, 2 as 0
/// but not stepped (no integrator history). Variants 0 and 1 take `steps` steps of 1 ms.
pub fn initialised(variant: usize, steps: usize) -> fmi2Component {
    let c = instantiate();
    let table = VariableTable::new(Config::built_in());
    check(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
    check(fmi2EnterInitializationMode(c));
    for (n, v) in [
        ("V_inf", 66.75),
        ("shaft_angle", -0.0995),
        ("collective", 0.2),
        ("cyclic_cos", 0.005),
        ("cyclic_sin", -0.1187),
    ] {
        set_real(c, &table, n, v);
    }
    if variant == 1 {
        set_bool(c, &table, "hinged_flap", true);
        set_int(c, &table, "inflow_model", 1);
        set_string(c, &table, "stall_params_file", "naca0012_stall.json");
    }
    assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "variant {variant}");
    if variant != 2 {
        for _ in 0..steps {
            assert_eq!(fmi2DoStep(c, time_of(c), 1e-3, 1), fmi2OK);
        }
    }
    c
}

/// The serialised state of `c`.
pub fn serialize(c: fmi2Component) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
    let mut n = 0usize;
    assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), fmi2OK);
    let mut b = vec![0u8; n];
    assert_eq!(
        fmi2SerializeFMUstate(c, s, b.as_mut_ptr() as *mut fmi2Byte, n),
        fmi2OK
    );
    fmi2FreeFMUstate(c, &mut s);
    b
}

/// Number of base states of the structure-aware mode.
pub const N_BASE: usize = 3;
/// First byte from which a state input is raw bytes.
pub const RAW: u8 = 0xF0;

/// The serialised base states of the current format version, one per [`initialised`] variant
/// (made once per process).
pub fn base_states() -> &'static [Vec<u8>] {
    static BASES: std::sync::OnceLock<Vec<Vec<u8>>> = std::sync::OnceLock::new();
    BASES.get_or_init(|| {
        (0..N_BASE)
            .map(|v| {
                let c = initialised(v, 20);
                let b = serialize(c);
                fmi2FreeInstance(c);
                b
            })
            .collect()
    })
}

/// Every f64 of a snapshot, in a fixed order (times, parameters, inputs, the flat state, the
/// stall, vortex and leading-edge-vortex states, the integrator history, the stall events,
/// the structural inputs).
pub fn reals(s: &mut Snapshot) -> Vec<&mut f64> {
    let Snapshot {
        params: p,
        inputs: i,
        elastic: e,
        state: t,
        start_time,
        stop_time,
        ..
    } = s;
    let mut v: Vec<&mut f64> = vec![start_time, &mut t.time];
    v.extend(stop_time.as_mut());
    v.extend([
        &mut p.radius,
        &mut p.chord,
        &mut p.root_cutout,
        &mut p.twist,
        &mut p.rho,
        &mut p.speed_of_sound,
        &mut p.max_azimuth_step,
        &mut p.inflow_m11,
        &mut p.flap_inertia,
        &mut p.flap_spring,
        &mut p.hinge_offset,
        &mut p.precone,
    ]);
    v.extend([
        &mut i.collective,
        &mut i.cyclic_cos,
        &mut i.cyclic_sin,
        &mut i.omega,
        &mut i.v_inf,
        &mut i.shaft_angle,
    ]);
    v.extend(t.x.iter_mut());
    v.extend(t.stall.iter_mut());
    v.extend(t.vortex.iter_mut());
    v.extend(t.lev.iter_mut());
    let h = &mut t.history;
    v.push(&mut h.dt);
    v.extend(h.rate.iter_mut());
    for d in h.deficiency.iter_mut() {
        v.extend([&mut d.lift, &mut d.moment]);
    }
    if let Some(hi) = h.inputs.as_mut() {
        v.extend([
            &mut hi.collective,
            &mut hi.cyclic_cos,
            &mut hi.cyclic_sin,
            &mut hi.omega,
            &mut hi.v_inf,
            &mut hi.shaft_angle,
        ]);
    }
    for ev in t.events.iter_mut() {
        v.extend([
            &mut ev.q_star,
            &mut ev.pulse_start,
            &mut ev.pulse_end,
            &mut ev.pulse_force,
            &mut ev.hyst_weight,
            &mut ev.last_rate,
            &mut ev.last_alpha,
            &mut ev.pulse_clock,
        ]);
    }
    for col in [
        &mut e.twist,
        &mut e.twist_rate,
        &mut e.v_normal,
        &mut e.v_inplane,
    ] {
        v.extend(col.iter_mut());
    }
    v
}

/// The value that mutation `kind` makes of `x`.
pub fn special(kind: u8, x: f64) -> f64 {
    match kind % 14 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e308,
        4 => -1e308,
        5 => 5e-324,
        6 => -f64::MIN_POSITIVE / 2.0,
        7 => -x,
        8 => x * 1e10,
        9 => x * 1e-10,
        10 => 0.0,
        11 => x + 1.0,
        12 => x * 2.0,
        _ => f64::MAX,
    }
}

/// Lengths that a resize can change: the flat state, the stall, vortex and leading-edge
/// states, the stall events, the integrator's rates and deficiencies, a structural input.
const N_VECS: usize = 8;

fn resize(s: &mut Snapshot, which: usize, arg: u8) {
    let t = &mut s.state;
    // Truncate to arg % (len + 1) for even arg, extend by arg % 7 + 1 copies of the last
    // value (or the default) for odd arg.
    fn re<T: Clone + Default>(v: &mut Vec<T>, arg: u8) {
        if arg % 2 == 0 {
            let n = arg as usize % (v.len() + 1);
            v.truncate(n);
        } else {
            let x = v.last().cloned().unwrap_or_default();
            v.extend(std::iter::repeat(x).take(arg as usize % 7 + 1));
        }
    }
    match which % N_VECS {
        0 => re(&mut t.x, arg),
        1 => re(&mut t.stall, arg),
        2 => re(&mut t.vortex, arg),
        3 => re(&mut t.lev, arg),
        4 => re(&mut t.events, arg),
        5 => re(&mut t.history.rate, arg),
        6 => re(&mut t.history.deficiency, arg),
        _ => re(&mut s.elastic.twist, arg),
    }
}

fn flags(s: &mut Snapshot, which: usize, arg: u8) {
    use rotor_airloads::fmi2::instance::FmiState as S;
    let p = &mut s.params;
    match which % 12 {
        0 => {
            s.fmi_state = [
                S::Instantiated,
                S::InitializationMode,
                S::StepComplete,
                S::Terminated,
                S::Error,
            ][arg as usize % 5]
        }
        1 => s.needs_init ^= true,
        2 => s.state.history.valid ^= true,
        3 => p.hinged_flap ^= true,
        4 => p.dynamic_stall ^= true,
        5 => p.secondary_stall ^= true,
        6 => p.unsteady_sections ^= true,
        7 => {
            let k = arg as usize % s.state.events.len().max(1);
            if let Some(e) = s.state.events.get_mut(k) {
                e.armed ^= true;
                e.above ^= arg % 2 == 0;
                e.hyst_on ^= arg % 3 == 0;
                e.reverse ^= arg % 5 == 0;
            }
        }
        8 => s.stop_time = s.stop_time.xor(Some(s.start_time + 1.0)),
        9 => s.state.history.inputs = s.state.history.inputs.xor(Some(s.inputs)),
        10 => {
            p.airfoil_file =
                ["naca0012.csv", "../x.csv", "", "naca0012_stall.json"][arg as usize % 4].into()
        }
        _ => {
            p.stall_params_file = [
                "naca0012_rotor_stall.json",
                "naca0012_stall.json",
                "/etc/passwd",
                "missing.json",
            ][arg as usize % 4]
                .into()
        }
    }
}

fn integers(s: &mut Snapshot, which: usize, arg: u8) {
    let p = &mut s.params;
    let x = arg as i8 as i32;
    match which % 8 {
        0 => p.n_blades = x,
        1 => p.n_segments = x,
        2 => p.inflow_model = x,
        3 => p.inflow_states = x,
        4 => p.radial_coupling = x,
        5 => s.clamp_events = u64::MAX - arg as u64,
        6 => {
            if let Some(e) = s.state.events.first_mut() {
                e.pulses = u32::MAX - arg as u32;
            }
        }
        _ => p.inflow_states = [3, 6, 10, 15, 21, 28][arg as usize % 6],
    }
}

/// Applies the mutation program `prog` to `s`: chunks of four bytes [op, index (two bytes),
/// argument]; op % 8 below 5 replaces a value (index into [`reals`], argument the [`special`]
/// kind), 5 resizes a vector, 6 flips a flag, 7 sets an integer.
pub fn mutate(s: &mut Snapshot, prog: &[u8]) {
    for ch in prog.chunks(4) {
        let g = |k: usize| ch.get(k).copied().unwrap_or(0);
        let (op, idx, arg) = (g(0) % 8, g(1) as usize | (g(2) as usize) << 8, g(3));
        match op {
            0..=4 => {
                let mut v = reals(s);
                let n = v.len();
                let x = &mut v[idx % n];
                **x = special(arg, **x);
            }
            5 => resize(s, idx, arg),
            6 => flags(s, idx, arg),
            _ => integers(s, idx, arg),
        }
    }
}

/// How far a state input got.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum StateReach {
    /// fmi2DeSerializeFMUstate refused the bytes (header, length, checksum, payload).
    Refused,
    /// Deserialised; fmi2SetFMUstate refused it (validation).
    Decoded,
    /// Restored; the step from it was refused.
    Restored,
    /// Restored and stepped, every Real finite.
    Stepped,
}

/// The bytes a state input stands for (see the module documentation).
pub fn state_bytes(data: &[u8]) -> Vec<u8> {
    match data.split_first() {
        Some((&m, rest)) if m < RAW => {
            let base = &base_states()[m as usize % N_BASE];
            let cfg = Config::built_in();
            let mut s = state_format::decode(cfg, base).expect("base state decodes");
            mutate(&mut s, rest);
            state_format::encode(cfg, &s)
        }
        Some((_, rest)) => rest.to_vec(),
        None => Vec::new(),
    }
}

/// Deserialises, restores and steps the state that `data` stands for.
pub fn state_case(data: &[u8]) -> StateReach {
    let bytes = state_bytes(data);
    let c = initialised(0, 0);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = check(fmi2DeSerializeFMUstate(
        c,
        bytes.as_ptr() as *const fmi2Byte,
        bytes.len(),
        &mut s,
    ));
    let mut reach = StateReach::Refused;
    if st == fmi2OK {
        reach = StateReach::Decoded;
        if check(fmi2SetFMUstate(c, s)) == fmi2OK {
            reach = StateReach::Restored;
            let t = time_of(c);
            if t.is_finite() && check(fmi2DoStep(c, t, 1e-3, 1)) == fmi2OK {
                let table = VariableTable::new(Config::built_in());
                assert_reals_finite(c, &real_outputs(&table));
                reach = StateReach::Stepped;
            }
        }
        check(fmi2FreeFMUstate(c, &mut s));
    }
    fmi2FreeInstance(c);
    reach
}

/// What a call sequence did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CallsReach {
    pub calls: usize,
    pub steps_ok: usize,
    pub restores_ok: usize,
    /// Successful steps after an fmi2Error (the instance was brought back by a restore or a
    /// reset and a new initialisation).
    pub recoveries: usize,
    pub errors: usize,
}

fn f64_at(d: &[u8], i: usize) -> f64 {
    let mut b = [0u8; 8];
    for (k, x) in b.iter_mut().enumerate() {
        *x = *d.get(i + k).unwrap_or(&0);
    }
    f64::from_le_bytes(b)
}

/// A value for a setter: mostly in the range of the model's variables, sometimes special.
fn value_at(d: &[u8], i: usize) -> f64 {
    let sel = *d.get(i).unwrap_or(&0);
    let x = f64_at(d, i + 1);
    match sel % 4 {
        0 => special(sel / 4, 1.0),
        // A fraction of a typical value: angles, speeds, lengths.
        1 => (sel as f64 - 128.0) / 256.0,
        2 => sel as f64,
        _ => x,
    }
}

/// Decodes `data` into C-API calls: 11-byte records [op, reference (two bytes), value (eight
/// bytes)]. References are drawn over every variable (all types) and a few beyond for every
/// setter and getter; the time of a step comes from the instance.
pub fn calls_case(data: &[u8]) -> CallsReach {
    let table = VariableTable::new(Config::built_in());
    let n_vr = table.vars.len() as u32 + 8;
    let reals = real_outputs(&table);
    let c = instantiate();
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    let mut r = CallsReach::default();
    let mut in_error = false;
    for rec in data.chunks(11) {
        let g = |k: usize| rec.get(k).copied().unwrap_or(0);
        let op = g(0) % 16;
        let vr = (g(1) as u32 | (g(2) as u32) << 8) % n_vr;
        let x = value_at(rec, 3);
        let st = match op {
            0 | 1 => fmi2SetReal(c, &vr, 1, &x),
            2 => {
                let mut y = 0.0;
                fmi2GetReal(c, &vr, 1, &mut y)
            }
            3 => {
                let n = x as i32;
                fmi2SetInteger(c, &vr, 1, &n)
            }
            4 => {
                let b = (x != 0.0) as i32;
                fmi2SetBoolean(c, &vr, 1, &b)
            }
            5 => {
                let s = CString::new(
                    ["naca0012.csv", "", "../x", "naca0012_stall.json"][g(3) as usize % 4],
                )
                .unwrap();
                fmi2SetString(c, &vr, 1, &s.as_ptr())
            }
            6..=8 => {
                // A step from the instance's time, of 10 µs to 10 ms (or the raw value).
                let t = time_of(c);
                let h = if op == 8 { x } else { 1e-5 + (x.abs() % 1e-2) };
                let s = fmi2DoStep(c, if t.is_nan() { 0.0 } else { t }, h, 1);
                if s == fmi2OK {
                    assert_reals_finite(c, &reals);
                    r.steps_ok += 1;
                }
                s
            }
            9 => fmi2SetupExperiment(c, 0, 0.0, x, (g(2) % 2) as i32, x + 1.0),
            10 => fmi2EnterInitializationMode(c),
            11 => fmi2ExitInitializationMode(c),
            12 => match g(1) % 3 {
                0 => fmi2Terminate(c),
                1 => fmi2Reset(c),
                _ => fmi2DoStep(c, x, x, 1),
            },
            13 => fmi2GetFMUstate(c, &mut saved),
            14 => {
                if saved.is_null() {
                    fmi2OK
                } else {
                    let s = fmi2SetFMUstate(c, saved);
                    r.restores_ok += (s == fmi2OK) as usize;
                    s
                }
            }
            _ => {
                // Serialise the saved state and restore it from the bytes.
                if saved.is_null() {
                    fmi2OK
                } else {
                    let mut n = 0usize;
                    check(fmi2SerializedFMUstateSize(c, saved, &mut n));
                    let mut b = vec![0u8; n];
                    check(fmi2SerializeFMUstate(
                        c,
                        saved,
                        b.as_mut_ptr() as *mut fmi2Byte,
                        n,
                    ));
                    let mut s2: fmi2FMUstate = std::ptr::null_mut();
                    let st = fmi2DeSerializeFMUstate(c, b.as_ptr() as *const fmi2Byte, n, &mut s2);
                    if st == fmi2OK {
                        let s = check(fmi2SetFMUstate(c, s2));
                        r.restores_ok += (s == fmi2OK) as usize;
                        check(fmi2FreeFMUstate(c, &mut s2));
                        s
                    } else {
                        st
                    }
                }
            }
        };
        check(st);
        r.calls += 1;
        if st == fmi2Error {
            r.errors += 1;
            in_error = true;
        } else if in_error && st == fmi2OK && matches!(op, 6..=8) {
            // Stepping again after an error: the sequence recovered (by a restore or a reset
            // and a new initialisation).
            r.recoveries += 1;
            in_error = false;
        }
    }
    if !saved.is_null() {
        check(fmi2FreeFMUstate(c, &mut saved));
    }
    fmi2FreeInstance(c);
    r
}

/// The airfoil-table parser on `data`: a table whose coefficients are finite everywhere, or an
/// error naming a line of the text. True for a table.
pub fn table_case(data: &[u8]) -> bool {
    let text = String::from_utf8_lossy(data);
    match rotor_airloads::airfoil::AirfoilTable::from_str("f.csv", &text) {
        Ok(t) => {
            for k in 0..16 {
                let c = t.coeffs(-3.2 + 0.4 * k as f64, 0.3);
                assert!(c.cl.is_finite() && c.cd.is_finite() && c.cm.is_finite());
            }
            true
        }
        Err(e) => {
            assert!(e.line <= text.lines().count() && !e.message.is_empty());
            false
        }
    }
}

/// Seeds of the current state format and of call sequences, written by `make_seeds` into
/// `dir/state` and `dir/calls` (the table seeds are the files in fuzz/in/table).
pub fn write_seeds(dir: &Path) -> std::io::Result<usize> {
    let mut n = 0;
    let mut put = |sub: &str, name: &str, b: &[u8]| -> std::io::Result<()> {
        std::fs::create_dir_all(dir.join(sub))?;
        std::fs::write(dir.join(sub).join(name), b)?;
        n += 1;
        Ok(())
    };
    for (k, b) in base_states().iter().enumerate() {
        // The state unchanged (structure-aware mode, empty program), and its raw bytes.
        put("state", &format!("base{k}.bin"), &[k as u8])?;
        let mut raw = vec![RAW];
        raw.extend_from_slice(b);
        put("state", &format!("raw{k}.bin"), &raw)?;
        // One value mutation of each kind on a stall state (index 40 lies in the flat state or
        // the stall filters of every base).
        for kind in 0..14u8 {
            put(
                "state",
                &format!("mut{k}_{kind}.bin"),
                &[k as u8, 0, 40, 0, kind],
            )?;
        }
    }
    // Calls: initialise (setup, enter, exit) and step ten times, save, step, restore, step.
    let rec = |op: u8| -> [u8; 11] { [op, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0] };
    let mut calls = Vec::new();
    for op in [9u8, 10, 11] {
        calls.extend(rec(op));
    }
    for _ in 0..10 {
        calls.extend(rec(6));
    }
    for op in [13u8, 6, 14, 6, 15, 6] {
        calls.extend(rec(op));
    }
    put("calls", "init_step_restore.bin", &calls)?;
    Ok(n)
}
