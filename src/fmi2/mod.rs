//! The FMI 2.0 Co-Simulation shell and the version-independent core that the FMI 3.0 shell
//! (`crate::fmi3`) shares — the only `unsafe` code of the crate (in the two APIs' exports, the
//! boundary's conversions and the logger calls).
//!
//! Core (used by both C APIs):
//! * [`variables`]: the one variable table (names, VRs, causality, bounds, slots), [`units`];
//! * [`model`]: the FMU parameters and the model adapter (safe, FMI-free logic), with the
//!   identifiers the table points at in `model::ids`;
//! * [`instance`]: the state machine, logging ([`logger`]), sub-stepping, values and FMU state;
//!   [`state_format`] (the state's bytes and physical bounds), [`output_check`],
//!   [`state_registry`], [`log_format`];
//! * [`boundary`]: the guard and pointer checks of both APIs' exports, the FMU-state handles;
//! * [`live_instances`]: the registry of live instances that every FMI 2.0 export looks its
//!   component up in first (a freed or foreign component is refused, never dereferenced);
//! * [`description_parts`]: what the FMI 2.0 and 3.0 model descriptions share (root element,
//!   units, log categories, default experiment, serialisation, identifier hash);
//!
//! FMI 2.0 only:
//! * [`model_description`]: modelDescription.xml, GUID and documentation, generated from the table;
//! * [`exports`]: the 34 C functions, each a call into one guard.

pub mod attributes;
pub mod boundary;
pub mod description_parts;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod live_instances;
pub mod log_format;
pub mod logger;
pub mod model;
pub mod model_description;
pub mod output_check;
pub mod state_format;
pub mod state_machine;
pub mod state_registry;
pub mod units;
pub mod variables;
