//! The station's FMI layer, knowing nothing of suspensions beyond the variable table: the
//! table (`variables`), the instance with the semantics of every call (`instance`, safe
//! Rust, a `fmu_common::component::Component`), and the FMU-state snapshot and its codec.
//! Each version has a module of its own with its model description and the core's C ABI
//! exported for the instance (`ffi`): `fmi2` (FMI 2.0) and `fmi3` (FMI 3.0, with FMI 3.0's
//! typing of the variables). One library exports both (the names differ: `fmi2…`,
//! `fmi3…`), so both FMUs carry the same binary.

pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod serialize;
pub mod snapshot;
pub mod structure;
/// The state machines (shared with the other FMUs of the workspace).
pub use fmu_common::state_machine;
pub mod variables;
