//! Equivalent viscous damper of the hydro-gas unit, acting along the strut (docs/model.md §2).
//!
//! `F_d = −c·l̇`, with `c = c_bump` while the strut shortens (l̇ < 0, bump) and
//! `c = c_rebound` while it lengthens. Dissipated power `−F_d·l̇ = c·l̇² ≥ 0`.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damper {
    /// N·s/m while the strut shortens
    pub bump: f64,
    /// N·s/m while the strut lengthens
    pub rebound: f64,
}

impl Damper {
    /// Coefficient in force for strut velocity l̇ (m/s).
    #[inline]
    pub fn coefficient(&self, velocity: f64) -> f64 {
        if velocity < 0.0 {
            self.bump
        } else {
            self.rebound
        }
    }

    /// Damper force along the strut, positive extending (N).
    #[inline]
    pub fn force(&self, velocity: f64) -> f64 {
        -self.coefficient(velocity) * velocity
    }

    /// The force with the direction given (`bump`: the bump coefficient), as Model Exchange
    /// holds it between events.
    #[inline]
    pub fn force_on(&self, bump: bool, velocity: f64) -> f64 {
        -(if bump { self.bump } else { self.rebound }) * velocity
    }
}
