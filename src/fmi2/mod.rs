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
//! * [`live_instances`]: the registry of live instances that every export looks its component
//!   up in first (a freed or foreign component is refused, never dereferenced);
//! * [`exports`]: the 34 C functions, each a call into one guard.

pub mod attributes;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod live_instances;
pub mod log_format;
pub mod model;
pub mod model_description;
pub mod output_check;
pub mod state_format;
pub mod state_machine;
pub mod state_registry;
pub mod variables;
