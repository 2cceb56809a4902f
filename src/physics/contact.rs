//! Unilateral track/ground contact under the road wheel (docs/model.md §2).
//!
//! Penetration `δ = z_r + R − z_w` (ground height, wheel radius, wheel-centre height).
//! For δ > 0 the upward force on the wheel is `F_c = max(0, k_t·δ + c_t·δ̇)`, else 0: the
//! wheel can lift off. Stored energy `½·k_t·δ²`; dissipated power `(F_c − k_t·δ)·δ̇`.

use super::branch::Clipped;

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
    /// the spring's part `k_t·δ` of the force while in contact, else 0 (N)
    pub spring: f64,
}

impl Contact {
    /// `k_t·δ + c_t·δ̇`: the law before clipping.
    #[inline]
    pub fn law(&self, penetration: f64, rate: f64) -> f64 {
        self.stiffness * penetration + self.damping * rate
    }

    /// The load on the branch the state is on.
    #[inline]
    pub fn load(&self, penetration: f64, rate: f64) -> ContactLoad {
        self.load_on(Clipped::of(penetration, self.law(penetration, rate)), penetration, rate)
    }

    /// The load on a given branch (Model Exchange holds it between events).
    #[inline]
    pub fn load_on(&self, branch: Clipped, penetration: f64, rate: f64) -> ContactLoad {
        let u = branch.load(self.stiffness, self.damping, penetration, rate);
        ContactLoad { force: u.force, energy: u.energy, dissipation: u.dissipation, spring: u.spring }
    }
}
