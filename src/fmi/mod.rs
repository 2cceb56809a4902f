//! The FMI 2.0 layer (co-simulation and model exchange), knowing nothing of suspensions
//! beyond the variable table: the table, the model description, the state machines, the
//! instance (safe Rust), the FMU-state snapshot and its codec, and the C ABI (`ffi`, the only
//! `unsafe` code of the crate).

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod serialize;
pub mod snapshot;
/// The FMI 2.0 state machines (shared with the other FMUs of the workspace).
pub use fmu_common::state_machine;
pub mod variables;
