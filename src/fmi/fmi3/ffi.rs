//! The C ABI of FMI 3.0, co-simulation and model exchange: the core's
//! (`fmu_common::fmi3`), all 75 functions of `fmi3Functions.h` exported for the station's
//! model, with FMI 3.0's typing of its variables from the model (enumerations as Int64,
//! `time` at value reference 1000 and the event indicators after it, as variables).
//!
//! Offered: co-simulation with variable communication steps, model exchange, FMU state
//! get/set/serialize. Not offered (each such function returns fmi3Error with a message):
//! co-simulation's event mode (`hasEventMode = false`: the station has no events an importer
//! must handle; its contact and stops switch inside a step), intermediate update and early
//! return (a step always ends at its communication point, so `intermediateUpdate` is never
//! called), scheduled execution, clocks, structural parameters (configuration modes),
//! directional and adjoint derivatives, output derivatives, per-element dependencies.

use crate::fmi::model::TrackedStation;
pub use fmu_common::fmi3::{
    fmi3Binary, fmi3Boolean, fmi3Byte, fmi3Char, fmi3Clock, fmi3ClockUpdateCallback, fmi3DependencyKind, fmi3FMUState, fmi3Float32, fmi3Float64, fmi3Instance,
    fmi3InstanceEnvironment, fmi3Int16, fmi3Int32, fmi3Int64, fmi3Int8, fmi3IntermediateUpdateCallback, fmi3IntervalQualifier, fmi3LockPreemptionCallback, fmi3LogMessageCallback,
    fmi3Status, fmi3String, fmi3UInt16, fmi3UInt32, fmi3UInt64, fmi3UInt8, fmi3UnlockPreemptionCallback, fmi3ValueReference,
};

fmu_common::export_fmi3!(TrackedStation);
