//! The station's FMI layer: the variable table (`variables`), the station as a model of
//! the FMI core (`model`, a `fmu_common::model::Model`: the core's generic instance gives
//! every call its semantics), and the serialized FMU state's identity (`serialize`).
//! Each version has a module of its own with its model description and the core's C ABI
//! exported for the model (`ffi`): `fmi2` (FMI 2.0) and `fmi3` (FMI 3.0, with FMI 3.0's
//! typing of the variables). One library exports both (the names differ: `fmi2…`,
//! `fmi3…`), so both FMUs carry the same binary.

pub mod fmi2;
pub mod fmi3;
pub mod model;
pub mod serialize;
pub mod structure;
/// The state machines (shared with the other FMUs of the workspace).
pub use fmu_common::state_machine;
pub mod variables;
