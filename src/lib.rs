//! TrackedStation: ride dynamics of one road-wheel station of a tracked vehicle with a
//! trailing-arm hydro-gas suspension (Banerjee, Balamurugan & Krishnakumar, J. Terramechanics
//! 53, 2014), as an FMI 2.0 co-simulation FMU.
//!
//! - [`physics`]: the model, in safe Rust, knowing nothing of FMI;
//! - [`solver`]: the integrators;
//! - [`fmi`]: the variable table, the model description, the FMI instance and its C ABI.

#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod physics;
pub mod solver;
pub mod fmi;
