//! A small safe wrapper over the crate's own C exports (linked from the rlib), with a logger that
//! collects the messages, for the reliability tests.

#![allow(dead_code, non_upper_case_globals)]

use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::variables::{Config, VarType, VariableTable};
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::{Arc, Mutex};

pub type Log = Arc<Mutex<Vec<(u32, String)>>>;

/// Non-variadic receiver for the FMU's logger calls. The FMU always calls the logger as
/// `logger(env, name, status, category, "%s", text)`, so the sixth argument is the text.
unsafe extern "C" fn collect(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    _fmt: fmi2String,
    text: *const c_char,
) {
    // SAFETY: env is the Box<Log> pointer we passed in componentEnvironment; text is the
    // NUL-terminated message the FMU passes for "%s".
    let log = unsafe { &*(env as *const Log) };
    let msg = unsafe { CStr::from_ptr(text) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, msg));
}

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Log,
    _env: Box<Log>,
    _functions: Box<fmi2CallbackFunctions>,
    pub table: VariableTable,
}

// SAFETY (test-only): an instance is used by one thread at a time, as FMI requires.
unsafe impl Send for Fmu {}

pub fn resource_uri() -> String {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    url::Url::from_directory_path(dir).unwrap().to_string()
}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Self::with(name, &guid(Config::built_in()), Some(&resource_uri())).expect("instantiate")
    }

    pub fn with(name: &str, guid_s: &str, resources: Option<&str>) -> Result<Fmu, Log> {
        let log: Log = Arc::new(Mutex::new(Vec::new()));
        let env = Box::new(log.clone());
        // SAFETY (test-only): on x86_64/aarch64 Linux a non-variadic function with the same six
        // leading integer/pointer arguments is call-compatible with the variadic logger type.
        let logger: fmi2CallbackLogger = unsafe { std::mem::transmute(collect as *const c_void) };
        let functions = Box::new(fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*env as *const Log as *mut c_void,
        });
        let n = CString::new(name).unwrap();
        let g = CString::new(guid_s).unwrap();
        let r = resources.map(|s| CString::new(s).unwrap());
        let c = fmi2Instantiate(
            n.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            r.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
            &*functions,
            fmi2False,
            fmi2False,
        );
        if c.is_null() {
            return Err(log);
        }
        Ok(Fmu {
            c,
            log,
            _env: env,
            _functions: functions,
            table: VariableTable::new(Config::built_in()),
        })
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .by_name(name)
            .unwrap_or_else(|| panic!("{name}"))
            .vr
    }

    pub fn setup(&self, stop: Option<f64>) -> u32 {
        fmi2SetupExperiment(
            self.c,
            fmi2False,
            0.0,
            0.0,
            stop.is_some() as i32,
            stop.unwrap_or(0.0),
        )
    }

    pub fn enter(&self) -> u32 {
        fmi2EnterInitializationMode(self.c)
    }

    pub fn exit(&self) -> u32 {
        fmi2ExitInitializationMode(self.c)
    }

    /// setup (stop 10 s), enter, set `values`, exit.
    pub fn init(&self, values: &[(&str, f64)]) {
        assert_eq!(self.setup(Some(10.0)), fmi2OK);
        assert_eq!(self.enter(), fmi2OK);
        for (n, v) in values {
            assert_eq!(self.set(n, *v), fmi2OK, "{n}");
        }
        assert_eq!(self.exit(), fmi2OK, "{:?}", self.messages());
    }

    pub fn set(&self, name: &str, v: f64) -> u32 {
        let vr = self.vr(name);
        fmi2SetReal(self.c, &vr, 1, &v)
    }

    pub fn set_reals(&self, vrs: &[u32], vals: &[f64]) -> u32 {
        fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr())
    }

    pub fn get(&self, name: &str) -> f64 {
        let vr = self.vr(name);
        let mut v = f64::NAN;
        assert_eq!(
            fmi2GetReal(self.c, &vr, 1, &mut v),
            fmi2OK,
            "{name}: {:?}",
            self.messages()
        );
        v
    }

    /// The FMU time (fmi2LastSuccessfulTime; the model has no `time` variable).
    pub fn time(&self) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut v),
            fmi2OK,
            "{:?}",
            self.messages()
        );
        v
    }

    /// The value references of every Real variable, in VR order.
    pub fn real_vrs(&self) -> Vec<u32> {
        self.table
            .vars
            .iter()
            .filter(|v| v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect()
    }

    /// Every Real variable, in VR order.
    pub fn all_reals(&self) -> Vec<f64> {
        let vrs = self.real_vrs();
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(
            fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            fmi2OK
        );
        out
    }

    pub fn step(&self, t: f64, h: f64) -> u32 {
        fmi2DoStep(self.c, t, h, fmi2True)
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(self.c, &mut s), fmi2OK);
        s
    }

    pub fn set_state(&self, s: fmi2FMUstate) -> u32 {
        fmi2SetFMUstate(self.c, s)
    }

    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(fmi2FreeFMUstate(self.c, &mut s), fmi2OK);
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(self.c, s, &mut n), fmi2OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(self.c, s, b.as_mut_ptr() as *mut c_char, n),
            fmi2OK
        );
        b
    }

    pub fn deserialize(&self, b: &[u8]) -> Result<fmi2FMUstate, u32> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        match fmi2DeSerializeFMUstate(self.c, b.as_ptr() as *const c_char, b.len(), &mut s) {
            fmi2OK => Ok(s),
            e => Err(e),
        }
    }

    pub fn messages(&self) -> Vec<(u32, String)> {
        self.log.lock().unwrap().clone()
    }

    pub fn last_error(&self) -> String {
        self.messages()
            .iter()
            .rev()
            .find(|m| m.0 >= fmi2Error)
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        fmi2FreeInstance(self.c);
    }
}

/// A forward-flight case with retreating-side stall (μ ≈ 0.35, high collective).
pub const FORWARD_FLIGHT: &[(&str, f64)] = &[
    ("V_inf", 66.75),
    ("shaft_angle", -0.0995),
    ("collective", 0.2),
    ("cyclic_cos", 0.005),
    ("cyclic_sin", -0.1187),
];
