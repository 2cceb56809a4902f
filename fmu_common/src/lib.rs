//! What the FMUs of the workspace (TrackedStation, TrackedHull) share, knowing nothing of
//! either model: the FMI 2.0 state machines, statuses and failures with their messages, the
//! log categories, numbers printed like `%g`, and the C types with the panic guard
//! (`c_api`, the only `unsafe` code of the crate).

#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod c_api;
pub mod state_machine;
pub mod status;
pub mod text;
pub mod xml;
