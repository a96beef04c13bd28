//! Unit tests of the stall layer against analytic solutions and fine integration.

use super::*;
use crate::integrate::{rk4_step, Rk4Buffers};

/// The exact step agrees with fine RK4 on the same linear system, for damped, oscillatory
/// and critically damped cases and for a step 100 times the filter time scale.
#[test]
fn exact_pair_matches_fine_integration() {
    for (r, a) in [(0.04, 0.25), (1.0, 0.1), (0.25, 1.0), (50.0, 2.0)] {
        let (g0, s0, h) = (0.7, -0.2, 3.0);
        let (mut g, mut s) = (g0, s0);
        let n = 300_000;
        let dt = h / n as f64;
        for _ in 0..n {
            let f = |g: f64, s: f64| (s, -r * g - a * s);
            let k1 = f(g, s);
            let k2 = f(g + 0.5 * dt * k1.0, s + 0.5 * dt * k1.1);
            let k3 = f(g + 0.5 * dt * k2.0, s + 0.5 * dt * k2.1);
            let k4 = f(g + dt * k3.0, s + dt * k3.1);
            g += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            s += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        let (ge, se) = exact_pair(g0, s0, r, a, h);
        assert!(
            (ge - g).abs() < 1e-9 && (se - s).abs() < 1e-9,
            "r={r} a={a}: {ge} {g}; {se} {s}"
        );
    }
    let (g, s) = exact_pair(1.0, 0.0, 1e4, 100.0, 50.0);
    assert!(g.abs() < 1e-12 && s.abs() < 1e-12, "stiff decay");
}

/// One RK4 step of the primary and secondary filters at constant inputs (u = 1).
fn rk4(p: &StallParams, x: &mut [f64; 6], d: Deficiency, f_s: f64, h: f64) {
    let mut buf = Rk4Buffers::new(6);
    rk4_step(x, 0.0, h, &mut buf, |_, x, dx| {
        p.rhs(x, d, f_s, 1.0, 0.0, 1.0, dx)
    });
}

fn step_response(w: f64, z: f64, t: f64) -> f64 {
    let wd = w * (1.0 - z * z).sqrt();
    1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin())
}

/// §9.3: a step in Δ_L with constant coefficients (e = 0, u = 1) gives the textbook
/// second-order step response with ω = √r, ζ = a/(2√r); the secondary filter likewise with
/// ω_s, ζ_s for a step in F_s.
#[test]
fn step_responses_are_second_order() {
    let p = StallParams {
        e2: 0.0,
        e_m2: 0.0,
        r2: 0.0,
        a2: 0.0,
        ..StallParams::default()
    };
    let d = Deficiency {
        lift: 0.5,
        moment: 0.0,
    };
    let mut x = [0.0; 6];
    let h = 1e-3;
    for n in 1..=30_000 {
        rk4(&p, &mut x, d, -0.4, h);
        let t = n as f64 * h;
        if n % 5000 == 0 {
            let want = 0.5 * step_response(p.r0, p.a0 / (2.0 * p.r0), t);
            assert!((x[0] - want).abs() < 1e-9, "t={t}: {} vs {want}", x[0]);
            let want_s = -0.4 * step_response(p.pulse_omega, p.pulse_zeta, t);
            assert!((x[4] - want_s).abs() < 1e-9, "t={t}: {} vs {want_s}", x[4]);
        }
    }
}

/// With constant Δ the quasi-static state is an equilibrium.
#[test]
fn quasi_static_state_is_an_equilibrium() {
    let p = StallParams::default();
    let d = Deficiency {
        lift: 0.8,
        moment: 0.1,
    };
    let mut x = [0.0; 6];
    p.quasi_static_state(d, 1.3, &mut x);
    let mut dx = [1.0; 6];
    p.rhs(&x, d, 0.0, 1.3, 0.0, 1.0, &mut dx);
    assert!(dx.iter().all(|v| v.abs() < 1e-14), "{dx:?}");
}

/// The pulse fires only at or above the critical rate; the hysteresis latch only below q_up,
/// with the linear weight in between.
#[test]
fn events_follow_the_critical_rates() {
    let p = StallParams {
        pulse_height: -0.5,
        hysteresis_deg: 2.0,
        ..StallParams::default()
    };
    let ss = 13f64.to_radians();
    for (q, pulse, hyst, w) in [
        (0.02, true, false, 0.0),
        (0.005, false, true, 0.625),
        (0.001, false, true, 1.0),
    ] {
        let mut ev = StallEvents::default();
        p.update_events(&mut ev, 0.0, ss - 0.01, q, ss);
        p.update_events(&mut ev, 1.0, ss + 0.01, q, ss);
        assert_eq!(ev.pulses > 0, pulse, "q={q}");
        assert_eq!(ev.hyst_on, hyst, "q={q}");
        assert!((ev.hyst_weight - w).abs() < 1e-12, "q={q}");
        assert_eq!(p.pulse(&ev, 2.0) != 0.0, pulse);
        // Shift on the downstroke only.
        assert_eq!(p.hysteresis_shift(&ev, 0.01), 0.0);
        assert!((p.hysteresis_shift(&ev, -0.01) - w * 2f64.to_radians()).abs() < 1e-15);
    }
}

/// The pulse's force is continuous in the pitch rate at the crossing: nothing at q_crit,
/// in proportion to q* − q_crit across the onset band, the full h_s + K(q* − q_crit) above
/// it; no pulse below q_crit.
#[test]
fn pulse_force_is_continuous_in_the_rate() {
    let p = StallParams {
        pulse_height: -0.4,
        pulse_gain: 3.0,
        q_crit: 0.01,
        pulse_onset_band: 0.004,
        ..StallParams::default()
    };
    let ss = 13f64.to_radians();
    let force = |q: f64| {
        let mut ev = StallEvents::default();
        p.update_events(&mut ev, 0.0, ss - 0.01, q, ss);
        p.update_events(&mut ev, 1.0, ss + 0.01, q, ss);
        if ev.pulses > 0 {
            ev.pulse_force
        } else {
            0.0
        }
    };
    assert_eq!(force(0.0099), 0.0);
    assert!(force(0.01).abs() < 1e-15);
    // Half-way across the band: half the height, the gain term at its excess.
    let half = force(0.012);
    assert!((half - (-0.2 + 3.0 * 0.002)).abs() < 1e-12, "{half}");
    let full = force(0.02);
    assert!((full - (-0.4 + 3.0 * 0.01)).abs() < 1e-12, "{full}");
    // No jump anywhere: a rate step of 1e-7 changes the force by at most the band's slope
    // h_s/Δq plus K, times 1e-7 (1e-5 here).
    let mut q = 0.0095;
    while q < 0.016 {
        assert!((force(q + 1e-7) - force(q)).abs() < 1.1e-5, "q* {q}");
        q += 1e-5;
    }
}

/// The vortex filter is the textbook second-order step response to F_v while the vortex is
/// over the chord (ω_v, ζ_v), and its centre of pressure follows ½ lev_cp (1 − cos πξ/T_vl).
#[test]
fn vortex_step_response_and_centre_of_pressure() {
    let p = StallParams {
        lev: true,
        lev_gain: 40.0,
        lev_delay: 0.0,
        lev_length: 1e9,
        lev_omega: 0.8,
        lev_zeta: 0.6,
        lev_cp: 0.4,
        ..StallParams::default()
    };
    let mut x = [0.0; N_LEV];
    p.lev_rest(&mut x);
    p.lev_onset(&mut x, 0.01);
    assert_eq!(x[3], 0.4);
    let h = 1e-3;
    let mut buf = Rk4Buffers::new(N_LEV);
    for n in 1..=20_000 {
        // RK4 on the vortex states (u = 1).
        rk4_step(&mut x, 0.0, h, &mut buf, |_, x, d| {
            p.lev_rhs(x, 1.0, 1.0, d)
        });
        if n % 5000 == 0 {
            let want = 0.4 * step_response(0.8, 0.6, n as f64 * h);
            assert!((x[0] - want).abs() < 1e-9, "{} vs {want}", x[0]);
        }
    }
    let q = StallParams {
        lev_length: 8.0,
        ..p.clone()
    };
    let (l, m) = q.lev_loads(&[0.5, 0.0, 4.0, 0.4]);
    assert!(
        (l - 0.5).abs() < 1e-15 && (m + 0.5 * 0.2).abs() < 1e-15,
        "{l} {m}"
    );
    let (_, m_end) = q.lev_loads(&[0.5, 0.0, 20.0, 0.4]);
    assert!((m_end + 0.5 * 0.4).abs() < 1e-15);
}

/// The vortex forcing builds up smoothly: the window is C¹ (value and slope continuous at
/// the crossing ξ = −T_d and at ξ = 0), so the vortex lift's second derivative
/// Γ_v'' = ω²(F w − Γ_v) − 2ζω Γ_v' is continuous: no corner in the lift. The earlier step
/// window made Γ_v'' jump by ω² F at ξ = 0 (here 0.81 · 0.6 = 0.49).
#[test]
fn vortex_forcing_builds_up_without_a_jump() {
    let p = StallParams {
        lev: true,
        lev_gain: 30.0,
        lev_delay: 5.0,
        lev_length: 6.0,
        lev_omega: 0.9,
        lev_zeta: 0.7,
        ..StallParams::default()
    };
    let eps = 1e-7;
    for edge in [-5.0, 0.0] {
        let (below, above) = (p.lev_window(edge - eps), p.lev_window(edge + eps));
        assert!((above - below).abs() < 1e-6, "{edge}: {below} {above}");
        let slope = |x: f64| (p.lev_window(x + eps) - p.lev_window(x - eps)) / (2.0 * eps);
        assert!(slope(edge - 2e-4).abs() < 1e-3 && slope(edge + 2e-4).abs() < 1e-3);
    }
    assert_eq!(p.lev_window(-2.5), 0.5);
    // Along a vortex passage at u = 1: the largest change of Γ_v'' over one step of 1e-3.
    let mut x = [0.0; N_LEV];
    p.lev_rest(&mut x);
    p.lev_onset(&mut x, 0.02);
    let h = 1e-3;
    let mut prev: Option<f64> = None;
    let mut jump: f64 = 0.0;
    while x[2] < 5.5 {
        let mut d = [0.0; N_LEV];
        p.lev_rhs(&x, 1.0, 1.0, &mut d);
        if let Some(q) = prev {
            jump = jump.max((d[1] - q).abs());
        }
        prev = Some(d[1]);
        p.lev_advance_exact(&mut x, h, 1.0);
    }
    // Smooth: Γ_v''' is bounded (≈ ω² F · 1.5/T_d), so a step of 1e-3 changes Γ_v'' by ~1e-4.
    assert!(jump < 1e-3, "{jump}");
}

/// The exact vortex step over a distance that spans the delay, the passage and the decay
/// agrees with fine RK4 of the vortex right-hand side.
#[test]
fn vortex_exact_step_matches_fine_integration() {
    let p = StallParams {
        lev: true,
        lev_gain: 30.0,
        lev_delay: 1.5,
        lev_length: 4.0,
        lev_omega: 0.9,
        lev_zeta: 0.7,
        ..StallParams::default()
    };
    let mut exact = [0.0; N_LEV];
    p.lev_rest(&mut exact);
    p.lev_onset(&mut exact, 0.02);
    let mut fine = exact;
    p.lev_advance_exact(&mut exact, 9.0, 1.3);
    let n = 900_000;
    let h = 9.0 / n as f64;
    let mut buf = Rk4Buffers::new(N_LEV);
    for _ in 0..n {
        // RK4 at a fixed step (the forcing switches at the window edges, inside a step).
        rk4_step(&mut fine, 0.0, h, &mut buf, |_, x, d| {
            p.lev_rhs(x, 1.0, 1.3, d)
        });
    }
    // RK4 with the clock crossing the window edges inside a sub-step: first order there,
    // O(h) = 1e-5.
    for i in 0..N_LEV {
        assert!(
            (exact[i] - fine[i]).abs() < 1e-4,
            "{i}: {exact:?} vs {fine:?}"
        );
    }
    assert_eq!(exact[2], 4.0);
    assert!(exact[0] > 0.1, "{exact:?}");
}

/// The vortex's forcing is continuous in the motion where a stall crossing appears or moves
/// from one step to the next (`lev_onset_deg` > 0): a crossing seen with α_eff only 10⁻¹² rad
/// past α_ss starts nothing measurable, and a crossing first seen one step earlier (a tiny
/// excess at a rate r₁) ends, after the next step (excess e₂ at rate r₂), with the F_v of the
/// crossing seen at that next step, lev_gain · r₂ · e₂/Δα_v, up to what the tiny excess gathered. At full strength
/// from the crossing on (`lev_onset_deg` 0) the two differ by lev_gain (r₁ − r₂): the jump.
#[test]
fn vortex_forcing_is_the_same_whichever_step_sees_the_crossing() {
    let gathered = StallParams {
        lev: true,
        lev_gain: 17.0,
        lev_delay: 4.0,
        lev_length: 3.0,
        lev_onset_deg: 0.25,
        ..StallParams::default()
    };
    let (r1, r2, e2) = (0.02, 0.015, 0.002);
    let forcing = |p: &StallParams, early: bool| {
        let mut x = [0.0; N_LEV];
        p.lev_rest(&mut x);
        let mut ev = StallEvents::default();
        if early {
            ev.q_star = r1;
            p.lev_start(&mut x, &mut ev, 1e-12, r1);
            p.lev_grow(&mut x, &mut ev, e2, r2);
        } else {
            ev.q_star = r2;
            p.lev_start(&mut x, &mut ev, e2, r2);
        }
        x[3]
    };
    let full = 17.0 * r2 * e2 / 0.25f64.to_radians();
    assert!((forcing(&gathered, false) - full).abs() < 1e-15);
    // The early sighting differs by lev_gain (r₁ − r₂) · 10⁻¹²/Δα_v = 2·10⁻¹¹: what its first,
    // tiny excess gathered at r₁; it vanishes with that excess.
    assert!((forcing(&gathered, true) - full).abs() < 3e-11);
    let mut x = [0.0; N_LEV];
    gathered.lev_rest(&mut x);
    let mut ev = StallEvents {
        q_star: r1,
        ..StallEvents::default()
    };
    gathered.lev_start(&mut x, &mut ev, 1e-12, r1);
    assert!(x[3] < 1e-9);
    let at_once = StallParams {
        lev_onset_deg: 0.0,
        ..gathered.clone()
    };
    let jump = forcing(&at_once, true) - forcing(&at_once, false);
    assert!((jump - 17.0 * (r1 - r2)).abs() < 1e-12, "{jump}");
}
