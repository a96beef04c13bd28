//! The hub geometry parameters `hinge_offset` and `precone` through the FMU's C API: bad values
//! (NaN, below 0 or beyond ±20°, a hinge on the lifting blade) give fmi2Error with a log line
//! naming the parameter and change nothing; good ones fly, and an offset hinge passes a hub
//! moment an articulated centre hinge does not.

use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;

mod common;
use common::capi::Fmu;

fn set_bool(f: &Fmu, name: &str, v: bool) -> u32 {
    let vr = f.vr(name);
    fmi2SetBoolean(f.c, &vr, 1, &(v as i32))
}

/// Out-of-range and non-finite values are refused where they are set, with the name in the
/// message, and every Real keeps its value.
#[test]
fn bad_hub_values_fail_where_they_are_set_and_change_nothing() {
    for (name, v) in [
        ("hinge_offset", -0.01),
        ("hinge_offset", f64::NAN),
        ("hinge_offset", 0.95),
        ("precone", 0.5),
        ("precone", -0.5),
        ("precone", f64::NAN),
        ("precone", f64::INFINITY),
    ] {
        let f = Fmu::new("hub");
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        let before = f.all_reals();
        assert_eq!(f.set(name, v), fmi2Error, "{name} = {v}");
        let e = f.last_error();
        assert!(e.contains(name), "{name} = {v}: {e}");
        let after = f.all_reals();
        let same = before
            .iter()
            .zip(&after)
            .all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "{name} = {v} changed the instance");
    }
}

/// A hinge offset at or outboard of the root cutout (0.2 R by default) puts the hinge on the
/// lifting blade: fmi2ExitInitializationMode fails with a message naming hinge_offset and the
/// root; just inboard of it the rotor flies.
#[test]
fn a_hinge_on_the_lifting_blade_fails_at_initialisation() {
    for (e, ok) in [(0.2, false), (0.5, false), (0.19, true)] {
        let f = Fmu::new("hinge");
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        assert_eq!(set_bool(&f, "hinged_flap", true), fmi2OK);
        assert_eq!(f.set("hinge_offset", e), fmi2OK);
        if ok {
            assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
        } else {
            assert_eq!(f.exit(), fmi2Error, "e = {e}");
            let msg = f.last_error();
            assert!(
                msg.contains("hinge_offset") && msg.contains("root"),
                "e = {e}: {msg}"
            );
        }
    }
}

/// μ 0.23, articulated (no spring): with the hinge on the shaft the hub receives no moment
/// (exactly 0: the spring moments are K_β β = 0); with the hinge at 0.05 R it receives the shear
/// times the offset, of the order of e R times a blade's 1/rev lift variation (here > 1 N m,
/// the blades lift some 200 N each); with a 2° precone and no spring the flap history is the
/// flat hub's bit for bit (precone acts through the spring alone).
#[test]
fn an_offset_hinge_passes_a_hub_moment() {
    let fly = |e: f64, precone: f64| {
        let f = Fmu::new("fly");
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        assert_eq!(set_bool(&f, "hinged_flap", true), fmi2OK);
        for (n, v) in [
            ("hinge_offset", e),
            ("precone", precone),
            ("V_inf", 43.86),
            ("shaft_angle", (-3.04f64).to_radians()),
            ("collective", 8.16f64.to_radians()),
            ("cyclic_cos", 1.52f64.to_radians()),
            ("cyclic_sin", (-4.13f64).to_radians()),
        ] {
            assert_eq!(f.set(n, v), fmi2OK, "{n}");
        }
        assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
        let h = 2.0 * std::f64::consts::PI / 221.27 / 90.0;
        let mut worst: f64 = 0.0;
        let mut flap = Vec::new();
        for k in 0..4 * 90 {
            assert_eq!(f.step(k as f64 * h, h), fmi2OK, "{:?}", f.messages());
            worst = worst.max(f.get("hub_roll_moment").hypot(f.get("hub_pitch_moment")));
            flap.push(f.get("flap_angle[1]").to_bits());
        }
        (worst, flap)
    };
    let (centre, flat) = fly(0.0, 0.0);
    let (offset, _) = fly(0.05, 0.0);
    let (_, coned) = fly(0.0, 2f64.to_radians());
    println!("mu 0.23 hub moment: hinge on the shaft {centre:.3e} N m, at 0.05 R {offset:.3} N m");
    assert_eq!(centre, 0.0);
    assert!(offset > 1.0, "{offset}");
    assert_eq!(flat, coned);
}
