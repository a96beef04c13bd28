//! Rotor inflow models (rotor-inflow.md §3). States are dimensional (m/s, the Ω-free form of
//! §3.4), positive down through the disk.

pub mod uniform;

pub use uniform::UniformInflow;
pub mod peters_he;
