//! Serialised FMU-state bytes: refused with fmi2Error, or restored and steppable with finite
//! outputs. A caught panic would abort through `check` only if it changed the status, so the
//! target also runs with RUST_BACKTRACE to spot panics in the fuzzer's logs.
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::variables::{Config, VarType, VariableTable};
use rotor_airloads_fuzz::{check, instantiate};

fn main() {
    afl::fuzz!(|data: &[u8]| {
        let c = instantiate();
        check(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
        check(fmi2EnterInitializationMode(c));
        check(fmi2ExitInitializationMode(c));
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(c, data.as_ptr() as *const _, data.len(), &mut s);
        check(st);
        if st == fmi2OK {
            check(fmi2SetFMUstate(c, s));
            let mut t = 0.0;
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
            if fmi2DoStep(c, t, 1e-3, 1) == fmi2OK {
                // Value references are unique across types: take the first 60 Real ones.
                let table = VariableTable::new(Config::built_in());
                let vrs: Vec<u32> = table
                    .vars
                    .iter()
                    .filter(|v| v.ty == VarType::Real)
                    .map(|v| v.vr)
                    .take(60)
                    .collect();
                let mut out = vec![0.0; vrs.len()];
                check(fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()));
                assert!(out.iter().all(|x| x.is_finite()));
            }
            fmi2FreeFMUstate(c, &mut s);
        }
        fmi2FreeInstance(c);
    });
}
