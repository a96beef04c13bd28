//! One blade element in 2-D (airloads-2d.md).
//!
//! This module holds the quasi-steady section used by the rotor: the static table at the
//! instantaneous angle of attack and section Mach number.

use crate::airfoil::{AirfoilTable, Coeffs};
use crate::rotor::SectionKinematics;

/// Below this resultant speed (m/s) a section carries no load (hub region, Ω → 0;
/// rotor-inflow.md §2.3).
pub const MIN_SPEED: f64 = 1e-6;

/// Quasi-steady coefficients: the static table at (α, M).
#[inline]
pub fn quasi_steady(table: &AirfoilTable, k: &SectionKinematics) -> Coeffs {
    if k.speed < MIN_SPEED {
        return Coeffs::default();
    }
    table.coeffs(k.alpha, k.mach)
}
