//! The FMI 2.0 Co-Simulation shell — the only `unsafe` code of the crate (in `exports.rs` and
//! the logger call of `instance.rs`).
//!
//! Layers, each importing only those above it: [`ffi`] (C types), [`attributes`] (variable
//! attributes, build configuration) and [`state_machine`], then [`model`], [`variables`],
//! [`model_description`], [`instance`] and [`exports`].
//!
//! * [`variables`]: the one variable table (names, VRs, causality, bounds, slots);
//! * [`model_description`]: modelDescription.xml, GUID and documentation, generated from it;
//! * [`model`]: the FMU parameters and the model adapter (safe, FMI-free logic);
//! * [`instance`]: the state machine, logging, sub-stepping and FMU state;
//! * [`exports`]: the 34 C functions, each a call into one guard.

pub mod attributes;
pub mod boundary;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod state_machine;
pub mod state_registry;
pub mod variables;
