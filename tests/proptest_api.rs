//! Property tests: random call sequences against the C API, random airfoil-table files and
//! random serialised-state bytes. No panic (a caught panic would show up as an "internal error"
//! log line), no crash, no NaN output after a successful step, every error reported.

mod common;

use common::capi::{Fmu, FORWARD_FLIGHT};
use proptest::prelude::*;
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;

#[derive(Debug, Clone)]
enum Op {
    SetReal(u32, f64),
    GetReal(u32),
    SetInteger(u32, i32),
    Step(f64, f64),
    StepNow(f64),
    Setup(f64, Option<f64>),
    Enter,
    Exit,
    Terminate,
    Reset,
    SaveState,
    RestoreState,
    SerializeRoundTrip,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1.0f64..1.0,
        0.0f64..300.0,
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(-f64::INFINITY),
        Just(1e300),
        Just(-0.0),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        4 => (0u32..450, value()).prop_map(|(v, x)| Op::SetReal(v, x)),
        2 => (0u32..450).prop_map(Op::GetReal),
        1 => (0u32..6, -5i32..20).prop_map(|(v, x)| Op::SetInteger(v, x)),
        1 => (value(), value()).prop_map(|(t, h)| Op::Step(t, h)),
        5 => prop_oneof![1e-5f64..5e-3, Just(0.0), Just(-1e-3)].prop_map(Op::StepNow),
        1 => (value(), proptest::option::of(value())).prop_map(|(a, b)| Op::Setup(a, b)),
        2 => Just(Op::Enter),
        2 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        1 => Just(Op::SaveState),
        1 => Just(Op::RestoreState),
        1 => Just(Op::SerializeRoundTrip),
    ]
}

fn no_panic_logged(f: &Fmu) -> Result<(), TestCaseError> {
    for (_, m) in f.messages() {
        prop_assert!(!m.contains("panic"), "panic caught: {m}");
    }
    Ok(())
}

proptest! {
    // 96 cases each in CI; PROPTEST_CASES=N runs a longer campaign.
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(96),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_call_sequences(ops in proptest::collection::vec(op(), 1..40), init_first in any::<bool>()) {
        let f = Fmu::new("prop");
        // Half the sequences start from a properly initialised forward-flight instance, so that
        // stepping, tunable sets and state round trips are exercised, not just refusals.
        if init_first {
            f.init(FORWARD_FLIGHT);
        }
        let mut saved: Option<fmi2FMUstate> = None;
        for o in &ops {
            f.clear_log();
            let st = match *o {
                Op::SetReal(vr, x) => fmi2SetReal(f.c, &vr, 1, &x),
                Op::GetReal(vr) => {
                    let mut x = 0.0;
                    fmi2GetReal(f.c, &vr, 1, &mut x)
                }
                Op::SetInteger(vr, x) => fmi2SetInteger(f.c, &vr, 1, &x),
                Op::Step(t, h) => f.step(t, h),
                Op::StepNow(h) => {
                    let mut t = 0.0;
                    let vr = 0u32; // time
                    fmi2GetReal(f.c, &vr, 1, &mut t);
                    f.step(t, h)
                }
                Op::Setup(a, b) => fmi2SetupExperiment(f.c, 0, 0.0, a, b.is_some() as i32, b.unwrap_or(0.0)),
                Op::Enter => f.enter(),
                Op::Exit => f.exit(),
                Op::Terminate => fmi2Terminate(f.c),
                Op::Reset => fmi2Reset(f.c),
                Op::SaveState => {
                    let mut s = saved.unwrap_or(std::ptr::null_mut());
                    let r = fmi2GetFMUstate(f.c, &mut s);
                    saved = Some(s);
                    r
                }
                Op::RestoreState => match saved {
                    Some(s) => f.set_state(s),
                    None => fmi2OK,
                },
                Op::SerializeRoundTrip => match saved {
                    Some(s) => {
                        let b = f.serialize(s);
                        match f.deserialize(&b) {
                            Ok(s2) => { f.free_state(s2); fmi2OK }
                            Err(e) => e,
                        }
                    }
                    None => fmi2OK,
                },
            };
            prop_assert!(st <= fmi2Error, "status {st} for {o:?}");
            if st == fmi2Error {
                let errs = f.messages().iter().filter(|m| m.0 >= fmi2Error).count();
                prop_assert!(errs >= 1, "error without a log line for {o:?}");
            }
            no_panic_logged(&f)?;
            if st <= fmi2Warning && matches!(o, Op::Step(..) | Op::StepNow(_)) {
                for x in f.all_reals() {
                    prop_assert!(x.is_finite(), "non-finite output after {o:?}");
                }
            }
        }
        if let Some(s) = saved { f.free_state(s); }
    }

    #[test]
    fn random_airfoil_tables_never_panic(
        rows in proptest::collection::vec(
            prop_oneof![
                (-200.0f64..200.0, -3.0f64..3.0, 0.0f64..2.0, -1.0f64..1.0)
                    .prop_map(|(a, l, d, m)| format!("{a},{l},{d},{m}")),
                (-200.0f64..200.0).prop_map(|a| format!("{a},,0.01,")),
                Just("180,0,0.02,0".to_string()),
                Just("-180,0,0.02,0".to_string()),
                Just("x,y".to_string()),
                Just("# comment".to_string()),
                Just("".to_string()),
                Just("nan,1,1,1".to_string()),
                "[ -~]{0,20}",
            ],
            0..30),
        header in prop_oneof![Just("alpha_deg,CL,CD,CM"), Just("alpha_deg,mach,CL,CD,CM"), Just("CL,CD"), Just("")],
    ) {
        let text = format!("{header}\n{}\n", rows.join("\n"));
        let n_lines = text.lines().count();
        match AirfoilTable::from_str("p.csv", &text) {
            Ok(t) => {
                for k in 0..50 {
                    let c = t.coeffs(-4.0 + 0.16 * k as f64, 0.3);
                    prop_assert!(c.cl.is_finite() && c.cd.is_finite() && c.cm.is_finite());
                }
            }
            Err(e) => {
                prop_assert!(e.line <= n_lines, "{e}");
                prop_assert_eq!(e.file.as_str(), "p.csv");
                prop_assert!(!e.message.is_empty());
            }
        }
    }

    #[test]
    fn random_state_bytes_are_refused_or_valid(
        flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..6),
        cut in any::<usize>(),
        random in proptest::collection::vec(any::<u8>(), 0..300),
        use_random in any::<bool>(),
    ) {
        let a = Fmu::new("bytes");
        a.init(FORWARD_FLIGHT);
        let s = a.get_state();
        let mut b = a.serialize(s);
        a.free_state(s);
        if use_random {
            b = random;
        } else {
            for (i, x) in flips { let n = b.len(); b[i % n] ^= x; }
            if cut % 3 == 0 { let n = b.len(); b.truncate(cut % (n + 1)); }
        }
        let f = Fmu::new("target");
        f.init(FORWARD_FLIGHT);
        match f.deserialize(&b) {
            Ok(st) => {
                let r = f.set_state(st);
                prop_assert!(r == fmi2OK || r == fmi2Error);
                if r == fmi2OK && f.step(f.time(), 1e-3) == fmi2OK {
                    for x in f.all_reals() { prop_assert!(x.is_finite()); }
                }
                f.free_state(st);
            }
            Err(e) => {
                prop_assert_eq!(e, fmi2Error);
                prop_assert!(f.last_error().contains("fmi2DeSerializeFMUstate"));
            }
        }
        no_panic_logged(&f)?;
    }
}
