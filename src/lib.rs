//! TrackedStation: ride dynamics of one road-wheel station of a tracked vehicle with a
//! trailing-arm hydro-gas suspension (Banerjee, Balamurugan & Krishnakumar, J. Terramechanics
//! 53, 2014), as FMI 2.0 and FMI 3.0 FMUs for co-simulation and model exchange.
//!
//! - [`physics`]: the model, in safe Rust, knowing nothing of FMI;
//! - [`solver`]: the integrators;
//! - [`fmi`]: the variable table, the model description and the FMI instance, exported
//!   through the FMI core's C ABIs (`fmu_common`, which holds all the `unsafe` code).

#![forbid(unsafe_code)]
// `!(x > 0.0)` is how this crate refuses NaN along with the values out of a rule: the
// negated comparison is deliberate wherever it appears.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Tests take their reference values from the platform's maths library on purpose: an
// implementation independent of the model's (src/math.rs, clippy.toml).
#![cfg_attr(test, allow(clippy::disallowed_methods))]

pub mod fmi;
pub mod math;
pub mod physics;
pub mod solver;

/// What the unit tests share.
#[cfg(test)]
pub(crate) mod test_support {
    /// `max` that keeps a NaN (f64::max drops it): a non-finite error must fail its bound.
    pub(crate) trait Worst {
        fn worst(self, x: f64) -> f64;
    }

    impl Worst for f64 {
        fn worst(self, x: f64) -> f64 {
            if x.is_nan() || x > self {
                x
            } else {
                self
            }
        }
    }
}
