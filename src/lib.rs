//! rotor-airloads: a semi-empirical rotor airloads model with dynamic stall (Peters / Ahaus /
//! Modarres line of work), shipped as an FMI 2.0 Co-Simulation FMU.
//!
//! The physics ([`airfoil`], [`section`], [`rotor`]) knows nothing of FMI; [`fmi2`] is the thin C
//! boundary (the only `unsafe` code).

pub mod airfoil;
pub mod cli;
pub mod fmi2;
pub mod fmi3;
pub mod identify;
pub mod integrate;
pub mod rotor;
pub mod section;
