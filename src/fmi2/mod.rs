//! The FMI 2.0 Co-Simulation shell and the version-independent core that the FMI 3.0 shell
//! (`crate::fmi3`) shares — the only `unsafe` code of the crate (in the two APIs' exports, the
//! boundary's conversions and the logger calls).
//!
//! Layers, each importing only those above it: [`ffi`] (C types), [`attributes`] (variable
//! attributes, build configuration), [`units`] and [`state_machine`], then [`model`],
//! [`variables`], [`model_description`], [`logger`], [`instance`], [`boundary`] and [`exports`].
//!
//! Core (used by both C APIs):
//! * [`variables`]: the one variable table (names, VRs, causality, bounds, slots);
//! * [`model`]: the FMU parameters and the model adapter (safe, FMI-free logic), with the
//!   identifiers the table points at in `model::ids`;
//! * [`instance`]: the state machine, sub-stepping; values (`instance::values`) and the FMU
//!   state (`instance::fmu_state`); [`logger`] and [`state_registry`] beside it;
//! * [`boundary`]: the guard every exported function of either API goes through, the pointer
//!   checks and the FMU-state handles.
//!
//! FMI 2.0 only:
//! * [`model_description`]: modelDescription.xml, GUID and documentation, generated from the table;
//! * [`exports`]: the 34 C functions, each a call into the guard.

pub mod attributes;
pub mod boundary;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod model;
pub mod model_description;
pub mod state_machine;
pub mod state_registry;
pub mod units;
pub mod variables;
