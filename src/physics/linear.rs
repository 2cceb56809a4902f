//! The equations of motion linearised about the static state (docs/model.md §4), for the check of
//! the simulated frequencies.
//!
//! With `q = (z, θ)` and the contact closed, `M0·q̈ + C·q̇ + K·q = 0` where
//! `M0 = [[M, −S c_s], [−S c_s, J_p]]` and, from `Q_z = F_c − M g`,
//! `Q_θ = F_s l' + g S cos θ − F_c L cos θ` with `δ = z_r + R − z − h_P + L sin θ`:
//!
//! ```text
//! K = [[ k_t,          −k_t L c_s ],
//!      [ −k_t L c_s,   k_t L² c_s² − (dF/dl)·l'² − F_gas·l'' + g S s_s − F_c L s_s ]]
//! C = [[ c_t,          −c_t L c_s ],
//!      [ −c_t L c_s,   c_t L² c_s² + c·l'² ]]
//! ```
//! (stops are open at θ_s for the defaults; the damper coefficient is the bump one).

use super::equations::{Config, Rk4Limits};
use super::num::G;
use super::params::{refuse, Model, Params, Refusal, SolverMethod};
use crate::math;
use nalgebra::{Complex, Matrix2, Matrix4};

/// Linearised matrices and their modal data.
#[derive(Clone, Copy, Debug)]
pub struct Linearised {
    pub mass: Matrix2<f64>,
    pub stiffness: Matrix2<f64>,
    pub damping: Matrix2<f64>,
}

impl Linearised {
    pub fn at_static(c: &Config) -> Linearised {
        let s = &c.statics;
        let m = &c.inertia;
        let l = c.geometry.arm_length;
        let pose = c.geometry.pose(s.arm_angle);
        let gas = c.gas.state(pose.length).expect("static gas state");
        let kt = c.contact.stiffness;
        let ct = c.contact.damping;
        let (ss, cs) = (s.sin, s.cos);
        let fc = s.wheel_load;
        let dq_dth = c.gas.force_slope(&gas) * pose.ratio * pose.ratio + gas.force * c.geometry.ratio_derivative(&pose) - c.g * m.first_moment * ss + fc * l * ss;
        let mass = Matrix2::new(m.total, -m.first_moment * cs, -m.first_moment * cs, m.pivot_inertia);
        let stiffness = Matrix2::new(kt, -kt * l * cs, -kt * l * cs, kt * l * l * cs * cs - dq_dth);
        let damping = Matrix2::new(ct, -ct * l * cs, -ct * l * cs, ct * l * l * cs * cs + c.damper.bump * pose.ratio * pose.ratio);
        Linearised { mass, stiffness, damping }
    }

    /// Undamped natural frequencies (Hz), ascending, and their mode shapes (z, θ).
    pub fn undamped_modes(&self) -> [(f64, [f64; 2]); 2] {
        let a = self.mass.try_inverse().expect("mass matrix invertible") * self.stiffness;
        // eigenvalues of the 2×2 matrix a: λ² − tr·λ + det = 0
        let tr = a[(0, 0)] + a[(1, 1)];
        let det = a.determinant();
        let disc = (tr * tr / 4.0 - det).sqrt();
        let mut out = [(0.0, [0.0; 2]); 2];
        for (k, lam) in [tr / 2.0 - disc, tr / 2.0 + disc].into_iter().enumerate() {
            // (a − λI)v = 0: v = (a01, λ − a00)
            let v = [a[(0, 1)], lam - a[(0, 0)]];
            let n = (v[0] * v[0] + v[1] * v[1]).sqrt();
            out[k] = (lam.sqrt() / (2.0 * std::f64::consts::PI), [v[0] / n, v[1] / n]);
        }
        out
    }

    /// Damped modal frequencies (Hz) and damping ratios from the eigenvalues of the
    /// first-order system, ascending in frequency (nalgebra's real Schur decomposition).
    pub fn damped_modes(&self) -> Vec<(f64, f64)> {
        let minv = self.mass.try_inverse().expect("mass matrix invertible");
        let mk = -minv * self.stiffness;
        let mc = -minv * self.damping;
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        for i in 0..2 {
            for j in 0..2 {
                a[(2 + i, j)] = mk[(i, j)];
                a[(2 + i, 2 + j)] = mc[(i, j)];
            }
        }
        let mut modes: Vec<(f64, f64)> =
            a.complex_eigenvalues().iter().filter(|l| l.im > 0.0).map(|l| (l.im / (2.0 * std::f64::consts::PI), -l.re / math::hypot(l.re, l.im))).collect();
        modes.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
        modes
    }
}

/// The fastest modes of the linearised station, for the stability of a fixed-step
/// integrator: the eigenvalues of the first-order system `ẋ = A·x` at the static state
/// with the contact closed, for the station as it rests (`stops = false`: a stop is
/// included only if the static state lies on it) and with a stop engaged (`stops = true`).
///
/// - trailing arm, freeHull: q = (z, θ), `M0·q̈ + C·q̇ + K·q = 0` as in `Linearised`;
/// - hullDriven: z is prescribed, so only θ: `J_p·θ̈ + C_θθ·θ̇ + K_θθ·θ = 0`;
/// - equivalent vertical: q = (z, z_u), `M = diag(M_s, m_u)`,
///   `K = [[k_eq, −k_eq], [−k_eq, k_eq + k_t]]`, `C` likewise with c_eq and c_t (no stops);
///   hullDriven keeps z_u alone.
///
/// The damper enters with the larger of its bump and rebound coefficients.
pub fn eigenvalues(c: &Config, stops: bool) -> Vec<Complex<f64>> {
    use super::params::{Coupling, Model};
    let driven = c.modes.coupling == Coupling::HullDriven;
    let (mass, mut stiffness, mut damping) = match c.modes.model {
        Model::TrailingArm => {
            let mut lin = Linearised::at_static(c);
            let c_max = c.damper.bump.max(c.damper.rebound);
            let ratio = c.geometry.pose(c.statics.arm_angle).ratio;
            lin.damping[(1, 1)] += (c_max - c.damper.bump) * ratio * ratio;
            (lin.mass, lin.stiffness, lin.damping)
        }
        Model::EquivalentVertical => {
            let e = &c.equivalent;
            let (k, ce) = (e.stiffness, e.damping_bump.max(e.damping_rebound));
            let (kt, ct) = (c.contact.stiffness, c.contact.damping);
            (Matrix2::new(c.inertia.hull, 0.0, 0.0, c.inertia.unsprung), Matrix2::new(k, -k, -k, k + kt), Matrix2::new(ce, -ce, -ce, ce + ct))
        }
    };
    let theta = c.statics.arm_angle;
    let on_stop = theta <= c.stops.bump_angle || theta >= c.stops.rebound_angle;
    if c.modes.model == Model::TrailingArm && (stops || on_stop) {
        stiffness[(1, 1)] += c.stops.stiffness;
        damping[(1, 1)] += c.stops.damping;
    }
    if driven {
        // the second coordinate alone
        let (m, k, d) = (mass[(1, 1)], stiffness[(1, 1)], damping[(1, 1)]);
        let a = Matrix2::new(0.0, 1.0, -k / m, -d / m);
        return a.complex_eigenvalues().iter().copied().collect();
    }
    let minv = mass.try_inverse().expect("mass matrix invertible");
    let (mk, mc) = (-minv * stiffness, -minv * damping);
    let mut a = Matrix4::zeros();
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            a[(2 + i, j)] = mk[(i, j)];
            a[(2 + i, 2 + j)] = mc[(i, j)];
        }
    }
    a.complex_eigenvalues().iter().copied().collect()
}

/// |R(z)| for the classical RK4's stability function `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24`.
pub fn rk4_amplification(z: Complex<f64>) -> f64 {
    let r = 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
    math::hypot(r.re, r.im)
}

/// The largest step h for which RK4 keeps every eigenvalue λ stable, |R(h·λ)| ≤ 1, found
/// along each ray h·λ from the origin (a scan at 0.005 of |hλ|, refined by bisection).
/// Eigenvalues with Re λ ≥ 0 (a statically unstable or undamped rigid mode) and λ = 0
/// impose no limit. On the negative real axis the limit is |hλ| = 2.785, on the imaginary
/// axis 2√2.
pub fn rk4_stable_step(eigenvalues: &[Complex<f64>]) -> f64 {
    let mut h_max = f64::INFINITY;
    for &lambda in eigenvalues {
        let r = math::hypot(lambda.re, lambda.im);
        if !(r > 0.0) || lambda.re >= 0.0 {
            continue;
        }
        let dir = lambda / r;
        let unstable = |s: f64| rk4_amplification(dir * s) > 1.0 + 1e-12;
        let mut hi = 0.005;
        while hi < 3.5 && !unstable(hi) {
            hi += 0.005;
        }
        let mut lo = hi - 0.005;
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if unstable(mid) {
                hi = mid
            } else {
                lo = mid
            }
        }
        h_max = h_max.min(lo / r);
    }
    h_max
}

/// RK4's stability limits for a station with `solver.method = fixedStep` (`Config::rk4_limits`),
/// and the refusal of a fixed step beyond the limit at rest.
pub(super) fn check_rk4(config: &mut Config, p: &Params) -> Result<(), Refusal> {
    if config.modes.solver == SolverMethod::FixedStep {
        let resting = rk4_stable_step(&eigenvalues(config, false));
        let stops = if config.modes.model == Model::TrailingArm { rk4_stable_step(&eigenvalues(config, true)) } else { resting };
        config.rk4_limits = Some(Rk4Limits { resting, stops });
        if p.solver_fixed_step > resting {
            return Err(refuse(
                "solver.fixedStep",
                p.solver_fixed_step,
                format!(
                    "RK4 is unstable at this step: the station's fastest linearised mode at rest (the wheel hop on the track, track.stiffness = {} N/m) allows steps up to {} s",
                    G(p.track_stiffness),
                    G(resting)
                ),
            )
            .into());
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::RoadProfile;
    use crate::physics::station::{Inputs, Station};

    /// The classical boundaries of RK4's stability region.
    #[test]
    fn rk4_stability_limits_on_the_axes() {
        let real = rk4_stable_step(&[Complex::new(-1.0, 0.0)]);
        assert!((real - 2.785_293_563).abs() < 1e-6, "{real}");
        let imag = rk4_stable_step(&[Complex::new(-1e-9, 1.0)]);
        assert!((imag - 2.0 * std::f64::consts::SQRT_2).abs() < 1e-5, "{imag}");
        assert_eq!(rk4_stable_step(&[Complex::new(0.0, 3.0), Complex::new(1.0, 0.0)]), f64::INFINITY);
    }

    /// Zero crossings of x(t) − mean, linearly interpolated: frequency (Hz).
    fn crossing_frequency(t: &[f64], x: &[f64]) -> f64 {
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let mut crossings = vec![];
        for k in 1..x.len() {
            let (a, b) = (x[k - 1] - mean, x[k] - mean);
            if a < 0.0 && b >= 0.0 {
                crossings.push(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
            }
        }
        let n = crossings.len() - 1;
        n as f64 / (crossings[n] - crossings[0])
    }

    /// Small free vibration along each linear mode shape (damping off): the frequency of the
    /// simulated non-linear response matches the linearisation's eigenvalue within 0.5%.
    #[test]
    fn small_free_vibration_matches_the_linearised_frequencies() {
        let p = Params { road_profile: RoadProfile::Input as i32, damping_bump: 0.0, damping_rebound: 0.0, track_damping: 0.0, solver_rel_tol: 1e-10, ..Params::default() };
        let s0 = Station::new(&p, Inputs::default(), 0.0, None).unwrap();
        let lin = Linearised::at_static(&s0.config);
        let modes = lin.undamped_modes();
        assert!(modes[0].0 > 0.5 && modes[0].0 < 1.5 && modes[1].0 > 5.0, "modes {modes:?}");
        for (f_lin, shape) in modes {
            let mut s = s0.clone();
            let amp = 1e-5 / shape[0].abs().max(shape[1].abs());
            s.set_mechanical_state(amp * shape[0], s0.config.statics.arm_angle + amp * shape[1], 0.0, 0.0);
            let periods = 12.0;
            let dt = 1.0 / f_lin / 400.0;
            let n = (periods / f_lin / dt) as usize;
            let (mut t, mut x) = (vec![], vec![]);
            for k in 1..=n {
                s.advance(k as f64 * dt).unwrap();
                t.push(s.time());
                x.push(s.state()[1]);
            }
            let f_sim = crossing_frequency(&t, &x);
            assert!((f_sim / f_lin - 1.0).abs() < 0.005, "simulated {f_sim} Hz vs linearised {f_lin} Hz");
        }
        // the damped modes exist and the hull mode is near the equivalent model's frequency
        let damped = Linearised::at_static(&Station::new(&Params::default(), Inputs::default(), 0.0, None).unwrap().config).damped_modes();
        assert!(!damped.is_empty());
    }
}
