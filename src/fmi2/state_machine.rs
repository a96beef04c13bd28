//! The FMI 2.0 Co-Simulation state machine's states. Apart from `attributes` the lowest layer:
//! the variable table asks which state may set what, the instance moves through them.

use serde::{Deserialize, Serialize};

/// FMI 2.0 Co-Simulation states (spec 4.2.4); we are synchronous, so StepInProgress, StepFailed
/// and StepCanceled never occur.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FmiState {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

impl FmiState {
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "Instantiated",
            FmiState::InitializationMode => "InitializationMode",
            FmiState::StepComplete => "StepComplete",
            FmiState::Terminated => "Terminated",
            FmiState::Error => "Error",
        }
    }
}
