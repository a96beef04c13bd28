//! Blade-element kinematics (rotor-inflow.md §2): pitch, velocities, inflow angle, angle of
//! attack, sweep and Mach number at one blade section, rigid blade, no flap.

use crate::airfoil::wrap_angle;
pub use crate::section::SectionKinematics;
use serde::{Deserialize, Serialize};

/// Rotor control and flight inputs (the FMU inputs), SI and rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RotorInputs {
    /// Collective θ_0 at 0.75 R (rad).
    pub collective: f64,
    /// Lateral/longitudinal cyclic: θ = θ_0 + θ_tw + θ_1c cos ψ + θ_1s sin ψ (rad).
    pub cyclic_cos: f64,
    pub cyclic_sin: f64,
    /// Rotor speed Ω (rad/s), counter-clockwise seen from above.
    pub omega: f64,
    /// Free-stream speed V∞ (m/s).
    pub v_inf: f64,
    /// Shaft angle α_s (rad), positive nose-up / aft tilt (rotor-inflow.md §1).
    pub shaft_angle: f64,
}

impl Default for RotorInputs {
    /// Hover of the NASA Langley rotor at 2113 rpm with θ_0.75 = 8°.
    fn default() -> Self {
        RotorInputs {
            collective: 8f64.to_radians(),
            cyclic_cos: 0.0,
            cyclic_sin: 0.0,
            omega: 221.27,
            v_inf: 0.0,
            shaft_angle: 0.0,
        }
    }
}

/// The forward-flight test points of the NASA Langley laser-velocimeter measurements on the
/// default rotor (Elliott et al. 1988, Hoad et al. 1989; data/nasa-inflow/README.md), C_T 0.0064.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NasaLangleyTest {
    Mu015,
    Mu023,
    Mu035,
}

impl RotorInputs {
    /// A NASA Langley test point: free stream, shaft angle and the measured θ_0.75, θ_1c, θ_1s,
    /// the cyclics in this project's convention (rotor-inflow.md §6.2: the NASA table's θ_1c and
    /// θ_1s change sign), at the default 2113 rpm.
    pub fn nasa_langley_test(t: NasaLangleyTest) -> RotorInputs {
        let (v, shaft, coll, c, s) = match t {
            NasaLangleyTest::Mu015 => (28.50, -3.00, 9.37, 1.11, -3.23),
            NasaLangleyTest::Mu023 => (43.86, -3.04, 8.16, 1.52, -4.13),
            NasaLangleyTest::Mu035 => (66.75, -5.70, 9.20, 0.30, -6.80),
        };
        RotorInputs {
            v_inf: v,
            shaft_angle: f64::to_radians(shaft),
            collective: f64::to_radians(coll),
            cyclic_cos: f64::to_radians(c),
            cyclic_sin: f64::to_radians(s),
            ..RotorInputs::default()
        }
    }

    /// The dissertation's chapter 6 high-thrust pitch law θ = 16.01° + θ_tw + 1.96° cos ψ
    /// − 2.26° sin ψ at the conditions of the μ = 0.15 NASA test point (C_T/σ ≈ 0.16, secondary
    /// stall on the retreating side).
    pub fn high_thrust_pitch_law() -> RotorInputs {
        RotorInputs {
            collective: 16.01f64.to_radians(),
            cyclic_cos: 1.96f64.to_radians(),
            cyclic_sin: (-2.26f64).to_radians(),
            ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu015)
        }
    }
}

impl RotorInputs {
    /// In-plane free-stream component V∞ cos α_s (m/s), towards ψ = 0.
    #[inline]
    pub fn v_inplane(&self) -> f64 {
        self.v_inf * self.shaft_angle.cos()
    }

    /// Free-stream component down through the disk, −V∞ sin α_s (m/s): λ_f ΩR.
    #[inline]
    pub fn v_through(&self) -> f64 {
        -self.v_inf * self.shaft_angle.sin()
    }
}

/// Section motion beyond the rigid blade: flap (U_P += r β̇ + V_x β cos ψ, §2.2) and structural
/// deformation (elastic twist and rate, section velocity). Zero = the rigid blade.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Motion {
    /// Added pitch (rad) and pitch rate (rad/s).
    pub dtheta: f64,
    pub dtheta_dot: f64,
    /// Added normal (down through the disk) and tangential flow at the section (m/s).
    pub dup: f64,
    pub dut: f64,
}

/// The blade-element flow at a section before the inflow angle: U_T, U_P, U_R, θ, θ̇, U and the
/// Mach number (rotor-inflow.md §2.1–2.2), at blade azimuth ψ (given as (cos ψ, sin ψ), computed
/// once per blade), station r (m, with twist θ_tw there), local induced velocity v_i (m/s,
/// positive down) and the section's `motion`. [`section`] completes it with φ and α; the rotor
/// kernel evaluates it lane by lane (its atan2 has a lane form).
#[derive(Debug, Clone, Copy)]
pub struct ElementFlow {
    pub ut: f64,
    pub up: f64,
    pub ur: f64,
    pub theta: f64,
    pub theta_dot: f64,
    pub speed: f64,
    pub mach: f64,
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn element_flow(
    inp: &RotorInputs,
    v_inplane: f64,
    v_through: f64,
    (c, s): (f64, f64),
    r: f64,
    twist: f64,
    v_induced: f64,
    inv_speed_of_sound: f64,
    motion: &Motion,
) -> ElementFlow {
    let ut = inp.omega * r + v_inplane * s + motion.dut;
    let up = v_through + v_induced + motion.dup;
    let ur = v_inplane * c;
    let theta = inp.collective + twist + inp.cyclic_cos * c + inp.cyclic_sin * s + motion.dtheta;
    // §2.1: θ* = −θ_1c sin ψ + θ_1s cos ψ with inputs held over the step; θ̇ = Ω θ*.
    let theta_dot = inp.omega * (-inp.cyclic_cos * s + inp.cyclic_sin * c) + motion.dtheta_dot;
    // (no overflow concern at rotor speeds: plain square roots, not hypot)
    let speed = (ut * ut + up * up).sqrt();
    ElementFlow {
        ut,
        up,
        ur,
        theta,
        theta_dot,
        speed,
        mach: (speed * speed + ur * ur).sqrt() * inv_speed_of_sound,
    }
}

/// Kinematics at one section ([`element_flow`] with the inflow angle φ = atan2(U_P, U_T) and
/// α = θ − φ wrapped into [−π, π]).
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn section(
    inp: &RotorInputs,
    v_inplane: f64,
    v_through: f64,
    trig: (f64, f64),
    r: f64,
    twist: f64,
    v_induced: f64,
    speed_of_sound: f64,
    motion: &Motion,
) -> SectionKinematics {
    let f = element_flow(
        inp,
        v_inplane,
        v_through,
        trig,
        r,
        twist,
        v_induced,
        1.0 / speed_of_sound,
        motion,
    );
    let phi = super::fast_math::atan2(f.up, f.ut);
    SectionKinematics {
        ut: f.ut,
        up: f.up,
        ur: f.ur,
        speed: f.speed,
        phi,
        theta: f.theta,
        theta_dot: f.theta_dot,
        alpha: wrap_angle(f.theta - phi),
        mach: f.mach,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn cos_sin(psi: f64) -> (f64, f64) {
        (psi.cos(), psi.sin())
    }

    #[test]
    fn advancing_and_retreating_side() {
        let inp = RotorInputs {
            v_inf: 40.0,
            cyclic_sin: -0.05,
            ..RotorInputs::default()
        };
        let (vx, vz) = (inp.v_inplane(), inp.v_through());
        let r = 0.5;
        let adv = section(
            &inp,
            vx,
            vz,
            cos_sin(PI / 2.0),
            r,
            0.0,
            2.0,
            340.0,
            &Motion::default(),
        );
        let ret = section(
            &inp,
            vx,
            vz,
            cos_sin(1.5 * PI),
            r,
            0.0,
            2.0,
            340.0,
            &Motion::default(),
        );
        assert!((adv.ut - (inp.omega * r + 40.0)).abs() < 1e-9);
        assert!((ret.ut - (inp.omega * r - 40.0)).abs() < 1e-9);
        // θ_1s < 0 lowers pitch on the advancing side.
        assert!(adv.theta < ret.theta);
        assert!(ret.alpha > adv.alpha);
        // At ψ = 0 the radial flow is outboard (free stream blows towards the tail).
        let tail = section(
            &inp,
            vx,
            vz,
            cos_sin(0.0f64),
            r,
            0.0,
            0.0,
            340.0,
            &Motion::default(),
        );
        assert!((tail.ur - 40.0).abs() < 1e-12 && tail.sweep() > 0.0);
    }

    #[test]
    fn reverse_flow_gives_alpha_near_180() {
        let inp = RotorInputs {
            v_inf: 80.0,
            ..RotorInputs::default()
        };
        let k = section(
            &inp,
            80.0,
            0.0,
            cos_sin(1.5 * PI),
            0.1,
            0.0,
            1.0,
            340.0,
            &Motion::default(),
        );
        assert!(k.ut < 0.0);
        assert!(k.alpha.abs() > PI / 2.0, "{}", k.alpha);
    }
}
