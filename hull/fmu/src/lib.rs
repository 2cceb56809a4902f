//! TrackedHull's C ABI (FMI 2.0 and FMI 3.0 co-simulation), the library packaged as
//! `binaries/<platform>/TrackedHull.{so,dll}` in `TrackedHull.fmu` and
//! `TrackedHull-fmi3.fmu`: the FMI core's functions (`fmu_common::fmi2`,
//! `fmu_common::fmi3`) exported for the hull's model. Every semantics — pointer checks,
//! the panic guard, the state machine, the checks of every value, FMU states — is the
//! core's.

pub use fmu_common::c_api::{fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2String, fmi2ValueReference};

fmu_common::export_fmi2!(tracked_hull::model::TrackedHull, co_simulation);
fmu_common::export_fmi3!(tracked_hull::model::TrackedHull);
