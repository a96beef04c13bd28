//! Well-posedness of the stall layer (docs/model.md §3): for random static tables and random
//! parameter sets inside the identification bounds (`identify::FITTABLE`, a0 through the
//! damping-ratio bounds), the section model
//! (a) tends to the static table as k → 0 (first-order convergence: the filter lag and the
//!     E-forcing response are both proportional to the pitch rate), and
//! (b) returns to the attached-flow model once the flow has been attached for 40 semichords,
//!     whatever the stall did before (the attached-flow eigenvalues of the filters are bounded
//!     away from zero by the bounds: decay rate ≥ 0.1 per semichord — ζ_0 = 0.5 at r_0 = 0.2 —,
//!     envelope e^{−0.1·40}/√(1 − 0.25) = 0.021 after 40 semichords).

use proptest::prelude::*;
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::identify::{attached_decay_rate, bounds_in, set_param, FITTABLE};
use rotor_airloads::section::oscillating::{run, Motion};
use rotor_airloads::section::{Section, StallParams};

/// A random static table: CL exactly linear (slope s, zero-lift angle α0) up to α_lin, a
/// rounded top to CL_max at α_ss, a drop of `drop` over `drop_width` degrees, then a flat
/// post-stall plateau falling slowly towards 90°; CM = C_M0 exactly in attached flow, with a
/// nose-down break of `dm` starting at α_ss + `dm_lag`. Symmetric treatment on the negative
/// side is a plain mirror of the linear part (not visited by the motions).
#[derive(Debug, Clone)]
struct RandomTable {
    alpha0: f64,
    slope: f64,
    alpha_lin: f64,
    rounding: f64,
    drop: f64,
    drop_width: f64,
    cm0: f64,
    dm: f64,
    dm_lag: f64,
}

impl RandomTable {
    fn alpha_ss(&self) -> f64 {
        self.alpha_lin + self.rounding
    }

    fn cl_cm(&self, a: f64) -> (f64, f64) {
        let lin = |a: f64| self.slope * (a - self.alpha0).to_radians();
        let ss = self.alpha_ss();
        let cl_top = lin(self.alpha_lin) + 0.5 * lin(ss) - 0.5 * lin(self.alpha_lin);
        let cl = if a <= self.alpha_lin {
            lin(a)
        } else if a <= ss {
            // Half the linear rise over the rounding: CL keeps growing, more slowly.
            let f = (a - self.alpha_lin) / self.rounding;
            lin(self.alpha_lin) + 0.5 * f * (lin(ss) - lin(self.alpha_lin))
        } else if a <= ss + self.drop_width {
            cl_top - self.drop * (a - ss) / self.drop_width
        } else {
            (cl_top - self.drop) * (1.0 - 0.4 * ((a - ss - self.drop_width) / 60.0).min(1.0))
        };
        let cm_break = ss + self.dm_lag;
        let cm = if a <= cm_break {
            self.cm0
        } else {
            self.cm0 - self.dm * ((a - cm_break) / 6.0).min(1.0)
        };
        (cl, cm)
    }

    fn table(&self) -> AirfoilTable {
        let mut text = String::from("alpha_deg,CL,CD,CM\n");
        let mut angles: Vec<f64> = vec![-180.0, -90.0, -40.0, -20.0];
        angles.extend((-12..=40).map(|a| a as f64));
        angles.extend([
            self.alpha_lin,
            self.alpha_ss(),
            self.alpha_ss() + self.drop_width,
        ]);
        angles.extend([50.0, 70.0, 90.0, 180.0]);
        angles.sort_by(f64::total_cmp);
        angles.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
        for a in angles {
            let (cl, cm) = if a < -12.0 {
                // Far negative side: a plateau (never visited here).
                let (c, m) = self.cl_cm(-12.0);
                (c * (1.0 - (a + 12.0) / -168.0), m)
            } else if a > 90.0 {
                (0.0, self.cm0 - self.dm)
            } else {
                self.cl_cm(a)
            };
            text += &format!(
                "{a},{cl},{},{cm}\n",
                0.01 + 0.5 * (a.to_radians().sin()).powi(2)
            );
        }
        AirfoilTable::from_str("random.csv", &text).unwrap()
    }
}

fn random_table() -> impl Strategy<Value = RandomTable> {
    (
        -4.0f64..1.0,
        5.0f64..6.8,
        7.0f64..12.0,
        1.0f64..5.0,
        (0.2f64..1.0, 0.5f64..4.0),
        (-0.1f64..0.02, 0.05f64..0.4, -2.0f64..3.0),
    )
        .prop_map(
            |(alpha0, slope, alpha_lin, rounding, (drop, drop_width), (cm0, dm, dm_lag))| {
                // The post-stall drop is at most 0.6 per degree: steeper than every static
                // table in data/ (the steepest, NACA TN 3361, falls 0.35 per degree; the C81
                // deck 0.14, the Glasgow polar 0.22, LS417 0.29). A near-cliff makes the
                // first-order quasi-static statement of (a) hold only at far smaller k.
                let drop_width = drop_width.max(drop / 0.6);
                RandomTable {
                    alpha0,
                    slope,
                    alpha_lin,
                    rounding,
                    drop,
                    drop_width,
                    cm0,
                    dm,
                    dm_lag,
                }
            },
        )
}

/// Every fittable parameter drawn uniformly inside its bounds (a0 last, its bounds follow r0).
fn random_params(features: bool) -> impl Strategy<Value = StallParams> {
    prop::collection::vec(0.0f64..=1.0, FITTABLE.len()).prop_map(move |u| {
        let mut p = StallParams {
            secondary_stall: features,
            hysteresis: features,
            lev: features,
            ..StallParams::default()
        };
        for pass in 0..2 {
            for ((name, _, _), f) in FITTABLE.iter().zip(&u) {
                if (*name == "a0") != (pass == 1) {
                    continue;
                }
                let (lo, hi) = bounds_in(&p, name);
                set_param(&mut p, name, lo + f * (hi - lo));
            }
        }
        p
    })
}

fn section(t: &RandomTable, p: Option<StallParams>) -> Section {
    let mut s = Section::from_table(t.table(), 0.0, 0.25, 4);
    s.stall = p;
    s
}

/// Largest |model − static| of CL and CM over the last cycle of a slow pitch cycle.
fn quasi_static_departure(t: &RandomTable, p: &StallParams, m: &Motion) -> (f64, f64) {
    let spc = 360;
    let rows = run(&section(t, Some(p.clone())), m, 2, spc);
    rows[spc..].iter().fold((0.0f64, 0.0f64), |acc, r| {
        (
            acc.0.max((r.cl - r.cl_static).abs()),
            acc.1.max((r.cm - r.cm_static).abs()),
        )
    })
}

proptest! {
    // 32 cases in CI; PROPTEST_CASES=N for a longer search.
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(32),
        ..ProptestConfig::default()
    })]

    /// (a) Quasi-static limit: the departure from the table falls at least linearly with k
    /// (k → k/4 in the first-order range, see below: ratio ≤ 0.4 where first order gives 0.25; the margin covers the
    /// table's kinks, which the look-up crosses at a k-dependent phase). The constant of that
    /// first-order term is the filters' lag, (|e| Δ² + a)/r semichords times the table's slope
    /// times the pitch rate: large for steep post-stall drops and |e| near its bound (a 0.8
    /// drop over 0.5° still departs by 0.7 at k = 0.001), so no absolute bound is asserted.
    /// The rate-triggered [R] events (secondary pulse, static hysteresis, vortex) are off: by
    /// design they are not quasi-static (tests/stall_behaviour.rs).
    #[test]
    fn quasi_static_limit_for_any_bounded_set(t in random_table(), p in random_params(false),
                                             over in 2.0f64..8.0, amp in 8.0f64..14.0) {
        let mean = t.alpha_ss() + over - 0.5 * amp;
        // First order holds once the lag L = (|e| Δ² + a)/r semichords times the pitch rate
        // (k·amp per semichord) is small against the width of the steepest feature of the
        // table (the post-stall drop); before that the departure saturates at the drop and
        // falls slower than k. Take the larger k so that L·k·amp is at most a tenth of the drop
        // width, within [0.001, 0.004] (0.004 for most tables), then a quarter of it.
        let deficiency = t.alpha_lin + t.rounding + t.drop_width;
        let lin = |a: f64| t.slope * (a - t.alpha0).to_radians();
        let delta = (lin(deficiency) - t.cl_cm(deficiency).0).abs();
        let lag = (p.e2.abs().max(p.e_m2.abs()) * delta * delta + p.a0) / p.r0;
        let k1 = (0.1 * t.drop_width.to_radians() / (lag * amp.to_radians())).clamp(0.001, 0.004);
        let slow = Motion::pitch(mean.to_radians(), amp.to_radians(), k1);
        let slower = Motion { k: 0.25 * k1, ..slow };
        let (l1, m1) = quasi_static_departure(&t, &p, &slow);
        let (l2, m2) = quasi_static_departure(&t, &p, &slower);
        prop_assert!(l2 <= 0.4 * l1 + 2e-3 && m2 <= 0.4 * m1 + 1e-3,
            "CL {l1:.4} -> {l2:.4}, CM {m1:.4} -> {m2:.4}; {t:?} {p:?}");
    }

    /// (b) Return to the attached model after reattachment, every feature on (pulse,
    /// hysteresis, leading-edge vortex): once α_eff has been below α_lin − Δα_hys (where the table is exactly linear
    /// and C_M = C_M0, so both deficiencies vanish) for 40 semichords, CL and CM equal the
    /// stall-free run within 5 % of the cycle's largest lift deficiency (plus 0.005) — the
    /// slowest attached-flow mode (ζ_0 = 0.5, decay 0.1 per semichord) has an envelope
    /// e^{−0.1·40}/√(1 − ζ²) = 0.021 then, leaving room for the deficiency's own tail.
    #[test]
    fn returns_to_the_attached_model_after_reattachment(t in random_table(), p in random_params(true),
                                                       over in 3.0f64..12.0, k in 0.02f64..0.05) {
        prop_assert!(attached_decay_rate(&p) >= 0.1 - 1e-12, "{p:?}");
        // Down to 14° below the linear limit, so that the attached part of the cycle is long.
        let low = t.alpha_lin - 14.0;
        let high = t.alpha_ss() + over;
        let m = Motion::pitch((0.5 * (low + high)).to_radians(), (0.5 * (high - low)).to_radians(), k);
        let spc = 720;
        let cycles = 3;
        let stalled = run(&section(&t, Some(p.clone())), &m, cycles, spc);
        let attached = run(&section(&t, None), &m, cycles, spc);
        let from = (cycles - 1) * spc;
        let dtau = stalled[1].tau - stalled[0].tau;
        let lin = (t.alpha_lin - p.hysteresis_deg).to_radians();
        let dl_max = stalled[from..].iter().map(|r| {
            let st = 2.0 * std::f64::consts::PI * (t.slope / (2.0 * std::f64::consts::PI))
                * (r.alpha_eff - t.alpha0.to_radians());
            (st - t.cl_cm(r.alpha_eff.to_degrees()).0).abs()
        }).fold(0.0f64, f64::max);
        let tol = 0.05 * dl_max + 0.005;
        let mut attached_for = 0.0;
        let mut checked = 0;
        for i in (cycles - 2) * spc..stalled.len() {
            let r = &stalled[i];
            attached_for = if r.alpha_eff < lin { attached_for + dtau } else { 0.0 };
            if i >= from && attached_for >= 40.0 {
                let a = &attached[i];
                checked += 1;
                prop_assert!((r.cl - a.cl).abs() <= tol && (r.cm - a.cm).abs() <= tol,
                    "at {:.2} deg after {attached_for:.1} semichords: CL {:.4} vs {:.4}, CM {:.4} vs {:.4} (tol {tol:.4}); {t:?} {p:?}",
                    r.alpha.to_degrees(), r.cl, a.cl, r.cm, a.cm);
            }
        }
        prop_assert!(checked > 0, "no point attached for 40 semichords (k {k})");
    }
}

/// The case that exposed the ill-posed bounds (docs/model.md §3, "Well-posedness"): the
/// parameters identified on LS417 C10m100AM14 (Re 1.0e6 polar) run at that loop's motion with
/// the Re 1.5e6 polar. With the earlier fit (r0 = 0.020 at its old bound) attached-flow CM
/// (α < 8°) left the attached model by 0.364 and reached +0.29; inside the new bounds the
/// departure is that of the filters' finite return rate a few semichords after reattachment
/// (measured 0.036), and CM stays nose-down like every tabulated CM between 0° and 30°.
#[test]
fn ls417_parameters_keep_the_attached_moment_with_the_re15_polar() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let p: StallParams = serde_json::from_str(
        &std::fs::read_to_string(root.join("docs/fits/osu_ls417_C10m100AM14.json")).unwrap(),
    )
    .unwrap();
    assert!(rotor_airloads::identify::outside_bounds(&p).is_empty());
    let table =
        AirfoilTable::from_mach_files(&[&root.join("data/osu-ls417/L417_C150_AD15_static.csv")])
            .unwrap();
    let m = Motion::pitch(14.1777f64.to_radians(), 10.8836f64.to_radians(), 0.0527);
    let spc = 360;
    let mut s = Section::from_table(table, 0.0958, 0.25, 8);
    let attached = run(&s, &m, 4, spc);
    s.stall = Some(p);
    let stalled = run(&s, &m, 4, spc);
    let (mut dep, mut cm_max) = (0.0f64, f64::MIN);
    for (r, a) in stalled[3 * spc..].iter().zip(&attached[3 * spc..]) {
        if r.alpha.to_degrees() < 8.0 {
            dep = dep.max((r.cm - a.cm).abs());
        }
        cm_max = cm_max.max(r.cm);
    }
    println!("LS417, Re 1.5e6 polar: attached-flow CM departure {dep:.4}, CM max {cm_max:.4}");
    assert!(dep < 0.06, "{dep}");
    assert!(cm_max < 0.02, "{cm_max}");
}
