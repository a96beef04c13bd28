//! Bitwise regression of the rotor: demanding runs (hover, μ 0.35 in stall, the high-thrust pitch
//! law, the hinged flap, structural inputs, a collective that changes at every communication
//! point, the quasi-steady Pitt–Peters rotor) compared bit for bit with reference outputs stored
//! in `tests/data/rotor_reference/` (f64 bit patterns, little endian). The references were made
//! by the rotor before its split into kernel, stall layer, inflow forcing, initial state and time
//! stepping, and re-blessed once since, for the stall filters' transitions computed
//! as a vectorised batch (C_T moved by at most 5.8e-16 relative, the section C_L by at
//! most 1.3e-15), and for the leading-edge vortex started at the stall crossing located inside
//! the step and the stall events' rate of α_eff taken without an input change's jump (C_T moved
//! by at most 1.9e-3 relative at μ 0.35 in stall, 4.4e-4 with the high-thrust law; with changing
//! inputs only the events' recorded rates), and for the flat-plate apparent mass of the sections'
//! unsteady terms (docs/model.md §5: the rate of the chord-normal velocity U sin α, the lift its
//! cos α share; C_T moved by at most 1.3e-3 relative at μ 0.35 in stall, 4.3e-4 with the
//! high-thrust law, 8e-5 or less in the other forward-flight runs, a section C_L by at most
//! 0.013; hover and the quasi-steady Pitt–Peters run unchanged): a refactoring must reproduce
//! them exactly.
//!
//! The model is driven through the Rust API (`rotor_airloads::rotor`), not through FMI value
//! references, so that renumbering the FMU variables does not touch it.
//!
//! A deliberate change of the model (a new stall term, a different restart) changes the
//! references; regenerate them with
//!
//! ```text
//! ROTOR_BITWISE_BLESS=1 cargo test --release --test rotor_bitwise
//! ```
//!
//! and say in the commit why the numbers moved.
//!
//! Each case records, at every communication step, the totals, C_T, power, the inflow and flap
//! states and the azimuth; at a few communication steps every field of every section
//! (kinematics, coefficients, loads, stall-layer quantities); and at the end the whole state
//! (x, stall filters, stall events, vortex field, integrator history).

use rotor_airloads::rotor::inflow::{InflowModel, PittPeters};
use rotor_airloads::rotor::{
    ElasticInputs, FlapParams, NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams,
    RotorState, SectionResult,
};
use std::f64::consts::PI;
use std::path::PathBuf;

mod common;
use common::{fmu_default_params, naca0012 as table};

/// The recorded numbers with a name for each (for the message of a mismatch).
#[derive(Default)]
struct Record {
    values: Vec<f64>,
    names: Vec<String>,
}

impl Record {
    fn push(&mut self, name: impl FnOnce() -> String, v: f64) {
        self.values.push(v);
        self.names.push(name());
    }

    fn section(&mut self, step: usize, i: usize, s: &SectionResult) {
        let k = &s.kin;
        let fields = [
            ("ut", k.ut),
            ("up", k.up),
            ("ur", k.ur),
            ("speed", k.speed),
            ("phi", k.phi),
            ("theta", k.theta),
            ("theta_dot", k.theta_dot),
            ("alpha", k.alpha),
            ("mach", k.mach),
            ("cl", s.coeffs.cl),
            ("cd", s.coeffs.cd),
            ("cm", s.coeffs.cm),
            ("f_normal", s.load.f_normal),
            ("f_inplane", s.load.f_inplane),
            ("m_pitch", s.load.m_pitch),
            ("alpha_eff", s.alpha_eff),
            ("deficiency.lift", s.deficiency.lift),
            ("deficiency.moment", s.deficiency.moment),
            ("stall_active", s.stall_active as u8 as f64),
            ("alpha_ss", s.alpha_ss),
            ("slow_down", s.slow_down),
        ];
        for (n, v) in fields {
            self.push(|| format!("step {step} section {i} {n}"), v);
        }
    }

    fn outputs(&mut self, step: usize, o: &RotorOutputs, sections: bool) {
        let t = &o.totals;
        for (n, v) in [
            ("thrust", t.thrust),
            ("torque", t.torque),
            ("totals.hub_roll", t.hub_roll),
            ("totals.hub_pitch", t.hub_pitch),
            ("ct", o.ct),
            ("power", o.power),
            ("inflow_mean", o.inflow_mean),
            ("azimuth", o.azimuth),
            ("hub_roll", o.hub_roll),
            ("hub_pitch", o.hub_pitch),
        ] {
            self.push(|| format!("step {step} {n}"), v);
        }
        for (j, v) in o.inflow_states.iter().enumerate() {
            self.push(|| format!("step {step} inflow state {j}"), *v);
        }
        for (j, v) in o.flap.iter().enumerate() {
            self.push(|| format!("step {step} flap {j}"), *v);
        }
        if sections {
            for (i, s) in o.sections.iter().enumerate() {
                self.section(step, i, &s);
            }
        }
    }

    fn state(&mut self, s: &RotorState) {
        self.push(|| "final time".into(), s.time);
        for (j, v) in s.x.iter().enumerate() {
            self.push(|| format!("final x[{j}]"), *v);
        }
        for (j, v) in s.stall.iter().enumerate() {
            self.push(|| format!("final stall[{j}]"), *v);
        }
        for (j, v) in s.vortex.iter().enumerate() {
            self.push(|| format!("final vortex[{j}]"), *v);
        }
        for (j, e) in s.events.iter().enumerate() {
            let fields = [
                ("armed", e.armed as u8 as f64),
                ("above", e.above as u8 as f64),
                ("q_star", e.q_star),
                ("pulse_start", e.pulse_start),
                ("pulse_end", e.pulse_end),
                ("pulse_force", e.pulse_force),
                ("hyst_on", e.hyst_on as u8 as f64),
                ("hyst_weight", e.hyst_weight),
                ("pulses", e.pulses as f64),
                ("reverse", e.reverse as u8 as f64),
                ("last_rate", e.last_rate),
                ("last_alpha", e.last_alpha),
                ("pulse_clock", e.pulse_clock),
            ];
            for (n, v) in fields {
                self.push(|| format!("final events[{j}].{n}"), v);
            }
        }
        let h = &s.history;
        self.push(|| "final history.valid".into(), h.valid as u8 as f64);
        self.push(|| "final history.dt".into(), h.dt);
        for (j, v) in h.rate.iter().enumerate() {
            self.push(|| format!("final history.rate[{j}]"), *v);
        }
        for (j, d) in h.deficiency.iter().enumerate() {
            self.push(|| format!("final history.deficiency[{j}].lift"), d.lift);
            self.push(|| format!("final history.deficiency[{j}].moment"), d.moment);
        }
    }
}

/// Runs `revs` revolutions in `per_rev` communication steps each; `inputs(k)` gives the inputs
/// of communication step k, `elastic(k)` the structural inputs (None: rigid). Every field of
/// every section is recorded at `section_every`-th step.
fn run(
    rotor: &Rotor,
    revs: usize,
    per_rev: usize,
    section_every: usize,
    inputs: impl Fn(usize) -> RotorInputs,
    elastic: impl Fn(usize) -> Option<ElasticInputs>,
) -> Record {
    let mut rec = Record::default();
    let mut ws = rotor.workspace();
    if let Some(e) = elastic(0) {
        ws.set_elastic(&e);
    }
    let inp0 = inputs(0);
    let mut st = rotor.initial_state(&inp0, 0.0, &mut ws);
    let mut out = RotorOutputs::default();
    rotor.outputs(&inp0, &st, &mut ws, &mut out);
    rec.outputs(0, &out, true);
    let h = 2.0 * PI / inp0.omega / per_rev as f64;
    for k in 0..revs * per_rev {
        let inp = inputs(k);
        if let Some(e) = elastic(k) {
            ws.set_elastic(&e);
        }
        rotor.advance(&inp, &mut st, h, &mut ws).unwrap();
        rotor.outputs(&inp, &st, &mut ws, &mut out);
        rec.outputs(k + 1, &out, (k + 1) % section_every == 0);
    }
    rec.state(&st);
    rec
}

fn reference_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/rotor_reference")
        .join(format!("{name}.bin"))
}

/// Compares the record with the stored reference bit for bit (or writes it when blessing).
fn check(name: &str, rec: Record) {
    let path = reference_path(name);
    let bits: Vec<u8> = rec
        .values
        .iter()
        .flat_map(|v| v.to_bits().to_le_bytes())
        .collect();
    if std::env::var_os("ROTOR_BITWISE_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &bits).unwrap();
        println!(
            "{name}: wrote {} values to {}",
            rec.values.len(),
            path.display()
        );
        return;
    }
    let stored = std::fs::read(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (make it with ROTOR_BITWISE_BLESS=1 cargo test --release --test rotor_bitwise)",
            path.display()
        )
    });
    let want: Vec<f64> = stored
        .chunks_exact(8)
        .map(|c| f64::from_bits(u64::from_le_bytes(c.try_into().unwrap())))
        .collect();
    let mismatches: Vec<usize> = (0..rec.values.len().min(want.len()))
        .filter(|&i| rec.values[i].to_bits() != want[i].to_bits())
        .collect();
    if let Some(&first) = mismatches.first() {
        // The largest relative difference over the values whose name ends in `suffix` (all
        // values for ""), with its name and absolute difference: C_T and the section C_L are
        // what a round-off change is judged by.
        let worst = |suffix: &str| {
            mismatches
                .iter()
                .filter(|&&i| rec.names[i].ends_with(suffix))
                .map(|&i| {
                    let (a, b) = (rec.values[i], want[i]);
                    ((a - b).abs() / b.abs().max(1e-300), (a - b).abs(), i)
                })
                .fold(None, |w: Option<(f64, f64, usize)>, v| match w {
                    Some(w) if w.0 >= v.0 => Some(w),
                    _ => Some(v),
                })
        };
        let describe = |w: Option<(f64, f64, usize)>| match w {
            Some((rel, abs, i)) => format!("{rel:.3e} (absolute {abs:.3e}, {})", rec.names[i]),
            None => "unchanged".to_string(),
        };
        panic!(
            "{name}: {} of {} values differ from the reference; first: {} = {:e}, reference {:e}; \
             largest relative difference {}; C_T {}; section C_L {}",
            mismatches.len(),
            want.len(),
            rec.names[first],
            rec.values[first],
            want[first],
            describe(worst("")),
            describe(worst(" ct")),
            describe(worst(" cl")),
        );
    }
    assert_eq!(
        rec.values.len(),
        want.len(),
        "{name}: number of recorded values"
    );
}

/// Hover at a high collective (12°), where the inflow and stall layer sit in equilibrium:
/// 3 revolutions in steps of 6° (two internal steps each).
#[test]
fn hover_is_bitwise_unchanged() {
    let r = Rotor::new(fmu_default_params(10), table());
    let inp = RotorInputs {
        collective: 12f64.to_radians(),
        ..RotorInputs::default()
    };
    check("hover", run(&r, 3, 60, 30, |_| inp, |_| None));
}

/// μ ≈ 0.35 at 16° collective: deep retreating-blade stall, reverse flow on the retreating side.
#[test]
fn mu_035_stall_is_bitwise_unchanged() {
    let r = Rotor::new(fmu_default_params(10), table());
    let inp = RotorInputs {
        collective: 16f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035)
    };
    check("mu035_stall", run(&r, 3, 90, 30, |_| inp, |_| None));
}

/// The dissertation's high-thrust pitch law (μ 0.15, θ_0 16.01°), 20 segments: secondary-stall
/// pulses on the retreating side.
#[test]
fn high_thrust_pitch_law_is_bitwise_unchanged() {
    let r = Rotor::new(fmu_default_params(20), table());
    let inp = RotorInputs::high_thrust_pitch_law();
    check("high_thrust", run(&r, 3, 60, 45, |_| inp, |_| None));
}

/// Hinged flapping blades with a hinge spring in forward flight (μ 0.23), full stall model.
#[test]
fn hinged_flap_is_bitwise_unchanged() {
    let mut p = fmu_default_params(10);
    p.flap = Some(FlapParams {
        inertia: 0.0318,
        spring: 150.0,
    });
    let r = Rotor::new(p, table());
    let inp = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023);
    check("hinged_flap", run(&r, 3, 60, 30, |_| inp, |_| None));
}

/// Structural inputs that differ per section and change every communication step (elastic
/// twist and rate, section velocities), forward flight, full stall model.
#[test]
fn structural_inputs_are_bitwise_unchanged() {
    let r = Rotor::new(fmu_default_params(10), table());
    let inp = RotorInputs {
        collective: 10f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023)
    };
    let elastic = |k: usize| {
        let mut e = ElasticInputs::zeros(40);
        let t = 0.2 * k as f64;
        for i in 0..40 {
            let x = i as f64;
            e.twist[i] = 0.01 * (t + 0.3 * x).sin();
            e.twist_rate[i] = 2.0 * (t + 0.3 * x).cos();
            e.v_normal[i] = 0.8 * (0.7 * t - 0.2 * x).sin();
            e.v_inplane[i] = 0.5 * (0.4 * t + 0.1 * x).cos();
        }
        Some(e)
    };
    check("structural", run(&r, 3, 60, 30, |_| inp, elastic));
}

/// A collective that changes at every communication point (the integrator's restart path).
/// A cheaper restart changes these numbers deliberately (bless them in that commit).
#[test]
fn changing_inputs_are_bitwise_unchanged() {
    let r = Rotor::new(fmu_default_params(10), table());
    let base = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023);
    let inputs = |k: usize| RotorInputs {
        collective: base.collective + 0.01 * (0.3 * k as f64).sin(),
        ..base
    };
    check("changing_inputs", run(&r, 2, 90, 45, inputs, |_| None));
}

/// Pitt–Peters inflow, quasi-steady sections (no unsteady terms, no stall layer), radial coupling
/// off: the other branches of the section evaluation.
#[test]
fn quasi_steady_pitt_peters_is_bitwise_unchanged() {
    let mut p = RotorParams::nasa_langley(4, 10);
    p.inflow = InflowModel::PittPeters(PittPeters {
        m11: 128.0 / (75.0 * PI),
    });
    p.unsteady_sections = false;
    let r = Rotor::new(p, table());
    let inp = RotorInputs {
        collective: 12f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035)
    };
    check(
        "pitt_peters_quasi_steady",
        run(&r, 2, 60, 30, |_| inp, |_| None),
    );
}
