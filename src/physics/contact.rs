//! Unilateral track/ground contact under the road wheel (SPEC §3).
//!
//! Penetration `δ = z_r + R − z_w` (ground height, wheel radius, wheel-centre height).
//! For δ > 0 the upward force on the wheel is `F_c = max(0, k_t·δ + c_t·δ̇)`, else 0: the
//! wheel can lift off. Stored energy `½·k_t·δ²`; dissipated power `(F_c − k_t·δ)·δ̇`.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    pub stiffness: f64,
    pub damping: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactLoad {
    /// upward force on the wheel (N)
    pub force: f64,
    /// ½·k_t·δ² (J)
    pub energy: f64,
    /// dissipated power (W)
    pub dissipation: f64,
}

impl Contact {
    #[inline]
    pub fn load(&self, penetration: f64, rate: f64) -> ContactLoad {
        if penetration <= 0.0 {
            return ContactLoad::default();
        }
        let spring = self.stiffness * penetration;
        let force = (spring + self.damping * rate).max(0.0);
        ContactLoad { force, energy: 0.5 * spring * penetration, dissipation: (force - spring) * rate }
    }
}
