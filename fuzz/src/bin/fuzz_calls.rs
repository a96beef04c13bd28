//! Random C-API call sequences decoded from bytes: statuses stay within OK..Error and every
//! successful step gives finite outputs.
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads_fuzz::{check, instantiate};

fn f64_at(d: &[u8], i: usize) -> f64 {
    let mut b = [0u8; 8];
    for (k, x) in b.iter_mut().enumerate() {
        *x = *d.get(i + k).unwrap_or(&0);
    }
    f64::from_le_bytes(b)
}

fn main() {
    afl::fuzz!(|data: &[u8]| {
        let c = instantiate();
        let mut saved: fmi2FMUstate = std::ptr::null_mut();
        let mut i = 0;
        while i < data.len() {
            let op = data[i] % 12;
            let vr = *data.get(i + 1).unwrap_or(&0) as u32 * 2;
            let x = f64_at(data, i + 2);
            i += 10;
            let st = match op {
                0 => fmi2SetReal(c, &vr, 1, &x),
                1 => { let mut y = 0.0; fmi2GetReal(c, &vr, 1, &mut y) }
                2 => { let n = (x as i32) % 20; fmi2SetInteger(c, &(vr % 4), 1, &n) }
                3 => {
                    let mut t = 0.0;
                    fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
                    let h = (x.abs() % 0.01).max(0.0);
                    let s = fmi2DoStep(c, t, h, 1);
                    if s == fmi2OK {
                        let vrs: Vec<u32> = (0..60).collect();
                        let mut out = vec![0.0; 60];
                        fmi2GetReal(c, vrs.as_ptr(), 60, out.as_mut_ptr());
                        assert!(out.iter().all(|v| v.is_finite()));
                    }
                    s
                }
                4 => fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, x),
                5 => fmi2EnterInitializationMode(c),
                6 => fmi2ExitInitializationMode(c),
                7 => fmi2Terminate(c),
                8 => fmi2Reset(c),
                9 => fmi2GetFMUstate(c, &mut saved),
                10 => if saved.is_null() { fmi2OK } else { fmi2SetFMUstate(c, saved) },
                _ => fmi2DoStep(c, x, x, 1),
            };
            check(st);
        }
        if !saved.is_null() {
            fmi2FreeFMUstate(c, &mut saved);
        }
        fmi2FreeInstance(c);
    });
}
