//! The equations of motion linearised about the static state (SPEC §5), for the check of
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

use super::station::Config;
use nalgebra::{Matrix2, Matrix4};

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
        let dq_dth = c.gas.force_slope(&gas) * pose.ratio * pose.ratio + gas.force * c.geometry.ratio_derivative(&pose)
            - c.g * m.first_moment * ss
            + fc * l * ss;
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
        let mut modes: Vec<(f64, f64)> = a
            .complex_eigenvalues()
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| (l.im / (2.0 * std::f64::consts::PI), -l.re / l.norm()))
            .collect();
        modes.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
        modes
    }
}
