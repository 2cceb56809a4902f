//! The physics of one road-wheel station (docs/model.md §1–7 and §12), with no knowledge of FMI.
//!
//! One module per physical element, as in the paper: the slider–crank kinematics, the gas
//! spring, the damper, the stops, the track contact, the equations of motion, the static
//! equilibrium, the wheel-load characteristic (and the equivalent vertical model derived
//! from it), the road, and the ride-comfort filters. `station` assembles them.
//! The derivation is written out in `docs/model.md`.

pub mod branch;
pub mod contact;
pub mod continuous;
pub mod damper;
pub mod equations;
pub mod gas_spring;
pub mod kinematics;
pub mod linear;
pub mod num;
pub mod params;
pub mod random_road;
pub mod ride;
pub mod road;
pub mod statics;
pub mod station;
pub mod stops;
pub mod terrain;
pub mod trailing_arm;
pub mod wheel_load;

pub use params::{Coupling, Model, ParamError, Params, Refusal, RoadProfile, SolverMethod};
pub use station::{Config, Inputs, Outputs, Station};
