//! The FMI layers, knowing nothing of suspensions beyond the variable table. A common core
//! serves both standard versions: the table (`variables`), the instance with the semantics
//! of every call (`instance`, safe Rust), and the FMU-state snapshot and its codec. Each
//! version has a module of its own with its model description and its C ABI (`ffi`, the only
//! `unsafe` code of the crate): `fmi2` (FMI 2.0) and `fmi3` (FMI 3.0). One library exports
//! both (the names differ: `fmi2…`, `fmi3…`), so both FMUs carry the same binary.

pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod serialize;
pub mod snapshot;
pub mod structure;
/// The state machines (shared with the other FMUs of the workspace).
pub use fmu_common::state_machine;
pub mod variables;
