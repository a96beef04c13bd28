//! A small safe wrapper over the crate's own C exports (linked from the rlib), FMI 2.0 or FMI 3.0,
//! with a logger that collects the messages, for the reliability tests: one test list runs
//! against both C APIs through the same methods.

#![allow(dead_code, non_upper_case_globals)]

use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::variables::{Config, VarType, VariableTable};
use rotor_airloads::fmi3::exports as e3;
use rotor_airloads::fmi3::ffi::fmi3IntermediateUpdateCallback;
use rotor_airloads::fmi3::variables::{Table3, Type3};
use std::cell::Cell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::{Arc, Mutex};

/// Which C API an [`Fmu`] drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Abi {
    Fmi2,
    Fmi3,
}

impl Abi {
    pub const ALL: [Abi; 2] = [Abi::Fmi2, Abi::Fmi3];
}

/// The FMI 3.0 logger's receiver (not variadic).
unsafe extern "C" fn collect3(
    env: *mut c_void,
    status: u32,
    _category: *const c_char,
    text: *const c_char,
) {
    // SAFETY: as in `collect`.
    let log = unsafe { &*(env as *const Log) };
    let msg = unsafe { CStr::from_ptr(text) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, msg));
}

/// The FMI 3.0 resource path of the repository's resources/ (a plain path, trailing slash).
pub fn resource_path() -> String {
    format!("{}/resources/", env!("CARGO_MANIFEST_DIR"))
}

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
    pub abi: Abi,
    pub log: Log,
    _env: Box<Log>,
    _functions: Box<fmi2CallbackFunctions>,
    pub table: VariableTable,
    pub table3: Table3,
    /// FMI 3.0 takes the experiment in fmi3EnterInitializationMode: `setup` keeps it here.
    stop: Cell<Option<f64>>,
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
        Ok(Fmu::made(c, Abi::Fmi2, log, env, functions))
    }

    fn made(
        c: *mut c_void,
        abi: Abi,
        log: Log,
        env: Box<Log>,
        functions: Box<fmi2CallbackFunctions>,
    ) -> Fmu {
        let table = VariableTable::new(Config::built_in());
        Fmu {
            c,
            abi,
            log,
            _env: env,
            _functions: functions,
            table3: Table3::new(&table),
            table,
            stop: Cell::new(None),
        }
    }

    /// An instance of the default build through `abi`.
    pub fn new_abi(name: &str, abi: Abi) -> Fmu {
        match abi {
            Abi::Fmi2 => Self::new(name),
            Abi::Fmi3 => Self::with3(
                name,
                &rotor_airloads::fmi3::model_description::instantiation_token(Config::built_in()),
                Some(&resource_path()),
            )
            .expect("instantiate"),
        }
    }

    /// fmi3InstantiateCoSimulation.
    pub fn with3(name: &str, token: &str, resources: Option<&str>) -> Result<Fmu, Log> {
        Self::with3_intermediate(name, token, resources, false, None)
    }

    /// An instance of the default build through FMI 3.0 with `earlyReturnAllowed` and an
    /// intermediateUpdate callback.
    pub fn new3_intermediate(
        name: &str,
        early_return_allowed: bool,
        intermediate_update: fmi3IntermediateUpdateCallback,
    ) -> Fmu {
        Self::with3_intermediate(
            name,
            &rotor_airloads::fmi3::model_description::instantiation_token(Config::built_in()),
            Some(&resource_path()),
            early_return_allowed,
            intermediate_update,
        )
        .expect("instantiate")
    }

    /// fmi3InstantiateCoSimulation with `earlyReturnAllowed` and an intermediateUpdate callback.
    pub fn with3_intermediate(
        name: &str,
        token: &str,
        resources: Option<&str>,
        early_return_allowed: bool,
        intermediate_update: fmi3IntermediateUpdateCallback,
    ) -> Result<Fmu, Log> {
        let log: Log = Arc::new(Mutex::new(Vec::new()));
        let env = Box::new(log.clone());
        let n = CString::new(name).unwrap();
        let t = CString::new(token).unwrap();
        let r = resources.map(|s| CString::new(s).unwrap());
        let c = e3::fmi3InstantiateCoSimulation(
            n.as_ptr(),
            t.as_ptr(),
            r.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
            false,
            false,
            false,
            early_return_allowed,
            std::ptr::null(),
            0,
            &*env as *const Log as *mut c_void,
            Some(collect3),
            intermediate_update,
        );
        if c.is_null() {
            return Err(log);
        }
        let functions = Box::new(fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        Ok(Fmu::made(c, Abi::Fmi3, log, env, functions))
    }

    /// The FMI 3.0 value reference of `name` and the number of values it has.
    fn vr3(&self, name: &str) -> (u32, usize) {
        let stem = name.split_once('[').map_or(name, |x| x.0);
        let v = self
            .table3
            .by_name(stem)
            .unwrap_or_else(|| panic!("{name}"));
        (v.vr, v.len())
    }

    /// Sets the Integer (FMI 3.0: Int32, or UInt64 for a structural parameter) `name`.
    pub fn set_int(&self, name: &str, v: i32) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2SetInteger(self.c, &self.vr(name), 1, &v),
            Abi::Fmi3 => {
                let (vr, _) = self.vr3(name);
                if self.table3.by_name(name).unwrap().ty == Type3::UInt64 {
                    e3::fmi3SetUInt64(self.c, &vr, 1, &(v as u64), 1)
                } else {
                    e3::fmi3SetInt32(self.c, &vr, 1, &v, 1)
                }
            }
        }
    }

    /// An Integer Set on the value reference of a Real variable (a type mismatch).
    pub fn set_int_on_real(&self, name: &str) -> u32 {
        let v = 1;
        match self.abi {
            Abi::Fmi2 => fmi2SetInteger(self.c, &self.vr(name), 1, &v),
            Abi::Fmi3 => e3::fmi3SetInt32(self.c, &self.vr3(name).0, 1, &v, 1),
        }
    }

    /// A Set of Reals with a NULL array and one element.
    pub fn set_null_array(&self) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2SetReal(self.c, std::ptr::null(), 1, std::ptr::null()),
            Abi::Fmi3 => e3::fmi3SetFloat64(self.c, std::ptr::null(), 1, std::ptr::null(), 1),
        }
    }

    pub fn directional_derivative(&self) -> u32 {
        use std::ptr::{null, null_mut};
        match self.abi {
            Abi::Fmi2 => {
                fmi2GetDirectionalDerivative(self.c, null(), 0, null(), 0, null(), null_mut())
            }
            Abi::Fmi3 => rotor_airloads::fmi3::unsupported::fmi3GetDirectionalDerivative(
                self.c,
                null(),
                0,
                null(),
                0,
                null(),
                0,
                null_mut(),
                0,
            ),
        }
    }

    pub fn reset(&self) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2Reset(self.c),
            Abi::Fmi3 => e3::fmi3Reset(self.c),
        }
    }

    pub fn terminate(&self) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2Terminate(self.c),
            Abi::Fmi3 => e3::fmi3Terminate(self.c),
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .by_name(name)
            .unwrap_or_else(|| panic!("{name}"))
            .vr
    }

    pub fn setup(&self, stop: Option<f64>) -> u32 {
        if self.abi == Abi::Fmi3 {
            self.stop.set(stop);
            return fmi2OK;
        }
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
        match self.abi {
            Abi::Fmi2 => fmi2EnterInitializationMode(self.c),
            Abi::Fmi3 => {
                let stop = self.stop.get();
                e3::fmi3EnterInitializationMode(
                    self.c,
                    false,
                    0.0,
                    0.0,
                    stop.is_some(),
                    stop.unwrap_or(0.0),
                )
            }
        }
    }

    pub fn exit(&self) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2ExitInitializationMode(self.c),
            Abi::Fmi3 => e3::fmi3ExitInitializationMode(self.c),
        }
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

    /// Sets the Real `name` (FMI 3.0: an element name such as `r[1]` sets every element of
    /// the array `r` to `v`).
    pub fn set(&self, name: &str, v: f64) -> u32 {
        match self.abi {
            Abi::Fmi2 => {
                let vr = self.vr(name);
                fmi2SetReal(self.c, &vr, 1, &v)
            }
            Abi::Fmi3 => {
                let (vr, n) = self.vr3(name);
                let vals = vec![v; n];
                e3::fmi3SetFloat64(self.c, &vr, 1, vals.as_ptr(), n)
            }
        }
    }

    /// Sets Reals by value reference (FMI 3.0: `vals.len()` values).
    pub fn set_reals(&self, vrs: &[u32], vals: &[f64]) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()),
            Abi::Fmi3 => {
                e3::fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len())
            }
        }
    }

    /// The Real `name` (FMI 3.0: the element of an array named `X[q,j]`, `X[j]`).
    pub fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        let st = match self.abi {
            Abi::Fmi2 => fmi2GetReal(self.c, &self.vr(name), 1, &mut v),
            Abi::Fmi3 => {
                let (vr, n) = self.vr3(name);
                let mut all = vec![0.0; n];
                let st = e3::fmi3GetFloat64(self.c, &vr, 1, all.as_mut_ptr(), n);
                // The element's place is its core reference's offset from the array's first.
                v = all[(self.vr(name) - vr) as usize];
                st
            }
        };
        assert_eq!(st, fmi2OK, "{name}: {:?}", self.messages());
        v
    }

    /// The FMU time (fmi2LastSuccessfulTime; the model has no `time` variable).
    pub fn time(&self) -> f64 {
        let mut v = f64::NAN;
        if self.abi == Abi::Fmi3 {
            let vr = self.table3.time_vr;
            assert_eq!(e3::fmi3GetFloat64(self.c, &vr, 1, &mut v, 1), fmi2OK);
            return v;
        }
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

    /// Every Real variable, in VR order (FMI 3.0: every Float64 but `time`, flattened in VR
    /// order, which is the same sequence of scalars).
    pub fn all_reals(&self) -> Vec<f64> {
        let vrs = self.real_vrs();
        let mut out = vec![0.0; vrs.len()];
        let st = match self.abi {
            Abi::Fmi2 => fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            Abi::Fmi3 => {
                let vrs3: Vec<u32> = self
                    .table3
                    .vars
                    .iter()
                    .filter(|v| v.ty == Type3::Float64 && v.name != "time")
                    .map(|v| v.vr)
                    .collect();
                e3::fmi3GetFloat64(
                    self.c,
                    vrs3.as_ptr(),
                    vrs3.len(),
                    out.as_mut_ptr(),
                    out.len(),
                )
            }
        };
        assert_eq!(st, fmi2OK, "{:?}", self.messages());
        out
    }

    pub fn step(&self, t: f64, h: f64) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2DoStep(self.c, t, h, fmi2True),
            Abi::Fmi3 => {
                let (mut a, mut b, mut e, mut last) = (true, true, true, f64::NAN);
                let st = e3::fmi3DoStep(self.c, t, h, true, &mut a, &mut b, &mut e, &mut last);
                // The flags are defined on success: no event, termination or early return.
                assert!(
                    st > fmi2Warning || !(a || b || e),
                    "event, termination or early return"
                );
                assert!(
                    st > fmi2Warning || last == self.time(),
                    "lastSuccessfulTime"
                );
                st
            }
        }
    }

    /// fmi3DoStep with its out-arguments: (status, earlyReturn, lastSuccessfulTime).
    pub fn step3(&self, t: f64, h: f64) -> (u32, bool, f64) {
        assert_eq!(self.abi, Abi::Fmi3);
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let st = e3::fmi3DoStep(
            self.c,
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        );
        assert!(!(event || terminate), "event or termination");
        (st, early, last)
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = match self.abi {
            Abi::Fmi2 => fmi2GetFMUstate(self.c, &mut s),
            Abi::Fmi3 => e3::fmi3GetFMUState(self.c, &mut s),
        };
        assert_eq!(st, fmi2OK);
        s
    }

    pub fn set_state(&self, s: fmi2FMUstate) -> u32 {
        match self.abi {
            Abi::Fmi2 => fmi2SetFMUstate(self.c, s),
            Abi::Fmi3 => e3::fmi3SetFMUState(self.c, s),
        }
    }

    pub fn free_state(&self, mut s: fmi2FMUstate) {
        let st = match self.abi {
            Abi::Fmi2 => fmi2FreeFMUstate(self.c, &mut s),
            Abi::Fmi3 => e3::fmi3FreeFMUState(self.c, &mut s),
        };
        assert_eq!(st, fmi2OK);
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        let mut b;
        match self.abi {
            Abi::Fmi2 => {
                assert_eq!(fmi2SerializedFMUstateSize(self.c, s, &mut n), fmi2OK);
                b = vec![0u8; n];
                assert_eq!(
                    fmi2SerializeFMUstate(self.c, s, b.as_mut_ptr() as *mut c_char, n),
                    fmi2OK
                );
            }
            Abi::Fmi3 => {
                assert_eq!(e3::fmi3SerializedFMUStateSize(self.c, s, &mut n), fmi2OK);
                b = vec![0u8; n];
                assert_eq!(
                    e3::fmi3SerializeFMUState(self.c, s, b.as_mut_ptr(), n),
                    fmi2OK
                );
            }
        }
        b
    }

    pub fn deserialize(&self, b: &[u8]) -> Result<fmi2FMUstate, u32> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = match self.abi {
            Abi::Fmi2 => {
                fmi2DeSerializeFMUstate(self.c, b.as_ptr() as *const c_char, b.len(), &mut s)
            }
            Abi::Fmi3 => e3::fmi3DeserializeFMUState(self.c, b.as_ptr(), b.len(), &mut s),
        };
        match st {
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
        match self.abi {
            Abi::Fmi2 => fmi2FreeInstance(self.c),
            Abi::Fmi3 => e3::fmi3FreeInstance(self.c),
        }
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
