//! Slider–crank kinematics of the trailing arm and its hydro-gas unit (docs/model.md §1).
//!
//! Positions are relative to the road-arm pivot P in the hull frame, x forward, z up.
//! θ is the arm angle from the hull horizontal, positive when the wheel swings down.
//!
//! - wheel centre  `W = (−L·cos θ, −L·sin θ)`
//! - arm CG        `C = (−Lc·cos θ, −Lc·sin θ)`
//! - crank point   `B = (−r·cos(θ+γ), −r·sin(θ+γ))`
//! - cylinder pin  `A = (x_A, z_A)` (hull-fixed)
//! - strut length  `l(θ) = |B − A|`
//! - velocity ratio `l'(θ) = dl/dθ = (B − A)·B' / l`, with `B' = dB/dθ = (r·sin(θ+γ), −r·cos(θ+γ))`
//! - its derivative `l''(θ) = (r² − (B − A)·B − l'²) / l`, because `B'' = −B` and `|B'| = r`.

use crate::math;

/// Geometry of arm and strut, with `cos γ`, `sin γ` computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// pivot to wheel centre, L (m)
    pub arm_length: f64,
    /// pivot to arm CG, Lc (m)
    pub cg_distance: f64,
    /// crank radius r (m)
    pub crank_radius: f64,
    /// crank angle γ (rad)
    pub crank_angle: f64,
    cos_gamma: f64,
    sin_gamma: f64,
    /// cylinder mount A (m)
    pub mount: [f64; 2],
}

/// Everything the dynamics needs of one arm angle, from a single `sin_cos`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub sin: f64,
    pub cos: f64,
    /// crank point B (m)
    pub b: [f64; 2],
    /// strut length l (m)
    pub length: f64,
    /// velocity ratio l' = dl/dθ (m/rad)
    pub ratio: f64,
}

impl Geometry {
    pub fn new(arm_length: f64, cg_distance: f64, crank_radius: f64, crank_angle: f64, mount: [f64; 2]) -> Self {
        let (sin_gamma, cos_gamma) = math::sin_cos(crank_angle);
        Geometry { arm_length, cg_distance, crank_radius, crank_angle, cos_gamma, sin_gamma, mount }
    }

    /// Pose of the arm and strut at angle θ.
    #[inline]
    pub fn pose(&self, theta: f64) -> Pose {
        let (s, c) = math::sin_cos(theta);
        // cos(θ+γ), sin(θ+γ) by the addition theorem: no second transcendental call.
        let cg = c * self.cos_gamma - s * self.sin_gamma;
        let sg = s * self.cos_gamma + c * self.sin_gamma;
        let r = self.crank_radius;
        let b = [-r * cg, -r * sg];
        let db = [r * sg, -r * cg];
        let d = [b[0] - self.mount[0], b[1] - self.mount[1]];
        let length = (d[0] * d[0] + d[1] * d[1]).sqrt();
        let ratio = (d[0] * db[0] + d[1] * db[1]) / length;
        Pose { sin: s, cos: c, b, length, ratio }
    }

    /// Strut length l(θ) (m).
    pub fn strut_length(&self, theta: f64) -> f64 {
        self.pose(theta).length
    }

    /// Second derivative l''(θ) (m/rad²).
    pub fn ratio_derivative(&self, pose: &Pose) -> f64 {
        let r = self.crank_radius;
        let d = [pose.b[0] - self.mount[0], pose.b[1] - self.mount[1]];
        let d_dot_b = d[0] * pose.b[0] + d[1] * pose.b[1];
        (r * r - d_dot_b - pose.ratio * pose.ratio) / pose.length
    }

    /// Arm angles (rad, in (−π, π]) of the two dead centres, where l' = 0: the crank PB lies
    /// along the line PA. Returns (shortest strut, longest strut).
    ///
    /// l' = 0 ⇔ A·B' = 0 ⇔ tan(θ+γ) = z_A/x_A. B points towards A (shortest) when
    /// θ+γ = atan2(z_A, x_A) + π, away from A (longest) when θ+γ = atan2(z_A, x_A).
    pub fn dead_centres(&self) -> (f64, f64) {
        let phi = math::atan2(self.mount[1], self.mount[0]);
        let wrap = |a: f64| {
            let mut a = a % (2.0 * std::f64::consts::PI);
            if a > std::f64::consts::PI {
                a -= 2.0 * std::f64::consts::PI;
            }
            if a <= -std::f64::consts::PI {
                a += 2.0 * std::f64::consts::PI;
            }
            a
        };
        (wrap(phi + std::f64::consts::PI - self.crank_angle), wrap(phi - self.crank_angle))
    }

    /// The smallest strut length over the arm travel [θ_lo, θ_hi]: at an end, or at the
    /// shortest dead centre where it lies inside.
    pub fn min_length_over(&self, lo: f64, hi: f64) -> f64 {
        let mut m = self.strut_length(lo).min(self.strut_length(hi));
        let (short, _) = self.dead_centres();
        for k in -2..=2 {
            let a = short + k as f64 * 2.0 * std::f64::consts::PI;
            if a > lo && a < hi {
                m = m.min(self.strut_length(a));
            }
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_geometry() -> Geometry {
        Geometry::new(0.5, 0.25, 0.15, -std::f64::consts::FRAC_PI_2, [0.55, 0.13])
    }

    /// Closed form for γ = −90°: B = (−r·sin θ, r·cos θ), so
    /// l² = (r sin θ + x_A)² + (r cos θ − z_A)² and l l' = r·(x_A cos θ + z_A sin θ).
    #[test]
    fn strut_length_and_ratio_match_closed_form() {
        let g = default_geometry();
        let (r, xa, za) = (0.15, 0.55, 0.13);
        for i in 0..=120 {
            let th = (-60.0 + i as f64).to_radians();
            let p = g.pose(th);
            let l = ((r * th.sin() + xa).powi(2) + (r * th.cos() - za).powi(2)).sqrt();
            let lp = r * (xa * th.cos() + za * th.sin()) / l;
            assert!((p.length - l).abs() < 1e-14, "l at {th}: {} vs {}", p.length, l);
            assert!((p.ratio - lp).abs() < 1e-14, "l' at {th}: {} vs {}", p.ratio, lp);
        }
    }

    #[test]
    fn ratio_and_its_derivative_match_finite_differences() {
        let g = Geometry::new(0.5, 0.25, 0.17, -1.3, [0.5, 0.2]);
        let h = 1e-6;
        for i in 0..=40 {
            let th = -0.5 + 0.03 * i as f64;
            let p = g.pose(th);
            let fd = (g.strut_length(th + h) - g.strut_length(th - h)) / (2.0 * h);
            assert!((p.ratio - fd).abs() < 1e-8, "l' {} vs fd {}", p.ratio, fd);
            let fd2 = (g.pose(th + h).ratio - g.pose(th - h).ratio) / (2.0 * h);
            assert!((g.ratio_derivative(&p) - fd2).abs() < 1e-7);
        }
    }

    #[test]
    fn dead_centres_have_zero_ratio_and_extreme_length() {
        let g = default_geometry();
        let (short, long) = g.dead_centres();
        assert!(g.pose(short).ratio.abs() < 1e-12);
        assert!(g.pose(long).ratio.abs() < 1e-12);
        let lmin = 0.55f64.hypot(0.13) - 0.15;
        let lmax = 0.55f64.hypot(0.13) + 0.15;
        assert!((g.strut_length(short) - lmin).abs() < 1e-12);
        assert!((g.strut_length(long) - lmax).abs() < 1e-12);
        assert!((g.min_length_over(-3.0, 3.0) - lmin).abs() < 1e-12);
    }
}
