//! The FMI 3.0 Co-Simulation shell: a second, thin C API over the same core as FMI 2.0
//! (`crate::fmi2`: the variable table, the model adapter, the instance with its state machine,
//! FMU states and logging, and the boundary guard). Nothing here holds model state of its own.
//!
//! Layers, each importing only those above it: [`ffi`] (C types), [`variables`] (the FMI 3.0
//! view of the variable table: arrays, structural parameters, `time`), [`model_description`]
//! (modelDescription.xml, instantiation token, documentation), [`instance`] (translation to the
//! core), [`exports`] and [`unsupported`] (the C functions).

pub mod exports;
pub mod ffi;
pub mod instance;
pub mod model_description;
mod signature_check;
pub mod unsupported;
pub mod variables;
