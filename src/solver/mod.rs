//! Time integrators over a small trait: a system gives the derivative of a fixed-size state.
//!
//! - [`Dopri5`]: the Dormand–Prince 5(4) embedded pair with FSAL and a PI step-size
//!   controller. Its step size and last stage persist from one call to the next, it lands
//!   exactly on the requested time, and its whole state is `Copy`.
//! - [`rk4_advance`]: the classical fixed-step Runge–Kutta method of order 4.
//!
//! Why not a crate: the FMU must save and restore the integrator bit for bit (FMU state),
//! carry the step size and the FSAL stage across communication steps, and never allocate
//! in a step. `ode_solvers` (the maintained DOPRI5 crate) integrates whole intervals and
//! collects the trajectory into `Vec`s, restarting its step-size selection every call;
//! `diffsol` is a large implicit-solver framework. Neither keeps a copyable stepper state.

mod dopri5;
mod rk4;

pub use dopri5::{Accepted, Dopri5, StepStats};
pub use rk4::rk4_advance;

/// An ODE `y' = f(t, y)` with `N` states. The error type lets a right-hand side refuse a
/// state that is physically impossible (for instance a gas volume ≤ 0).
pub trait OdeSystem<const N: usize> {
    type Error: Copy;
    fn derivative(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Self::Error>;

    /// The derivative at the result of a step (Dormand–Prince's last stage): the system
    /// may keep what it computed there for the outputs.
    #[inline]
    fn derivative_at_result(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Self::Error> {
        self.derivative(t, y, dy)
    }
}

/// Why an integration stopped short of its target time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolverError<E> {
    /// The step size fell below the resolution of time at t.
    StepTooSmall { t: f64, h: f64 },
    /// The right-hand side refused every attempt near t.
    Rejected { t: f64, reason: E },
    /// The state became non-finite at t.
    NonFinite { t: f64 },
    /// The work budget of the call ran out at t (the last accepted point).
    Budget { t: f64 },
}
