//! Rubber bump and rebound stops on the arm angle (docs/model.md §2).
//!
//! Below the bump stop the penetration is `e = θ_b − θ`, above the rebound stop
//! `e = θ − θ_r`. The stop torque `τ = max(0, k·e + c·ė)` pushes the arm back into its
//! travel and never pulls. Stored energy `½·k·e²`; dissipated power `(τ − k·e)·ė`, which is
//! `c·ė²` while the law is not clipped and `−k·e·ė ≥ 0` while it is.

use super::branch::Clipped;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stops {
    pub bump_angle: f64,
    pub rebound_angle: f64,
    pub stiffness: f64,
    pub damping: f64,
}

/// Effect of the stops at one arm angle and rate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StopLoad {
    /// torque on the arm, positive in the +θ sense (N·m)
    pub torque: f64,
    /// ½·k·e² (J)
    pub energy: f64,
    /// dissipated power (W)
    pub dissipation: f64,
}

impl Stops {
    /// Penetration and its rate at the bump stop, `(θ_b − θ, −θ̇)`, and at the rebound
    /// stop, `(θ − θ_r, θ̇)`.
    #[inline]
    pub fn penetrations(&self, theta: f64, rate: f64) -> [(f64, f64); 2] {
        [(self.bump_angle - theta, -rate), (theta - self.rebound_angle, rate)]
    }

    /// `k·e + c·ė`: a stop's law before clipping.
    #[inline]
    pub fn law(&self, (e, de): (f64, f64)) -> f64 {
        self.stiffness * e + self.damping * de
    }

    /// The branches the state is on (bump, rebound).
    #[inline]
    pub fn branches(&self, theta: f64, rate: f64) -> [Clipped; 2] {
        self.penetrations(theta, rate).map(|p| Clipped::of(p.0, self.law(p)))
    }

    /// The load on the branches the state is on.
    #[inline]
    pub fn load(&self, theta: f64, rate: f64) -> StopLoad {
        let [bump, rebound] = self.branches(theta, rate);
        self.load_on(bump, rebound, theta, rate)
    }

    /// The load on given branches (Model Exchange holds them between events). The bump
    /// stop's torque is positive (it pushes θ up), the rebound stop's negative.
    #[inline]
    pub fn load_on(&self, bump: Clipped, rebound: Clipped, theta: f64, rate: f64) -> StopLoad {
        let [(eb, deb), (er, der)] = self.penetrations(theta, rate);
        let b = bump.load(self.stiffness, self.damping, eb, deb);
        let r = rebound.load(self.stiffness, self.damping, er, der);
        StopLoad { torque: b.force - r.force, energy: b.energy + r.energy, dissipation: b.dissipation + r.dissipation }
    }

    /// Static stop torque (no rate) and its slope dτ/dθ.
    pub fn static_torque(&self, theta: f64) -> (f64, f64) {
        if theta < self.bump_angle {
            (self.stiffness * (self.bump_angle - theta), -self.stiffness)
        } else if theta > self.rebound_angle {
            (-self.stiffness * (theta - self.rebound_angle), -self.stiffness)
        } else {
            (0.0, 0.0)
        }
    }
}
