//! The fuzz targets reach what they are meant to test, checked without the fuzzer: the bodies
//! of the AFL++ targets (fuzz/src/harness.rs, included here) run on their seeds and on
//! deterministic pseudo-random inputs, and each test asserts how far the inputs got — so a
//! change that makes the state fuzzing stop at the checksum again, or the call sequences stop
//! stepping, fails here. Also the oracle of the state validation: no value that is absurd for
//! the model (NaN, ±inf, ±1e308) in any field of a saved state is ever restored.

#[allow(dead_code)]
#[path = "../fuzz/src/harness.rs"]
mod harness;

use harness::*;
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::state_format;
use rotor_airloads::fmi2::variables::Config;

/// splitmix64: deterministic inputs without a dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next() as u8).collect()
    }
}

/// The current-version base states, unchanged and as raw bytes, restore and step: the seeds
/// start the fuzzer beyond the checksum (the earlier seed was a version-1 state the FMU refused).
#[test]
fn seeds_restore_and_step() {
    let dir = std::env::temp_dir().join(format!("rotor-fuzz-seeds-{}", std::process::id()));
    let n = write_seeds(&dir).unwrap();
    assert!(n > 3 * 16, "{n} seeds");
    for k in 0..N_BASE as u8 {
        assert_eq!(state_case(&[k]), StateReach::Stepped, "base {k}");
        let raw = std::fs::read(dir.join(format!("state/raw{k}.bin"))).unwrap();
        assert_eq!(state_case(&raw), StateReach::Stepped, "raw base {k}");
    }
    let calls = std::fs::read(dir.join("calls/init_step_restore.bin")).unwrap();
    let r = calls_case(&calls);
    // The seed: 10 + 3 steps, a restore from a handle and one from bytes.
    assert_eq!((r.steps_ok, r.restores_ok, r.errors), (13, 2, 0), "{r:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every f64 of every base state, set in turn to NaN, ±inf and ±1e308, re-encoded with a
/// valid length and CRC: deserialisation accepts the bytes, fmi2SetFMUstate refuses them with
/// fmi2Error. (Before the validation by physical bounds a 1e308 in a zero-valued state was
/// restored, and the step after it returned m_pitch = ±inf with fmi2OK.)
#[test]
fn absurd_values_in_any_field_are_refused_at_restore() {
    let cfg = Config::built_in();
    let c = initialised(0, 0);
    let mut fields = 0;
    for (k, base) in base_states().iter().enumerate() {
        let s0 = state_format::decode(cfg, base).unwrap();
        let n = reals(&mut s0.clone()).len();
        for i in 0..n {
            for kind in [0u8, 1, 2, 3, 4] {
                let mut s = s0.clone();
                let old = *reals(&mut s)[i];
                *reals(&mut s)[i] = special(kind, old);
                let b = state_format::encode(cfg, &s);
                let mut h: fmi2FMUstate = std::ptr::null_mut();
                assert_eq!(
                    fmi2DeSerializeFMUstate(c, b.as_ptr() as *const fmi2Byte, b.len(), &mut h),
                    fmi2OK
                );
                let st = fmi2SetFMUstate(c, h);
                assert_eq!(
                    st,
                    fmi2Error,
                    "base {k}, field {i} of {n}: {} (was {old}) restored",
                    special(kind, old)
                );
                assert_eq!(fmi2FreeFMUstate(c, &mut h), fmi2OK);
            }
            fields += 1;
        }
    }
    // Three bases of the 4 x 20 rotor: the stall filters, events, integrator history.
    assert!(fields > 2000, "{fields} fields");
    fmi2FreeInstance(c);
}

/// Random structure-aware mutation programs (one to four operations: values, lengths, flags,
/// integers) on the base states: every one decodes (the re-encoding is valid), and the share
/// that is restored and that steps stays above a floor — about half of the single operations
/// replace a value by something harmless (a sign flip of a zero, a subnormal, a doubling of a
/// small state) or flip a flag the model accepts, so that is what restore and step see.
#[test]
fn structure_aware_mutations_reach_restore_and_step() {
    let mut rng = Rng(0x5EED_0001);
    let n = 240;
    let mut reach = [0usize; 4];
    for _ in 0..n {
        let ops = 1 + rng.next() as usize % 4;
        let mut input = vec![(rng.next() % N_BASE as u64) as u8];
        input.extend(rng.bytes(4 * ops));
        reach[state_case(&input) as usize] += 1;
    }
    let [refused, decoded, restored, stepped] = reach;
    eprintln!("{n} mutated states: refused {refused}, decoded {decoded}, restored {restored}, stepped {stepped}");
    assert_eq!(
        refused, 0,
        "a re-encoded state was refused by its header or checksum"
    );
    assert!(decoded >= n / 4, "validation reached {decoded} times");
    assert!(
        restored + stepped >= n / 5,
        "restore reached {} times",
        restored + stepped
    );
    assert!(
        stepped >= n / 8,
        "a step from a mutated state {stepped} times"
    );
}

/// Raw random bytes stop at the header (what the structure-aware mode is for).
#[test]
fn raw_random_bytes_are_refused_by_the_header() {
    let mut rng = Rng(0x5EED_0002);
    for _ in 0..50 {
        let len = rng.next() as usize % 400;
        let mut input = vec![RAW];
        input.extend(rng.bytes(len));
        assert_eq!(state_case(&input), StateReach::Refused);
    }
}

/// Random call sequences after an initialisation and a saved state: they step, restore and
/// recover from errors at a floor per sequence. Half the calls are any of the 16 operation kinds
/// with any value reference and value (about two in three of those are refused: a Set of a
/// value outside its range, of a variable not settable then, a step from a wrong time), the
/// other half steps from the instance's time and restores of the saved state (from the handle
/// and from bytes), the calls by which a master continues after an error.
#[test]
fn random_call_sequences_step_restore_and_recover() {
    let mut rng = Rng(0x5EED_0003);
    let init: Vec<u8> = [9u8, 10, 11, 13]
        .iter()
        .flat_map(|&op| [op, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0])
        .collect();
    let n = 120;
    let mut total = CallsReach::default();
    for _ in 0..n {
        let mut input = init.clone();
        for _ in 0..40 {
            let mut rec = rng.bytes(11);
            if rng.next() % 2 == 0 {
                rec[0] = [6u8, 7, 6, 7, 14, 15][rng.next() as usize % 6];
            } else if rec[0] % 16 == 13 {
                // Keep the saved state a good one: no second fmi2GetFMUstate.
                rec[0] = 14;
            }
            input.extend(rec);
        }
        let r = calls_case(&input);
        total.calls += r.calls;
        total.steps_ok += r.steps_ok;
        total.restores_ok += r.restores_ok;
        total.recoveries += r.recoveries;
        total.errors += r.errors;
    }
    eprintln!("{n} sequences: {total:?}");
    assert!(total.steps_ok >= 4 * n, "{total:?}");
    assert!(total.restores_ok >= 4 * n, "{total:?}");
    assert!(total.recoveries >= 2 * n, "{total:?}");
    assert!(total.errors >= 4 * n, "{total:?}");
}

/// How far a fuzzing corpus got: `FUZZ_CORPUS=fuzz/out/state/default/queue cargo test --release
/// --test fuzz_reach -- --ignored corpus_reach --nocapture` (or a calls queue with
/// FUZZ_TARGET=calls). Not a check: a report of a campaign, so ignored by default.
#[test]
#[ignore]
fn corpus_reach() {
    let dir = std::env::var("FUZZ_CORPUS").expect("FUZZ_CORPUS");
    let calls = std::env::var("FUZZ_TARGET").is_ok_and(|t| t == "calls");
    let mut reach = [0usize; 4];
    let mut total = CallsReach::default();
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if !p.is_file() {
            continue;
        }
        let data = std::fs::read(&p).unwrap();
        n += 1;
        if calls {
            let r = calls_case(&data);
            total.calls += r.calls;
            total.steps_ok += r.steps_ok;
            total.restores_ok += r.restores_ok;
            total.recoveries += r.recoveries;
            total.errors += r.errors;
        } else {
            reach[state_case(&data) as usize] += 1;
        }
    }
    if calls {
        eprintln!("{n} call sequences: {total:?}");
    } else {
        let [refused, decoded, restored, stepped] = reach;
        eprintln!("{n} states: refused {refused}, decoded {decoded}, restored {restored}, stepped {stepped}");
    }
}
