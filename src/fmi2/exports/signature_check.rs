//! Every FMI 2.0 export must coerce to the official typedef of the FMI 2.0 headers (fmi-sys, a
//! dev-dependency): a signature mismatch fails to compile.

#![cfg(test)]

use super::*;
use fmi_sys::fmi2 as s;

#[test]
fn exports_match_the_official_typedefs() {
    let _: s::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: s::fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: s::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: s::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: s::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: s::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: s::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: s::fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: s::fmi2ResetTYPE = Some(fmi2Reset);
    let _: s::fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: s::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: s::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: s::fmi2GetStringTYPE = Some(fmi2GetString);
    let _: s::fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: s::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: s::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: s::fmi2SetStringTYPE = Some(fmi2SetString);
    let _: s::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: s::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: s::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: s::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: s::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: s::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: s::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: s::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: s::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: s::fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: s::fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: s::fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: s::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: s::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: s::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: s::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
}
