//! Property tests: random call sequences against the C API, random airfoil-table files and
//! random serialised-state bytes. No panic (a caught panic would show up as an "internal error"
//! log line), no crash, no NaN output after a successful step, every error reported. The call
//! sequences and the state bytes count what they reached (successful steps, state round trips,
//! recoveries from errors; states decoded, restored, stepped) and assert a floor per case, so a
//! change that stops them stepping or restoring fails them.

mod common;

#[allow(dead_code)]
#[path = "../fuzz/src/harness.rs"]
mod harness;

use common::capi::{Fmu, FORWARD_FLIGHT};
use proptest::prelude::*;
use proptest::test_runner::{Config as RunnerConfig, TestRunner};
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use std::cell::Cell;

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
    /// fmi2Reset and a new initialisation in forward flight: how a master starts over.
    Recover,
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
        // Mostly the six inputs (value references 0-5, settable while stepping), also any
        // variable of the first 450 (parameters, outputs: mostly refused after initialisation).
        4 => (prop_oneof![3 => 0u32..6, 1 => 0u32..450], value()).prop_map(|(v, x)| Op::SetReal(v, x)),
        2 => (0u32..450).prop_map(Op::GetReal),
        1 => (0u32..6, -5i32..20).prop_map(|(v, x)| Op::SetInteger(v, x)),
        1 => (value(), value()).prop_map(|(t, h)| Op::Step(t, h)),
        8 => prop_oneof![4 => 1e-5f64..5e-3, 1 => Just(0.0), 1 => Just(-1e-3)].prop_map(Op::StepNow),
        1 => (value(), proptest::option::of(value())).prop_map(|(a, b)| Op::Setup(a, b)),
        1 => Just(Op::Enter),
        1 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        5 => Just(Op::Recover),
        1 => Just(Op::SaveState),
        2 => Just(Op::RestoreState),
        1 => Just(Op::SerializeRoundTrip),
    ]
}

// Floors of the call sequences, per case (see random_call_sequences): measured over 96 cases
// 1.06 successful steps, 0.82 state round trips and 0.65 recoveries per case; the floors are
// about half, over three standard deviations of a 96-case mean below it (the seed is random).
// Before the time came from the instance: 0 successful steps in 2 153 attempts over 500 cases.
const STEP_FLOOR: f64 = 0.5;
const ROUND_TRIP_FLOOR: f64 = 0.4;
const RECOVERY_FLOOR: f64 = 0.3;
// Floors of the structure-aware states (see random_state_bytes_are_refused_or_valid): measured
// 0.45 restored and 0.43 stepped of some 48 cases; floors over three standard deviations below.
// Before (bit flips of a checksummed state): none got past the checksum.
const RESTORED_FLOOR: f64 = 0.25;
const STEPPED_FLOOR: f64 = 0.2;

fn no_panic_logged(f: &Fmu) -> Result<(), TestCaseError> {
    for (_, m) in f.messages() {
        prop_assert!(!m.contains("panic"), "panic caught: {m}");
    }
    Ok(())
}

/// Cases of each property test: 96 in CI; PROPTEST_CASES=N runs a longer campaign.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(96)
}

/// What the call sequences did, over all cases.
#[derive(Default)]
struct CallCounts {
    cases: Cell<usize>,
    steps_ok: Cell<usize>,
    round_trips: Cell<usize>,
    recoveries: Cell<usize>,
}

fn bump(c: &Cell<usize>) {
    c.set(c.get() + 1);
}

/// Runs one call sequence on a new instance.
fn call_sequence(ops: &[Op], init_first: bool, n: &CallCounts) -> Result<(), TestCaseError> {
    let f = Fmu::new("prop");
    // Half the sequences start from a properly initialised forward-flight instance, so that
    // stepping, tunable sets and state round trips are exercised, not just refusals.
    if init_first {
        f.init(FORWARD_FLIGHT);
    }
    bump(&n.cases);
    let mut saved: Option<fmi2FMUstate> = None;
    let mut after_error = false;
    for o in ops {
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
                // The time from the instance (there is no time variable: value reference 0
                // is the collective).
                let t = harness::time_of(f.c);
                f.step(if t.is_nan() { 0.0 } else { t }, h)
            }
            Op::Setup(a, b) => {
                fmi2SetupExperiment(f.c, 0, 0.0, a, b.is_some() as i32, b.unwrap_or(0.0))
            }
            Op::Enter => f.enter(),
            Op::Exit => f.exit(),
            Op::Terminate => fmi2Terminate(f.c),
            Op::Reset => fmi2Reset(f.c),
            Op::Recover => {
                prop_assert_eq!(fmi2Reset(f.c), fmi2OK);
                f.init(FORWARD_FLIGHT);
                fmi2OK
            }
            Op::SaveState => {
                let mut s = saved.unwrap_or(std::ptr::null_mut());
                let r = fmi2GetFMUstate(f.c, &mut s);
                saved = Some(s);
                r
            }
            Op::RestoreState => match saved {
                Some(s) => {
                    let r = f.set_state(s);
                    if r == fmi2OK {
                        bump(&n.round_trips);
                    }
                    r
                }
                None => fmi2OK,
            },
            Op::SerializeRoundTrip => match saved {
                Some(s) => {
                    let b = f.serialize(s);
                    match f.deserialize(&b) {
                        Ok(s2) => {
                            let r = f.set_state(s2);
                            if r == fmi2OK {
                                bump(&n.round_trips);
                            }
                            f.free_state(s2);
                            r
                        }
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
            after_error = true;
        }
        no_panic_logged(&f)?;
        if st <= fmi2Warning && matches!(o, Op::Step(..) | Op::StepNow(_)) {
            bump(&n.steps_ok);
            if after_error {
                bump(&n.recoveries);
                after_error = false;
            }
            for x in f.all_reals() {
                prop_assert!(x.is_finite(), "non-finite output after {o:?}");
            }
        }
    }
    if let Some(s) = saved {
        f.free_state(s);
    }
    Ok(())
}

/// Random call sequences (1 to 39 calls, half from an initialised instance). Floors per case,
/// about half of what the generator gives (measured over 96 cases: see the README's
/// Reliability section), so that sampling noise does not trip them but a change that stops the
/// test stepping does: successful steps, state round trips (fmi2SetFMUstate from a handle or
/// from bytes), and recoveries (a successful step after an fmi2Error in the same sequence).
#[test]
fn random_call_sequences() {
    let counts = CallCounts::default();
    let mut runner = TestRunner::new(RunnerConfig {
        cases: cases(),
        ..RunnerConfig::default()
    });
    let strategy = (proptest::collection::vec(op(), 1..40), any::<bool>());
    runner
        .run(&strategy, |(ops, init_first)| {
            call_sequence(&ops, init_first, &counts)
        })
        .unwrap();
    let per_case = |c: &Cell<usize>| c.get() as f64 / counts.cases.get() as f64;
    let (steps, trips, rec) = (
        per_case(&counts.steps_ok),
        per_case(&counts.round_trips),
        per_case(&counts.recoveries),
    );
    eprintln!(
        "per case: {steps:.2} successful steps, {trips:.2} state round trips, {rec:.2} recoveries"
    );
    assert!(steps >= STEP_FLOOR, "{steps:.2} successful steps per case");
    assert!(
        trips >= ROUND_TRIP_FLOOR,
        "{trips:.2} state round trips per case"
    );
    assert!(rec >= RECOVERY_FLOOR, "{rec:.2} recoveries per case");
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        ..ProptestConfig::default()
    })]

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
}

/// Random serialised states: half structure-aware mutation programs on the current-version base
/// states (harness::mutate, re-encoded with a valid length and CRC), half raw bytes (flipped
/// bytes of a valid state, truncations, random bytes). Refused with fmi2Error and a message,
/// or restored and stepped with every output finite; the share of structure-aware cases that
/// reach validation, restore and a step is asserted (floors about half the measured shares).
#[test]
fn random_state_bytes_are_refused_or_valid() {
    let reach = [Cell::new(0usize), Cell::new(0), Cell::new(0), Cell::new(0)];
    let structured = Cell::new(0usize);
    let mut runner = TestRunner::new(RunnerConfig {
        cases: cases(),
        ..RunnerConfig::default()
    });
    let strategy = (
        0u8..harness::N_BASE as u8,
        prop_oneof![
            // One value op that keeps the state plausible (subnormal, sign flip, 10⁻¹⁰ scaling,
            // zero): what restore and step see.
            (
                0u8..5,
                any::<u16>(),
                prop_oneof![Just(5u8), Just(6), Just(7), Just(9), Just(10)]
            )
                .prop_map(|(op, i, k)| vec![op, i as u8, (i >> 8) as u8, k]),
            // Any one to four ops.
            proptest::collection::vec(any::<u8>(), 4..17),
        ],
        any::<bool>(),
        proptest::collection::vec((any::<usize>(), any::<u8>()), 0..6),
        any::<usize>(),
        proptest::collection::vec(any::<u8>(), 0..300),
        any::<bool>(),
    );
    runner
        .run(
            &strategy,
            |(base, prog, structure, flips, cut, random, use_random)| {
                let bytes = if structure {
                    let mut input = vec![base];
                    input.extend(&prog);
                    harness::state_bytes(&input)
                } else if use_random {
                    random
                } else {
                    let mut b = harness::base_states()[base as usize].clone();
                    for (i, x) in flips {
                        let n = b.len();
                        b[i % n] ^= x;
                    }
                    if cut % 3 == 0 {
                        let n = b.len();
                        b.truncate(cut % (n + 1));
                    }
                    b
                };
                let f = Fmu::new("target");
                f.init(FORWARD_FLIGHT);
                let mut level = 0;
                match f.deserialize(&bytes) {
                    Ok(st) => {
                        level = 1;
                        let r = f.set_state(st);
                        prop_assert!(r == fmi2OK || r == fmi2Error);
                        if r == fmi2Error {
                            prop_assert!(f.last_error().contains("fmi2SetFMUstate"));
                        } else {
                            level = 2;
                            // A restored state may be of any FMI state (Instantiated: no time yet).
                            let t = harness::time_of(f.c);
                            if t.is_finite() && f.step(t, 1e-3) == fmi2OK {
                                level = 3;
                                for x in f.all_reals() {
                                    prop_assert!(x.is_finite());
                                }
                            }
                        }
                        f.free_state(st);
                    }
                    Err(e) => {
                        prop_assert_eq!(e, fmi2Error);
                        prop_assert!(f.last_error().contains("fmi2DeSerializeFMUstate"));
                    }
                }
                no_panic_logged(&f)?;
                if structure {
                    structured.set(structured.get() + 1);
                    reach[level].set(reach[level].get() + 1);
                }
                Ok(())
            },
        )
        .unwrap();
    let n = structured.get().max(1) as f64;
    let share = |k: usize| reach[k..].iter().map(Cell::get).sum::<usize>() as f64 / n;
    eprintln!(
        "{} structure-aware states: decoded {:.2}, restored {:.2}, stepped {:.2}",
        structured.get(),
        share(1),
        share(2),
        share(3)
    );
    assert_eq!(
        share(1),
        1.0,
        "a re-encoded state stopped at the header or checksum"
    );
    assert!(share(2) >= RESTORED_FLOOR, "restored share {:.2}", share(2));
    assert!(share(3) >= STEPPED_FLOOR, "stepped share {:.2}", share(3));
}
