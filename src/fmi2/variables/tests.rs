//! The variable table against its invariants: unique names and references, slots that read
//! what they name, bounds and units declared.

use super::*;

/// The default build's table without and with structural inputs.
fn both_tables() -> [VariableTable; 2] {
    [false, true].map(|structural_inputs| {
        VariableTable::new(Config {
            structural_inputs,
            ..Config::DEFAULT
        })
    })
}

/// The precomputed reads of fmi2GetReal are the slots' values: a per-section output's column
/// at its index is `SectionQty::get` there (on outputs whose every column and element holds
/// a different value), any other Real goes through its slot, and a value reference of
/// another type or of none is not a Real.
#[test]
fn real_reads_read_what_the_slots_name() {
    use crate::rotor::RotorOutputs;
    for t in both_tables() {
        let n = t.config.n_blades * t.config.n_segments;
        let mut o = RotorOutputs::default();
        o.sections.resize(n);
        let s = &mut o.sections;
        for (c, col) in [
            &mut s.cl,
            &mut s.cd,
            &mut s.cm,
            &mut s.alpha,
            &mut s.f_normal,
            &mut s.f_inplane,
            &mut s.m_pitch,
            &mut s.mach,
        ]
        .into_iter()
        .enumerate()
        {
            for (i, v) in col.iter_mut().enumerate() {
                *v = (1000 * c + i) as f64 + 0.5;
            }
        }
        let columns = SectionQty::columns(&o);
        let mut seen = 0;
        for v in &t.vars {
            let read = t.real_read(v.vr);
            match (v.ty, v.slot) {
                (VarType::Real, Slot::Section(q, i)) if q.column().is_some() => {
                    let RealRead::Column(c, k) = read else {
                        panic!("{}: {read:?}", v.name)
                    };
                    assert_eq!(columns[c as usize][k as usize], q.get(&o, i), "{}", v.name);
                    // And it is the named field's value (the fill order above), stated here
                    // apart from `SectionQty::column`, which `get` reads through.
                    let field = match q {
                        SectionQty::Cl => 0,
                        SectionQty::Cd => 1,
                        SectionQty::Cm => 2,
                        SectionQty::Alpha => 3,
                        SectionQty::FNormal => 4,
                        SectionQty::FInplane => 5,
                        SectionQty::MPitch => 6,
                        SectionQty::Mach => 7,
                        SectionQty::Sweep => unreachable!("the sweep has no column"),
                    };
                    assert_eq!(q.get(&o, i), (1000 * field + i) as f64 + 0.5, "{}", v.name);
                    seen += 1;
                }
                (VarType::Real, _) => assert_eq!(read, RealRead::Slot, "{}", v.name),
                _ => assert_eq!(read, RealRead::NotReal, "{}", v.name),
            }
        }
        assert_eq!(seen, 8 * n, "every column of every section");
        assert_eq!(t.real_read(t.vars.len() as u32), RealRead::NotReal);
    }
}

/// Every unit a variable names is declared in UnitDefinitions (importers reject the XML
/// otherwise), for every build configuration.
#[test]
fn every_unit_is_defined() {
    for t in both_tables() {
        for v in &t.vars {
            if let Some(u) = v.unit {
                assert!(UNITS.iter().any(|d| d.name == u), "{}: unit {u}", v.name);
            }
        }
    }
}

/// Names unique; value references unique across ALL types and dense (a Set
/// of the wrong type must hit "is not of type", never another variable).
#[test]
fn names_are_unique_and_vrs_unique_across_types() {
    for t in both_tables() {
        let mut names: Vec<&str> = t.vars.iter().map(|v| v.name.as_str()).collect();
        names.sort();
        let n = names.len();
        names.dedup();
        assert_eq!(n, names.len());
        let mut vrs: Vec<u32> = t.vars.iter().map(|v| v.vr).collect();
        vrs.sort();
        assert_eq!(vrs, (0..t.vars.len() as u32).collect::<Vec<_>>());
        for v in &t.vars {
            assert_eq!(t.lookup(v.ty, v.vr).unwrap().name, v.name);
            for other in [
                VarType::Real,
                VarType::Integer,
                VarType::Boolean,
                VarType::String,
            ] {
                if other != v.ty {
                    assert!(
                        t.lookup(other, v.vr).is_none(),
                        "{} found as {:?}",
                        v.name,
                        other
                    );
                }
            }
        }
        // The `time` variable is gone (FMIL warns on an independent variable; optional).
        assert!(t.by_name("time").is_none());
        assert!(t.vars.iter().all(|v| v.causality != Causality::Independent));
    }
    let t = VariableTable::new(Config::DEFAULT);
    // 4 blades × 10 segments × each per-section quantity.
    assert_eq!(
        t.vars.iter().filter(|v| v.name.starts_with("CL[")).count(),
        40
    );
    assert!(t.by_name("CL[4,10]").is_some() && t.by_name("CL[5,1]").is_none());
}

#[test]
fn contract_names_exist() {
    let t = VariableTable::new(Config::DEFAULT);
    for n in [
        "collective",
        "cyclic_cos",
        "cyclic_sin",
        "Omega",
        "V_inf",
        "shaft_angle",
        "thrust",
        "CT",
        "torque",
        "power",
        "inflow_mean",
        "CL[1,1]",
        "CM[1,1]",
        "alpha[1,1]",
        "f_normal[1,1]",
        "f_inplane[1,1]",
        "m_pitch[1,1]",
        "r[1]",
        "dr[1]",
        "radius",
        "chord",
        "root_cutout",
        "twist",
        "rho",
        "speed_of_sound",
        "airfoil_file",
        "max_azimuth_step",
    ] {
        assert!(t.by_name(n).is_some(), "{n}");
    }
    let inp = t.by_name("collective").unwrap();
    assert_eq!((inp.unit, inp.display_unit), (Some("rad"), Some("deg")));
}
