//! Polytropic gas spring of the hydro-gas unit (SPEC §3).
//!
//! Charged at full rebound: strut length `l_reb`, gas volume `Vc`, absolute pressure `pc`.
//! - volume   `V(l) = Vc − Ap·(l_reb − l)` (must stay > 0)
//! - pressure `p = pc·(Vc/V)^n`
//! - force    `F_gas = (p − p_atm)·Ap`, extending the strut
//! - potential energy, with `dE/dl = −F_gas` and E = 0 at the charge state:
//!   `E(V) = pc·Vc·((V/Vc)^(1−n) − 1)/(n − 1) + p_atm·(V − Vc)`, which tends to
//!   `−pc·Vc·ln(V/Vc) + p_atm·(V − Vc)` as n → 1 (computed with `expm1` so both are exact).

use crate::math;

/// Parameters of the gas spring, with the piston area precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasSpring {
    /// piston area Ap = π·D²/4 (m²)
    pub area: f64,
    /// charge volume Vc (m³)
    pub charge_volume: f64,
    /// charge pressure pc, absolute (Pa)
    pub charge_pressure: f64,
    /// polytropic index n
    pub index: f64,
    /// atmospheric pressure (Pa)
    pub atmospheric: f64,
    /// strut length at the charging position l_reb (m)
    pub charge_length: f64,
}

/// The fraction of the charge volume below which `state_extended` continues the gas law by
/// its tangent: there the pressure is 10^(3n) times the charge pressure (10⁴ at n = 1.4).
pub const EXTENSION_VOLUME: f64 = 1e-3;

/// The gas volume has reached zero: the piston would bottom on the gas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasExhausted {
    pub volume: f64,
}

/// State of the gas at one strut length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasState {
    pub volume: f64,
    pub pressure: f64,
    pub force: f64,
}

impl GasSpring {
    pub fn new(piston_diameter: f64, charge_volume: f64, charge_pressure: f64, index: f64, atmospheric: f64, charge_length: f64) -> Self {
        GasSpring { area: std::f64::consts::PI * piston_diameter * piston_diameter / 4.0, charge_volume, charge_pressure, index, atmospheric, charge_length }
    }

    /// V(l) = Vc − Ap·(l_reb − l) (m³)
    #[inline]
    pub fn volume(&self, length: f64) -> f64 {
        self.charge_volume - self.area * (self.charge_length - length)
    }

    /// Pressure and force at strut length l; an error once V ≤ 0 (or so near 0 that the
    /// pressure is not a finite number).
    #[inline]
    pub fn state(&self, length: f64) -> Result<GasState, GasExhausted> {
        let volume = self.volume(length);
        if !(volume > 0.0) {
            return Err(GasExhausted { volume });
        }
        // (V_c/V)^n as e^(n·ln(V_c/V)): a third cheaper than powf here, within 1e-15
        let pressure = self.charge_pressure * math::exp(self.index * math::ln(self.charge_volume / volume));
        let force = (pressure - self.atmospheric) * self.area;
        if !force.is_finite() {
            // a volume so close to 0 that the pressure overflows: as good as exhausted
            return Err(GasExhausted { volume });
        }
        Ok(GasState { volume, pressure, force })
    }

    /// The gas law continued below `EXTENSION_VOLUME`·Vc by its tangent in V (continuous
    /// with a continuous slope), so that it has a value at every strut length: the trial
    /// states of an importer's solver (Model Exchange) may go where the unit cannot, and
    /// the solver must see a large finite force there (and reject its step), not a failure.
    /// At the real state the volume never gets there: Model Exchange ends the simulation
    /// when it does (`continuous`).
    #[inline]
    pub fn state_extended(&self, length: f64) -> GasState {
        let floor = EXTENSION_VOLUME * self.charge_volume;
        let volume = self.volume(length);
        match self.state(length) {
            Ok(s) if volume >= floor => s,
            _ => {
                let at = self.state(self.charge_length - (self.charge_volume - floor) / self.area).unwrap_or(GasState { volume: floor, pressure: f64::MAX, force: f64::MAX });
                // p(V) ≈ p_f + (dp/dV)_f·(V − V_f), dp/dV = −n·p/V
                let pressure = at.pressure - self.index * at.pressure / floor * (volume - floor);
                GasState { volume, pressure, force: (pressure - self.atmospheric) * self.area }
            }
        }
    }

    /// dF_gas/dl = −n·p·Ap²/V (N/m): the gas force falls as the strut extends.
    pub fn force_slope(&self, gas: &GasState) -> f64 {
        -self.index * gas.pressure * self.area * self.area / gas.volume
    }

    /// Potential energy of gas and atmosphere (J), zero at the charge state.
    pub fn potential(&self, gas: &GasState) -> f64 {
        let x = gas.volume / self.charge_volume;
        let n = self.index;
        let shape = if n == 1.0 { -math::ln(x) } else { math::exp_m1((1.0 - n) * math::ln(x)) / (n - 1.0) };
        self.charge_pressure * self.charge_volume * shape + self.atmospheric * (gas.volume - self.charge_volume)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn potential_is_minus_the_integral_of_force() {
        for n in [1.0, 1.0 + 1e-9, 1.4, 2.0] {
            let gs = GasSpring::new(0.09, 1.2e-3, 110e5, n, 101325.0, 0.66);
            let h = 1e-7;
            for l in [0.52, 0.58, 0.64, 0.70] {
                let e = |l: f64| gs.potential(&gs.state(l).unwrap());
                let de = (e(l + h) - e(l - h)) / (2.0 * h);
                let f = gs.state(l).unwrap().force;
                assert!((de + f).abs() < 1e-5 * f.abs(), "n={n} l={l}: dE/dl={de} F={f}");
            }
        }
    }

    /// The extension is the law itself above the floor, continuous at it, and finite at any
    /// length (a negative volume included).
    #[test]
    fn the_extended_law_continues_the_law() {
        let gs = GasSpring::new(0.09, 1.2e-3, 110e5, 1.4, 101325.0, 0.66);
        let l_floor = 0.66 - (1.2e-3 - EXTENSION_VOLUME * 1.2e-3) / gs.area;
        for l in [0.66, 0.6, 0.5, l_floor + 1e-9] {
            assert_eq!(gs.state_extended(l), gs.state(l).unwrap());
        }
        let (above, below) = (gs.state(l_floor + 1e-12).unwrap(), gs.state_extended(l_floor - 1e-12));
        assert!((above.force - below.force).abs() < 1e-6 * above.force);
        for l in [l_floor - 1e-3, 0.0, -1.0] {
            let s = gs.state_extended(l);
            assert!(s.force.is_finite() && s.force > above.force, "{l}: {s:?}");
        }
    }

    #[test]
    fn charge_state_and_exhaustion() {
        let gs = GasSpring::new(0.09, 1.2e-3, 110e5, 1.4, 101325.0, 0.66);
        let s = gs.state(0.66).unwrap();
        assert_eq!(s.pressure, 110e5);
        assert!((s.force - (110e5 - 101325.0) * gs.area).abs() < 1e-9);
        let l0 = 0.66 - 1.2e-3 / gs.area;
        assert!(gs.state(l0 - 1e-9).is_err());
        assert!(gs.state(l0 + 1e-6).is_ok());
        // the potential's reference: zero at the charge state, for any index
        for n in [1.0, 1.4, 2.0] {
            let gs = GasSpring::new(0.09, 1.2e-3, 110e5, n, 101325.0, 0.66);
            assert_eq!(gs.potential(&gs.state(0.66).unwrap()), 0.0, "n = {n}");
        }
    }
}
