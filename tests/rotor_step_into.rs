//! The rotor's out-of-place step (`Rotor::advance_into`, the FMU's step from its state of record
//! into a scratch state): it reads nothing of the state it writes into, and leaves the state it
//! steps from as it was.

mod common;

use rotor_airloads::rotor::inflow::{InflowModel, PetersHe};
use rotor_airloads::rotor::{Rotor, RotorInputs, RotorParams, RotorState};
use std::f64::consts::PI;

/// The out-of-place step reads nothing of the state it writes into: stepping into a fresh
/// state, into one left over from another run (other lengths, other values) and into one
/// filled with NaN gives the same bits, over single and several internal steps a
/// communication step (the two buffers alternate), the Heun start, the collective changed at
/// some communication points (the shifted history) and the stall layer with pulses, the
/// leading-edge vortex and the convected vortex moving. The state stepped from is left as it
/// was, also when the step fails.
#[test]
fn a_step_into_a_state_reads_nothing_of_it() {
    let r = {
        let mut p = RotorParams::nasa_langley(4, 20);
        p.inflow = InflowModel::PetersHe(PetersHe::new(4));
        p.stall =
            Some(serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap());
        Rotor::new(p, common::naca0012())
    };
    let inp0 = RotorInputs::high_thrust_pitch_law();
    let rev = 2.0 * PI / inp0.omega;
    let mut ws = r.workspace();
    let s0 = r.initial_state(&inp0, 0.0, &mut ws);
    // Left over from another rotor's run: other lengths, other values.
    let leftover = {
        let other = Rotor::new(RotorParams::nasa_langley(4, 10), common::naca0012());
        let mut w = other.workspace();
        let mut s = other.initial_state(&RotorInputs::default(), 0.0, &mut w);
        other
            .advance(&RotorInputs::default(), &mut s, 0.01, &mut w)
            .unwrap();
        s
    };
    let poisoned = |s: &RotorState| {
        let mut p = s.clone();
        for v in
            p.x.iter_mut()
                .chain(&mut p.stall)
                .chain(&mut p.vortex)
                .chain(&mut p.lev)
                .chain(&mut p.history.rate)
        {
            *v = f64::NAN;
        }
        p.events.iter_mut().for_each(|e| e.pulse_clock = f64::NAN);
        p.history.dt = f64::NAN;
        p
    };
    let mut ws_ref = ws.clone();
    let mut reference = s0.clone();
    let mut current = s0.clone();
    let mut inp = inp0;
    for k in 0..120 {
        if k % 7 == 3 {
            inp.collective = inp0.collective + 0.01 * (0.3 * k as f64).sin();
        }
        // Every fifth communication step spans three internal steps' worth of azimuth.
        let h = if k % 5 == 4 { rev / 30.0 } else { rev / 90.0 };
        r.advance(&inp, &mut reference, h, &mut ws_ref).unwrap();
        let before = format!("{current:?}");
        let mut results = Vec::new();
        for into in [RotorState::default(), leftover.clone(), poisoned(&current)] {
            let (mut into, mut w) = (into, ws.clone());
            r.advance_into(&inp, &current, &mut into, h, &mut w)
                .unwrap();
            results.push(format!("{into:?}"));
        }
        assert_eq!(
            format!("{current:?}"),
            before,
            "step {k}: the start state moved"
        );
        assert_eq!(
            results[0], results[1],
            "step {k}: a leftover state's contents were read"
        );
        assert_eq!(
            results[0], results[2],
            "step {k}: a poisoned state's contents were read"
        );
        assert_eq!(
            results[0],
            format!("{reference:?}"),
            "step {k}: not Rotor::advance's step"
        );
        let mut next = RotorState::default();
        r.advance_into(&inp, &current, &mut next, h, &mut ws)
            .unwrap();
        current = next;
    }
    assert!(
        current.events.iter().any(|e| e.pulses > 0),
        "no secondary pulse"
    );
    assert!(
        current.lev.iter().any(|&v| v != 0.0),
        "no leading-edge vortex"
    );
    assert!(
        current.vortex.iter().any(|&v| v != 0.0),
        "no convected vortex"
    );
    // A failing step leaves the state stepped from as it was.
    let mut bad = current.clone();
    bad.x[r.layout.inflow + 2] = f64::NAN;
    let before = format!("{bad:?}");
    let mut into = RotorState::default();
    assert!(r
        .advance_into(&inp, &bad, &mut into, rev / 90.0, &mut ws)
        .is_err());
    assert_eq!(format!("{bad:?}"), before);
}

/// The earlier names of the step (`advance_in_place`, `advance_in_place_vouched`) step the
/// state they are given as `advance` and `advance_into_vouched` do, bit for bit.
#[test]
#[allow(deprecated)]
fn the_earlier_step_names_make_the_same_step() {
    let r = Rotor::new(RotorParams::nasa_langley(4, 10), common::naca0012());
    let inp = RotorInputs::high_thrust_pitch_law();
    let h = 2.0 * PI / inp.omega / 90.0;
    let (mut wa, mut wb) = (r.workspace(), r.workspace());
    let mut a = r.initial_state(&inp, 0.0, &mut wa);
    let mut b = r.initial_state(&inp, 0.0, &mut wb);
    let mut out = rotor_airloads::rotor::RotorOutputs::default();
    for k in 0..40 {
        if k % 2 == 0 {
            r.advance(&inp, &mut a, h, &mut wa).unwrap();
            r.advance_in_place(&inp, &mut b, h, &mut wb).unwrap();
        } else {
            // Both vouch for the state the outputs were just read at.
            r.outputs(&inp, &a, &mut wa, &mut out);
            r.outputs(&inp, &b, &mut wb, &mut out);
            let mut next = RotorState::default();
            r.advance_into_vouched(&inp, &a, &mut next, h, &mut wa)
                .unwrap();
            a = next;
            r.advance_in_place_vouched(&inp, &mut b, h, &mut wb)
                .unwrap();
        }
        assert_eq!(format!("{a:?}"), format!("{b:?}"), "step {k}");
    }
}
