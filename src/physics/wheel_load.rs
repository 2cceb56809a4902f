//! The static wheel-load characteristic of the trailing-arm unit: the paper's non-linear
//! stiffness (docs/model.md §5).
//!
//! The wheel load `F_w(θ)` is the vertical force at W that balances, about P, the HSU gas
//! force and the unsprung weight:
//! `F_w·L·cos θ = F_gas(θ)·l'(θ) + g·S·cos θ`, so `F_w = N(θ)/(L·cos θ)`.
//! The wheel travel (bump positive) is `x = L·(sin θ_s − sin θ)`, `dx/dθ = −L·cos θ`, and
//! the wheel rate is `k_w = dF_w/dx = −(dF_w/dθ)/(L·cos θ)`, with
//! `dF_w/dθ = (N'·cos θ + N·sin θ)/(L·cos² θ)` and
//! `N' = (dF_gas/dl)·l'² + F_gas·l'' − g·S·sin θ`.

use super::gas_spring::{GasExhausted, GasSpring};
use super::kinematics::Geometry;
use super::trailing_arm::Inertia;

/// One point of the characteristic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelLoadPoint {
    /// arm angle θ (rad)
    pub angle: f64,
    /// wheel load F_w (N)
    pub load: f64,
    /// wheel rate dF_w/dx (N/m)
    pub rate: f64,
    /// gas pressure, absolute (Pa)
    pub pressure: f64,
}

/// N(θ) = F_gas·l' + g·S·cos θ and its derivative N'(θ).
pub(crate) fn arm_torque(geom: &Geometry, gas: &GasSpring, inertia: &Inertia, g: f64, theta: f64) -> Result<ArmTorque, GasExhausted> {
    let pose = geom.pose(theta);
    let state = gas.state(pose.length)?;
    let n = state.force * pose.ratio + g * inertia.first_moment * pose.cos;
    let dn = gas.force_slope(&state) * pose.ratio * pose.ratio + state.force * geom.ratio_derivative(&pose) - g * inertia.first_moment * pose.sin;
    Ok(ArmTorque { torque: n, slope: dn, pressure: state.pressure, sin: pose.sin, cos: pose.cos })
}

/// N(θ), N'(θ), the gas pressure, and sin θ, cos θ (so that callers need no second sin_cos).
pub(crate) struct ArmTorque {
    pub torque: f64,
    pub slope: f64,
    pub pressure: f64,
    pub sin: f64,
    pub cos: f64,
}

/// Wheel load and wheel rate at arm angle θ.
pub fn wheel_load(geom: &Geometry, gas: &GasSpring, inertia: &Inertia, g: f64, theta: f64) -> Result<WheelLoadPoint, GasExhausted> {
    let ArmTorque { torque: n, slope: dn, pressure, sin: s, cos: c } = arm_torque(geom, gas, inertia, g, theta)?;
    let l = geom.arm_length;
    let load = n / (l * c);
    let dload = (dn * c + n * s) / (l * c * c);
    Ok(WheelLoadPoint { angle: theta, load, rate: -dload / (l * c), pressure })
}
