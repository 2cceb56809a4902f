//! Static equilibrium of the station (docs/model.md §4).
//!
//! With the whole weight M·g on the wheel (contact force F_c = M·g, deflection M·g/k_t),
//! the static arm torque about P is
//! `f(θ) = F_gas(θ)·l'(θ) + g·S·cos θ − M·g·L·cos θ + τ_stop(θ)`, with the stop torque
//! taken at zero rate. The equilibrium θ_s is a root with f' < 0 (stable: a small rebound
//! brings a restoring torque).
//!
//! The search domain is the physically possible travel: cos θ > 0 (the arm trails), the
//! strut between its two dead centres on the branch that contains the stops (l' > 0), and
//! gas volume > 0. f is sampled on a grid to bracket the stable roots; the root nearest to
//! the stops' travel (inside it when there is one, then the lowest) is refined by Newton's
//! method safeguarded by bisection.

use super::gas_spring::GasSpring;
use super::kinematics::Geometry;
use super::stops::Stops;
use super::trailing_arm::Inertia;
use super::wheel_load::arm_torque;
use std::f64::consts::{FRAC_PI_2, PI};

/// Why no equilibrium was found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoEquilibrium {
    pub wheel_load: f64,
    pub lowest: f64,
    pub highest: f64,
    /// true when the load wins at the bump stop (the static torque pushes the arm into
    /// bump there): the station is overloaded for its HSU; false when the gas wins
    /// everywhere
    pub overloaded: bool,
}

/// f(θ) and f'(θ); `None` where the gas volume is not positive.
fn torque(geom: &Geometry, gas: &GasSpring, stops: &Stops, inertia: &Inertia, g: f64, theta: f64) -> Option<(f64, f64)> {
    let at = arm_torque(geom, gas, inertia, g, theta).ok()?;
    let (n, dn, s, c) = (at.torque, at.slope, at.sin, at.cos);
    let w = inertia.total * g * geom.arm_length;
    let (tau, dtau) = stops.static_torque(theta);
    Some((n - w * c + tau, dn + w * s + dtau))
}

/// The physically possible travel (θ_lo, θ_hi) around the stops.
pub fn travel_limits(geom: &Geometry, stops: &Stops) -> (f64, f64) {
    let (short, long) = geom.dead_centres();
    let mid = 0.5 * (stops.bump_angle + stops.rebound_angle);
    // Nearest dead centres below and above the middle of the travel, whatever their kind.
    let mut lo = -FRAC_PI_2;
    let mut hi = FRAC_PI_2;
    for base in [short, long] {
        for k in -2..=2 {
            let a = base + 2.0 * PI * k as f64;
            if a < mid {
                lo = lo.max(a);
            } else {
                hi = hi.min(a);
            }
        }
    }
    (lo, hi)
}

/// θ_s, the static arm angle (rad).
pub fn static_angle(geom: &Geometry, gas: &GasSpring, stops: &Stops, inertia: &Inertia, g: f64) -> Result<f64, NoEquilibrium> {
    let (lo, hi) = travel_limits(geom, stops);
    let overloaded = torque(geom, gas, stops, inertia, g, stops.bump_angle).is_none_or(|(f, _)| f < 0.0);
    let fail = NoEquilibrium { wheel_load: inertia.total * g, lowest: lo, highest: hi, overloaded };
    const SAMPLES: usize = 2000;
    let margin = 1e-9;
    let at = |k: usize| lo + margin + (hi - lo - 2.0 * margin) * k as f64 / SAMPLES as f64;
    let target = |a: f64| {
        if a < stops.bump_angle {
            stops.bump_angle - a
        } else if a > stops.rebound_angle {
            a - stops.rebound_angle
        } else {
            0.0
        }
    };
    // The scan keeps the stable bracket nearest to the stops' travel, the lowest first
    // among equals. A bracket whose midpoint lies inside the travel (distance 0) cannot be
    // beaten, and its ends lie within one grid interval of the travel: scan those grid
    // points first (a quarter of the grid for the default travel) and the whole grid only
    // when they hold no such bracket. Same grid, same answer as the full scan.
    let scan = |from: usize, to: usize, inside_only: bool| {
        let mut best: Option<(f64, f64, f64)> = None; // (distance to the travel, a, b)
        let mut prev = (at(from), torque(geom, gas, stops, inertia, g, at(from)));
        for k in from + 1..=to {
            let a = at(k);
            let cur = (a, torque(geom, gas, stops, inertia, g, a));
            if let (Some((fa, _)), Some((fb, _))) = (prev.1, cur.1) {
                if fa > 0.0 && fb <= 0.0 {
                    let d = target(0.5 * (prev.0 + cur.0));
                    if (!inside_only || d == 0.0) && best.is_none_or(|(bd, _, _)| d < bd) {
                        best = Some((d, prev.0, cur.0));
                        if inside_only {
                            break;
                        }
                    }
                }
            }
            prev = cur;
        }
        best
    };
    let index = |angle: f64| ((angle - lo - margin) / (hi - lo - 2.0 * margin) * SAMPLES as f64).clamp(0.0, SAMPLES as f64);
    let (k_lo, k_hi) = (index(stops.bump_angle).floor() as usize, index(stops.rebound_angle).ceil() as usize);
    let best = scan(k_lo, k_hi, true).or_else(|| scan(0, SAMPLES, false));
    let (_, mut a, mut b) = best.ok_or(fail)?;
    // Safeguarded Newton on [a, b] with f(a) > 0 ≥ f(b).
    let mut x = 0.5 * (a + b);
    for _ in 0..100 {
        let (f, df) = torque(geom, gas, stops, inertia, g, x).ok_or(fail)?;
        if f > 0.0 {
            a = x
        } else {
            b = x
        }
        let newton = x - f / df;
        let next = if df < 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
        if (next - x).abs() <= 1e-15 * (1.0 + x.abs()) || b - a <= 1e-15 {
            return Ok(next);
        }
        x = next;
    }
    Ok(x)
}
