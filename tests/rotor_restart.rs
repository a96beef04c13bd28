//! The integrator's restart when the inputs change at a communication point (docs/model.md §6):
//! a 2° collective step, stepped at the default 4° against a 0.25° reference, in hover and at
//! μ 0.23 with the FMU defaults (Peters–He 15, full stall model, radial coupling). The thrust error
//! over the two revolutions after the step, as a fraction of the thrust change the step causes,
//! must stay within what the Heun restart achieved (0.046 % hover, 0.555 % μ 0.23 measured here;
//! 0.1 % / 0.6 % at first) — the bounds are set just above those figures. The shifted-history
//! restart the integrator uses (one evaluation with the new inputs) measured 0.027 % / 0.553 %. Run with `--nocapture` for the numbers.

mod common;

use rotor_airloads::rotor::{NasaLangleyTest, Rotor, RotorInputs, RotorOutputs};
use std::f64::consts::PI;

fn rotor(max_step_deg: f64) -> Rotor {
    let mut p = common::fmu_default_params(20);
    p.max_azimuth_step = max_step_deg.to_radians();
    Rotor::new(p, common::naca0012())
}

/// Thrust at every communication point (rev/96, one internal step each at 4°): one revolution
/// before the step, two after.
fn thrust_history(r: &Rotor, before: RotorInputs, after: RotorInputs) -> Vec<f64> {
    thrust_of(r, |k| if k < 2 * 96 { before } else { after })
}

/// Thrust at every communication point (rev/96) from the second revolution to the fourth, with
/// the inputs `inputs(k)` held over communication step k.
fn thrust_of(r: &Rotor, inputs: impl Fn(usize) -> RotorInputs) -> Vec<f64> {
    let before = inputs(0);
    let mut ws = r.workspace();
    let mut st = r.initial_state(&before, 0.0, &mut ws);
    let mut out = RotorOutputs::default();
    let h = 2.0 * PI / before.omega / 96.0;
    let mut t = Vec::new();
    for k in 0..4 * 96 {
        let inp = inputs(k);
        r.advance(&inp, &mut st, h, &mut ws).unwrap();
        r.outputs(&inp, &st, &mut ws, &mut out);
        if k >= 96 {
            t.push(out.totals.thrust);
        }
    }
    t
}

/// (error before the step, error after it): the largest difference of the blade-passage means
/// (quarter revolutions, which remove the 4/rev that both runs carry) of the thrust, as a
/// fraction of the step's thrust change (revolution means of the reference before the step and
/// over the last revolution).
fn restart_error(before: RotorInputs) -> (f64, f64) {
    let after = RotorInputs {
        collective: before.collective + 2f64.to_radians(),
        ..before
    };
    let coarse = thrust_history(&rotor(4.0), before, after);
    let fine = thrust_history(&rotor(0.25), before, after);
    let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
    let change = mean(&fine[192..288]) - mean(&fine[0..96]);
    let worst = |a: usize, b: usize| {
        (a..b)
            .map(|p| {
                (mean(&coarse[24 * p..24 * (p + 1)]) - mean(&fine[24 * p..24 * (p + 1)])).abs()
            })
            .fold(0.0, f64::max)
            / change.abs()
    };
    (worst(0, 4), worst(4, 12))
}

#[test]
fn collective_step_restart_keeps_the_response_accurate() {
    let hover = RotorInputs::default();
    let forward = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023);
    for (name, inp, bound) in [("hover", hover, 0.002), ("mu 0.23", forward, 0.007)] {
        let (pre, post) = restart_error(inp);
        println!(
            "{name}: 2 deg collective step, 4 deg steps against 0.25 deg: thrust error {:.3} % of \
             the response after the step ({:.3} % before it)",
            100.0 * post,
            100.0 * pre
        );
        assert!(post < bound, "{name}: {post}");
    }
}

/// Inputs that change at every communication point (the benchmark's collective sinusoid,
/// 0.57° amplitude, period 21 communication steps): the restart runs at every step, so the
/// integrator is effectively the restart method. The thrust at 4° steps stays within 0.3 % of
/// the 0.25° reference's thrust range (peak to peak): the shifted-history restart measured
/// 0.23 %, the Heun restart before it 0.14 %; the other one-evaluation restarts measured
/// gave 1.0 % (explicit Euler, first order when every step restarts) and 0.55 % (Adams–Bashforth
/// carrying the unshifted history across the change, 0.9 % on the collective step above).
#[test]
fn inputs_changing_every_step_stay_accurate() {
    let base = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023);
    let inputs = |k: usize| RotorInputs {
        collective: base.collective + 0.01 * (0.3 * k as f64).sin(),
        ..base
    };
    let coarse = thrust_of(&rotor(4.0), inputs);
    let fine = thrust_of(&rotor(0.25), inputs);
    let range = fine.iter().cloned().fold(f64::MIN, f64::max)
        - fine.iter().cloned().fold(f64::MAX, f64::min);
    let worst = coarse
        .iter()
        .zip(&fine)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!(
        "collective changing every step: worst thrust error {:.3} % of the oscillation",
        100.0 * worst / range
    );
    assert!(worst / range < 0.003, "{}", worst / range);
}
