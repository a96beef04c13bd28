//! Section loads and their blade/hub integrals (rotor-inflow.md §4.1 step 6, §5.1).

use super::kinematics::SectionKinematics;
use crate::airfoil::Coeffs;

/// Dimensional loads of one section, per unit span.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SectionLoad {
    /// Force normal to the disk, positive along thrust (N/m).
    pub f_normal: f64,
    /// In-plane force, positive opposing the blade's motion (N/m).
    pub f_inplane: f64,
    /// Pitching moment about the quarter chord, nose-up positive (N·m/m).
    pub m_pitch: f64,
}

/// Rotates the wind-axis coefficients into disk axes (§4.1 step 6): lift is normal to the
/// relative wind, drag along it, φ the inflow angle. Valid over the whole circle of φ, so reverse
/// flow (U_T < 0, φ near π) gets the right load direction.
#[inline]
pub fn section_load(k: &SectionKinematics, c: &Coeffs, rho: f64, chord: f64) -> SectionLoad {
    let q = 0.5 * rho * k.speed * k.speed * chord;
    // sin φ, cos φ of φ = atan2(U_P, U_T), without trigonometry.
    let (s, co) = if k.speed > 0.0 {
        (k.up / k.speed, k.ut / k.speed)
    } else {
        (0.0, 1.0)
    };
    SectionLoad {
        f_normal: q * (c.cl * co - c.cd * s),
        f_inplane: q * (c.cl * s + c.cd * co),
        m_pitch: q * chord * c.cm,
    }
}

/// Rotor totals in the shaft frame (§5.1).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RotorTotals {
    /// Thrust T = Σ L dr (N).
    pub thrust: f64,
    /// Torque Σ F_x r dr (N·m).
    pub torque: f64,
    /// Hub roll moment M_x = Σ L r sin ψ dr (N·m), positive for more lift on the advancing side.
    pub hub_roll: f64,
    /// Hub pitch moment M_y = −Σ L r cos ψ dr (N·m), positive nose-up (ψ = 0 at the tail).
    pub hub_pitch: f64,
}

impl RotorTotals {
    /// [`Self::add`] for a section whose quarter chord lies `x` aft of the pitch axis, with the
    /// radial in-plane force `f_radial` (outboard): the lift acts at r e_r − x e_ψ, so its hub
    /// moment arms are (r sin ψ − x cos ψ, r cos ψ + x sin ψ), and the radial force at the
    /// offset adds −x f_radial to the torque.
    #[inline]
    pub fn add_offset(
        &mut self,
        l: &SectionLoad,
        f_radial: f64,
        x: f64,
        r: f64,
        dr: f64,
        (c, s): (f64, f64),
    ) {
        self.thrust += l.f_normal * dr;
        self.torque += (l.f_inplane * r - x * f_radial) * dr;
        self.hub_roll += l.f_normal * (r * s - x * c) * dr;
        self.hub_pitch -= l.f_normal * (r * c + x * s) * dr;
    }

    #[inline]
    pub fn add(&mut self, l: &SectionLoad, r: f64, dr: f64, (c, s): (f64, f64)) {
        self.thrust += l.f_normal * dr;
        self.torque += l.f_inplane * r * dr;
        self.hub_roll += l.f_normal * r * s * dr;
        self.hub_pitch -= l.f_normal * r * c * dr;
    }
}
