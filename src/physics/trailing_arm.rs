//! Equations of motion of the trailing-arm station (docs/model.md §3), from Lagrange's equations.
//!
//! Coordinates: hull displacement z, arm angle θ. With `m_u = m_w + m_a`, `M = M_s + m_u`,
//! `S = m_w·L + m_a·L_c`, `J_p = m_w·L² + m_a·L_c² + I_a`, the kinetic energy is
//! `T = ½·M·ż² + ½·J_p·θ̇² − S·cos θ·ż·θ̇`, and Lagrange's equations give
//!
//! ```text
//!   M·z̈ − S·cos θ·θ̈ + S·sin θ·θ̇² = Q_z = F_c − M·g
//!  −S·cos θ·z̈ + J_p·θ̈            = Q_θ = F_s·l'(θ) + g·S·cos θ − F_c·L·cos θ + τ_stop
//! ```
//!
//! (the θ equation has no velocity term: d/dt(∂T/∂θ̇) = J_p·θ̈ − S·cos θ·z̈ + S·sin θ·ż·θ̇
//! cancels ∂T/∂θ = S·sin θ·ż·θ̇). In hullDriven z̈ is prescribed and only the θ equation is
//! integrated.
//!
//! Loads of the station on the hull at P (from the momentum of arm and wheel):
//! - vertical   `F_z = F_c − m_u·g − m_u·z̈ + S·(cos θ·θ̈ − sin θ·θ̇²)`
//! - horizontal `F_x = −S·(sin θ·θ̈ + cos θ·θ̇²)`
//! - moment     `M_P = −(F_s·l'(θ) + τ_stop)` (counter-clockwise, nose-up positive): the
//!   pivot reaction passes through P and the strut's two end forces have no resultant moment,
//!   so only the strut torque and the stop torque on the arm are returned to the hull.
//!
//! In freeHull the hull's own equation `M_s·z̈ = F_z − M_s·g` is the sum of the two above.

/// Mass properties of the station.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    pub hull: f64,
    pub wheel: f64,
    pub arm: f64,
    pub arm_inertia: f64,
    pub arm_length: f64,
    pub cg_distance: f64,
    /// m_u = m_w + m_a
    pub unsprung: f64,
    /// M = M_s + m_u
    pub total: f64,
    /// S = m_w·L + m_a·L_c
    pub first_moment: f64,
    /// J_p = m_w·L² + m_a·L_c² + I_a
    pub pivot_inertia: f64,
}

impl Inertia {
    pub fn new(hull: f64, wheel: f64, arm: f64, arm_inertia: f64, arm_length: f64, cg_distance: f64) -> Self {
        let unsprung = wheel + arm;
        Inertia {
            hull,
            wheel,
            arm,
            arm_inertia,
            arm_length,
            cg_distance,
            unsprung,
            total: hull + unsprung,
            first_moment: wheel * arm_length + arm * cg_distance,
            pivot_inertia: wheel * arm_length * arm_length + arm * cg_distance * cg_distance + arm_inertia,
        }
    }

    /// (z̈, θ̈) of the free hull: the 2×2 mass matrix `[[M, −S c], [−S c, J_p]]` inverted in
    /// closed form (its determinant `M·J_p − S²c²` is positive: J_p > S²/m_u ≥ S²/M).
    #[inline]
    pub fn free_accelerations(&self, cos: f64, sin: f64, omega: f64, q_z: f64, q_theta: f64) -> (f64, f64) {
        let sc = self.first_moment * cos;
        let det = self.total * self.pivot_inertia - sc * sc;
        let rz = q_z - self.first_moment * sin * omega * omega;
        ((self.pivot_inertia * rz + sc * q_theta) / det, (sc * rz + self.total * q_theta) / det)
    }

    /// θ̈ with the hull acceleration prescribed.
    #[inline]
    pub fn driven_acceleration(&self, cos: f64, z_acc: f64, q_theta: f64) -> f64 {
        (q_theta + self.first_moment * cos * z_acc) / self.pivot_inertia
    }

    /// (F_z, F_x): force of the station on the hull at P (N).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn hull_force(&self, cos: f64, sin: f64, omega: f64, theta_acc: f64, z_acc: f64, contact: f64, g: f64) -> (f64, f64) {
        let s = self.first_moment;
        let fz = contact - self.unsprung * (g + z_acc) + s * (cos * theta_acc - sin * omega * omega);
        let fx = -s * (sin * theta_acc + cos * omega * omega);
        (fz, fx)
    }
}
