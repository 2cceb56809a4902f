//! Rubber bump and rebound stops on the arm angle (SPEC §3).
//!
//! Below the bump stop the penetration is `e = θ_b − θ`, above the rebound stop
//! `e = θ − θ_r`. The stop torque `τ = max(0, k·e + c·ė)` pushes the arm back into its
//! travel and never pulls. Stored energy `½·k·e²`; dissipated power `(τ − k·e)·ė`, which is
//! `c·ė²` while the law is not clipped and `−k·e·ė ≥ 0` while it is.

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
    #[inline]
    pub fn load(&self, theta: f64, rate: f64) -> StopLoad {
        // (penetration, its rate, direction of the torque in θ)
        let (e, de, sign) = if theta < self.bump_angle {
            (self.bump_angle - theta, -rate, 1.0)
        } else if theta > self.rebound_angle {
            (theta - self.rebound_angle, rate, -1.0)
        } else {
            return StopLoad::default();
        };
        let spring = self.stiffness * e;
        let tau = (spring + self.damping * de).max(0.0);
        StopLoad { torque: sign * tau, energy: 0.5 * spring * e, dissipation: (tau - spring) * de }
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
