//! Loads the packaged FMU with the `fmi` crate's importer (an independent reader of the XML and
//! caller of the C API) and steps it through a hover case.

#[allow(dead_code)]
mod common;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::variables::{Causality, Config, VarType, VariableTable};

fn vr(imp: &Fmi2Import, name: &str) -> u32 {
    imp.model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("{name} not in the XML"))
        .value_reference
}

/// The XML inside the FMU, read back by fmi-schema, has exactly the variables of the table, with
/// the same value references and causalities, and the GUID the binary checks.
#[test]
fn packaged_xml_matches_the_variable_table() {
    let imp: Fmi2Import = fmi::import::from_path(common::fmu_path()).expect("import FMU");
    let md = imp.model_description();
    let table = VariableTable::new(Config::DEFAULT);
    assert_eq!(md.guid, guid(Config::DEFAULT));
    assert_eq!(md.fmi_version, "2.0");
    let vars: Vec<_> = md.get_model_variables().collect();
    assert_eq!(vars.len(), table.vars.len());
    for (x, t) in vars.iter().zip(&table.vars) {
        assert_eq!(x.name, t.name);
        assert_eq!(x.value_reference, t.vr, "{}", t.name);
        assert_eq!(x.causality.to_string(), t.causality.xml(), "{}", t.name);
        let ty = match &x.elem {
            fmi::schema::fmi2::ScalarVariableElement::Real(_) => VarType::Real,
            fmi::schema::fmi2::ScalarVariableElement::Integer(_) => VarType::Integer,
            fmi::schema::fmi2::ScalarVariableElement::Boolean(_) => VarType::Boolean,
            _ => VarType::String,
        };
        assert_eq!(ty, t.ty, "{}", t.name);
    }
    let outputs = table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    assert_eq!(md.model_structure.outputs.unknowns.len(), outputs);
}

/// Hover through the importer: thrust is steady (uniform inflow starts at its equilibrium),
/// equals Σ f_normal·dr, and the mean inflow is momentum theory's √(C_T/2).
#[test]
fn hover_through_the_fmi_importer() {
    let imp: Fmi2Import = fmi::import::from_path(common::fmu_path()).expect("import FMU");
    let mut inst = imp
        .instantiate_cs("hover", false, true)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr(&imp, "collective")], &[9f64.to_radians()])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let (h, n) = (1e-3, 100);
    let names = ["thrust", "CT", "inflow_mean"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(&imp, n)).collect();
    let mut first = [0.0; 3];
    inst.get_real(&vrs, &mut first).unwrap();
    for k in 0..n {
        inst.do_step(k as f64 * h, h, true).unwrap();
    }
    let mut last = [0.0; 3];
    inst.get_real(&vrs, &mut last).unwrap();
    // Hover is axisymmetric and starts in equilibrium: 100 steps change nothing beyond round-off.
    assert!(
        (last[0] / first[0] - 1.0).abs() < 1e-9,
        "{first:?} {last:?}"
    );
    assert!(last[0] > 100.0);
    // Default Peters–He 15: λ_m/√(C_T/2) within 2 % (the finite radial expansion leaves
    // 0.4–1.2 %, rotor-inflow.md §7.2).
    assert!((last[2] / (last[1] / 2.0).sqrt() - 1.0).abs() < 0.02);
    // thrust = Σ_q Σ_j f_normal[q,j] dr[j]
    let mut sum = 0.0;
    for j in 1..=10 {
        let mut dr = [0.0];
        inst.get_real(&[vr(&imp, &format!("dr[{j}]"))], &mut dr)
            .unwrap();
        for q in 1..=4 {
            let mut f = [0.0];
            inst.get_real(&[vr(&imp, &format!("f_normal[{q},{j}]"))], &mut f)
                .unwrap();
            sum += f[0] * dr[0];
        }
    }
    assert!((sum / last[0] - 1.0).abs() < 1e-12, "{sum} {}", last[0]);
    // A step from the wrong communication point is refused.
    assert!(inst.do_step(0.5, h, true).is_err());
}
