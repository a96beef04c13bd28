//! The FMI 3.0 FMU through the `fmi` crate's FMI 3.0 importer (an independent reader of the XML,
//! fmi-schema, and caller of the C API), against the FMI 2.0 FMU through its FMI 2.0 importer:
//! the same model, so over the FMI cross-check case (forward flight with retreating-side stall,
//! crosscheck/RotorAirloads_in.csv, 500 steps of 0.2 ms) thrust and every section's CL and CM
//! must agree to the bit at every communication point.

#[allow(dead_code)]
mod common;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model, GetSet as _};
use fmi::traits::FmiImport;
use rotor_airloads::fmi2::variables::{Config, VariableTable};
use rotor_airloads::fmi3::model_description::instantiation_token;
use rotor_airloads::fmi3::variables::{Dim, Table3};

/// The cross-check inputs: (input names, rows of time and values), held over each step.
fn crosscheck_inputs() -> (Vec<String>, Vec<Vec<f64>>) {
    let text = include_str!("../crosscheck/RotorAirloads_in.csv");
    let mut lines = text.lines();
    let names = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (names, rows)
}

/// The inputs at time t (the last row at or before t: the file's rows are step changes).
fn inputs_at(rows: &[Vec<f64>], t: f64) -> &[f64] {
    let r = rows
        .iter()
        .rev()
        .find(|r| r[0] <= t + 1e-12)
        .unwrap_or(&rows[0]);
    &r[1..]
}

const H: f64 = 2e-4;
const N: usize = 500;

/// Per step: thrust, then every CL, then every CM (row-major blade, segment).
fn run_fmi2() -> Vec<Vec<f64>> {
    let imp: Fmi2Import = fmi::import::from_path(common::fmu_path()).expect("import FMI 2.0");
    use fmi::fmi2::instance::{CoSimulation, Common};
    let md = imp.model_description();
    let vr = |n: &str| md.model_variable_by_name(n).unwrap().value_reference;
    let (names, rows) = crosscheck_inputs();
    let in_vrs: Vec<u32> = names[1..].iter().map(|n| vr(n)).collect();
    let c = Config::DEFAULT;
    let mut outs = vec![vr("thrust")];
    for q in ["CL", "CM"] {
        for b in 1..=c.n_blades {
            for j in 1..=c.n_segments {
                outs.push(vr(&format!("{q}[{b},{j}]")));
            }
        }
    }
    let mut inst = imp.instantiate_cs("fmi2", false, true).unwrap();
    inst.setup_experiment(None, 0.0, Some(N as f64 * H))
        .unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&in_vrs, inputs_at(&rows, 0.0)).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut got = Vec::new();
    for k in 0..N {
        let t = k as f64 * H;
        inst.set_real(&in_vrs, inputs_at(&rows, t)).unwrap();
        inst.do_step(t, H, true).unwrap();
        let mut v = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut v).unwrap();
        got.push(v);
    }
    got
}

fn run_fmi3() -> Vec<Vec<f64>> {
    let imp: Fmi3Import = fmi::import::from_path(common::fmu3_path()).expect("import FMI 3.0");
    let md = imp.model_description();
    let vr = |n: &str| {
        md.model_variables
            .iter_floating()
            .find(|v| v.name() == n)
            .map(|v| v.value_reference())
            .unwrap_or_else(|| panic!("{n} not in the FMI 3.0 XML"))
    };
    let (names, rows) = crosscheck_inputs();
    let in_vrs: Vec<u32> = names[1..].iter().map(|n| vr(n)).collect();
    let outs = [vr("thrust"), vr("CL"), vr("CM")];
    let c = Config::DEFAULT;
    let n_out = 1 + 2 * c.n_blades * c.n_segments;
    let mut inst = imp
        .instantiate_cs("fmi3", false, true, false, false, &[])
        .unwrap();
    inst.enter_initialization_mode(None, 0.0, Some(N as f64 * H))
        .unwrap();
    inst.set_float64(&in_vrs, inputs_at(&rows, 0.0)).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut got = Vec::new();
    let mut now = 0.0;
    for k in 0..N {
        let t = k as f64 * H;
        inst.set_float64(&in_vrs, inputs_at(&rows, t)).unwrap();
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        inst.do_step(t, H, true, &mut ev, &mut term, &mut early, &mut last)
            .unwrap();
        assert!(
            !ev && !term && !early,
            "step {k}: no event, termination or early return"
        );
        // The step lands on the communication point, as fmi2DoStep does (the FMU time is
        // the sum of the steps).
        assert_eq!(last, now + H, "step {k}: lastSuccessfulTime");
        now = last;
        let mut v = vec![0.0; n_out];
        inst.get_float64(&outs, &mut v).unwrap();
        got.push(v);
    }
    got
}

#[test]
fn fmi3_results_equal_fmi2_results_to_the_bit_over_the_crosscheck_case() {
    let (a, b) = (run_fmi2(), run_fmi3());
    assert_eq!(a.len(), N);
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        let xb: Vec<u64> = x.iter().map(|v| v.to_bits()).collect();
        let yb: Vec<u64> = y.iter().map(|v| v.to_bits()).collect();
        assert_eq!(xb, yb, "step {k}");
    }
    // Not a constant: the retreating side stalls, so thrust and the loads move.
    let thrust: Vec<f64> = a.iter().map(|r| r[0]).collect();
    let (lo, hi) = thrust
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &t| {
            (l.min(t), h.max(t))
        });
    assert!(hi - lo > 10.0, "thrust range {lo}..{hi} N");
}

/// The packaged FMI 3.0 XML, read by fmi-schema: the variables of the FMI 3.0 view with their
/// value references, the arrays with the structural parameters as dimensions, and the
/// instantiation token the binary checks.
#[test]
fn packaged_fmi3_xml_matches_the_view() {
    let imp: Fmi3Import = fmi::import::from_path(common::fmu3_path()).expect("import FMI 3.0");
    let md = imp.model_description();
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.instantiation_token, instantiation_token(Config::DEFAULT));
    let t3 = Table3::new(&VariableTable::new(Config::DEFAULT));
    assert_eq!(md.model_variables.len(), t3.vars.len());
    let cl = md
        .model_variables
        .iter_floating()
        .find(|v| v.name() == "CL")
        .expect("CL");
    let nb = t3.by_name("n_blades").unwrap().vr;
    let ns = t3.by_name("n_segments").unwrap().vr;
    let dims: Vec<Option<u32>> = cl.dimensions().iter().map(|d| d.as_variable()).collect();
    assert_eq!(dims, vec![Some(nb), Some(ns)]);
    assert_eq!(
        t3.by_name("CL").unwrap().dims,
        vec![Dim::Param(nb), Dim::Param(ns)]
    );
    // The importer's own dimension arithmetic: CL has n_blades × n_segments values.
    let mut inst = imp
        .instantiate_cs("dims", false, true, false, false, &[])
        .unwrap();
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    let n = inst.get_variable_dimensions(md, &[cl.value_reference()]);
    assert_eq!(n, Config::DEFAULT.n_blades * Config::DEFAULT.n_segments);
}
