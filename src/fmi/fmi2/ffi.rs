//! The C ABI of FMI 2.0, co-simulation and model exchange: the core's
//! (`fmu_common::fmi2`), exported for the station's model on the core's generic instance.
//! Every function null-checks its pointers, runs the call under the state machine inside the
//! panic guard and maps the result to an `fmi2Status`; all semantics live in safe Rust.

use crate::fmi::model::TrackedStation;
pub use fmu_common::c_api::{
    escape, fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2ComponentEnvironment, fmi2EventInfo, fmi2FMUstate, fmi2Integer, fmi2Real,
    fmi2Status, fmi2String, fmi2ValueReference,
};

/// The station's instance: the core's, for its model.
pub type Instance = fmu_common::instance::Instance<TrackedStation>;

fmu_common::export_fmi2!(TrackedStation);
