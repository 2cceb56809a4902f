//! TrackedHull: the rigid hull of a tracked vehicle in bounce and pitch, as an FMI 2.0
//! co-simulation FMU that carries TrackedStation FMUs (`coupling = hullDriven`).
//!
//! - [`body`]: the hull's equations, with the stations' inertia through their affine loads;
//! - [`variables`]: the variable table;
//! - [`model`]: the hull as a model of the workspace's FMI core (`fmu_common`), which holds
//!   every FMI semantics, FMU states included;
//! - [`model_description`]: `modelDescription.xml`, written from the table;
//! - the C ABI is the crate `tracked_hull_fmu` (`hull/fmu`), the core's FMI 2.0 functions
//!   exported for this model: this crate exports no symbol, so that tools (the packager) can
//!   link it beside TrackedStation.

#![forbid(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod body;
pub mod model;
pub mod model_description;
pub mod variables;
