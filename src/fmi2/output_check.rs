//! The check of a step's outputs before the step is accepted, generated from the variable table:
//! every output variable of the table is covered, so an output added to the table is checked
//! without anyone remembering to add it here.
//!
//! A per-section output that is a column of the outputs ([`SectionQty::column`]) is checked a
//! column at a time (the scan vectorises: 80 sections cost some 30 instructions a column); every
//! other output (totals, per-blade, inflow states, the computed per-section ones) is read
//! through its slot.

use super::model::{BladeQty, SectionQty};
use super::variables::{Causality, Slot, VarType, VariableTable};
use crate::rotor::{all_finite, RotorOutputs};

/// How a per-section output is scanned over all sections at once.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Scan {
    /// Its column of [`SectionQty::columns`].
    Column(u8),
    /// The sweep, atan2(U_R, |U_T|), has no column: it is finite wherever U_T and U_R are, so
    /// those two columns are scanned instead of evaluating an atan2 per section.
    SweepInputs,
}

/// A vector of the outputs that a family of output variables reads element by element, scanned
/// at once (the inflow states, the flap angles).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Family {
    InflowStates,
    Blade(BladeQty),
}

impl Family {
    fn of(slot: Slot) -> Option<Family> {
        match slot {
            Slot::InflowState(_) => Some(Family::InflowStates),
            Slot::Blade(q, _) => Some(Family::Blade(q)),
            _ => None,
        }
    }

    fn values(self, o: &RotorOutputs) -> &[f64] {
        match self {
            Family::InflowStates => &o.inflow_states,
            Family::Blade(BladeQty::FlapAngle) => &o.flap,
        }
    }

    /// Whether the variable of `slot` reads element `i` of this family's vector.
    fn reads(self, slot: Slot, i: usize) -> bool {
        match (self, slot) {
            (Family::InflowStates, Slot::InflowState(k)) => k == i,
            (Family::Blade(q), Slot::Blade(r, k)) => q == r && k == i,
            _ => false,
        }
    }
}

impl Scan {
    fn of(q: SectionQty) -> Option<Scan> {
        match (q.column(), q) {
            (Some(c), _) => Some(Scan::Column(c)),
            (None, SectionQty::Sweep) => Some(Scan::SweepInputs),
            // A computed quantity added later is read section by section through its slot.
            _ => None,
        }
    }

    /// The first section at which the scanned values are not finite.
    fn first_bad(self, o: &RotorOutputs) -> Option<usize> {
        let bad = |v: &[f64]| {
            (!all_finite(v))
                .then(|| v.iter().position(|x| !x.is_finite()))
                .flatten()
        };
        match self {
            Scan::Column(c) => bad(SectionQty::columns(o)[c as usize]),
            Scan::SweepInputs => {
                let s = &o.sections;
                match (bad(&s.ut), bad(&s.ur)) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                }
            }
        }
    }
}

/// What to check, built once per instance from its table.
#[derive(Debug, Clone, Default)]
pub struct OutputCheck {
    /// The per-section quantities of the table that are scanned over all sections.
    scans: Vec<(SectionQty, Scan)>,
    /// The families of per-element outputs, each scanned over its whole vector.
    families: Vec<Family>,
    /// Every other Real output (the totals): its value reference and slot.
    slots: Vec<(u32, Slot)>,
    /// Number of output variables covered by the families.
    n_family_vars: usize,
}

impl OutputCheck {
    pub fn new(table: &VariableTable) -> OutputCheck {
        let mut c = OutputCheck::default();
        for v in &table.vars {
            if v.causality != Causality::Output || v.ty != VarType::Real {
                continue;
            }
            match v.slot {
                Slot::Section(q, _) if Scan::of(q).is_some() => {
                    if !c.scans.iter().any(|&(k, _)| k == q) {
                        c.scans.push((q, Scan::of(q).expect("checked")));
                    }
                }
                slot => match Family::of(slot) {
                    Some(f) => {
                        c.n_family_vars += 1;
                        if !c.families.contains(&f) {
                            c.families.push(f);
                        }
                    }
                    None => c.slots.push((v.vr, slot)),
                },
            }
        }
        c
    }

    /// Number of per-section quantities scanned, and of other output variables (in families of
    /// per-element outputs or read one by one).
    pub fn counts(&self) -> (usize, usize) {
        (self.scans.len(), self.slots.len() + self.n_family_vars)
    }

    /// The value reference of the first output variable of `table` that is not finite in `o`,
    /// or None.
    pub fn first_non_finite(&self, table: &VariableTable, o: &RotorOutputs) -> Option<u32> {
        for &(q, scan) in &self.scans {
            if let Some(i) = scan.first_bad(o) {
                let var = table
                    .vars
                    .iter()
                    .find(|v| v.causality == Causality::Output && v.slot == Slot::Section(q, i));
                return Some(var.map_or(u32::MAX, |v| v.vr));
            }
        }
        for &f in &self.families {
            let v = f.values(o);
            if !all_finite(v) {
                let i = v.iter().position(|x| !x.is_finite()).unwrap_or(0);
                let var = table
                    .vars
                    .iter()
                    .find(|var| var.causality == Causality::Output && f.reads(var.slot, i));
                // An element beyond the variables (a longer vector than the table names) is
                // not an output a master can read.
                if let Some(var) = var {
                    return Some(var.vr);
                }
            }
        }
        self.slots
            .iter()
            .find(|&&(_, slot)| !value(slot, o).is_finite())
            .map(|&(vr, _)| vr)
    }
}

/// The value of output slot `slot` in `o` (what fmi2GetReal returns after the step).
fn value(slot: Slot, o: &RotorOutputs) -> f64 {
    match slot {
        Slot::Out(id) => id.get(o),
        Slot::Section(q, i) => q.get(o, i),
        Slot::InflowState(i) => o.inflow_states.get(i).copied().unwrap_or(0.0),
        Slot::Blade(q, b) => q.get(o, b),
        // Not an output slot: nothing of the step to check.
        _ => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::attributes::Config;
    use crate::fmi2::model::OutScalar;

    /// Every Real output variable of the table is covered, by a scan or a slot, and a
    /// non-finite value feeding any one of them is found and named.
    #[test]
    fn every_output_is_checked_and_named() {
        for structural_inputs in [false, true] {
            let t = VariableTable::new(Config {
                structural_inputs,
                ..Config::DEFAULT
            });
            let chk = OutputCheck::new(&t);
            let n = t.config.n_blades * t.config.n_segments;
            let mut o = RotorOutputs::default();
            o.sections.resize(n);
            o.flap = vec![0.0; t.config.n_blades];
            o.inflow_states = vec![0.0; 28];
            assert_eq!(chk.first_non_finite(&t, &o), None);
            let outputs: Vec<_> = t
                .vars
                .iter()
                .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
                .collect();
            let (n_scans, n_slots) = chk.counts();
            assert_eq!(
                n_scans * n + n_slots,
                outputs.len(),
                "every output covered once"
            );
            assert_eq!(n_scans, SectionQty::ALL.len());
            for v in &outputs {
                let mut p = o.clone();
                poison(&mut p, v.slot);
                assert!(!value(v.slot, &p).is_finite(), "{} not poisoned", v.name);
                assert_eq!(chk.first_non_finite(&t, &p), Some(v.vr), "{}", v.name);
            }
        }
    }

    /// Sets the field that output `slot` reads to NaN.
    fn poison(o: &mut RotorOutputs, slot: Slot) {
        let bad = f64::NAN;
        match slot {
            Slot::Section(SectionQty::Sweep, i) => o.sections.ur[i] = bad,
            Slot::Section(q, i) => {
                let s = &mut o.sections;
                // In the order of SectionQty::columns (a swap there fails the test).
                let cols = [
                    &mut s.cl,
                    &mut s.cd,
                    &mut s.cm,
                    &mut s.alpha,
                    &mut s.f_normal,
                    &mut s.f_inplane,
                    &mut s.m_pitch,
                    &mut s.mach,
                ];
                let c = q.column().expect("a column") as usize;
                cols.into_iter().nth(c).expect("column")[i] = bad;
            }
            Slot::InflowState(i) => o.inflow_states[i] = bad,
            Slot::Blade(_, b) => o.flap[b] = bad,
            Slot::Out(id) => match id {
                OutScalar::Thrust => o.totals.thrust = bad,
                OutScalar::Ct => o.ct = bad,
                OutScalar::Torque => o.totals.torque = bad,
                OutScalar::Power => o.power = bad,
                OutScalar::InflowMean => o.inflow_mean = bad,
                OutScalar::HubRoll => o.hub_roll = bad,
                OutScalar::HubPitch => o.hub_pitch = bad,
                OutScalar::Azimuth => o.azimuth = bad,
            },
            _ => {}
        }
    }
}
