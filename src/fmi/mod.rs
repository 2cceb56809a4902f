//! The FMI 2.0 co-simulation layer, knowing nothing of suspensions beyond the variable
//! table: the table, the model description, the state machine, the instance (safe Rust),
//! the FMU-state codec, and the C ABI (`ffi`, the only `unsafe` code of the crate).

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod serialize;
pub mod state_machine;
pub mod variables;
