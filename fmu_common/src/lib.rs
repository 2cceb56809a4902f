//! The FMI core of the workspace's FMUs, knowing nothing of any model: the [`model::Model`]
//! trait a model implements, the generic [`instance::Instance`] with the semantics of every
//! call, FMU states and their persistence ([`persist`]), the FMI 2.0 and 3.0 state
//! machines, statuses and failures with their messages, the log categories, numbers printed
//! like `%g`, model-description writing, and the C ABIs over the generic instance of any
//! model: the C types with the panic
//! guard (`c_api`), the instance handle (`handle`), FMI 2.0 (`fmi2`, exported by
//! [`export_fmi2!`]) and FMI 3.0 (`fmi3`, exported by [`export_fmi3!`]), co-simulation and
//! model exchange. Only `c_api`, `handle`, `fmi2` and `fmi3` hold `unsafe` code.

#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod c_api;
pub mod description;
pub mod fmi2;
pub mod fmi3;
pub mod handle;
pub mod instance;
pub mod model;
pub mod persist;
pub mod shared;
pub mod state_machine;
pub mod status;
pub mod text;
pub mod xml;

/// For the exports of [`export_fmi2!`].
pub use libc;
