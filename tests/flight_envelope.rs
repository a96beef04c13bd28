//! The flight envelope as a property (through the C API, the built-in 4 × 10 FMU): random flight
//! conditions inside the declared ranges — μ 0 to 0.5, θ_0.75 0 to 20°, cyclics ±12°, shaft
//! angle ±15°, rotor speed 60–120 % of nominal, rigid and hinged blades — with the inputs stepped
//! (zero-order hold, as a master gives them) at random communication points, each flown for 3
//! revolutions at 72 communication points a revolution.
//!
//! The CI property (64 cases from the seed [`SEED`]; `ENVELOPE_CASES`, `ENVELOPE_SEED` change
//! them): at the default 4° azimuth step every `fmi2DoStep` returns `fmi2OK` and every Real output
//! is finite, and the last revolution's mean C_T agrees with the same flight at a 1° step to
//! 10 % (of the larger of |C_T| and 0.005; [`STEP_TOLERANCE`]): the time integration's share,
//! which in deep stall at the default step used to be a factor of 4
//! (tools/rotor_sweep/diagnostics/README.md §2).
//!
//! The section loads are held to physical bounds too: |C_L| ≤ 3.5 and |C_M| ≤ 1.0 on every
//! section whose speed is at least 0.3 of the fastest section's (measured dynamic-stall extremes
//! are about 2.5 and −0.6: McAlister, Carr and McCroskey, NASA TM 84245); slower sections (near
//! the reverse-flow boundary, where U → 0 and the coefficients of a finite force are unbounded)
//! by their force per length against the same coefficients at 0.3 of the fastest speed. The CI
//! property asserts them (the default stall set's ranges keep the stall layer's loads bounded:
//! docs/model.md §3 "Deficiency range"; without them 17 of these 64 cases went past, up to 4.6
//! times the bound). An `fmi2Warning` (the FMU's one line for a condition without a physical
//! solution of the momentum closure, naming the inputs) is recorded, not a failure.
//! `cargo test --release --test flight_envelope -- --ignored --nocapture` flies `ENVELOPE_CASES`
//! (default 3 000) cases and prints every failure, the cases outside the bounds, those whose C_T
//! is more than 5 % off the 1° step's, the warned ones and the worst load against its bound
//! (`ENVELOPE_STEP_DEG` flies them at another step only, `ENVELOPE_ONLY` = case numbers flies
//! only those); tools/rotor_sweep/diagnostics/README.md §4 records a campaign.

mod common;

use common::capi::Fmu;
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;

/// The seed of the CI cases (any 32 bytes; fixed so that CI flies the same 64 conditions).
const SEED: [u8; 32] = *b"rotor-airloads flight envelope 1";
const SAMPLES_PER_REV: usize = 72;
const REVS: usize = 3;
/// Bounds on the coefficients (module documentation).
const CL_MAX: f64 = 3.5;
const CM_MAX: f64 = 1.0;
/// Sections slower than this share of the fastest are judged by their force per length.
const SLOW: f64 = 0.3;
/// The last revolution's C_T at the default step against the 1° step's, relative. The default
/// step's own error on an input step's transient is 0.55 % for a 2° collective step at μ 0.23
/// (tests/rotor_restart.rs); the cases here step up to every input at once, up to μ 0.5, as late
/// as a revolution before the compared one, and deep stall's discrete events (pulse crossings)
/// fall on different samples at the two steps: measured over 200 of them, median 0.06 %, 99 %
/// 1.3 %, largest 2.8 %, and 6.7 % in one hinged case at μ 0.45, θ_0.75 18.6° stepped to hover
/// (the earlier default set); with the ten-frame default over 3 000 cases median 0.06 %, 99 %
/// 0.6 %, largest 1.8 %.
/// 10 % sits above that spread and far below what a failure of the stall step bound gave
/// (C_T 0.055 against 0.015 in the deep-stall case it fixed: 270 %).
const STEP_TOLERANCE: f64 = 0.1;

/// One flight condition: the inputs a master sets.
#[derive(Debug, Clone, Copy)]
struct Condition {
    mu: f64,
    collective_deg: f64,
    cyclic_cos_deg: f64,
    cyclic_sin_deg: f64,
    shaft_deg: f64,
    omega_ratio: f64,
}

/// A case: blades, the initial condition, and input steps (communication point, new condition,
/// which inputs change: a bit each for collective, cyclics, shaft angle, μ, rotor speed).
#[derive(Debug, Clone)]
struct Case {
    hinged: bool,
    start: Condition,
    steps: Vec<(usize, Condition, u8)>,
}

fn condition() -> impl Strategy<Value = Condition> {
    (
        0.0f64..=0.5,
        0.0f64..=20.0,
        -12.0f64..=12.0,
        -12.0f64..=12.0,
        -15.0f64..=15.0,
        0.6f64..=1.2,
    )
        .prop_map(|(mu, c, c1, s1, a, w)| Condition {
            mu,
            collective_deg: c,
            cyclic_cos_deg: c1,
            cyclic_sin_deg: s1,
            shaft_deg: a,
            omega_ratio: w,
        })
}

fn case() -> impl Strategy<Value = Case> {
    (
        any::<bool>(),
        condition(),
        proptest::collection::vec((0..REVS * SAMPLES_PER_REV, condition(), 1u8..32), 0..4),
    )
        .prop_map(|(hinged, start, mut steps)| {
            steps.sort_by_key(|s| s.0);
            Case {
                hinged,
                start,
                steps,
            }
        })
}

/// What a flight found: an error or a non-finite output (`failure`), the last revolution's mean
/// C_T, and the worst section load against the bounds (1 = at the bound) with where it was.
#[derive(Debug, Clone, Default)]
struct Flight {
    worst: f64,
    worst_at: String,
    failure: Option<String>,
    /// The first fmi2Warning's log line (a flight condition the FMU flags as not physical).
    warning: Option<String>,
    ct_last_rev: f64,
    /// |C_T(4°) − C_T(1°)| over the larger of |C_T(1°)| and 0.005 (CI property only).
    step_change: f64,
}

struct Vrs {
    inputs: [u32; 6],
    cl: Vec<u32>,
    cm: Vec<u32>,
    mach: Vec<u32>,
    f_normal: Vec<u32>,
    f_inplane: Vec<u32>,
    m_pitch: Vec<u32>,
}

fn set_condition(f: &Fmu, vrs: &Vrs, c: &Condition, omega0: f64, radius: f64) -> u32 {
    let omega = c.omega_ratio * omega0;
    let shaft = c.shaft_deg.to_radians();
    // μ = V cos α_s / (Ω R).
    let v = c.mu * omega * radius / shaft.cos();
    let vals = [
        c.collective_deg.to_radians(),
        c.cyclic_cos_deg.to_radians(),
        c.cyclic_sin_deg.to_radians(),
        shaft,
        v,
        omega,
    ];
    f.set_reals(&vrs.inputs, &vals)
}

fn get(f: &Fmu, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![f64::NAN; vrs.len()];
    let st = fmi2GetReal(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
    assert_eq!(st, fmi2OK);
    out
}

fn fly(case: &Case, step_deg: Option<f64>) -> Flight {
    let f = Fmu::new("envelope");
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let hinged = f.table.by_name("hinged_flap").unwrap().vr;
    let flag: fmi2Boolean = case.hinged as fmi2Boolean;
    assert_eq!(fmi2SetBoolean(f.c, &hinged, 1, &flag), fmi2OK);
    let (omega0, radius, chord, rho, a) = (
        f.get("Omega"),
        f.get("radius"),
        f.get("chord"),
        f.get("rho"),
        f.get("speed_of_sound"),
    );
    let get_int = |n: &str| {
        let (vr, mut v) = (f.vr(n), 0);
        assert_eq!(fmi2GetInteger(f.c, &vr, 1, &mut v), fmi2OK);
        v as usize
    };
    let (nq, nk) = (get_int("n_blades"), get_int("n_segments"));
    let names = |p: &str| -> Vec<u32> {
        (1..=nq)
            .flat_map(|q| (1..=nk).map(move |j| (q, j)))
            .map(|(q, j)| f.vr(&format!("{p}[{q},{j}]")))
            .collect()
    };
    let vrs = Vrs {
        inputs: [
            "collective",
            "cyclic_cos",
            "cyclic_sin",
            "shaft_angle",
            "V_inf",
            "Omega",
        ]
        .map(|n| f.vr(n)),
        cl: names("CL"),
        cm: names("CM"),
        mach: names("mach"),
        f_normal: names("f_normal"),
        f_inplane: names("f_inplane"),
        m_pitch: names("m_pitch"),
    };
    let mut now = case.start;
    assert_eq!(set_condition(&f, &vrs, &now, omega0, radius), fmi2OK);
    if let Some(deg) = step_deg {
        assert_eq!(f.set("max_azimuth_step", deg.to_radians()), fmi2OK);
    }
    let mut out = Flight::default();
    if f.exit() != fmi2OK {
        out.failure = Some(format!("initialisation: {}", f.last_error()));
        return out;
    }
    let all = f.real_vrs();
    let ct_vr = f.vr("CT");
    let h = 2.0 * std::f64::consts::PI / (now.omega_ratio * omega0) / SAMPLES_PER_REV as f64;
    let mut steps = case.steps.iter().peekable();
    for k in 0..REVS * SAMPLES_PER_REV {
        while let Some((_, c, which)) = steps.next_if(|s| s.0 == k) {
            // The chosen inputs take the new condition's values (μ and the rotor speed set
            // V_inf together, so that μ stays in its range).
            let pick = |bit: u8, new: f64, old: f64| if which & bit != 0 { new } else { old };
            now = Condition {
                collective_deg: pick(1, c.collective_deg, now.collective_deg),
                cyclic_cos_deg: pick(2, c.cyclic_cos_deg, now.cyclic_cos_deg),
                cyclic_sin_deg: pick(2, c.cyclic_sin_deg, now.cyclic_sin_deg),
                shaft_deg: pick(4, c.shaft_deg, now.shaft_deg),
                mu: pick(8, c.mu, now.mu),
                omega_ratio: pick(16, c.omega_ratio, now.omega_ratio),
            };
            assert_eq!(set_condition(&f, &vrs, &now, omega0, radius), fmi2OK);
        }
        let t = k as f64 * h;
        let status = f.step(t, h);
        let last = || {
            f.messages()
                .iter()
                .rev()
                .find(|m| m.0 >= fmi2Warning)
                .map(|m| m.1.clone())
                .unwrap_or_default()
        };
        if status == fmi2Warning {
            // The FMU's one line for a condition without a physical solution of the momentum
            // closure (vortex ring, near-zero mass flow), naming the inputs; the step is made.
            if out.warning.is_none() {
                out.warning = Some(format!("t = {t:.5}: {}", last()));
            }
        } else if status != fmi2OK {
            out.failure = Some(format!("fmi2DoStep at t = {t:.5}: {}", last()));
            return out;
        }
        let reals = get(&f, &all);
        if let Some(i) = reals.iter().position(|v| !v.is_finite()) {
            out.failure = Some(format!(
                "step {k}: Real output vr {} = {}",
                all[i], reals[i]
            ));
            return out;
        }
        if k >= (REVS - 1) * SAMPLES_PER_REV {
            out.ct_last_rev += get(&f, &[ct_vr])[0] / SAMPLES_PER_REV as f64;
        }
        let (cl, cm, mach) = (get(&f, &vrs.cl), get(&f, &vrs.cm), get(&f, &vrs.mach));
        let (fz, fx, mp) = (
            get(&f, &vrs.f_normal),
            get(&f, &vrs.f_inplane),
            get(&f, &vrs.m_pitch),
        );
        let fastest = mach.iter().cloned().fold(0.0, f64::max);
        // The loads of a section at the slow limit with coefficients at the bounds.
        let q_slow = 0.5 * rho * (SLOW * fastest * a).powi(2);
        for i in 0..cl.len() {
            let (ratio, what) = if mach[i] >= SLOW * fastest {
                let (l, m) = (cl[i].abs() / CL_MAX, cm[i].abs() / CM_MAX);
                if l >= m {
                    (l, format!("CL {:.3}", cl[i]))
                } else {
                    (m, format!("CM {:.3}", cm[i]))
                }
            } else {
                let force = fz[i].hypot(fx[i]) / (CL_MAX * q_slow * chord);
                let moment = mp[i].abs() / (CM_MAX * q_slow * chord * chord);
                (
                    force.max(moment),
                    format!("slow section, force {:.1} N/m", fz[i].hypot(fx[i])),
                )
            };
            if ratio > out.worst {
                out.worst = ratio;
                out.worst_at = format!(
                    "step {k}, blade {}, segment {}, M {:.3} (fastest {fastest:.3}): {what}",
                    i / nk + 1,
                    i % nk + 1,
                    mach[i]
                );
            }
        }
    }
    out
}

/// The CI property for one case (module documentation): no error, finite outputs, and the last
/// revolution's C_T at the default step within [`STEP_TOLERANCE`] of the 1° step's (the floor
/// 0.005 is the order of the rotor's thrust in flight, so near-zero thrust is judged on that
/// scale).
fn integrates(c: &Case) -> Result<Flight, String> {
    let coarse = fly(c, None);
    if let Some(why) = coarse.failure {
        return Err(why);
    }

    let fine = fly(c, Some(1.0));
    if let Some(why) = fine.failure {
        return Err(format!("at a 1° step: {why}"));
    }
    let (a, b) = (coarse.ct_last_rev, fine.ct_last_rev);
    let change = (a - b).abs() / b.abs().max(0.005);
    if change > STEP_TOLERANCE {
        return Err(format!(
            "last revolution C_T {a:.6} at 4° against {b:.6} at 1°"
        ));
    }
    Ok(Flight {
        step_change: change,
        ..coarse
    })
}

/// The physical bounds on the section loads (module documentation): the worst load of the
/// flight at the default step at most its bound.
fn within_bounds(f: &Flight) -> Result<(), String> {
    if f.worst > 1.0 {
        return Err(format!(
            "a section load at {:.3} times its bound: {}",
            f.worst, f.worst_at
        ));
    }
    Ok(())
}

fn cases() -> u32 {
    std::env::var("ENVELOPE_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

fn runner(cases: u32) -> TestRunner {
    let seed = match std::env::var("ENVELOPE_SEED") {
        Ok(s) => {
            let mut b = [0u8; 32];
            for (d, c) in b.iter_mut().zip(s.bytes().cycle()) {
                *d = c;
            }
            b
        }
        Err(_) => SEED,
    };
    let config = Config {
        cases,
        // A fixed set of conditions: no regression file (it would add cases of its own).
        failure_persistence: None,
        max_shrink_iters: 32,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &seed))
}

/// 64 random flight conditions with input steps: no error, finite outputs, step-converged C_T,
/// section loads inside the physical bounds.
#[test]
fn the_flight_envelope_flies_without_error_and_step_converged() {
    let mut r = runner(cases());
    r.run(&case(), |c| {
        integrates(&c)
            .and_then(|f| within_bounds(&f))
            .map_err(TestCaseError::fail)
    })
    .unwrap();
}

/// The campaign: `ENVELOPE_CASES` (default 3 000) cases; every failure of the CI property, the
/// cases outside the load bounds, and the worst load against its bound.
#[test]
#[ignore]
fn envelope_campaign() {
    let n = std::env::var("ENVELOPE_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000);
    let step_deg = std::env::var("ENVELOPE_STEP_DEG")
        .ok()
        .and_then(|v| v.parse::<f64>().ok());
    // ENVELOPE_ONLY = a comma-separated list of case numbers to fly (the others are drawn and
    // skipped, so the numbers stay those of the full campaign).
    let only: Option<Vec<u32>> = std::env::var("ENVELOPE_ONLY")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect());
    let mut r = runner(n);
    let strategy = case();
    let (mut failures, mut outside, mut flown, mut warned) = (0, 0, 0, 0);
    let mut worst = (0.0, String::new());
    let (mut ratios, mut changes) = (Vec::new(), Vec::new());
    for i in 0..n {
        let c = strategy.new_tree(&mut r).unwrap().current();
        if only.as_ref().is_some_and(|o| !o.contains(&i)) {
            continue;
        }
        flown += 1;
        let flight = match step_deg {
            None => integrates(&c),
            Some(d) => {
                let f = fly(&c, Some(d));
                match f.failure.clone() {
                    Some(why) => Err(why),
                    None => Ok(f),
                }
            }
        };
        let flight = match flight {
            Ok(f) => f,
            Err(why) => {
                failures += 1;
                println!("case {i} FAILED: {why}\n    {c:?}");
                continue;
            }
        };
        if flight.step_change > 0.05 {
            println!(
                "case {i}: last revolution C_T {:.1} % off the 1° step's\n    {c:?}",
                100.0 * flight.step_change
            );
        }
        if let Some(w) = &flight.warning {
            warned += 1;
            println!("case {i} warned: {w}");
        }
        ratios.push(flight.worst);
        changes.push(flight.step_change);
        if flight.worst > 1.0 {
            outside += 1;
            println!(
                "case {i} outside the bounds at {}\n    {c:?}",
                flight.worst_at
            );
        }
        if flight.worst > worst.0 {
            worst = (
                flight.worst,
                format!("case {i}: {}\n    {c:?}", flight.worst_at),
            );
        }
    }
    ratios.sort_by(|a, b| a.partial_cmp(b).unwrap());
    changes.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let at = |v: &[f64], p: f64| v.get(((v.len().max(1) - 1) as f64 * p) as usize).copied();
    println!(
        "C_T at 4° against 1° (relative): median {:?}, 99 % {:?}, max {:?}",
        at(&changes, 0.5),
        at(&changes, 0.99),
        changes.last()
    );
    let pct = |p: f64| at(&ratios, p).unwrap_or(0.0);
    println!(
        "{flown} cases: {failures} failed (error, non-finite output or C_T off the 1° step's), \
         {warned} warned, {outside} outside the load bounds; worst load against its bound: \
         median {:.3}, \
         90 % {:.3}, 99 % {:.3}, max {:.3} at {}",
        pct(0.5),
        pct(0.9),
        pct(0.99),
        worst.0,
        worst.1
    );
}
