//! Every FMI 3.0 export coerces to the official typedef of the FMI 3.0 headers (`fmi-sys`, a
//! dev-dependency): a signature mismatch fails to compile, and a function of the standard that
//! is not exported fails to resolve (importers such as fmpy load every one).

#![cfg(test)]

use super::exports::*;
use super::unsupported::*;
use fmi_sys::fmi3 as s;

#[test]
fn exports_match_the_official_typedefs() {
    let _: s::fmi3GetVersionTYPE = Some(fmi3GetVersion);
    let _: s::fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
    let _: s::fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
    let _: s::fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
    let _: s::fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
    let _: s::fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
    let _: s::fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
    let _: s::fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
    let _: s::fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
    let _: s::fmi3TerminateTYPE = Some(fmi3Terminate);
    let _: s::fmi3ResetTYPE = Some(fmi3Reset);
    let _: s::fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
    let _: s::fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
    let _: s::fmi3GetInt8TYPE = Some(fmi3GetInt8);
    let _: s::fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
    let _: s::fmi3GetInt16TYPE = Some(fmi3GetInt16);
    let _: s::fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
    let _: s::fmi3GetInt32TYPE = Some(fmi3GetInt32);
    let _: s::fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
    let _: s::fmi3GetInt64TYPE = Some(fmi3GetInt64);
    let _: s::fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
    let _: s::fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
    let _: s::fmi3GetStringTYPE = Some(fmi3GetString);
    let _: s::fmi3GetBinaryTYPE = Some(fmi3GetBinary);
    let _: s::fmi3GetClockTYPE = Some(fmi3GetClock);
    let _: s::fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
    let _: s::fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
    let _: s::fmi3SetInt8TYPE = Some(fmi3SetInt8);
    let _: s::fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
    let _: s::fmi3SetInt16TYPE = Some(fmi3SetInt16);
    let _: s::fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
    let _: s::fmi3SetInt32TYPE = Some(fmi3SetInt32);
    let _: s::fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
    let _: s::fmi3SetInt64TYPE = Some(fmi3SetInt64);
    let _: s::fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
    let _: s::fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
    let _: s::fmi3SetStringTYPE = Some(fmi3SetString);
    let _: s::fmi3SetBinaryTYPE = Some(fmi3SetBinary);
    let _: s::fmi3SetClockTYPE = Some(fmi3SetClock);
    let _: s::fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
    let _: s::fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
    let _: s::fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
    let _: s::fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
    let _: s::fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
    let _: s::fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
    let _: s::fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
    let _: s::fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
    let _: s::fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
    let _: s::fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
    let _: s::fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
    let _: s::fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
    let _: s::fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
    let _: s::fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
    let _: s::fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
    let _: s::fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
    let _: s::fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
    let _: s::fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
    let _: s::fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
    let _: s::fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
    let _: s::fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
    let _: s::fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
    let _: s::fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
    let _: s::fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
    let _: s::fmi3SetTimeTYPE = Some(fmi3SetTime);
    let _: s::fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
    let _: s::fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
    let _: s::fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
    let _: s::fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
    let _: s::fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
    let _: s::fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
    let _: s::fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
    let _: s::fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
    let _: s::fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
    let _: s::fmi3DoStepTYPE = Some(fmi3DoStep);
    let _: s::fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
}
