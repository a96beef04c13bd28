//! The default fit of a single loop: a reference set (the shipped NACA 0012 set, identified on
//! ten loops) carried to the loop's airfoil through its static table, and only the constants
//! one loop determines fitted — well below the reference Mach number the stall onset too, where
//! the loop shows it (docs/model.md §4, "Single-loop fits that extrapolate").
//!
//! One loop at one reduced frequency, amplitude and Mach number cannot tell apart the sixteen
//! constants of the whole model: fitted all at once they follow the loop's details (the
//! per-loop noise included) along directions that the loop does not see, and a sibling loop of
//! the same airfoil is predicted worse than by fewer constants. The rest are taken from a set
//! that generalises, made dimensionless the way the Beddoes–Leishman family makes its
//! constants transfer between airfoils: through the airfoil's own lift slope and maximum lift.

use super::staged::optional_stage;
use super::{Fit, Problem, MOMENT_ONLY};
use crate::airfoil::{AirfoilTable, Derived};
use crate::section::StallParams;
use argmin::core::Error;

/// The constants a single loop determines, fitted by the default single-loop fit
/// ([`Problem::fit_single_loop`]); every other constant keeps the carried reference value
/// ([`carry_to_table`]). They are the ones that act on every loop, whatever its stall depth:
///
/// - `r0`: the attached-flow filter rate, how far the loads lag the static table over the whole
///   loop (a0 follows it at the reference's damping ratio ζ_0 = a_0/(2 r_0): a second
///   attached-flow constant that one loop confuses with the rate);
/// - `e2`: the lift filter's lead term, the lift overshoot at stall (the primary lift peak
///   above the table's);
/// - `lev_gain`: the strength of the leading-edge vortex (lift per unit pitch rate), the size
///   of the dynamic-stall peak where the loop reaches the vortex's onset.
///
/// Everything else stays: the delays and passage times (in semichords; one loop has one lift
/// peak, whose position on the α axis the vortex delay, the filter rates and the Mach schedule
/// share), the Δ_L² rate terms (they only show against r0 and a0 over loops of several
/// amplitudes), the moment constants (a single loop's moment error is dominated by the static
/// table's C_M, which no stall constant should absorb), the secondary pulse and the Mach
/// schedule's shape (one loop is at one Mach number; its onset stretch at the loop's Mach
/// number is the onset stage's, [`SINGLE_LOOP_ONSET`]).
pub const SINGLE_LOOP_FREE: &[&str] = &["r0", "e2", "lev_gain"];

/// The reference set of the default single-loop fit (`resources/naca0012_stall.json`, the
/// shipped NACA 0012 set) and the table it was identified on (`resources/naca0012.csv`).
pub fn reference() -> (StallParams, AirfoilTable) {
    let set: StallParams =
        serde_json::from_str(include_str!("../../resources/naca0012_stall.json"))
            .expect("the shipped stall set parses");
    let table =
        AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
            .expect("the shipped table parses");
    (set, table)
}

/// The reference set `reference`, identified on a table with derived quantities `from`, carried
/// to a table with `to`:
///
/// - the Δ_L² terms of the filters (r2, a2, e2, e_M2) are divided by (CL_max,to/CL_max,from)²,
///   so that the filters respond the same way to the same deficiency *relative to the
///   airfoil's maximum lift* (Δ_L is in units of CL; a section with a larger CL_max stalls
///   with a proportionally larger deficiency);
/// - the vortex and pulse gains (lift per unit pitch rate) are multiplied by the ratio of the
///   lift slopes, as Beddoes–Leishman's vortex lift is a share of the circulatory lift
///   C_N^C = C_Nα α_E;
/// - the ranges in units of CL (`deficiency_limit`, `overshoot_limit_lift`) are multiplied by
///   CL_max,to/CL_max,from, so that they bound the same share of the airfoil's maximum lift;
///   the moment's overshoot range and the pitch-rate range stay (the table's moment and the
///   motion's rate are not scaled by a larger lift);
/// - rates, delays and passage times stay: they are in semichords, which is what makes them
///   transfer across reduced frequency;
/// - the Mach schedule (k_Ms, k_Md) stays: it is the low-Mach delay of the dynamic-stall
///   onset and of the stall filters relative to the static stall angle of the table at that
///   Mach number, identified over M 0.11–0.30, and one loop at one Mach number cannot
///   identify a schedule (measured: switched off, the shipped set predicts the NACA 23012A
///   loops at M 0.12 twice as badly, docs/model.md §4); the onset stage of
///   [`Problem::fit_single_loop`] refits its onset stretch at the loop's Mach number.
///
/// With these rules an airfoil whose table is the reference's with every lift coefficient
/// multiplied by c (slope and CL_max alike) gets the reference's stall lift losses and vortex
/// lift multiplied by c (tests/identify_single_loop.rs).
pub fn carry_to_table(reference: &StallParams, from: &Derived, to: &Derived) -> StallParams {
    let s = to.cl_max / from.cl_max;
    let inv_s2 = 1.0 / (s * s);
    let slope = to.lift_slope / from.lift_slope;
    StallParams {
        r2: reference.r2 * inv_s2,
        a2: reference.a2 * inv_s2,
        e2: reference.e2 * inv_s2,
        e_m2: reference.e_m2 * inv_s2,
        lev_gain: reference.lev_gain * slope,
        pulse_gain: reference.pulse_gain * slope,
        pulse_height: reference.pulse_height * slope,
        deficiency_limit: reference.deficiency_limit.map(|l| l * s),
        overshoot_limit_lift: reference.overshoot_limit_lift.map(|l| l * s),
        provenance: None,
        ..reference.clone()
    }
}

/// The onset stage of the default single-loop fit ([`Problem::fit_single_loop`]): the stall
/// onset of the events at the loop's Mach number, through the Mach schedule's stretch
/// `k_mach_stall`, fitted with [`SINGLE_LOOP_FREE`] where the schedule acts (the loop at least
/// half-way down from the reference set's `mach_hook_ref` to its `mach_hook_low`,
/// [`ONSET_STAGE_DEPTH`]). A loop whose lift and moment stall show fixes the angle
/// at which its dynamic stall sets in; the reference's onset is its own table's (the NACA 0012
/// C81 deck's) stall angle stretched for the McAlister frames, which a table measured for
/// another section at the loop's conditions does not share (docs/model.md §4).
pub const SINGLE_LOOP_ONSET: &str = "k_mach_stall";

/// How far down the reference's Mach schedule a loop must lie for the onset stage, as a share
/// of its range: M ≤ M_ref − ½(M_ref − M_low) (0.2 for the shipped set). The stage sets the
/// schedule's slope through the loop's Mach number, so near M_ref a small change of the onset
/// there rewrites the whole low-Mach schedule (measured: McAlister 9214 at M 0.292 took k_Ms to
/// its bound 6 — the onset at M 0.1 from 1.80 to 2.20 times the table's stall angle — for a
/// 1.6 % change at its own Mach number).
pub const ONSET_STAGE_DEPTH: f64 = 0.5;

/// Starts of the onset stage, as shares of the reference's stretch k_Ms: the onset is a
/// threshold, and while the loop never reaches it the cost does not change with it, so the
/// simplex needs starts on both sides of the loop's peak angle (at M 0.12 on the NACA 23012A
/// table the three put the onset at 22.7°, 17.9° and 15.5°).
pub const ONSET_STARTS: [f64; 3] = [1.0, 0.5, 0.25];

impl Problem {
    /// The default fit of one loop: the reference set carried to the loop's table at its Mach
    /// number ([`carry_to_table`], the reference table read at the reference set's
    /// `mach_hook_ref`), then [`SINGLE_LOOP_FREE`] fitted from there with a0 tied to r0 at the
    /// carried damping ratio, Nelder–Mead with one restart; `effort` scales the iterations
    /// (1 = 400 per round). Half-way down the reference's Mach schedule and below
    /// ([`ONSET_STAGE_DEPTH`]), the onset stage follows:
    /// the same constants and [`SINGLE_LOOP_ONSET`] from each of [`ONSET_STARTS`], kept if it
    /// lowers the cost by [`super::STAGE_GAIN`] (the rule of the staged fit's optional stages: a
    /// constant the loop barely needs is one it does not determine). Returns the fit, the
    /// carried start set and the names fitted.
    pub fn fit_single_loop(
        &self,
        reference: &StallParams,
        reference_table: &AirfoilTable,
        effort: f64,
        progress: &mut dyn FnMut(&str),
    ) -> Result<(Fit, StallParams, Vec<String>), Error> {
        let case = &self.cases[0];
        let from = reference_table.derived(reference.mach_hook_ref);
        let to = case.section.table.derived(case.section.mach_ref);
        let carried = carry_to_table(reference, &from, &to);
        let names = self.single_loop_names();
        let me = Problem {
            names: names.clone(),
            tied_damping: Some(carried.a0 / (2.0 * carried.r0)),
            start: carried.clone(),
            ..self.clone()
        };
        let iters = ((400.0 * effort).round() as u64).max(10);
        let fit = me.fit_from(&carried, iters, 1, progress)?;
        let depth = carried.mach_hook_ref - case.section.mach_ref.abs();
        let deep_enough =
            depth >= ONSET_STAGE_DEPTH * (carried.mach_hook_ref - carried.mach_hook_low);
        if !deep_enough || carried.k_mach_stall <= 0.0 {
            return Ok((fit, carried, names));
        }
        let mut with_onset = names.clone();
        with_onset.push(SINGLE_LOOP_ONSET.to_string());
        let onset = Problem {
            names: with_onset.clone(),
            ..me
        };
        let starts: Vec<StallParams> = ONSET_STARTS
            .iter()
            .map(|share| StallParams {
                k_mach_stall: carried.k_mach_stall * share,
                ..fit.params.clone()
            })
            .collect();
        let mut evaluations = fit.evaluations;
        let mut best = fit;
        let kept = optional_stage(
            &onset,
            &starts,
            iters,
            1,
            &mut best,
            ("onset stage", SINGLE_LOOP_ONSET),
            &mut evaluations,
            progress,
            |_| {},
        )?;
        let fitted = if kept { with_onset } else { names };
        Ok((
            Fit {
                evaluations,
                ..best
            },
            carried,
            fitted,
        ))
    }

    /// The names the default single-loop fit fits (for the provenance record).
    pub fn single_loop_names(&self) -> Vec<String> {
        let moment = self.fits_moment();
        SINGLE_LOOP_FREE
            .iter()
            .filter(|n| moment || !MOMENT_ONLY.contains(n))
            .map(|n| n.to_string())
            .collect()
    }
}
